<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FullCar" instantiationToken="{5acaa6fc-8020-8528-b507-60929b0d5e2c}" description="Full car: body bounce, pitch and roll on four wheels, with anti-roll bars (Jazar, Vehicle Dynamics: Theory and Application, full-car example)" generationTool="ridefmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="FullCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="FullCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="3" providesIntermediateUpdate="true" recommendedIntermediateInputSmoothness="0" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64 name="time" valueReference="134" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="body.mass" valueReference="0" description="Mass of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="840"/>
    <Float64 name="body.pitchInertia" valueReference="1" description="Pitch moment of inertia of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="MomentOfInertia" start="1100"/>
    <Float64 name="body.rollInertia" valueReference="2" description="Roll moment of inertia of the body (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="MomentOfInertia" start="820"/>
    <Float64 name="front.left.wheel.mass" valueReference="3" description="Mass of the front left wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="53"/>
    <Float64 name="front.right.wheel.mass" valueReference="4" description="Mass of the front right wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="53"/>
    <Float64 name="rear.left.wheel.mass" valueReference="5" description="Mass of the rear left wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="76"/>
    <Float64 name="rear.right.wheel.mass" valueReference="6" description="Mass of the rear right wheel (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Mass" start="76"/>
    <Float64 name="front.distance" valueReference="7" description="Distance a1 from the centre of gravity to the front axle (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Length" start="1.4"/>
    <Float64 name="rear.distance" valueReference="8" description="Distance a2 from the centre of gravity to the rear axle (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Length" start="1.47"/>
    <Float64 name="left.distance" valueReference="9" description="Lateral distance b1 from the centre of gravity to the left wheels (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Length" start="0.7"/>
    <Float64 name="right.distance" valueReference="10" description="Lateral distance b2 from the centre of gravity to the right wheels (&gt; 0)" causality="parameter" variability="tunable" initial="exact" declaredType="Length" start="0.75"/>
    <Float64 name="front.left.suspension.stiffness" valueReference="11" description="Stiffness of the front left suspension" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="10000" min="0"/>
    <Float64 name="front.left.suspension.damping" valueReference="12" description="Viscous damping of the front left suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="5000" min="0"/>
    <Float64 name="front.right.suspension.stiffness" valueReference="13" description="Stiffness of the front right suspension" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="10000" min="0"/>
    <Float64 name="front.right.suspension.damping" valueReference="14" description="Viscous damping of the front right suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="5000" min="0"/>
    <Float64 name="rear.left.suspension.stiffness" valueReference="15" description="Stiffness of the rear left suspension" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="13000" min="0"/>
    <Float64 name="rear.left.suspension.damping" valueReference="16" description="Viscous damping of the rear left suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="5000" min="0"/>
    <Float64 name="rear.right.suspension.stiffness" valueReference="17" description="Stiffness of the rear right suspension" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="13000" min="0"/>
    <Float64 name="rear.right.suspension.damping" valueReference="18" description="Viscous damping of the rear right suspension (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="5000" min="0"/>
    <Float64 name="front.left.tire.stiffness" valueReference="19" description="Stiffness of the front left tire" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="200000" min="0"/>
    <Float64 name="front.left.tire.damping" valueReference="20" description="Viscous damping of the front left tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="front.right.tire.stiffness" valueReference="21" description="Stiffness of the front right tire" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="200000" min="0"/>
    <Float64 name="front.right.tire.damping" valueReference="22" description="Viscous damping of the front right tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="rear.left.tire.stiffness" valueReference="23" description="Stiffness of the rear left tire" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="200000" min="0"/>
    <Float64 name="rear.left.tire.damping" valueReference="24" description="Viscous damping of the rear left tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="rear.right.tire.stiffness" valueReference="25" description="Stiffness of the rear right tire" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalSpringConstant" start="200000" min="0"/>
    <Float64 name="rear.right.tire.damping" valueReference="26" description="Viscous damping of the rear right tire (in addition to rayleigh.beta times its stiffness)" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="0" min="0"/>
    <Float64 name="front.antiroll.stiffness" valueReference="27" description="Stiffness of the front anti-roll bar" causality="parameter" variability="tunable" initial="exact" declaredType="RotationalSpringConstant" start="10000" min="0"/>
    <Float64 name="rear.antiroll.stiffness" valueReference="28" description="Stiffness of the rear anti-roll bar" causality="parameter" variability="tunable" initial="exact" declaredType="RotationalSpringConstant" start="0" min="0"/>
    <Float64 name="rayleigh.alpha" valueReference="29" description="Rayleigh damping on the mass matrix, C += alpha M (damps absolute velocities)" causality="parameter" variability="tunable" initial="exact" declaredType="Rate" start="0" min="0"/>
    <Float64 name="rayleigh.beta" valueReference="30" description="Rayleigh damping on the stiffness matrix, applied per element: c_eff = c + beta k" causality="parameter" variability="tunable" initial="exact" declaredType="Time" start="0" min="0"/>
    <Float64 name="start.body.z" valueReference="31" description="Initial value of body.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.body.pitch" valueReference="32" description="Initial value of body.pitch (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0"/>
    <Float64 name="start.body.roll" valueReference="33" description="Initial value of body.roll (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Angle" start="0"/>
    <Float64 name="start.front.left.wheel.z" valueReference="34" description="Initial value of front.left.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.front.right.wheel.z" valueReference="35" description="Initial value of front.right.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.rear.left.wheel.z" valueReference="36" description="Initial value of rear.left.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.rear.right.wheel.z" valueReference="37" description="Initial value of rear.right.wheel.z (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Float64 name="start.body.v" valueReference="38" description="Initial value of body.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="start.body.pitchRate" valueReference="39" description="Initial value of body.pitchRate (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0"/>
    <Float64 name="start.body.rollRate" valueReference="40" description="Initial value of body.rollRate (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="AngularVelocity" start="0"/>
    <Float64 name="start.front.left.wheel.v" valueReference="41" description="Initial value of front.left.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="start.front.right.wheel.v" valueReference="42" description="Initial value of front.right.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="start.rear.left.wheel.v" valueReference="43" description="Initial value of rear.left.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="start.rear.right.wheel.v" valueReference="44" description="Initial value of rear.right.wheel.v (deviation from static equilibrium)" causality="parameter" variability="fixed" initial="exact" declaredType="Velocity" start="0"/>
    <Float64 name="front.left.road.z" valueReference="45" description="Road elevation under the front left wheel, positive up" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Length" start="0"/>
    <Float64 name="front.left.road.v" valueReference="46" description="Vertical velocity of the road under the front left wheel (time derivative of front.left.road.z)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="front.right.road.z" valueReference="47" description="Road elevation under the front right wheel, positive up" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Length" start="0"/>
    <Float64 name="front.right.road.v" valueReference="48" description="Vertical velocity of the road under the front right wheel (time derivative of front.right.road.z)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="rear.left.road.z" valueReference="49" description="Road elevation under the rear left wheel, positive up" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Length" start="0"/>
    <Float64 name="rear.left.road.v" valueReference="50" description="Vertical velocity of the road under the rear left wheel (time derivative of rear.left.road.z)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="rear.right.road.z" valueReference="51" description="Road elevation under the rear right wheel, positive up" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Length" start="0"/>
    <Float64 name="rear.right.road.v" valueReference="52" description="Vertical velocity of the road under the rear right wheel (time derivative of rear.right.road.z)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="front.left.suspension.force" valueReference="53" description="Force of an actuator in parallel with the front left suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="0"/>
    <Float64 name="front.right.suspension.force" valueReference="54" description="Force of an actuator in parallel with the front right suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="0"/>
    <Float64 name="rear.left.suspension.force" valueReference="55" description="Force of an actuator in parallel with the rear left suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="0"/>
    <Float64 name="rear.right.suspension.force" valueReference="56" description="Force of an actuator in parallel with the rear right suspension, positive pushing it to extend (the body up, the wheel down)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Force" start="0"/>
    <Float64 name="body.z" valueReference="57" description="Vertical displacement of the body from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="body.v" valueReference="58" description="Vertical velocity of the body" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="body.a" valueReference="59" description="Vertical acceleration of the body" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="body.pitch" valueReference="60" description="Pitch angle of the body, positive when the front goes down" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="body.pitchRate" valueReference="61" description="Pitch rate of the body" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="body.pitchAcc" valueReference="62" description="Pitch acceleration of the body" causality="output" variability="continuous" initial="calculated" declaredType="AngularAcceleration"/>
    <Float64 name="body.roll" valueReference="63" description="Roll angle of the body, positive when the left side goes up" causality="output" variability="continuous" initial="calculated" declaredType="Angle"/>
    <Float64 name="body.rollRate" valueReference="64" description="Roll rate of the body" causality="output" variability="continuous" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="body.rollAcc" valueReference="65" description="Roll acceleration of the body" causality="output" variability="continuous" initial="calculated" declaredType="AngularAcceleration"/>
    <Float64 name="front.left.wheel.z" valueReference="66" description="Vertical displacement of the front left wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.left.wheel.v" valueReference="67" description="Vertical velocity of the front left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="front.left.wheel.a" valueReference="68" description="Vertical acceleration of the front left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="front.right.wheel.z" valueReference="69" description="Vertical displacement of the front right wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.right.wheel.v" valueReference="70" description="Vertical velocity of the front right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="front.right.wheel.a" valueReference="71" description="Vertical acceleration of the front right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="rear.left.wheel.z" valueReference="72" description="Vertical displacement of the rear left wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.left.wheel.v" valueReference="73" description="Vertical velocity of the rear left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.left.wheel.a" valueReference="74" description="Vertical acceleration of the rear left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="rear.right.wheel.z" valueReference="75" description="Vertical displacement of the rear right wheel from static equilibrium, positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.right.wheel.v" valueReference="76" description="Vertical velocity of the rear right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.right.wheel.a" valueReference="77" description="Vertical acceleration of the rear right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="front.left.suspension.deflection" valueReference="78" description="Deflection of the front left suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.right.suspension.deflection" valueReference="79" description="Deflection of the front right suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.left.suspension.deflection" valueReference="80" description="Deflection of the rear left suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.right.suspension.deflection" valueReference="81" description="Deflection of the rear right suspension: body point minus wheel, positive = extension" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.left.tire.deflection" valueReference="82" description="Deflection of the front left tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.right.tire.deflection" valueReference="83" description="Deflection of the front right tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.left.tire.deflection" valueReference="84" description="Deflection of the rear left tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.right.tire.deflection" valueReference="85" description="Deflection of the rear right tire: wheel minus road, positive = extension (unloading)" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.left.tire.force" valueReference="86" description="Dynamic load of the front left tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="front.right.tire.force" valueReference="87" description="Dynamic load of the front right tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="rear.left.tire.force" valueReference="88" description="Dynamic load of the rear left tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="rear.right.tire.force" valueReference="89" description="Dynamic load of the rear right tire on the road, -(k e + (c + beta k) de/dt), positive = more load" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="front.left.suspension.velocity" valueReference="90" description="Extension rate of the front left suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="front.right.suspension.velocity" valueReference="91" description="Extension rate of the front right suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.left.suspension.velocity" valueReference="92" description="Extension rate of the rear left suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.right.suspension.velocity" valueReference="93" description="Extension rate of the rear right suspension (the damper&apos;s velocity), positive = extending" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="front.left.body.z" valueReference="94" description="Vertical displacement of the body above the front left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.left.body.v" valueReference="95" description="Vertical velocity of the body above the front left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="front.left.body.a" valueReference="96" description="Vertical acceleration of the body above the front left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="front.right.body.z" valueReference="97" description="Vertical displacement of the body above the front right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.right.body.v" valueReference="98" description="Vertical velocity of the body above the front right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="front.right.body.a" valueReference="99" description="Vertical acceleration of the body above the front right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="rear.left.body.z" valueReference="100" description="Vertical displacement of the body above the rear left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.left.body.v" valueReference="101" description="Vertical velocity of the body above the rear left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.left.body.a" valueReference="102" description="Vertical acceleration of the body above the rear left wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="rear.right.body.z" valueReference="103" description="Vertical displacement of the body above the rear right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.right.body.v" valueReference="104" description="Vertical velocity of the body above the rear right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.right.body.a" valueReference="105" description="Vertical acceleration of the body above the rear right wheel" causality="output" variability="continuous" initial="calculated" declaredType="Acceleration"/>
    <Float64 name="modal.omega[1]" valueReference="106" description="Undamped natural frequency 1 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[2]" valueReference="107" description="Undamped natural frequency 2 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[3]" valueReference="108" description="Undamped natural frequency 3 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[4]" valueReference="109" description="Undamped natural frequency 4 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[5]" valueReference="110" description="Undamped natural frequency 5 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[6]" valueReference="111" description="Undamped natural frequency 6 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.omega[7]" valueReference="112" description="Undamped natural frequency 7 (ascending), from det(K - omega^2 M) = 0" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="AngularVelocity"/>
    <Float64 name="modal.zeta[1]" valueReference="113" description="Modal damping ratio of mode 1: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[2]" valueReference="114" description="Modal damping ratio of mode 2: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[3]" valueReference="115" description="Modal damping ratio of mode 3: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[4]" valueReference="116" description="Modal damping ratio of mode 4: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[5]" valueReference="117" description="Modal damping ratio of mode 5: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[6]" valueReference="118" description="Modal damping ratio of mode 6: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="modal.zeta[7]" valueReference="119" description="Modal damping ratio of mode 7: (u^T C u)_kk / (2 omega_k) with mass-normalized mode shapes u; for a rigid-body mode (omega_k = 0) 0 if undamped, 1 if damped (it does not oscillate)" causality="calculatedParameter" variability="tunable" initial="calculated" declaredType="DimensionlessRatio"/>
    <Float64 name="der(body.z)" valueReference="120" description="Time derivative of body.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="57"/>
    <Float64 name="der(body.pitch)" valueReference="121" description="Time derivative of body.pitch" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity" derivative="60"/>
    <Float64 name="der(body.roll)" valueReference="122" description="Time derivative of body.roll" causality="local" variability="continuous" initial="calculated" declaredType="AngularVelocity" derivative="63"/>
    <Float64 name="der(front.left.wheel.z)" valueReference="123" description="Time derivative of front.left.wheel.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="66"/>
    <Float64 name="der(front.right.wheel.z)" valueReference="124" description="Time derivative of front.right.wheel.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="69"/>
    <Float64 name="der(rear.left.wheel.z)" valueReference="125" description="Time derivative of rear.left.wheel.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="72"/>
    <Float64 name="der(rear.right.wheel.z)" valueReference="126" description="Time derivative of rear.right.wheel.z" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="75"/>
    <Float64 name="der(body.v)" valueReference="127" description="Time derivative of body.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="58"/>
    <Float64 name="der(body.pitchRate)" valueReference="128" description="Time derivative of body.pitchRate" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration" derivative="61"/>
    <Float64 name="der(body.rollRate)" valueReference="129" description="Time derivative of body.rollRate" causality="local" variability="continuous" initial="calculated" declaredType="AngularAcceleration" derivative="64"/>
    <Float64 name="der(front.left.wheel.v)" valueReference="130" description="Time derivative of front.left.wheel.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="67"/>
    <Float64 name="der(front.right.wheel.v)" valueReference="131" description="Time derivative of front.right.wheel.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="70"/>
    <Float64 name="der(rear.left.wheel.v)" valueReference="132" description="Time derivative of rear.left.wheel.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="73"/>
    <Float64 name="der(rear.right.wheel.v)" valueReference="133" description="Time derivative of rear.right.wheel.v" causality="local" variability="continuous" initial="calculated" declaredType="Acceleration" derivative="76"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="57" dependencies="57" dependenciesKind="constant"/>
    <Output valueReference="58" dependencies="58" dependenciesKind="constant"/>
    <Output valueReference="59" dependencies="0 7 8 9 10 11 12 13 14 15 16 17 18 29 30 53 54 55 56 57 58 60 61 63 64 66 67 69 70 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="60" dependencies="60" dependenciesKind="constant"/>
    <Output valueReference="61" dependencies="61" dependenciesKind="constant"/>
    <Output valueReference="62" dependencies="1 7 8 9 10 11 12 13 14 15 16 17 18 29 30 53 54 55 56 57 58 60 61 63 64 66 67 69 70 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="63" dependencies="63" dependenciesKind="constant"/>
    <Output valueReference="64" dependencies="64" dependenciesKind="constant"/>
    <Output valueReference="65" dependencies="2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 53 54 55 56 57 58 60 61 63 64 66 67 69 70 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="66" dependencies="66" dependenciesKind="constant"/>
    <Output valueReference="67" dependencies="67" dependenciesKind="constant"/>
    <Output valueReference="68" dependencies="3 7 9 10 11 12 19 20 27 29 30 45 46 53 57 58 60 61 63 64 66 67 69 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="69" dependencies="69" dependenciesKind="constant"/>
    <Output valueReference="70" dependencies="70" dependenciesKind="constant"/>
    <Output valueReference="71" dependencies="4 7 9 10 13 14 21 22 27 29 30 47 48 54 57 58 60 61 63 64 66 67 69 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="72" dependencies="72" dependenciesKind="constant"/>
    <Output valueReference="73" dependencies="73" dependenciesKind="constant"/>
    <Output valueReference="74" dependencies="5 8 9 10 15 16 23 24 28 29 30 49 50 55 57 58 60 61 63 64 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="75" dependencies="75" dependenciesKind="constant"/>
    <Output valueReference="76" dependencies="76" dependenciesKind="constant"/>
    <Output valueReference="77" dependencies="6 8 9 10 17 18 25 26 28 29 30 51 52 56 57 58 60 61 63 64 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="78" dependencies="7 9 57 60 63 66" dependenciesKind="dependent dependent constant tunable tunable constant"/>
    <Output valueReference="79" dependencies="7 10 57 60 63 69" dependenciesKind="dependent dependent constant tunable tunable constant"/>
    <Output valueReference="80" dependencies="8 9 57 60 63 72" dependenciesKind="dependent dependent constant tunable tunable constant"/>
    <Output valueReference="81" dependencies="8 10 57 60 63 75" dependenciesKind="dependent dependent constant tunable tunable constant"/>
    <Output valueReference="82" dependencies="45 66" dependenciesKind="constant constant"/>
    <Output valueReference="83" dependencies="47 69" dependenciesKind="constant constant"/>
    <Output valueReference="84" dependencies="49 72" dependenciesKind="constant constant"/>
    <Output valueReference="85" dependencies="51 75" dependenciesKind="constant constant"/>
    <Output valueReference="86" dependencies="19 20 30 45 46 66 67" dependenciesKind="dependent dependent dependent tunable tunable tunable tunable"/>
    <Output valueReference="87" dependencies="21 22 30 47 48 69 70" dependenciesKind="dependent dependent dependent tunable tunable tunable tunable"/>
    <Output valueReference="88" dependencies="23 24 30 49 50 72 73" dependenciesKind="dependent dependent dependent tunable tunable tunable tunable"/>
    <Output valueReference="89" dependencies="25 26 30 51 52 75 76" dependenciesKind="dependent dependent dependent tunable tunable tunable tunable"/>
    <Output valueReference="90" dependencies="7 9 58 61 64 67" dependenciesKind="dependent dependent constant tunable tunable constant"/>
    <Output valueReference="91" dependencies="7 10 58 61 64 70" dependenciesKind="dependent dependent constant tunable tunable constant"/>
    <Output valueReference="92" dependencies="8 9 58 61 64 73" dependenciesKind="dependent dependent constant tunable tunable constant"/>
    <Output valueReference="93" dependencies="8 10 58 61 64 76" dependenciesKind="dependent dependent constant tunable tunable constant"/>
    <Output valueReference="94" dependencies="7 9 57 60 63" dependenciesKind="dependent dependent constant tunable tunable"/>
    <Output valueReference="95" dependencies="7 9 58 61 64" dependenciesKind="dependent dependent constant tunable tunable"/>
    <Output valueReference="96" dependencies="0 1 2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 53 54 55 56 57 58 60 61 63 64 66 67 69 70 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="97" dependencies="7 10 57 60 63" dependenciesKind="dependent dependent constant tunable tunable"/>
    <Output valueReference="98" dependencies="7 10 58 61 64" dependenciesKind="dependent dependent constant tunable tunable"/>
    <Output valueReference="99" dependencies="0 1 2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 53 54 55 56 57 58 60 61 63 64 66 67 69 70 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="100" dependencies="8 9 57 60 63" dependenciesKind="dependent dependent constant tunable tunable"/>
    <Output valueReference="101" dependencies="8 9 58 61 64" dependenciesKind="dependent dependent constant tunable tunable"/>
    <Output valueReference="102" dependencies="0 1 2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 53 54 55 56 57 58 60 61 63 64 66 67 69 70 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <Output valueReference="103" dependencies="8 10 57 60 63" dependenciesKind="dependent dependent constant tunable tunable"/>
    <Output valueReference="104" dependencies="8 10 58 61 64" dependenciesKind="dependent dependent constant tunable tunable"/>
    <Output valueReference="105" dependencies="0 1 2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 53 54 55 56 57 58 60 61 63 64 66 67 69 70 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="120" dependencies="58" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="121" dependencies="61" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="122" dependencies="64" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="123" dependencies="67" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="124" dependencies="70" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="125" dependencies="73" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="126" dependencies="76" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="127" dependencies="0 7 8 9 10 11 12 13 14 15 16 17 18 29 30 53 54 55 56 57 58 60 61 63 64 66 67 69 70 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="128" dependencies="1 7 8 9 10 11 12 13 14 15 16 17 18 29 30 53 54 55 56 57 58 60 61 63 64 66 67 69 70 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="129" dependencies="2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 53 54 55 56 57 58 60 61 63 64 66 67 69 70 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="130" dependencies="3 7 9 10 11 12 19 20 27 29 30 45 46 53 57 58 60 61 63 64 66 67 69 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="131" dependencies="4 7 9 10 13 14 21 22 27 29 30 47 48 54 57 58 60 61 63 64 66 67 69 70" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="132" dependencies="5 8 9 10 15 16 23 24 28 29 30 49 50 55 57 58 60 61 63 64 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <ContinuousStateDerivative valueReference="133" dependencies="6 8 9 10 17 18 25 26 28 29 30 51 52 56 57 58 60 61 63 64 72 73 75 76" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable tunable"/>
    <InitialUnknown valueReference="57" dependencies="31"/>
    <InitialUnknown valueReference="58" dependencies="38"/>
    <InitialUnknown valueReference="59" dependencies="0 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56"/>
    <InitialUnknown valueReference="60" dependencies="32"/>
    <InitialUnknown valueReference="61" dependencies="39"/>
    <InitialUnknown valueReference="62" dependencies="1 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56"/>
    <InitialUnknown valueReference="63" dependencies="33"/>
    <InitialUnknown valueReference="64" dependencies="40"/>
    <InitialUnknown valueReference="65" dependencies="2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56"/>
    <InitialUnknown valueReference="66" dependencies="34"/>
    <InitialUnknown valueReference="67" dependencies="41"/>
    <InitialUnknown valueReference="68" dependencies="3 7 9 10 11 12 19 20 27 29 30 31 32 33 34 35 38 39 40 41 42 45 46 53"/>
    <InitialUnknown valueReference="69" dependencies="35"/>
    <InitialUnknown valueReference="70" dependencies="42"/>
    <InitialUnknown valueReference="71" dependencies="4 7 9 10 13 14 21 22 27 29 30 31 32 33 34 35 38 39 40 41 42 47 48 54"/>
    <InitialUnknown valueReference="72" dependencies="36"/>
    <InitialUnknown valueReference="73" dependencies="43"/>
    <InitialUnknown valueReference="74" dependencies="5 8 9 10 15 16 23 24 28 29 30 31 32 33 36 37 38 39 40 43 44 49 50 55"/>
    <InitialUnknown valueReference="75" dependencies="37"/>
    <InitialUnknown valueReference="76" dependencies="44"/>
    <InitialUnknown valueReference="77" dependencies="6 8 9 10 17 18 25 26 28 29 30 31 32 33 36 37 38 39 40 43 44 51 52 56"/>
    <InitialUnknown valueReference="78" dependencies="7 9 31 32 33 34"/>
    <InitialUnknown valueReference="79" dependencies="7 10 31 32 33 35"/>
    <InitialUnknown valueReference="80" dependencies="8 9 31 32 33 36"/>
    <InitialUnknown valueReference="81" dependencies="8 10 31 32 33 37"/>
    <InitialUnknown valueReference="82" dependencies="34 45"/>
    <InitialUnknown valueReference="83" dependencies="35 47"/>
    <InitialUnknown valueReference="84" dependencies="36 49"/>
    <InitialUnknown valueReference="85" dependencies="37 51"/>
    <InitialUnknown valueReference="86" dependencies="19 20 30 34 41 45 46"/>
    <InitialUnknown valueReference="87" dependencies="21 22 30 35 42 47 48"/>
    <InitialUnknown valueReference="88" dependencies="23 24 30 36 43 49 50"/>
    <InitialUnknown valueReference="89" dependencies="25 26 30 37 44 51 52"/>
    <InitialUnknown valueReference="90" dependencies="7 9 38 39 40 41"/>
    <InitialUnknown valueReference="91" dependencies="7 10 38 39 40 42"/>
    <InitialUnknown valueReference="92" dependencies="8 9 38 39 40 43"/>
    <InitialUnknown valueReference="93" dependencies="8 10 38 39 40 44"/>
    <InitialUnknown valueReference="94" dependencies="7 9 31 32 33"/>
    <InitialUnknown valueReference="95" dependencies="7 9 38 39 40"/>
    <InitialUnknown valueReference="96" dependencies="0 1 2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56"/>
    <InitialUnknown valueReference="97" dependencies="7 10 31 32 33"/>
    <InitialUnknown valueReference="98" dependencies="7 10 38 39 40"/>
    <InitialUnknown valueReference="99" dependencies="0 1 2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56"/>
    <InitialUnknown valueReference="100" dependencies="8 9 31 32 33"/>
    <InitialUnknown valueReference="101" dependencies="8 9 38 39 40"/>
    <InitialUnknown valueReference="102" dependencies="0 1 2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56"/>
    <InitialUnknown valueReference="103" dependencies="8 10 31 32 33"/>
    <InitialUnknown valueReference="104" dependencies="8 10 38 39 40"/>
    <InitialUnknown valueReference="105" dependencies="0 1 2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56"/>
    <InitialUnknown valueReference="106" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 13 15 17 19 21 23 25 27 28"/>
    <InitialUnknown valueReference="107" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 13 15 17 19 21 23 25 27 28"/>
    <InitialUnknown valueReference="108" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 13 15 17 19 21 23 25 27 28"/>
    <InitialUnknown valueReference="109" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 13 15 17 19 21 23 25 27 28"/>
    <InitialUnknown valueReference="110" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 13 15 17 19 21 23 25 27 28"/>
    <InitialUnknown valueReference="111" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 13 15 17 19 21 23 25 27 28"/>
    <InitialUnknown valueReference="112" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 13 15 17 19 21 23 25 27 28"/>
    <InitialUnknown valueReference="113" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    <InitialUnknown valueReference="114" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    <InitialUnknown valueReference="115" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    <InitialUnknown valueReference="116" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    <InitialUnknown valueReference="117" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    <InitialUnknown valueReference="118" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    <InitialUnknown valueReference="119" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30"/>
    <InitialUnknown valueReference="120" dependencies="38"/>
    <InitialUnknown valueReference="121" dependencies="39"/>
    <InitialUnknown valueReference="122" dependencies="40"/>
    <InitialUnknown valueReference="123" dependencies="41"/>
    <InitialUnknown valueReference="124" dependencies="42"/>
    <InitialUnknown valueReference="125" dependencies="43"/>
    <InitialUnknown valueReference="126" dependencies="44"/>
    <InitialUnknown valueReference="127" dependencies="0 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56"/>
    <InitialUnknown valueReference="128" dependencies="1 7 8 9 10 11 12 13 14 15 16 17 18 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56"/>
    <InitialUnknown valueReference="129" dependencies="2 7 8 9 10 11 12 13 14 15 16 17 18 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 53 54 55 56"/>
    <InitialUnknown valueReference="130" dependencies="3 7 9 10 11 12 19 20 27 29 30 31 32 33 34 35 38 39 40 41 42 45 46 53"/>
    <InitialUnknown valueReference="131" dependencies="4 7 9 10 13 14 21 22 27 29 30 31 32 33 34 35 38 39 40 41 42 47 48 54"/>
    <InitialUnknown valueReference="132" dependencies="5 8 9 10 15 16 23 24 28 29 30 31 32 33 36 37 38 39 40 43 44 49 50 55"/>
    <InitialUnknown valueReference="133" dependencies="6 8 9 10 17 18 25 26 28 29 30 31 32 33 36 37 38 39 40 43 44 51 52 56"/>
  </ModelStructure>
</fmiModelDescription>
