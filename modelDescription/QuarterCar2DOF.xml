<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuarterCar2DOF" guid="{84dd72b9-8996-8c90-a7ac-6b00feb1526c}" description="Quarter car, two degrees of freedom: body and wheel bounce (thesis §2.2.2, eq. 2.6–2.12)" generationTool="ridefmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="QuarterCar2DOF" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="QuarterCar2DOF" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="3" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="wheel.mass" valueReference="1" description="Mass of the wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.stiffness" valueReference="2" description="Stiffness of the suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.damping" valueReference="3" description="Viscous damping of the suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.stiffness" valueReference="4" description="Stiffness of the tire" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="150000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.damping" valueReference="5" description="Viscous damping of the tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh.alpha" valueReference="6" description="Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh.beta" valueReference="7" description="Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.z" valueReference="8" description="Initial value of body.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.wheel.z" valueReference="9" description="Initial value of wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.v" valueReference="10" description="Initial value of body.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.wheel.v" valueReference="11" description="Initial value of wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.z" valueReference="12" description="Road elevation under the wheel, positive up" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.v" valueReference="13" description="Vertical velocity of the road under the wheel (time derivative of road.z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.force" valueReference="14" description="Force of an actuator in parallel with the suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="15" description="Vertical displacement of the body from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.v" valueReference="16" description="Vertical velocity of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="17" description="Vertical acceleration of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.z" valueReference="18" description="Vertical displacement of the wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.v" valueReference="19" description="Vertical velocity of the wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.a" valueReference="20" description="Vertical acceleration of the wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.deflection" valueReference="21" description="Deflection of the suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.deflection" valueReference="22" description="Deflection of the tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.force" valueReference="23" description="Dynamic load of the tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.velocity" valueReference="24" description="Extension rate of the suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[1]" valueReference="25" description="Undamped natural frequency 1 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[2]" valueReference="26" description="Undamped natural frequency 2 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[1]" valueReference="27" description="Modal damping ratio of mode 1: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[2]" valueReference="28" description="Modal damping ratio of mode 2: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.z)" valueReference="29" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="16"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel.z)" valueReference="30" description="Time derivative of wheel.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="19"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.v)" valueReference="31" description="Time derivative of body.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="17"/>
    </ScalarVariable>
    <ScalarVariable name="der(wheel.v)" valueReference="32" description="Time derivative of wheel.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="20"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies="16" dependenciesKind="constant"/>
      <Unknown index="17" dependencies="17" dependenciesKind="constant"/>
      <Unknown index="18" dependencies="15 16 17 19 20" dependenciesKind="tunable tunable tunable tunable tunable"/>
      <Unknown index="19" dependencies="19" dependenciesKind="constant"/>
      <Unknown index="20" dependencies="20" dependenciesKind="constant"/>
      <Unknown index="21" dependencies="13 14 15 16 17 19 20" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="22" dependencies="16 19" dependenciesKind="constant constant"/>
      <Unknown index="23" dependencies="13 19" dependenciesKind="constant constant"/>
      <Unknown index="24" dependencies="13 14 19 20" dependenciesKind="tunable tunable tunable tunable"/>
      <Unknown index="25" dependencies="17 20" dependenciesKind="constant constant"/>
    </Outputs>
    <Derivatives>
      <Unknown index="30" dependencies="17" dependenciesKind="constant"/>
      <Unknown index="31" dependencies="20" dependenciesKind="constant"/>
      <Unknown index="32" dependencies="15 16 17 19 20" dependenciesKind="tunable tunable tunable tunable tunable"/>
      <Unknown index="33" dependencies="13 14 15 16 17 19 20" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="16" dependencies="9"/>
      <Unknown index="17" dependencies="11"/>
      <Unknown index="18" dependencies="1 3 4 7 8 9 10 11 12 15"/>
      <Unknown index="19" dependencies="10"/>
      <Unknown index="20" dependencies="12"/>
      <Unknown index="21" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="22" dependencies="9 10"/>
      <Unknown index="23" dependencies="10 13"/>
      <Unknown index="24" dependencies="5 6 8 10 12 13 14"/>
      <Unknown index="25" dependencies="11 12"/>
      <Unknown index="26" dependencies="1 2 3 5"/>
      <Unknown index="27" dependencies="1 2 3 5"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8"/>
      <Unknown index="30" dependencies="11"/>
      <Unknown index="31" dependencies="12"/>
      <Unknown index="32" dependencies="1 3 4 7 8 9 10 11 12 15"/>
      <Unknown index="33" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
