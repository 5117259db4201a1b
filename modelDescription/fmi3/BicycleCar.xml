<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="BicycleCar" instantiationToken="{9e3ea4e6-6c8c-86be-ab6c-6b220f245d3c}" description="Bicycle car: body bounce and pitch on front and rear wheels (thesis §2.2.3, matrices 2.18–2.20)" generationTool="ridefmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="BicycleCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="BicycleCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="3" providesIntermediateUpdate="true" recommendedIntermediateInputSmoothness="0" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="Angle" quantity="Angle" unit="rad"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s"/>
    <Float64Type name="AngularAcceleration" quantity="AngularAcceleration" unit="rad/s2"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
    <Float64Type name="MomentOfInertia" quantity="MomentOfInertia" unit="kg.m2"/>
    <Float64Type name="TranslationalSpringConstant" quantity="TranslationalSpringConstant" unit="N/m"/>
    <Float64Type name="TranslationalDampingConstant" quantity="TranslationalDampingConstant" unit="N.s/m"/>
    <Float64Type name="Rate" quantity="Rate" unit="1/s"/>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="DimensionlessRatio" quantity="DimensionlessRatio" unit="1"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi3Warning"/>
    <Category name="logStatusError" description="Calls that return fmi3Error: what was wrong"/>
    <Category name="logStatusFatal" description="Calls that return fmi3Fatal"/>
    <Category name="logCalls" description="Every FMI call with its arguments (only when named: logging on alone leaves it off)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="72" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="body.mass" valueReference="0" description="Mass of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="542.5"/>
    <Float64 name="body.pitchInertia" valueReference="1" description="Pitch moment of inertia of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="MomentOfInertia" start="1100"/>
    <Float64 name="front.wheel.mass" valueReference="2" description="Mass of the front wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="40"/>
    <Float64 name="rear.wheel.mass" valueReference="3" description="Mass of the rear wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="40"/>
    <Float64 name="front.distance" valueReference="4" description="Distance a1 from the centre of gravity to the front axle (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Length" start="1.4"/>
    <Float64 name="rear.distance" valueReference="5" description="Distance a2 from the centre of gravity to the rear axle (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Length" start="1.47"/>
    <Float64 name="front.suspension.stiffness" valueReference="6" description="Stiffness of the front suspension" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="10000" min="0"/>
    <Float64 name="front.suspension.damping" valueReference="7" description="Viscous damping of the front suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="rear.suspension.stiffness" valueReference="8" description="Stiffness of the rear suspension" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="10000" min="0"/>
    <Float64 name="rear.suspension.damping" valueReference="9" description="Viscous damping of the rear suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="front.tire.stiffness" valueReference="10" description="Stiffness of the front tire" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="150000" min="0"/>
    <Float64 name="front.tire.damping" valueReference="11" description="Viscous damping of the front tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="rear.tire.stiffness" valueReference="12" description="Stiffness of the rear tire" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="150000" min="0"/>
    <Float64 name="rear.tire.damping" valueReference="13" description="Viscous damping of the rear tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="rayleigh.alpha" valueReference="14" description="Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)" causality="parameter" variability="tunable" initial="exact" declaredType="Rate" start="0" min="0"/>
    <Float64 name="rayleigh.beta" valueReference="15" description="Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k" causality="parameter" variability="tunable" initial="exact" declaredType="Time" start="0.08" min="0"/>
    <Float64 name="start.body.z" valueReference="16" description="Initial value of body.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.body.pitch" valueReference="17" description="Initial value of body.pitch (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0"/>
    <Float64 name="start.front.wheel.z" valueReference="18" description="Initial value of front.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.rear.wheel.z" valueReference="19" description="Initial value of rear.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.body.v" valueReference="20" description="Initial value of body.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="start.body.pitchRate" valueReference="21" description="Initial value of body.pitchRate (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0"/>
    <Float64 name="start.front.wheel.v" valueReference="22" description="Initial value of front.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="start.rear.wheel.v" valueReference="23" description="Initial value of rear.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="front.road.z" valueReference="24" description="Road elevation under the front wheel, positive up" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Length" start="0"/>
    <Float64 name="front.road.v" valueReference="25" description="Vertical velocity of the road under the front wheel (time derivative of front.road.z)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="rear.road.z" valueReference="26" description="Road elevation under the rear wheel, positive up" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Length" start="0"/>
    <Float64 name="rear.road.v" valueReference="27" description="Vertical velocity of the road under the rear wheel (time derivative of rear.road.z)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="front.suspension.force" valueReference="28" description="Force of an actuator in parallel with the front suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="0"/>
    <Float64 name="rear.suspension.force" valueReference="29" description="Force of an actuator in parallel with the rear suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="0"/>
    <Float64 name="body.z" valueReference="30" description="Vertical displacement of the body from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="body.v" valueReference="31" description="Vertical velocity of the body" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="body.a" valueReference="32" description="Vertical acceleration of the body" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="body.pitch" valueReference="33" description="Pitch angle of the body, positive when the front goes down" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="body.pitchRate" valueReference="34" description="Pitch rate of the body" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="body.pitchAcc" valueReference="35" description="Pitch acceleration of the body" causality="output" variability="continuous" initial="calculated" declaredType="AngularAcceleration"/>
    <Float64 name="front.wheel.z" valueReference="36" description="Vertical displacement of the front wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.wheel.v" valueReference="37" description="Vertical velocity of the front wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="front.wheel.a" valueReference="38" description="Vertical acceleration of the front wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="rear.wheel.z" valueReference="39" description="Vertical displacement of the rear wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.wheel.v" valueReference="40" description="Vertical velocity of the rear wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.wheel.a" valueReference="41" description="Vertical acceleration of the rear wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="front.suspension.deflection" valueReference="42" description="Deflection of the front suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.suspension.deflection" valueReference="43" description="Deflection of the rear suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.tire.deflection" valueReference="44" description="Deflection of the front tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.tire.deflection" valueReference="45" description="Deflection of the rear tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.tire.force" valueReference="46" description="Dynamic load of the front tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="rear.tire.force" valueReference="47" description="Dynamic load of the rear tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="front.suspension.velocity" valueReference="48" description="Extension rate of the front suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.suspension.velocity" valueReference="49" description="Extension rate of the rear suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="front.body.z" valueReference="50" description="Vertical displacement of the body above the front axle" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.body.v" valueReference="51" description="Vertical velocity of the body above the front axle" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="front.body.a" valueReference="52" description="Vertical acceleration of the body above the front axle" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="rear.body.z" valueReference="53" description="Vertical displacement of the body above the rear axle" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.body.v" valueReference="54" description="Vertical velocity of the body above the rear axle" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.body.a" valueReference="55" description="Vertical acceleration of the body above the rear axle" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="modal.omega[1]" valueReference="56" description="Undamped natural frequency 1 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[2]" valueReference="57" description="Undamped natural frequency 2 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[3]" valueReference="58" description="Undamped natural frequency 3 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[4]" valueReference="59" description="Undamped natural frequency 4 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.zeta[1]" valueReference="60" description="Modal damping ratio of mode 1: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[2]" valueReference="61" description="Modal damping ratio of mode 2: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[3]" valueReference="62" description="Modal damping ratio of mode 3: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[4]" valueReference="63" description="Modal damping ratio of mode 4: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="der(body.z)" valueReference="64" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="30"/>
    <Float64 name="der(body.pitch)" valueReference="65" description="Time derivative of body.pitch" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity" derivative="33"/>
    <Float64 name="der(front.wheel.z)" valueReference="66" description="Time derivative of front.wheel.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="36"/>
    <Float64 name="der(rear.wheel.z)" valueReference="67" description="Time derivative of rear.wheel.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="39"/>
    <Float64 name="der(body.v)" valueReference="68" description="Time derivative of body.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="31"/>
    <Float64 name="der(body.pitchRate)" valueReference="69" description="Time derivative of body.pitchRate" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration" derivative="34"/>
    <Float64 name="der(front.wheel.v)" valueReference="70" description="Time derivative of front.wheel.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="37"/>
    <Float64 name="der(rear.wheel.v)" valueReference="71" description="Time derivative of rear.wheel.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="40"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="30" dependencies="30" dependenciesKind="constant"/>
    <Output valueReference="31" dependencies="31" dependenciesKind="constant"/>
    <Output valueReference="32" dependencies="0 4 5 6 7 8 9 14 15 28 29 30 31 33 34 36 37 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="33" dependencies="33" dependenciesKind="constant"/>
    <Output valueReference="34" dependencies="34" dependenciesKind="constant"/>
    <Output valueReference="35" dependencies="1 4 5 6 7 8 9 14 15 28 29 30 31 33 34 36 37 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="36" dependencies="36" dependenciesKind="constant"/>
    <Output valueReference="37" dependencies="37" dependenciesKind="constant"/>
    <Output valueReference="38" dependencies="2 4 6 7 10 11 14 15 24 25 28 30 31 33 34 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="39" dependencies="39" dependenciesKind="constant"/>
    <Output valueReference="40" dependencies="40" dependenciesKind="constant"/>
    <Output valueReference="41" dependencies="3 5 8 9 12 13 14 15 26 27 29 30 31 33 34 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="42" dependencies="4 30 33 36" dependenciesKind="dependent constant tunable constant"/>
    <Output valueReference="43" dependencies="5 30 33 39" dependenciesKind="dependent constant tunable constant"/>
    <Output valueReference="44" dependencies="24 36" dependenciesKind="constant constant"/>
    <Output valueReference="45" dependencies="26 39" dependenciesKind="constant constant"/>
    <Output valueReference="46" dependencies="10 11 15 24 25 36 37" dependenciesKind="dependent dependent dependent tunable tunable tunable tunable"/>
    <Output valueReference="47" dependencies="12 13 15 26 27 39 40" dependenciesKind="dependent dependent dependent tunable tunable tunable tunable"/>
    <Output valueReference="48" dependencies="4 31 34 37" dependenciesKind="dependent constant tunable constant"/>
    <Output valueReference="49" dependencies="5 31 34 40" dependenciesKind="dependent constant tunable constant"/>
    <Output valueReference="50" dependencies="4 30 33" dependenciesKind="dependent constant tunable"/>
    <Output valueReference="51" dependencies="4 31 34" dependenciesKind="dependent constant tunable"/>
    <Output valueReference="52" dependencies="0 1 4 5 6 7 8 9 14 15 28 29 30 31 33 34 36 37 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="53" dependencies="5 30 33" dependenciesKind="dependent constant tunable"/>
    <Output valueReference="54" dependencies="5 31 34" dependenciesKind="dependent constant tunable"/>
    <Output valueReference="55" dependencies="0 1 4 5 6 7 8 9 14 15 28 29 30 31 33 34 36 37 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="64" dependencies="31" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="65" dependencies="34" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="66" dependencies="37" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="67" dependencies="40" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="68" dependencies="0 4 5 6 7 8 9 14 15 28 29 30 31 33 34 36 37 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="69" dependencies="1 4 5 6 7 8 9 14 15 28 29 30 31 33 34 36 37 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="70" dependencies="2 4 6 7 10 11 14 15 24 25 28 30 31 33 34 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="71" dependencies="3 5 8 9 12 13 14 15 26 27 29 30 31 33 34 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <InitialUnknown valueReference="30" dependencies="16"/>
    <InitialUnknown valueReference="31" dependencies="20"/>
    <InitialUnknown valueReference="32" dependencies="0 4 5 6 7 8 9 14 15 16 17 18 19 20 21 22 23 28 29"/>
    <InitialUnknown valueReference="33" dependencies="17"/>
    <InitialUnknown valueReference="34" dependencies="21"/>
    <InitialUnknown valueReference="35" dependencies="1 4 5 6 7 8 9 14 15 16 17 18 19 20 21 22 23 28 29"/>
    <InitialUnknown valueReference="36" dependencies="18"/>
    <InitialUnknown valueReference="37" dependencies="22"/>
    <InitialUnknown valueReference="38" dependencies="2 4 6 7 10 11 14 15 16 17 18 20 21 22 24 25 28"/>
    <InitialUnknown valueReference="39" dependencies="19"/>
    <InitialUnknown valueReference="40" dependencies="23"/>
    <InitialUnknown valueReference="41" dependencies="3 5 8 9 12 13 14 15 16 17 19 20 21 23 26 27 29"/>
    <InitialUnknown valueReference="42" dependencies="4 16 17 18"/>
    <InitialUnknown valueReference="43" dependencies="5 16 17 19"/>
    <InitialUnknown valueReference="44" dependencies="18 24"/>
    <InitialUnknown valueReference="45" dependencies="19 26"/>
    <InitialUnknown valueReference="46" dependencies="10 11 15 18 22 24 25"/>
    <InitialUnknown valueReference="47" dependencies="12 13 15 19 23 26 27"/>
    <InitialUnknown valueReference="48" dependencies="4 20 21 22"/>
    <InitialUnknown valueReference="49" dependencies="5 20 21 23"/>
    <InitialUnknown valueReference="50" dependencies="4 16 17"/>
    <InitialUnknown valueReference="51" dependencies="4 20 21"/>
    <InitialUnknown valueReference="52" dependencies="0 1 4 5 6 7 8 9 14 15 16 17 18 19 20 21 22 23 28 29"/>
    <InitialUnknown valueReference="53" dependencies="5 16 17"/>
    <InitialUnknown valueReference="54" dependencies="5 20 21"/>
    <InitialUnknown valueReference="55" dependencies="0 1 4 5 6 7 8 9 14 15 16 17 18 19 20 21 22 23 28 29"/>
    <InitialUnknown valueReference="56" dependencies="0 1 2 3 4 5 6 8 10 12"/>
    <InitialUnknown valueReference="57" dependencies="0 1 2 3 4 5 6 8 10 12"/>
    <InitialUnknown valueReference="58" dependencies="0 1 2 3 4 5 6 8 10 12"/>
    <InitialUnknown valueReference="59" dependencies="0 1 2 3 4 5 6 8 10 12"/>
    <InitialUnknown valueReference="60" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
    <InitialUnknown valueReference="61" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
    <InitialUnknown valueReference="62" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
    <InitialUnknown valueReference="63" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
    <InitialUnknown valueReference="64" dependencies="20"/>
    <InitialUnknown valueReference="65" dependencies="21"/>
    <InitialUnknown valueReference="66" dependencies="22"/>
    <InitialUnknown valueReference="67" dependencies="23"/>
    <InitialUnknown valueReference="68" dependencies="0 4 5 6 7 8 9 14 15 16 17 18 19 20 21 22 23 28 29"/>
    <InitialUnknown valueReference="69" dependencies="1 4 5 6 7 8 9 14 15 16 17 18 19 20 21 22 23 28 29"/>
    <InitialUnknown valueReference="70" dependencies="2 4 6 7 10 11 14 15 16 17 18 20 21 22 24 25 28"/>
    <InitialUnknown valueReference="71" dependencies="3 5 8 9 12 13 14 15 16 17 19 20 21 23 26 27 29"/>
  </ModelStructure>
</fmiModelDescription>
