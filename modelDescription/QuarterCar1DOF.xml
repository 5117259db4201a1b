<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuarterCar1DOF" guid="{d67457ac-18c3-8944-821c-0ddcbf2d5f53}" description="Quarter car, one degree of freedom: body bounce on a suspension resting on the road (thesis §2.2.1, eq. 2.4–2.5)" generationTool="ridefmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="QuarterCar1DOF" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="QuarterCar1DOF" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="3" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  <LogCategories>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning"/>
    <Category name="logStatusError" description="Calls that return fmi2Error: what was wrong (always logged)"/>
    <Category name="logStatusFatal" description="Calls that return fmi2Fatal (always logged)"/>
    <Category name="logCalls" description="Every FMI call with its arguments (only when named: logging on alone leaves it off)"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="body.mass" valueReference="0" description="Mass of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="271.25"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.stiffness" valueReference="1" description="Stiffness of the suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.damping" valueReference="2" description="Viscous damping of the suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh.alpha" valueReference="3" description="Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh.beta" valueReference="4" description="Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.z" valueReference="5" description="Initial value of body.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.v" valueReference="6" description="Initial value of body.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.z" valueReference="7" description="Road elevation under the car, positive up" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.v" valueReference="8" description="Vertical velocity of the road under the car (time derivative of road.z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.force" valueReference="9" description="Force of an actuator in parallel with the suspension, positive pushing it to extend (the body up)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="10" description="Vertical displacement of the body from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.v" valueReference="11" description="Vertical velocity of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="12" description="Vertical acceleration of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.deflection" valueReference="13" description="Deflection of the suspension: body minus road, positive = extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.velocity" valueReference="14" description="Extension rate of the suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[1]" valueReference="15" description="Undamped natural frequency 1 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[1]" valueReference="16" description="Modal damping ratio of mode 1: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.z)" valueReference="17" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="11"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.v)" valueReference="18" description="Time derivative of body.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="12"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies="11" dependenciesKind="constant"/>
      <Unknown index="12" dependencies="12" dependenciesKind="constant"/>
      <Unknown index="13" dependencies="8 9 10 11 12" dependenciesKind="tunable tunable tunable tunable tunable"/>
      <Unknown index="14" dependencies="8 11" dependenciesKind="constant constant"/>
      <Unknown index="15" dependencies="9 12" dependenciesKind="constant constant"/>
    </Outputs>
    <Derivatives>
      <Unknown index="18" dependencies="12" dependenciesKind="constant"/>
      <Unknown index="19" dependencies="8 9 10 11 12" dependenciesKind="tunable tunable tunable tunable tunable"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="11" dependencies="6"/>
      <Unknown index="12" dependencies="7"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 8 9 10"/>
      <Unknown index="14" dependencies="6 8"/>
      <Unknown index="15" dependencies="7 9"/>
      <Unknown index="16" dependencies="1 2"/>
      <Unknown index="17" dependencies="1 2 3 4 5"/>
      <Unknown index="18" dependencies="7"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
