<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HalfCar" instantiationToken="{f4727546-e5fe-8538-958f-044b6fc2532d}" description="Half car: body bounce and roll on left and right wheels, with anti-roll bar (thesis §2.2.4, matrices 2.27–2.29)" generationTool="ridefmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="HalfCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="HalfCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="3" providesIntermediateUpdate="true" recommendedIntermediateInputSmoothness="0" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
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
    <Float64Type name="RotationalSpringConstant" quantity="RotationalSpringConstant" unit="N.m/rad"/>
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
    <Float64 name="time" valueReference="73" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="body.mass" valueReference="0" description="Mass of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="542.5"/>
    <Float64 name="body.rollInertia" valueReference="1" description="Roll moment of inertia of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="MomentOfInertia" start="820"/>
    <Float64 name="left.wheel.mass" valueReference="2" description="Mass of the left wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="40"/>
    <Float64 name="right.wheel.mass" valueReference="3" description="Mass of the right wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="40"/>
    <Float64 name="left.distance" valueReference="4" description="Lateral distance b1 from the centre of gravity to the left wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Length" start="0.7"/>
    <Float64 name="right.distance" valueReference="5" description="Lateral distance b2 from the centre of gravity to the right wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Length" start="0.75"/>
    <Float64 name="left.suspension.stiffness" valueReference="6" description="Stiffness of the left suspension" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="10000" min="0"/>
    <Float64 name="left.suspension.damping" valueReference="7" description="Viscous damping of the left suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="right.suspension.stiffness" valueReference="8" description="Stiffness of the right suspension" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="10000" min="0"/>
    <Float64 name="right.suspension.damping" valueReference="9" description="Viscous damping of the right suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="left.tire.stiffness" valueReference="10" description="Stiffness of the left tire" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="150000" min="0"/>
    <Float64 name="left.tire.damping" valueReference="11" description="Viscous damping of the left tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="right.tire.stiffness" valueReference="12" description="Stiffness of the right tire" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="150000" min="0"/>
    <Float64 name="right.tire.damping" valueReference="13" description="Viscous damping of the right tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="antiroll.stiffness" valueReference="14" description="Stiffness of the anti-roll bar" causality="parameter" variability="tunable" initial="exact" declaredType="RotationalSpringConstant" start="0" min="0"/>
    <Float64 name="rayleigh.alpha" valueReference="15" description="Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)" causality="parameter" variability="tunable" initial="exact" declaredType="Rate" start="0" min="0"/>
    <Float64 name="rayleigh.beta" valueReference="16" description="Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k" causality="parameter" variability="tunable" initial="exact" declaredType="Time" start="0.08" min="0"/>
    <Float64 name="start.body.z" valueReference="17" description="Initial value of body.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.body.roll" valueReference="18" description="Initial value of body.roll (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0"/>
    <Float64 name="start.left.wheel.z" valueReference="19" description="Initial value of left.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.right.wheel.z" valueReference="20" description="Initial value of right.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.body.v" valueReference="21" description="Initial value of body.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="start.body.rollRate" valueReference="22" description="Initial value of body.rollRate (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0"/>
    <Float64 name="start.left.wheel.v" valueReference="23" description="Initial value of left.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="start.right.wheel.v" valueReference="24" description="Initial value of right.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="left.road.z" valueReference="25" description="Road elevation under the left wheel, positive up" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Length" start="0"/>
    <Float64 name="left.road.v" valueReference="26" description="Vertical velocity of the road under the left wheel (time derivative of left.road.z)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="right.road.z" valueReference="27" description="Road elevation under the right wheel, positive up" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Length" start="0"/>
    <Float64 name="right.road.v" valueReference="28" description="Vertical velocity of the road under the right wheel (time derivative of right.road.z)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="left.suspension.force" valueReference="29" description="Force of an actuator in parallel with the left suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="0"/>
    <Float64 name="right.suspension.force" valueReference="30" description="Force of an actuator in parallel with the right suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="0"/>
    <Float64 name="body.z" valueReference="31" description="Vertical displacement of the body from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="body.v" valueReference="32" description="Vertical velocity of the body" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="body.a" valueReference="33" description="Vertical acceleration of the body" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="body.roll" valueReference="34" description="Roll angle of the body, positive when the left side goes up" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="body.rollRate" valueReference="35" description="Roll rate of the body" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="body.rollAcc" valueReference="36" description="Roll acceleration of the body" causality="output" variability="continuous" initial="calculated" declaredType="AngularAcceleration"/>
    <Float64 name="left.wheel.z" valueReference="37" description="Vertical displacement of the left wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="left.wheel.v" valueReference="38" description="Vertical velocity of the left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="left.wheel.a" valueReference="39" description="Vertical acceleration of the left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="right.wheel.z" valueReference="40" description="Vertical displacement of the right wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="right.wheel.v" valueReference="41" description="Vertical velocity of the right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="right.wheel.a" valueReference="42" description="Vertical acceleration of the right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="left.suspension.deflection" valueReference="43" description="Deflection of the left suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="right.suspension.deflection" valueReference="44" description="Deflection of the right suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="left.tire.deflection" valueReference="45" description="Deflection of the left tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="right.tire.deflection" valueReference="46" description="Deflection of the right tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="left.tire.force" valueReference="47" description="Dynamic load of the left tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="right.tire.force" valueReference="48" description="Dynamic load of the right tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="left.suspension.velocity" valueReference="49" description="Extension rate of the left suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="right.suspension.velocity" valueReference="50" description="Extension rate of the right suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="left.body.z" valueReference="51" description="Vertical displacement of the body above the left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="left.body.v" valueReference="52" description="Vertical velocity of the body above the left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="left.body.a" valueReference="53" description="Vertical acceleration of the body above the left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="right.body.z" valueReference="54" description="Vertical displacement of the body above the right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="right.body.v" valueReference="55" description="Vertical velocity of the body above the right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="right.body.a" valueReference="56" description="Vertical acceleration of the body above the right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="modal.omega[1]" valueReference="57" description="Undamped natural frequency 1 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[2]" valueReference="58" description="Undamped natural frequency 2 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[3]" valueReference="59" description="Undamped natural frequency 3 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[4]" valueReference="60" description="Undamped natural frequency 4 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.zeta[1]" valueReference="61" description="Modal damping ratio of mode 1: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[2]" valueReference="62" description="Modal damping ratio of mode 2: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[3]" valueReference="63" description="Modal damping ratio of mode 3: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[4]" valueReference="64" description="Modal damping ratio of mode 4: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="der(body.z)" valueReference="65" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="31"/>
    <Float64 name="der(body.roll)" valueReference="66" description="Time derivative of body.roll" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity" derivative="34"/>
    <Float64 name="der(left.wheel.z)" valueReference="67" description="Time derivative of left.wheel.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="37"/>
    <Float64 name="der(right.wheel.z)" valueReference="68" description="Time derivative of right.wheel.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="40"/>
    <Float64 name="der(body.v)" valueReference="69" description="Time derivative of body.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="32"/>
    <Float64 name="der(body.rollRate)" valueReference="70" description="Time derivative of body.rollRate" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration" derivative="35"/>
    <Float64 name="der(left.wheel.v)" valueReference="71" description="Time derivative of left.wheel.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="38"/>
    <Float64 name="der(right.wheel.v)" valueReference="72" description="Time derivative of right.wheel.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="41"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="31" dependencies="31" dependenciesKind="constant"/>
    <Output valueReference="32" dependencies="32" dependenciesKind="constant"/>
    <Output valueReference="33" dependencies="0 4 5 6 7 8 9 15 16 29 30 31 32 34 35 37 38 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="34" dependencies="34" dependenciesKind="constant"/>
    <Output valueReference="35" dependencies="35" dependenciesKind="constant"/>
    <Output valueReference="36" dependencies="1 4 5 6 7 8 9 14 15 16 29 30 31 32 34 35 37 38 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="37" dependencies="37" dependenciesKind="constant"/>
    <Output valueReference="38" dependencies="38" dependenciesKind="constant"/>
    <Output valueReference="39" dependencies="2 4 6 7 10 11 15 16 25 26 29 31 32 34 35 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="40" dependencies="40" dependenciesKind="constant"/>
    <Output valueReference="41" dependencies="41" dependenciesKind="constant"/>
    <Output valueReference="42" dependencies="3 5 8 9 12 13 15 16 27 28 30 31 32 34 35 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="43" dependencies="4 31 34 37" dependenciesKind="dependent constant tunable constant"/>
    <Output valueReference="44" dependencies="5 31 34 40" dependenciesKind="dependent constant tunable constant"/>
    <Output valueReference="45" dependencies="25 37" dependenciesKind="constant constant"/>
    <Output valueReference="46" dependencies="27 40" dependenciesKind="constant constant"/>
    <Output valueReference="47" dependencies="10 11 16 25 26 37 38" dependenciesKind="dependent dependent dependent tunable tunable tunable tunable"/>
    <Output valueReference="48" dependencies="12 13 16 27 28 40 41" dependenciesKind="dependent dependent dependent tunable tunable tunable tunable"/>
    <Output valueReference="49" dependencies="4 32 35 38" dependenciesKind="dependent constant tunable constant"/>
    <Output valueReference="50" dependencies="5 32 35 41" dependenciesKind="dependent constant tunable constant"/>
    <Output valueReference="51" dependencies="4 31 34" dependenciesKind="dependent constant tunable"/>
    <Output valueReference="52" dependencies="4 32 35" dependenciesKind="dependent constant tunable"/>
    <Output valueReference="53" dependencies="0 1 4 5 6 7 8 9 14 15 16 29 30 31 32 34 35 37 38 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="54" dependencies="5 31 34" dependenciesKind="dependent constant tunable"/>
    <Output valueReference="55" dependencies="5 32 35" dependenciesKind="dependent constant tunable"/>
    <Output valueReference="56" dependencies="0 1 4 5 6 7 8 9 14 15 16 29 30 31 32 34 35 37 38 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="65" dependencies="32" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="66" dependencies="35" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="67" dependencies="38" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="68" dependencies="41" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="69" dependencies="0 4 5 6 7 8 9 15 16 29 30 31 32 34 35 37 38 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="70" dependencies="1 4 5 6 7 8 9 14 15 16 29 30 31 32 34 35 37 38 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="71" dependencies="2 4 6 7 10 11 15 16 25 26 29 31 32 34 35 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="72" dependencies="3 5 8 9 12 13 15 16 27 28 30 31 32 34 35 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <InitialUnknown valueReference="31" dependencies="17"/>
    <InitialUnknown valueReference="32" dependencies="21"/>
    <InitialUnknown valueReference="33" dependencies="0 4 5 6 7 8 9 15 16 17 18 19 20 21 22 23 24 29 30"/>
    <InitialUnknown valueReference="34" dependencies="18"/>
    <InitialUnknown valueReference="35" dependencies="22"/>
    <InitialUnknown valueReference="36" dependencies="1 4 5 6 7 8 9 14 15 16 17 18 19 20 21 22 23 24 29 30"/>
    <InitialUnknown valueReference="37" dependencies="19"/>
    <InitialUnknown valueReference="38" dependencies="23"/>
    <InitialUnknown valueReference="39" dependencies="2 4 6 7 10 11 15 16 17 18 19 21 22 23 25 26 29"/>
    <InitialUnknown valueReference="40" dependencies="20"/>
    <InitialUnknown valueReference="41" dependencies="24"/>
    <InitialUnknown valueReference="42" dependencies="3 5 8 9 12 13 15 16 17 18 20 21 22 24 27 28 30"/>
    <InitialUnknown valueReference="43" dependencies="4 17 18 19"/>
    <InitialUnknown valueReference="44" dependencies="5 17 18 20"/>
    <InitialUnknown valueReference="45" dependencies="19 25"/>
    <InitialUnknown valueReference="46" dependencies="20 27"/>
    <InitialUnknown valueReference="47" dependencies="10 11 16 19 23 25 26"/>
    <InitialUnknown valueReference="48" dependencies="12 13 16 20 24 27 28"/>
    <InitialUnknown valueReference="49" dependencies="4 21 22 23"/>
    <InitialUnknown valueReference="50" dependencies="5 21 22 24"/>
    <InitialUnknown valueReference="51" dependencies="4 17 18"/>
    <InitialUnknown valueReference="52" dependencies="4 21 22"/>
    <InitialUnknown valueReference="53" dependencies="0 1 4 5 6 7 8 9 14 15 16 17 18 19 20 21 22 23 24 29 30"/>
    <InitialUnknown valueReference="54" dependencies="5 17 18"/>
    <InitialUnknown valueReference="55" dependencies="5 21 22"/>
    <InitialUnknown valueReference="56" dependencies="0 1 4 5 6 7 8 9 14 15 16 17 18 19 20 21 22 23 24 29 30"/>
    <InitialUnknown valueReference="57" dependencies="0 1 2 3 4 5 6 8 10 12 14"/>
    <InitialUnknown valueReference="58" dependencies="0 1 2 3 4 5 6 8 10 12 14"/>
    <InitialUnknown valueReference="59" dependencies="0 1 2 3 4 5 6 8 10 12 14"/>
    <InitialUnknown valueReference="60" dependencies="0 1 2 3 4 5 6 8 10 12 14"/>
    <InitialUnknown valueReference="61" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="62" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="63" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="64" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="65" dependencies="21"/>
    <InitialUnknown valueReference="66" dependencies="22"/>
    <InitialUnknown valueReference="67" dependencies="23"/>
    <InitialUnknown valueReference="68" dependencies="24"/>
    <InitialUnknown valueReference="69" dependencies="0 4 5 6 7 8 9 15 16 17 18 19 20 21 22 23 24 29 30"/>
    <InitialUnknown valueReference="70" dependencies="1 4 5 6 7 8 9 14 15 16 17 18 19 20 21 22 23 24 29 30"/>
    <InitialUnknown valueReference="71" dependencies="2 4 6 7 10 11 15 16 17 18 19 21 22 23 25 26 29"/>
    <InitialUnknown valueReference="72" dependencies="3 5 8 9 12 13 15 16 17 18 20 21 22 24 27 28 30"/>
  </ModelStructure>
</fmiModelDescription>
