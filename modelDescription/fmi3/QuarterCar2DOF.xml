<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="QuarterCar2DOF" instantiationToken="{84dd72b9-8996-8c90-a7ac-6b00feb1526c}" description="Quarter car, two degrees of freedom: body and wheel bounce (thesis §2.2.2, eq. 2.6–2.12)" generationTool="ridefmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="QuarterCar2DOF" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="QuarterCar2DOF" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="3" providesIntermediateUpdate="true" recommendedIntermediateInputSmoothness="0" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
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
    <Float64 name="time" valueReference="33" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="body.mass" valueReference="0" description="Mass of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="271.25"/>
    <Float64 name="wheel.mass" valueReference="1" description="Mass of the wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="40"/>
    <Float64 name="suspension.stiffness" valueReference="2" description="Stiffness of the suspension" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="10000" min="0"/>
    <Float64 name="suspension.damping" valueReference="3" description="Viscous damping of the suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="tire.stiffness" valueReference="4" description="Stiffness of the tire" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="150000" min="0"/>
    <Float64 name="tire.damping" valueReference="5" description="Viscous damping of the tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="rayleigh.alpha" valueReference="6" description="Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)" causality="parameter" variability="tunable" initial="exact" declaredType="Rate" start="0" min="0"/>
    <Float64 name="rayleigh.beta" valueReference="7" description="Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k" causality="parameter" variability="tunable" initial="exact" declaredType="Time" start="0.08" min="0"/>
    <Float64 name="start.body.z" valueReference="8" description="Initial value of body.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.wheel.z" valueReference="9" description="Initial value of wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.body.v" valueReference="10" description="Initial value of body.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="start.wheel.v" valueReference="11" description="Initial value of wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="road.z" valueReference="12" description="Road elevation under the wheel, positive up" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Length" start="0"/>
    <Float64 name="road.v" valueReference="13" description="Vertical velocity of the road under the wheel (time derivative of road.z)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="suspension.force" valueReference="14" description="Force of an actuator in parallel with the suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="0"/>
    <Float64 name="body.z" valueReference="15" description="Vertical displacement of the body from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="body.v" valueReference="16" description="Vertical velocity of the body" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="body.a" valueReference="17" description="Vertical acceleration of the body" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="wheel.z" valueReference="18" description="Vertical displacement of the wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="wheel.v" valueReference="19" description="Vertical velocity of the wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="wheel.a" valueReference="20" description="Vertical acceleration of the wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="suspension.deflection" valueReference="21" description="Deflection of the suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="tire.deflection" valueReference="22" description="Deflection of the tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="tire.force" valueReference="23" description="Dynamic load of the tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="suspension.velocity" valueReference="24" description="Extension rate of the suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="modal.omega[1]" valueReference="25" description="Undamped natural frequency 1 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[2]" valueReference="26" description="Undamped natural frequency 2 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.zeta[1]" valueReference="27" description="Modal damping ratio of mode 1: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[2]" valueReference="28" description="Modal damping ratio of mode 2: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="der(body.z)" valueReference="29" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="15"/>
    <Float64 name="der(wheel.z)" valueReference="30" description="Time derivative of wheel.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="18"/>
    <Float64 name="der(body.v)" valueReference="31" description="Time derivative of body.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="16"/>
    <Float64 name="der(wheel.v)" valueReference="32" description="Time derivative of wheel.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="19"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="15" dependencies="15" dependenciesKind="constant"/>
    <Output valueReference="16" dependencies="16" dependenciesKind="constant"/>
    <Output valueReference="17" dependencies="0 2 3 6 7 14 15 16 18 19" dependenciesKind="dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable"/>
    <Output valueReference="18" dependencies="18" dependenciesKind="constant"/>
    <Output valueReference="19" dependencies="19" dependenciesKind="constant"/>
    <Output valueReference="20" dependencies="1 2 3 4 5 6 7 12 13 14 15 16 18 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="21" dependencies="15 18" dependenciesKind="constant constant"/>
    <Output valueReference="22" dependencies="12 18" dependenciesKind="constant constant"/>
    <Output valueReference="23" dependencies="4 5 7 12 13 18 19" dependenciesKind="dependent dependent dependent tunable tunable tunable tunable"/>
    <Output valueReference="24" dependencies="16 19" dependenciesKind="constant constant"/>
    <ContinuousStateDerivative valueReference="29" dependencies="16" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="30" dependencies="19" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="31" dependencies="0 2 3 6 7 14 15 16 18 19" dependenciesKind="dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="32" dependencies="1 2 3 4 5 6 7 12 13 14 15 16 18 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable"/>
    <InitialUnknown valueReference="15" dependencies="8"/>
    <InitialUnknown valueReference="16" dependencies="10"/>
    <InitialUnknown valueReference="17" dependencies="0 2 3 6 7 8 9 10 11 14"/>
    <InitialUnknown valueReference="18" dependencies="9"/>
    <InitialUnknown valueReference="19" dependencies="11"/>
    <InitialUnknown valueReference="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
    <InitialUnknown valueReference="21" dependencies="8 9"/>
    <InitialUnknown valueReference="22" dependencies="9 12"/>
    <InitialUnknown valueReference="23" dependencies="4 5 7 9 11 12 13"/>
    <InitialUnknown valueReference="24" dependencies="10 11"/>
    <InitialUnknown valueReference="25" dependencies="0 1 2 4"/>
    <InitialUnknown valueReference="26" dependencies="0 1 2 4"/>
    <InitialUnknown valueReference="27" dependencies="0 1 2 3 4 5 6 7"/>
    <InitialUnknown valueReference="28" dependencies="0 1 2 3 4 5 6 7"/>
    <InitialUnknown valueReference="29" dependencies="10"/>
    <InitialUnknown valueReference="30" dependencies="11"/>
    <InitialUnknown valueReference="31" dependencies="0 2 3 6 7 8 9 10 11 14"/>
    <InitialUnknown valueReference="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14"/>
  </ModelStructure>
</fmiModelDescription>
