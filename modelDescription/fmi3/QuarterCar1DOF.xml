<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="QuarterCar1DOF" instantiationToken="{d67457ac-18c3-8944-821c-0ddcbf2d5f53}" description="Quarter car, one degree of freedom: body bounce on a suspension resting on the road (thesis §2.2.1, eq. 2.4–2.5)" generationTool="ridefmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="QuarterCar1DOF" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="QuarterCar1DOF" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="3" providesIntermediateUpdate="true" recommendedIntermediateInputSmoothness="0" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64 name="time" valueReference="19" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="body.mass" valueReference="0" description="Mass of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="271.25"/>
    <Float64 name="suspension.stiffness" valueReference="1" description="Stiffness of the suspension" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="10000" min="0"/>
    <Float64 name="suspension.damping" valueReference="2" description="Viscous damping of the suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="rayleigh.alpha" valueReference="3" description="Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)" causality="parameter" variability="tunable" initial="exact" declaredType="Rate" start="0" min="0"/>
    <Float64 name="rayleigh.beta" valueReference="4" description="Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k" causality="parameter" variability="tunable" initial="exact" declaredType="Time" start="0.08" min="0"/>
    <Float64 name="start.body.z" valueReference="5" description="Initial value of body.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.body.v" valueReference="6" description="Initial value of body.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="road.z" valueReference="7" description="Road elevation under the car, positive up" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Length" start="0"/>
    <Float64 name="road.v" valueReference="8" description="Vertical velocity of the road under the car (time derivative of road.z)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="suspension.force" valueReference="9" description="Force of an actuator in parallel with the suspension, positive pushing it to extend (the body up)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="0"/>
    <Float64 name="body.z" valueReference="10" description="Vertical displacement of the body from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="body.v" valueReference="11" description="Vertical velocity of the body" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="body.a" valueReference="12" description="Vertical acceleration of the body" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="suspension.deflection" valueReference="13" description="Deflection of the suspension: body minus road, positive = extension" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="suspension.velocity" valueReference="14" description="Extension rate of the suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="modal.omega[1]" valueReference="15" description="Undamped natural frequency 1 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.zeta[1]" valueReference="16" description="Modal damping ratio of mode 1: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="der(body.z)" valueReference="17" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="10"/>
    <Float64 name="der(body.v)" valueReference="18" description="Time derivative of body.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="11"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="10" dependencies="10" dependenciesKind="constant"/>
    <Output valueReference="11" dependencies="11" dependenciesKind="constant"/>
    <Output valueReference="12" dependencies="0 1 2 3 4 7 8 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable"/>
    <Output valueReference="13" dependencies="7 10" dependenciesKind="constant constant"/>
    <Output valueReference="14" dependencies="8 11" dependenciesKind="constant constant"/>
    <ContinuousStateDerivative valueReference="17" dependencies="11" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="18" dependencies="0 1 2 3 4 7 8 9 10 11" dependenciesKind="dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable"/>
    <InitialUnknown valueReference="10" dependencies="5"/>
    <InitialUnknown valueReference="11" dependencies="6"/>
    <InitialUnknown valueReference="12" dependencies="0 1 2 3 4 5 6 7 8 9"/>
    <InitialUnknown valueReference="13" dependencies="5 7"/>
    <InitialUnknown valueReference="14" dependencies="6 8"/>
    <InitialUnknown valueReference="15" dependencies="0 1"/>
    <InitialUnknown valueReference="16" dependencies="0 1 2 3 4"/>
    <InitialUnknown valueReference="17" dependencies="6"/>
    <InitialUnknown valueReference="18" dependencies="0 1 2 3 4 5 6 7 8 9"/>
  </ModelStructure>
</fmiModelDescription>
