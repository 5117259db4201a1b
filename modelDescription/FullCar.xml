<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FullCar" guid="{5acaa6fc-8020-8528-b507-60929b0d5e2c}" description="Full car: body bounce, pitch and roll on four wheels, with anti-roll bars (Jazar, Vehicle Dynamics: Theory and Application, full-car example)" generationTool="ridefmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FullCar" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="FullCar" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="3" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
      <Real unit="kg" start="840"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitchInertia" valueReference="1" description="Pitch moment of inertia of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="1100"/>
    </ScalarVariable>
    <ScalarVariable name="body.rollInertia" valueReference="2" description="Roll moment of inertia of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg.m2" start="820"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.wheel.mass" valueReference="3" description="Mass of the front left wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="53"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.wheel.mass" valueReference="4" description="Mass of the front right wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="53"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.wheel.mass" valueReference="5" description="Mass of the rear left wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="76"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.wheel.mass" valueReference="6" description="Mass of the rear right wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="76"/>
    </ScalarVariable>
    <ScalarVariable name="front.distance" valueReference="7" description="Distance a1 from the centre of gravity to the front axle (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="rear.distance" valueReference="8" description="Distance a2 from the centre of gravity to the rear axle (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="1.47"/>
    </ScalarVariable>
    <ScalarVariable name="left.distance" valueReference="9" description="Lateral distance b1 from the centre of gravity to the left wheels (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="right.distance" valueReference="10" description="Lateral distance b2 from the centre of gravity to the right wheels (&gt; 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.75"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.suspension.stiffness" valueReference="11" description="Stiffness of the front left suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.suspension.damping" valueReference="12" description="Viscous damping of the front left suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="5000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.suspension.stiffness" valueReference="13" description="Stiffness of the front right suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.suspension.damping" valueReference="14" description="Viscous damping of the front right suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="5000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.suspension.stiffness" valueReference="15" description="Stiffness of the rear left suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="13000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.suspension.damping" valueReference="16" description="Viscous damping of the rear left suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="5000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.suspension.stiffness" valueReference="17" description="Stiffness of the rear right suspension" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="13000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.suspension.damping" valueReference="18" description="Viscous damping of the rear right suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="5000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.tire.stiffness" valueReference="19" description="Stiffness of the front left tire" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="200000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.tire.damping" valueReference="20" description="Viscous damping of the front left tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.tire.stiffness" valueReference="21" description="Stiffness of the front right tire" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="200000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.tire.damping" valueReference="22" description="Viscous damping of the front right tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.tire.stiffness" valueReference="23" description="Stiffness of the rear left tire" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="200000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.tire.damping" valueReference="24" description="Viscous damping of the rear left tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.tire.stiffness" valueReference="25" description="Stiffness of the rear right tire" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="200000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.tire.damping" valueReference="26" description="Viscous damping of the rear right tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.antiroll.stiffness" valueReference="27" description="Stiffness of the front anti-roll bar" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.antiroll.stiffness" valueReference="28" description="Stiffness of the rear anti-roll bar" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh.alpha" valueReference="29" description="Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rayleigh.beta" valueReference="30" description="Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.z" valueReference="31" description="Initial value of body.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.pitch" valueReference="32" description="Initial value of body.pitch (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.roll" valueReference="33" description="Initial value of body.roll (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.front.left.wheel.z" valueReference="34" description="Initial value of front.left.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.front.right.wheel.z" valueReference="35" description="Initial value of front.right.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.rear.left.wheel.z" valueReference="36" description="Initial value of rear.left.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.rear.right.wheel.z" valueReference="37" description="Initial value of rear.right.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.v" valueReference="38" description="Initial value of body.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.pitchRate" valueReference="39" description="Initial value of body.pitchRate (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.body.rollRate" valueReference="40" description="Initial value of body.rollRate (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.front.left.wheel.v" valueReference="41" description="Initial value of front.left.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.front.right.wheel.v" valueReference="42" description="Initial value of front.right.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.rear.left.wheel.v" valueReference="43" description="Initial value of rear.left.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="start.rear.right.wheel.v" valueReference="44" description="Initial value of rear.right.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.road.z" valueReference="45" description="Road elevation under the front left wheel, positive up" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.road.v" valueReference="46" description="Vertical velocity of the road under the front left wheel (time derivative of front.left.road.z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.road.z" valueReference="47" description="Road elevation under the front right wheel, positive up" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.road.v" valueReference="48" description="Vertical velocity of the road under the front right wheel (time derivative of front.right.road.z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.road.z" valueReference="49" description="Road elevation under the rear left wheel, positive up" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.road.v" valueReference="50" description="Vertical velocity of the road under the rear left wheel (time derivative of rear.left.road.z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.road.z" valueReference="51" description="Road elevation under the rear right wheel, positive up" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.road.v" valueReference="52" description="Vertical velocity of the road under the rear right wheel (time derivative of rear.right.road.z)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.suspension.force" valueReference="53" description="Force of an actuator in parallel with the front left suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.suspension.force" valueReference="54" description="Force of an actuator in parallel with the front right suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.suspension.force" valueReference="55" description="Force of an actuator in parallel with the rear left suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.suspension.force" valueReference="56" description="Force of an actuator in parallel with the rear right suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="57" description="Vertical displacement of the body from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.v" valueReference="58" description="Vertical velocity of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="59" description="Vertical acceleration of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="60" description="Pitch angle of the body, positive when the front goes down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitchRate" valueReference="61" description="Pitch rate of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitchAcc" valueReference="62" description="Pitch acceleration of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll" valueReference="63" description="Roll angle of the body, positive when the left side goes up" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="body.rollRate" valueReference="64" description="Roll rate of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.rollAcc" valueReference="65" description="Roll acceleration of the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.wheel.z" valueReference="66" description="Vertical displacement of the front left wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.wheel.v" valueReference="67" description="Vertical velocity of the front left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.wheel.a" valueReference="68" description="Vertical acceleration of the front left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.wheel.z" valueReference="69" description="Vertical displacement of the front right wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.wheel.v" valueReference="70" description="Vertical velocity of the front right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.wheel.a" valueReference="71" description="Vertical acceleration of the front right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.wheel.z" valueReference="72" description="Vertical displacement of the rear left wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.wheel.v" valueReference="73" description="Vertical velocity of the rear left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.wheel.a" valueReference="74" description="Vertical acceleration of the rear left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.wheel.z" valueReference="75" description="Vertical displacement of the rear right wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.wheel.v" valueReference="76" description="Vertical velocity of the rear right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.wheel.a" valueReference="77" description="Vertical acceleration of the rear right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.suspension.deflection" valueReference="78" description="Deflection of the front left suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.suspension.deflection" valueReference="79" description="Deflection of the front right suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.suspension.deflection" valueReference="80" description="Deflection of the rear left suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.suspension.deflection" valueReference="81" description="Deflection of the rear right suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.tire.deflection" valueReference="82" description="Deflection of the front left tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.tire.deflection" valueReference="83" description="Deflection of the front right tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.tire.deflection" valueReference="84" description="Deflection of the rear left tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.tire.deflection" valueReference="85" description="Deflection of the rear right tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.tire.force" valueReference="86" description="Dynamic load of the front left tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.tire.force" valueReference="87" description="Dynamic load of the front right tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.tire.force" valueReference="88" description="Dynamic load of the rear left tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.tire.force" valueReference="89" description="Dynamic load of the rear right tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.suspension.velocity" valueReference="90" description="Extension rate of the front left suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.suspension.velocity" valueReference="91" description="Extension rate of the front right suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.suspension.velocity" valueReference="92" description="Extension rate of the rear left suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.suspension.velocity" valueReference="93" description="Extension rate of the rear right suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.body.z" valueReference="94" description="Vertical displacement of the body above the front left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.body.v" valueReference="95" description="Vertical velocity of the body above the front left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.body.a" valueReference="96" description="Vertical acceleration of the body above the front left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.body.z" valueReference="97" description="Vertical displacement of the body above the front right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.body.v" valueReference="98" description="Vertical velocity of the body above the front right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.body.a" valueReference="99" description="Vertical acceleration of the body above the front right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.body.z" valueReference="100" description="Vertical displacement of the body above the rear left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.body.v" valueReference="101" description="Vertical velocity of the body above the rear left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.body.a" valueReference="102" description="Vertical acceleration of the body above the rear left wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.body.z" valueReference="103" description="Vertical displacement of the body above the rear right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.body.v" valueReference="104" description="Vertical velocity of the body above the rear right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.body.a" valueReference="105" description="Vertical acceleration of the body above the rear right wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[1]" valueReference="106" description="Undamped natural frequency 1 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[2]" valueReference="107" description="Undamped natural frequency 2 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[3]" valueReference="108" description="Undamped natural frequency 3 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[4]" valueReference="109" description="Undamped natural frequency 4 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[5]" valueReference="110" description="Undamped natural frequency 5 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[6]" valueReference="111" description="Undamped natural frequency 6 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.omega[7]" valueReference="112" description="Undamped natural frequency 7 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[1]" valueReference="113" description="Modal damping ratio of mode 1: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[2]" valueReference="114" description="Modal damping ratio of mode 2: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[3]" valueReference="115" description="Modal damping ratio of mode 3: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[4]" valueReference="116" description="Modal damping ratio of mode 4: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[5]" valueReference="117" description="Modal damping ratio of mode 5: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[6]" valueReference="118" description="Modal damping ratio of mode 6: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.zeta[7]" valueReference="119" description="Modal damping ratio of mode 7: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.z)" valueReference="120" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="58"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.pitch)" valueReference="121" description="Time derivative of body.pitch" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="61"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.roll)" valueReference="122" description="Time derivative of body.roll" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="64"/>
    </ScalarVariable>
    <ScalarVariable name="der(front.left.wheel.z)" valueReference="123" description="Time derivative of front.left.wheel.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="67"/>
    </ScalarVariable>
    <ScalarVariable name="der(front.right.wheel.z)" valueReference="124" description="Time derivative of front.right.wheel.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="70"/>
    </ScalarVariable>
    <ScalarVariable name="der(rear.left.wheel.z)" valueReference="125" description="Time derivative of rear.left.wheel.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="73"/>
    </ScalarVariable>
    <ScalarVariable name="der(rear.right.wheel.z)" valueReference="126" description="Time derivative of rear.right.wheel.z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="76"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.v)" valueReference="127" description="Time derivative of body.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="59"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.pitchRate)" valueReference="128" description="Time derivative of body.pitchRate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="62"/>
    </ScalarVariable>
    <ScalarVariable name="der(body.rollRate)" valueReference="129" description="Time derivative of body.rollRate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="65"/>
    </ScalarVariable>
    <ScalarVariable name="der(front.left.wheel.v)" valueReference="130" description="Time derivative of front.left.wheel.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="68"/>
    </ScalarVariable>
    <ScalarVariable name="der(front.right.wheel.v)" valueReference="131" description="Time derivative of front.right.wheel.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="71"/>
    </ScalarVariable>
    <ScalarVariable name="der(rear.left.wheel.v)" valueReference="132" description="Time derivative of rear.left.wheel.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="74"/>
    </ScalarVariable>
    <ScalarVariable name="der(rear.right.wheel.v)" valueReference="133" description="Time derivative of rear.right.wheel.v" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="77"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="58" dependencies="58" dependenciesKind="constant"/>
      <Unknown index="59" dependencies="59" dependenciesKind="constant"/>
      <Unknown index="60" dependencies="54 55 56 57 58 59 61 62 64 65 67 68 70 71 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="61" dependencies="61" dependenciesKind="constant"/>
      <Unknown index="62" dependencies="62" dependenciesKind="constant"/>
      <Unknown index="63" dependencies="54 55 56 57 58 59 61 62 64 65 67 68 70 71 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="64" dependencies="64" dependenciesKind="constant"/>
      <Unknown index="65" dependencies="65" dependenciesKind="constant"/>
      <Unknown index="66" dependencies="54 55 56 57 58 59 61 62 64 65 67 68 70 71 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="67" dependencies="67" dependenciesKind="constant"/>
      <Unknown index="68" dependencies="68" dependenciesKind="constant"/>
      <Unknown index="69" dependencies="46 47 54 58 59 61 62 64 65 67 68 70 71" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="70" dependencies="70" dependenciesKind="constant"/>
      <Unknown index="71" dependencies="71" dependenciesKind="constant"/>
      <Unknown index="72" dependencies="48 49 55 58 59 61 62 64 65 67 68 70 71" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="73" dependencies="73" dependenciesKind="constant"/>
      <Unknown index="74" dependencies="74" dependenciesKind="constant"/>
      <Unknown index="75" dependencies="50 51 56 58 59 61 62 64 65 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="76" dependencies="76" dependenciesKind="constant"/>
      <Unknown index="77" dependencies="77" dependenciesKind="constant"/>
      <Unknown index="78" dependencies="52 53 57 58 59 61 62 64 65 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="79" dependencies="58 61 64 67" dependenciesKind="constant tunable tunable constant"/>
      <Unknown index="80" dependencies="58 61 64 70" dependenciesKind="constant tunable tunable constant"/>
      <Unknown index="81" dependencies="58 61 64 73" dependenciesKind="constant tunable tunable constant"/>
      <Unknown index="82" dependencies="58 61 64 76" dependenciesKind="constant tunable tunable constant"/>
      <Unknown index="83" dependencies="46 67" dependenciesKind="constant constant"/>
      <Unknown index="84" dependencies="48 70" dependenciesKind="constant constant"/>
      <Unknown index="85" dependencies="50 73" dependenciesKind="constant constant"/>
      <Unknown index="86" dependencies="52 76" dependenciesKind="constant constant"/>
      <Unknown index="87" dependencies="46 47 67 68" dependenciesKind="tunable tunable tunable tunable"/>
      <Unknown index="88" dependencies="48 49 70 71" dependenciesKind="tunable tunable tunable tunable"/>
      <Unknown index="89" dependencies="50 51 73 74" dependenciesKind="tunable tunable tunable tunable"/>
      <Unknown index="90" dependencies="52 53 76 77" dependenciesKind="tunable tunable tunable tunable"/>
      <Unknown index="91" dependencies="59 62 65 68" dependenciesKind="constant tunable tunable constant"/>
      <Unknown index="92" dependencies="59 62 65 71" dependenciesKind="constant tunable tunable constant"/>
      <Unknown index="93" dependencies="59 62 65 74" dependenciesKind="constant tunable tunable constant"/>
      <Unknown index="94" dependencies="59 62 65 77" dependenciesKind="constant tunable tunable constant"/>
      <Unknown index="95" dependencies="58 61 64" dependenciesKind="constant tunable tunable"/>
      <Unknown index="96" dependencies="59 62 65" dependenciesKind="constant tunable tunable"/>
      <Unknown index="97" dependencies="54 55 56 57 58 59 61 62 64 65 67 68 70 71 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="98" dependencies="58 61 64" dependenciesKind="constant tunable tunable"/>
      <Unknown index="99" dependencies="59 62 65" dependenciesKind="constant tunable tunable"/>
      <Unknown index="100" dependencies="54 55 56 57 58 59 61 62 64 65 67 68 70 71 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="101" dependencies="58 61 64" dependenciesKind="constant tunable tunable"/>
      <Unknown index="102" dependencies="59 62 65" dependenciesKind="constant tunable tunable"/>
      <Unknown index="103" dependencies="54 55 56 57 58 59 61 62 64 65 67 68 70 71 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="104" dependencies="58 61 64" dependenciesKind="constant tunable tunable"/>
      <Unknown index="105" dependencies="59 62 65" dependenciesKind="constant tunable tunable"/>
      <Unknown index="106" dependencies="54 55 56 57 58 59 61 62 64 65 67 68 70 71 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    </Outputs>
    <Derivatives>
      <Unknown index="121" dependencies="59" dependenciesKind="constant"/>
      <Unknown index="122" dependencies="62" dependenciesKind="constant"/>
      <Unknown index="123" dependencies="65" dependenciesKind="constant"/>
      <Unknown index="124" dependencies="68" dependenciesKind="constant"/>
      <Unknown index="125" dependencies="71" dependenciesKind="constant"/>
      <Unknown index="126" dependencies="74" dependenciesKind="constant"/>
      <Unknown index="127" dependencies="77" dependenciesKind="constant"/>
      <Unknown index="128" dependencies="54 55 56 57 58 59 61 62 64 65 67 68 70 71 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="129" dependencies="54 55 56 57 58 59 61 62 64 65 67 68 70 71 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="130" dependencies="54 55 56 57 58 59 61 62 64 65 67 68 70 71 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="131" dependencies="46 47 54 58 59 61 62 64 65 67 68 70 71" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="132" dependencies="48 49 55 58 59 61 62 64 65 67 68 70 71" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="133" dependencies="50 51 56 58 59 61 62 64 65 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
      <Unknown index="134" dependencies="52 53 57 58 59 61 62 64 65 73 74 76 77" dependenciesKind="tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="58" dependencies="32"/>
      <Unknown index="59" dependencies="39"/>
      <Unknown index="60" dependencies="1 8 9 10 11 12 13 14 15 16 17 18 19 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 54 55 56 57"/>
      <Unknown index="61" dependencies="33"/>
      <Unknown index="62" dependencies="40"/>
      <Unknown index="63" dependencies="2 8 9 10 11 12 13 14 15 16 17 18 19 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 54 55 56 57"/>
      <Unknown index="64" dependencies="34"/>
      <Unknown index="65" dependencies="41"/>
      <Unknown index="66" dependencies="3 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 54 55 56 57"/>
      <Unknown index="67" dependencies="35"/>
      <Unknown index="68" dependencies="42"/>
      <Unknown index="69" dependencies="4 8 10 11 12 13 20 21 28 30 31 32 33 34 35 36 39 40 41 42 43 46 47 54"/>
      <Unknown index="70" dependencies="36"/>
      <Unknown index="71" dependencies="43"/>
      <Unknown index="72" dependencies="5 8 10 11 14 15 22 23 28 30 31 32 33 34 35 36 39 40 41 42 43 48 49 55"/>
      <Unknown index="73" dependencies="37"/>
      <Unknown index="74" dependencies="44"/>
      <Unknown index="75" dependencies="6 9 10 11 16 17 24 25 29 30 31 32 33 34 37 38 39 40 41 44 45 50 51 56"/>
      <Unknown index="76" dependencies="38"/>
      <Unknown index="77" dependencies="45"/>
      <Unknown index="78" dependencies="7 9 10 11 18 19 26 27 29 30 31 32 33 34 37 38 39 40 41 44 45 52 53 57"/>
      <Unknown index="79" dependencies="8 10 32 33 34 35"/>
      <Unknown index="80" dependencies="8 11 32 33 34 36"/>
      <Unknown index="81" dependencies="9 10 32 33 34 37"/>
      <Unknown index="82" dependencies="9 11 32 33 34 38"/>
      <Unknown index="83" dependencies="35 46"/>
      <Unknown index="84" dependencies="36 48"/>
      <Unknown index="85" dependencies="37 50"/>
      <Unknown index="86" dependencies="38 52"/>
      <Unknown index="87" dependencies="20 21 31 35 42 46 47"/>
      <Unknown index="88" dependencies="22 23 31 36 43 48 49"/>
      <Unknown index="89" dependencies="24 25 31 37 44 50 51"/>
      <Unknown index="90" dependencies="26 27 31 38 45 52 53"/>
      <Unknown index="91" dependencies="8 10 39 40 41 42"/>
      <Unknown index="92" dependencies="8 11 39 40 41 43"/>
      <Unknown index="93" dependencies="9 10 39 40 41 44"/>
      <Unknown index="94" dependencies="9 11 39 40 41 45"/>
      <Unknown index="95" dependencies="8 10 32 33 34"/>
      <Unknown index="96" dependencies="8 10 39 40 41"/>
      <Unknown index="97" dependencies="1 2 3 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 54 55 56 57"/>
      <Unknown index="98" dependencies="8 11 32 33 34"/>
      <Unknown index="99" dependencies="8 11 39 40 41"/>
      <Unknown index="100" dependencies="1 2 3 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 54 55 56 57"/>
      <Unknown index="101" dependencies="9 10 32 33 34"/>
      <Unknown index="102" dependencies="9 10 39 40 41"/>
      <Unknown index="103" dependencies="1 2 3 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 54 55 56 57"/>
      <Unknown index="104" dependencies="9 11 32 33 34"/>
      <Unknown index="105" dependencies="9 11 39 40 41"/>
      <Unknown index="106" dependencies="1 2 3 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 54 55 56 57"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 16 18 20 22 24 26 28 29"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 16 18 20 22 24 26 28 29"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 16 18 20 22 24 26 28 29"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 16 18 20 22 24 26 28 29"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 16 18 20 22 24 26 28 29"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 16 18 20 22 24 26 28 29"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 14 16 18 20 22 24 26 28 29"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31"/>
      <Unknown index="121" dependencies="39"/>
      <Unknown index="122" dependencies="40"/>
      <Unknown index="123" dependencies="41"/>
      <Unknown index="124" dependencies="42"/>
      <Unknown index="125" dependencies="43"/>
      <Unknown index="126" dependencies="44"/>
      <Unknown index="127" dependencies="45"/>
      <Unknown index="128" dependencies="1 8 9 10 11 12 13 14 15 16 17 18 19 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 54 55 56 57"/>
      <Unknown index="129" dependencies="2 8 9 10 11 12 13 14 15 16 17 18 19 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 54 55 56 57"/>
      <Unknown index="130" dependencies="3 8 9 10 11 12 13 14 15 16 17 18 19 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 54 55 56 57"/>
      <Unknown index="131" dependencies="4 8 10 11 12 13 20 21 28 30 31 32 33 34 35 36 39 40 41 42 43 46 47 54"/>
      <Unknown index="132" dependencies="5 8 10 11 14 15 22 23 28 30 31 32 33 34 35 36 39 40 41 42 43 48 49 55"/>
      <Unknown index="133" dependencies="6 9 10 11 16 17 24 25 29 30 31 32 33 34 37 38 39 40 41 44 45 50 51 56"/>
      <Unknown index="134" dependencies="7 9 10 11 18 19 26 27 29 30 31 32 33 34 37 38 39 40 41 44 45 52 53 57"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
