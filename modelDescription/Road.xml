<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Road" guid="{683065b1-0fee-838f-bca8-3dd2b231568a}" description="Road profile under the four wheels of a car: flat, harmonic, ISO 8608 random, a bump or a measured profile" generationTool="ridefmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Road" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Road" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="2" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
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
    <ScalarVariable name="vehicle.speed" valueReference="0" description="Speed of the car along the road (&gt;= 0)" causality="input" variability="continuous">
      <Real unit="m/s" start="13.88888888888889" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheelbase" valueReference="1" description="Distance from the front to the rear axle: the rear wheels see the front&apos;s profile that much later" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.87" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="track" valueReference="2" description="Distance from the left to the right wheel track (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.45"/>
    </ScalarVariable>
    <ScalarVariable name="start.distance" valueReference="3" description="Distance of the front axle along the road at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="profile" valueReference="4" description="Road profile: 0 flat, 1 harmonic, 2 ISO 8608 random, 3 half-sine bump, 4 measured (file)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="0" max="4"/>
    </ScalarVariable>
    <ScalarVariable name="harmonic.amplitude" valueReference="5" description="Amplitude of the harmonic profile (profile = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="harmonic.wavelength" valueReference="6" description="Wavelength of the harmonic profile (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="6"/>
    </ScalarVariable>
    <ScalarVariable name="iso8608.class" valueReference="7" description="ISO 8608 road class 1..8 = A..H (used while iso8608.Gd0 = 0)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="1" max="8"/>
    </ScalarVariable>
    <ScalarVariable name="iso8608.Gd0" valueReference="8" description="Gd(n0) of the ISO 8608 road at n0 = 0.1 cycles/m; &gt; 0 overrides the class" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="iso8608.waviness" valueReference="9" description="Waviness w of Gd(n) = Gd(n0) (n/n0)^-w (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="iso8608.nMin" valueReference="10" description="Lowest spatial frequency of the random road, cycles/m (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="0.011"/>
    </ScalarVariable>
    <ScalarVariable name="iso8608.nMax" valueReference="11" description="Highest spatial frequency of the random road, cycles/m (below 1/(2 iso8608.spacing)) (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" start="2.83"/>
    </ScalarVariable>
    <ScalarVariable name="iso8608.spacing" valueReference="12" description="Distance between the random road&apos;s samples; it is linear in between (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="iso8608.length" valueReference="13" description="Least length of the random road: it repeats after the next power of two of length/spacing samples (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="14" description="Seed of the random road: the same seed gives the same road" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tracks" valueReference="15" description="Left and right tracks of the random road: 1 identical, 2 independent, 3 isotropic surface" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="bump.height" valueReference="16" description="Height of the half-sine bump (profile = 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="bump.length" valueReference="17" description="Length of the bump along the road (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="bump.distance" valueReference="18" description="Distance along the road where the bump starts" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="file" valueReference="19" description="Measured profile (profile = 4): CSV distance,left[,right] in m, or an OpenCRG file (LRFI/LDFI text); relative paths from the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="front.left.z" valueReference="20" description="Road elevation under the front.left wheel (front axle), positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.left.v" valueReference="21" description="Vertical velocity of the road under the front.left wheel: the time derivative of front.left.z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.z" valueReference="22" description="Road elevation under the front.right wheel (front axle), positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="front.right.v" valueReference="23" description="Vertical velocity of the road under the front.right wheel: the time derivative of front.right.z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.z" valueReference="24" description="Road elevation under the rear.left wheel (rear axle, wheelbase behind the front), positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.left.v" valueReference="25" description="Vertical velocity of the road under the rear.left wheel: the time derivative of rear.left.z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.z" valueReference="26" description="Road elevation under the rear.right wheel (rear axle, wheelbase behind the front), positive up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.right.v" valueReference="27" description="Vertical velocity of the road under the rear.right wheel: the time derivative of rear.right.z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="distance" valueReference="28" description="Distance of the front axle along the road" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="der(distance)" valueReference="29" description="Time derivative of distance: the speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="29"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="22" dependencies="1 29" dependenciesKind="dependent dependent"/>
      <Unknown index="23" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="24" dependencies="1 29" dependenciesKind="dependent dependent"/>
      <Unknown index="25" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="1 29" dependenciesKind="dependent dependent"/>
      <Unknown index="27" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="28" dependencies="1 29" dependenciesKind="dependent dependent"/>
      <Unknown index="29" dependencies="29" dependenciesKind="constant"/>
    </Outputs>
    <Derivatives>
      <Unknown index="30" dependencies="1" dependenciesKind="constant"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="21" dependencies="4 5 6 7 8 9 10 11 12 13 14 15 17 18 19 20"/>
      <Unknown index="22" dependencies="1 4 5 6 7 8 9 10 11 12 13 14 15 17 18 19 20"/>
      <Unknown index="23" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="24" dependencies="1 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="25" dependencies="2 4 5 6 7 8 9 10 11 12 13 14 15 17 18 19 20"/>
      <Unknown index="26" dependencies="1 2 4 5 6 7 8 9 10 11 12 13 14 15 17 18 19 20"/>
      <Unknown index="27" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20"/>
      <Unknown index="29" dependencies="4"/>
      <Unknown index="30" dependencies="1"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
