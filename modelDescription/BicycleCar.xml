<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BicycleCar" guid="{9e3ea4e6-6c8c-86be-ab6c-6b220f245d3c}" description="Bicycle car: body bounce and pitch on front and rear wheels (thesis §2.2.3, matrices 2.18–2.20)" generationTool="ridefmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="BicycleCar" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="BicycleCar" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="3" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
      <Real unit="kg" start="542.5"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitchInertia" valueReference="1" description="Pitch moment of inertia of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="1100"/>
    </ScalarVariable>
    <ScalarVariable name="front.wheel.mass" valueReference="2" description="Mass of the front wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="rear.wheel.mass" valueReference="3" description="Mass of the rear wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="front.distance" valueReference="4" description="Distance a1 from the centre of gravity to the front axle (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="rear.distance" valueReference="5" description="Distance a2 from the centre of gravity to the rear axle (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1.47"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.stiffness" valueReference="6" description="Stiffness of the front suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.damping" valueReference="7" description="Viscous damping of the front suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.stiffness" valueReference="8" description="Stiffness of the rear suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.damping" valueReference="9" description="Viscous damping of the rear suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire.stiffness" valueReference="10" description="Stiffness of the front tire" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="150000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire.damping" valueReference="11" description="Viscous damping of the front tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire.stiffness" valueReference="12" description="Stiffness of the rear tire" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="150000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire.damping" valueReference="13" description="Viscous damping of the rear tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh.alpha" valueReference="14" description="Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh.beta" valueReference="15" description="Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.z" valueReference="16" description="Initial value of body.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.pitch" valueReference="17" description="Initial value of body.pitch (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.front.wheel.z" valueReference="18" description="Initial value of front.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.rear.wheel.z" valueReference="19" description="Initial value of rear.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.v" valueReference="20" description="Initial value of body.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.pitchRate" valueReference="21" description="Initial value of body.pitchRate (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.front.wheel.v" valueReference="22" description="Initial value of front.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.rear.wheel.v" valueReference="23" description="Initial value of rear.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.road.z" valueReference="24" description="Road elevation under the front wheel, positive up" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.road.v" valueReference="25" description="Vertical velocity of the road under the front wheel (time derivative of front.road.z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.road.z" valueReference="26" description="Road elevation under the rear wheel, positive up" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.road.v" valueReference="27" description="Vertical velocity of the road under the rear wheel (time derivative of rear.road.z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.force" valueReference="28" description="Force of an actuator in parallel with the front suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.force" valueReference="29" description="Force of an actuator in parallel with the rear suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="30" description="Vertical displacement of the body from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.v" valueReference="31" description="Vertical velocity of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="32" description="Vertical acceleration of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="33" description="Pitch angle of the body, positive when the front goes down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitchRate" valueReference="34" description="Pitch rate of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitchAcc" valueReference="35" description="Pitch acceleration of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front.wheel.z" valueReference="36" description="Vertical displacement of the front wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.wheel.v" valueReference="37" description="Vertical velocity of the front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.wheel.a" valueReference="38" description="Vertical acceleration of the front wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rear.wheel.z" valueReference="39" description="Vertical displacement of the rear wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.wheel.v" valueReference="40" description="Vertical velocity of the rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.wheel.a" valueReference="41" description="Vertical acceleration of the rear wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.deflection" valueReference="42" description="Deflection of the front suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.deflection" valueReference="43" description="Deflection of the rear suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire.deflection" valueReference="44" description="Deflection of the front tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire.deflection" valueReference="45" description="Deflection of the rear tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.tire.force" valueReference="46" description="Dynamic load of the front tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.tire.force" valueReference="47" description="Dynamic load of the rear tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front.suspension.velocity" valueReference="48" description="Extension rate of the front suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.suspension.velocity" valueReference="49" description="Extension rate of the rear suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.body.z" valueReference="50" description="Vertical displacement of the body above the front axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.body.v" valueReference="51" description="Vertical velocity of the body above the front axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.body.a" valueReference="52" description="Vertical acceleration of the body above the front axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rear.body.z" valueReference="53" description="Vertical displacement of the body above the rear axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.body.v" valueReference="54" description="Vertical velocity of the body above the rear axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.body.a" valueReference="55" description="Vertical acceleration of the body above the rear axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[1]" valueReference="56" description="Undamped natural frequency 1 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[2]" valueReference="57" description="Undamped natural frequency 2 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[3]" valueReference="58" description="Undamped natural frequency 3 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[4]" valueReference="59" description="Undamped natural frequency 4 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[1]" valueReference="60" description="Modal damping ratio of mode 1: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[2]" valueReference="61" description="Modal damping ratio of mode 2: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[3]" valueReference="62" description="Modal damping ratio of mode 3: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[4]" valueReference="63" description="Modal damping ratio of mode 4: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.z)" valueReference="64" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="31"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.pitch)" valueReference="65" description="Time derivative of body.pitch" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="34"/>
    </ScalarVariable>
    <ScalarVariable name="der(front.wheel.z)" valueReference="66" description="Time derivative of front.wheel.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="der(rear.wheel.z)" valueReference="67" description="Time derivative of rear.wheel.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="40"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.v)" valueReference="68" description="Time derivative of body.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="32"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.pitchRate)" valueReference="69" description="Time derivative of body.pitchRate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="der(front.wheel.v)" valueReference="70" description="Time derivative of front.wheel.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="38"/>
    </ScalarVariable>
    <ScalarVariable name="der(rear.wheel.v)" valueReference="71" description="Time derivative of rear.wheel.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="41"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="31" dependencies="31" dependenciesKind="constant"/>
      <Unknown index="32" dependencies="32" dependenciesKind="constant"/>
      <Unknown index="33" dependencies="29 30 31 32 34 35 37 38 40 41" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="34" dependencies="34" dependenciesKind="constant"/>
      <Unknown index="35" dependencies="35" dependenciesKind="constant"/>
      <Unknown index="36" dependencies="29 30 31 32 34 35 37 38 40 41" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="37" dependencies="37" dependenciesKind="constant"/>
      <Unknown index="38" dependencies="38" dependenciesKind="constant"/>
      <Unknown index="39" dependencies="25 26 29 31 32 34 35 37 38" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="40" dependencies="40" dependenciesKind="constant"/>
      <Unknown index="41" dependencies="41" dependenciesKind="constant"/>
      <Unknown index="42" dependencies="27 28 30 31 32 34 35 40 41" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="43" dependencies="31 34 37" dependenciesKind="constant tunable constant"/>
      <Unknown index="44" dependencies="31 34 40" dependenciesKind="constant tunable constant"/>
      <Unknown index="45" dependencies="25 37" dependenciesKind="constant constant"/>
      <Unknown index="46" dependencies="27 40" dependenciesKind="constant constant"/>
      <Unknown index="47" dependencies="25 26 37 38" dependenciesKind="tunable tunable tunable tunable"/>
      <Unknown index="48" dependencies="27 28 40 41" dependenciesKind="tunable tunable tunable tunable"/>
      <Unknown index="49" dependencies="32 35 38" dependenciesKind="constant tunable constant"/>
      <Unknown index="50" dependencies="32 35 41" dependenciesKind="constant tunable constant"/>
      <Unknown index="51" dependencies="31 34" dependenciesKind="constant tunable"/>
      <Unknown index="52" dependencies="32 35" dependenciesKind="constant tunable"/>
      <Unknown index="53" dependencies="29 30 31 32 34 35 37 38 40 41" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="54" dependencies="31 34" dependenciesKind="constant tunable"/>
      <Unknown index="55" dependencies="32 35" dependenciesKind="constant tunable"/>
      <Unknown index="56" dependencies="29 30 31 32 34 35 37 38 40 41" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    </Outputs>
    <Derivatives>
      <Unknown index="65" dependencies="32" dependenciesKind="constant"/>
      <Unknown index="66" dependencies="35" dependenciesKind="constant"/>
      <Unknown index="67" dependencies="38" dependenciesKind="constant"/>
      <Unknown index="68" dependencies="41" dependenciesKind="constant"/>
      <Unknown index="69" dependencies="29 30 31 32 34 35 37 38 40 41" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="70" dependencies="29 30 31 32 34 35 37 38 40 41" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="71" dependencies="25 26 29 31 32 34 35 37 38" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="72" dependencies="27 28 30 31 32 34 35 40 41" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="31" dependencies="17"/>
      <Unknown index="32" dependencies="21"/>
      <Unknown index="33" dependencies="1 5 6 7 8 9 10 15 16 17 18 19 20 21 22 23 24 29 30"/>
      <Unknown index="34" dependencies="18"/>
      <Unknown index="35" dependencies="22"/>
      <Unknown index="36" dependencies="2 5 6 7 8 9 10 15 16 17 18 19 20 21 22 23 24 29 30"/>
      <Unknown index="37" dependencies="19"/>
      <Unknown index="38" dependencies="23"/>
      <Unknown index="39" dependencies="3 5 7 8 11 12 15 16 17 18 19 21 22 23 25 26 29"/>
      <Unknown index="40" dependencies="20"/>
      <Unknown index="41" dependencies="24"/>
      <Unknown index="42" dependencies="4 6 9 10 13 14 15 16 17 18 20 21 22 24 27 28 30"/>
      <Unknown index="43" dependencies="5 17 18 19"/>
      <Unknown index="44" dependencies="6 17 18 20"/>
      <Unknown index="45" dependencies="19 25"/>
      <Unknown index="46" dependencies="20 27"/>
      <Unknown index="47" dependencies="11 12 16 19 23 25 26"/>
      <Unknown index="48" dependencies="13 14 16 20 24 27 28"/>
      <Unknown index="49" dependencies="5 21 22 23"/>
      <Unknown index="50" dependencies="6 21 22 24"/>
      <Unknown index="51" dependencies="5 17 18"/>
      <Unknown index="52" dependencies="5 21 22"/>
      <Unknown index="53" dependencies="1 2 5 6 7 8 9 10 15 16 17 18 19 20 21 22 23 24 29 30"/>
      <Unknown index="54" dependencies="6 17 18"/>
      <Unknown index="55" dependencies="6 21 22"/>
      <Unknown index="56" dependencies="1 2 5 6 7 8 9 10 15 16 17 18 19 20 21 22 23 24 29 30"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 9 11 13"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 9 11 13"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 9 11 13"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 9 11 13"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16"/>
      <Unknown index="65" dependencies="21"/>
      <Unknown index="66" dependencies="22"/>
      <Unknown index="67" dependencies="23"/>
      <Unknown index="68" dependencies="24"/>
      <Unknown index="69" dependencies="1 5 6 7 8 9 10 15 16 17 18 19 20 21 22 23 24 29 30"/>
      <Unknown index="70" dependencies="2 5 6 7 8 9 10 15 16 17 18 19 20 21 22 23 24 29 30"/>
      <Unknown index="71" dependencies="3 5 7 8 11 12 15 16 17 18 19 21 22 23 25 26 29"/>
      <Unknown index="72" dependencies="4 6 9 10 13 14 15 16 17 18 20 21 22 24 27 28 30"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
