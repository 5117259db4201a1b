<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HalfCar" guid="{f4727546-e5fe-8538-958f-044b6fc2532d}" description="Half car: body bounce and roll on left and right wheels, with anti-roll bar (thesis §2.2.4, matrices 2.27–2.29)" generationTool="ridefmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="HalfCar" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="HalfCar" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="3" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="body.rollInertia" valueReference="1" description="Roll moment of inertia of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="820"/>
    </ScalarVariable>
    <ScalarVariable name="left.wheel.mass" valueReference="2" description="Mass of the left wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="right.wheel.mass" valueReference="3" description="Mass of the right wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="40"/>
    </ScalarVariable>
    <ScalarVariable name="left.distance" valueReference="4" description="Lateral distance b1 from the centre of gravity to the left wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="right.distance" valueReference="5" description="Lateral distance b2 from the centre of gravity to the right wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.75"/>
    </ScalarVariable>
    <ScalarVariable name="left.suspension.stiffness" valueReference="6" description="Stiffness of the left suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="left.suspension.damping" valueReference="7" description="Viscous damping of the left suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="right.suspension.stiffness" valueReference="8" description="Stiffness of the right suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="right.suspension.damping" valueReference="9" description="Viscous damping of the right suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="left.tire.stiffness" valueReference="10" description="Stiffness of the left tire" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="150000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="left.tire.damping" valueReference="11" description="Viscous damping of the left tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="right.tire.stiffness" valueReference="12" description="Stiffness of the right tire" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="150000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="right.tire.damping" valueReference="13" description="Viscous damping of the right tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="antiroll.stiffness" valueReference="14" description="Stiffness of the anti-roll bar" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh.alpha" valueReference="15" description="Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh.beta" valueReference="16" description="Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.z" valueReference="17" description="Initial value of body.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.roll" valueReference="18" description="Initial value of body.roll (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.left.wheel.z" valueReference="19" description="Initial value of left.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.right.wheel.z" valueReference="20" description="Initial value of right.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.v" valueReference="21" description="Initial value of body.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.rollRate" valueReference="22" description="Initial value of body.rollRate (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.left.wheel.v" valueReference="23" description="Initial value of left.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.right.wheel.v" valueReference="24" description="Initial value of right.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left.road.z" valueReference="25" description="Road elevation under the left wheel, positive up" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left.road.v" valueReference="26" description="Vertical velocity of the road under the left wheel (time derivative of left.road.z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right.road.z" valueReference="27" description="Road elevation under the right wheel, positive up" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right.road.v" valueReference="28" description="Vertical velocity of the road under the right wheel (time derivative of right.road.z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="left.suspension.force" valueReference="29" description="Force of an actuator in parallel with the left suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="right.suspension.force" valueReference="30" description="Force of an actuator in parallel with the right suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="31" description="Vertical displacement of the body from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.v" valueReference="32" description="Vertical velocity of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="33" description="Vertical acceleration of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll" valueReference="34" description="Roll angle of the body, positive when the left side goes up" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.rollRate" valueReference="35" description="Roll rate of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.rollAcc" valueReference="36" description="Roll acceleration of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="left.wheel.z" valueReference="37" description="Vertical displacement of the left wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="left.wheel.v" valueReference="38" description="Vertical velocity of the left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="left.wheel.a" valueReference="39" description="Vertical acceleration of the left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="right.wheel.z" valueReference="40" description="Vertical displacement of the right wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="right.wheel.v" valueReference="41" description="Vertical velocity of the right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="right.wheel.a" valueReference="42" description="Vertical acceleration of the right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="left.suspension.deflection" valueReference="43" description="Deflection of the left suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="right.suspension.deflection" valueReference="44" description="Deflection of the right suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="left.tire.deflection" valueReference="45" description="Deflection of the left tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="right.tire.deflection" valueReference="46" description="Deflection of the right tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="left.tire.force" valueReference="47" description="Dynamic load of the left tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="right.tire.force" valueReference="48" description="Dynamic load of the right tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="left.suspension.velocity" valueReference="49" description="Extension rate of the left suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="right.suspension.velocity" valueReference="50" description="Extension rate of the right suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="left.body.z" valueReference="51" description="Vertical displacement of the body above the left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="left.body.v" valueReference="52" description="Vertical velocity of the body above the left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="left.body.a" valueReference="53" description="Vertical acceleration of the body above the left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="right.body.z" valueReference="54" description="Vertical displacement of the body above the right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="right.body.v" valueReference="55" description="Vertical velocity of the body above the right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="right.body.a" valueReference="56" description="Vertical acceleration of the body above the right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[1]" valueReference="57" description="Undamped natural frequency 1 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[2]" valueReference="58" description="Undamped natural frequency 2 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[3]" valueReference="59" description="Undamped natural frequency 3 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[4]" valueReference="60" description="Undamped natural frequency 4 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[1]" valueReference="61" description="Modal damping ratio of mode 1: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[2]" valueReference="62" description="Modal damping ratio of mode 2: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[3]" valueReference="63" description="Modal damping ratio of mode 3: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[4]" valueReference="64" description="Modal damping ratio of mode 4: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.z)" valueReference="65" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="32"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.roll)" valueReference="66" description="Time derivative of body.roll" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="der(left.wheel.z)" valueReference="67" description="Time derivative of left.wheel.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="38"/>
    </ScalarVariable>
    <ScalarVariable name="der(right.wheel.z)" valueReference="68" description="Time derivative of right.wheel.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="41"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.v)" valueReference="69" description="Time derivative of body.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="33"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.rollRate)" valueReference="70" description="Time derivative of body.rollRate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="der(left.wheel.v)" valueReference="71" description="Time derivative of left.wheel.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="39"/>
    </ScalarVariable>
    <ScalarVariable name="der(right.wheel.v)" valueReference="72" description="Time derivative of right.wheel.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="42"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="32" dependencies="32" dependenciesKind="constant"/>
      <Unknown index="33" dependencies="33" dependenciesKind="constant"/>
      <Unknown index="34" dependencies="30 31 32 33 35 36 38 39 41 42" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="35" dependencies="35" dependenciesKind="constant"/>
      <Unknown index="36" dependencies="36" dependenciesKind="constant"/>
      <Unknown index="37" dependencies="30 31 32 33 35 36 38 39 41 42" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="38" dependencies="38" dependenciesKind="constant"/>
      <Unknown index="39" dependencies="39" dependenciesKind="constant"/>
      <Unknown index="40" dependencies="26 27 30 32 33 35 36 38 39" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="41" dependencies="41" dependenciesKind="constant"/>
      <Unknown index="42" dependencies="42" dependenciesKind="constant"/>
      <Unknown index="43" dependencies="28 29 31 32 33 35 36 41 42" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="44" dependencies="32 35 38" dependenciesKind="constant tunable constant"/>
      <Unknown index="45" dependencies="32 35 41" dependenciesKind="constant tunable constant"/>
      <Unknown index="46" dependencies="26 38" dependenciesKind="constant constant"/>
      <Unknown index="47" dependencies="28 41" dependenciesKind="constant constant"/>
      <Unknown index="48" dependencies="26 27 38 39" dependenciesKind="tunable tunable tunable tunable"/>
      <Unknown index="49" dependencies="28 29 41 42" dependenciesKind="tunable tunable tunable tunable"/>
      <Unknown index="50" dependencies="33 36 39" dependenciesKind="constant tunable constant"/>
      <Unknown index="51" dependencies="33 36 42" dependenciesKind="constant tunable constant"/>
      <Unknown index="52" dependencies="32 35" dependenciesKind="constant tunable"/>
      <Unknown index="53" dependencies="33 36" dependenciesKind="constant tunable"/>
      <Unknown index="54" dependencies="30 31 32 33 35 36 38 39 41 42" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="55" dependencies="32 35" dependenciesKind="constant tunable"/>
      <Unknown index="56" dependencies="33 36" dependenciesKind="constant tunable"/>
      <Unknown index="57" dependencies="30 31 32 33 35 36 38 39 41 42" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    </Outputs>
    <Derivatives>
      <Unknown index="66" dependencies="33" dependenciesKind="constant"/>
      <Unknown index="67" dependencies="36" dependenciesKind="constant"/>
      <Unknown index="68" dependencies="39" dependenciesKind="constant"/>
      <Unknown index="69" dependencies="42" dependenciesKind="constant"/>
      <Unknown index="70" dependencies="30 31 32 33 35 36 38 39 41 42" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="71" dependencies="30 31 32 33 35 36 38 39 41 42" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="72" dependencies="26 27 30 32 33 35 36 38 39" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="73" dependencies="28 29 31 32 33 35 36 41 42" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="32" dependencies="18"/>
      <Unknown index="33" dependencies="22"/>
      <Unknown index="34" dependencies="1 5 6 7 8 9 10 16 17 18 19 20 21 22 23 24 25 30 31"/>
      <Unknown index="35" dependencies="19"/>
      <Unknown index="36" dependencies="23"/>
      <Unknown index="37" dependencies="2 5 6 7 8 9 10 15 16 17 18 19 20 21 22 23 24 25 30 31"/>
      <Unknown index="38" dependencies="20"/>
      <Unknown index="39" dependencies="24"/>
      <Unknown index="40" dependencies="3 5 7 8 11 12 16 17 18 19 20 22 23 24 26 27 30"/>
      <Unknown index="41" dependencies="21"/>
      <Unknown index="42" dependencies="25"/>
      <Unknown index="43" dependencies="4 6 9 10 13 14 16 17 18 19 21 22 23 25 28 29 31"/>
      <Unknown index="44" dependencies="5 18 19 20"/>
      <Unknown index="45" dependencies="6 18 19 21"/>
      <Unknown index="46" dependencies="20 26"/>
      <Unknown index="47" dependencies="21 28"/>
      <Unknown index="48" dependencies="11 12 17 20 24 26 27"/>
      <Unknown index="49" dependencies="13 14 17 21 25 28 29"/>
      <Unknown index="50" dependencies="5 22 23 24"/>
      <Unknown index="51" dependencies="6 22 23 25"/>
      <Unknown index="52" dependencies="5 18 19"/>
      <Unknown index="53" dependencies="5 22 23"/>
      <Unknown index="54" dependencies="1 2 5 6 7 8 9 10 15 16 17 18 19 20 21 22 23 24 25 30 31"/>
      <Unknown index="55" dependencies="6 18 19"/>
      <Unknown index="56" dependencies="6 22 23"/>
      <Unknown index="57" dependencies="1 2 5 6 7 8 9 10 15 16 17 18 19 20 21 22 23 24 25 30 31"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 9 11 13 15"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 9 11 13 15"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 9 11 13 15"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 9 11 13 15"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="66" dependencies="22"/>
      <Unknown index="67" dependencies="23"/>
      <Unknown index="68" dependencies="24"/>
      <Unknown index="69" dependencies="25"/>
      <Unknown index="70" dependencies="1 5 6 7 8 9 10 16 17 18 19 20 21 22 23 24 25 30 31"/>
      <Unknown index="71" dependencies="2 5 6 7 8 9 10 15 16 17 18 19 20 21 22 23 24 25 30 31"/>
      <Unknown index="72" dependencies="3 5 7 8 11 12 16 17 18 19 20 22 23 24 26 27 30"/>
      <Unknown index="73" dependencies="4 6 9 10 13 14 16 17 18 19 21 22 23 25 28 29 31"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
