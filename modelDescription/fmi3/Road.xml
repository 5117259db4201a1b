<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Road" instantiationToken="{683065b1-0fee-838f-bca8-3dd2b231568a}" description="Road profile under the four wheels of a car: flat, harmonic, ISO 8608 random, a bump or a measured profile" generationTool="ridefmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Road" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="Road" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="2" providesIntermediateUpdate="true" recommendedIntermediateInputSmoothness="0" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
  <TypeDefinitions>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="DimensionlessRatio" quantity="DimensionlessRatio" unit="1"/>
    <Float64Type name="DisplacementSpectralDensity" quantity="DisplacementSpectralDensity" unit="m3"/>
    <Float64Type name="SpatialFrequency" quantity="SpatialFrequency" unit="1/m"/>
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
    <Float64 name="time" valueReference="30" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="vehicle.speed" valueReference="0" description="Speed of the car along the road (&gt;= 0)" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="13.88888888888889" min="0"/>
    <Float64 name="wheelbase" valueReference="1" description="Distance from the front to the rear axle: the rear wheels see the front&apos;s profile that much later" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="2.87" min="0"/>
    <Float64 name="track" valueReference="2" description="Distance from the left to the right wheel track (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="1.45"/>
    <Float64 name="start.distance" valueReference="3" description="Distance of the front axle along the road at the start" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0"/>
    <Int32 name="profile" valueReference="4" description="Road profile: 0 flat, 1 harmonic, 2 ISO 8608 random, 3 half-sine bump, 4 measured (file)" causality="parameter" variability="fixed" initial="exact" start="2" min="0" max="4"/>
    <Float64 name="harmonic.amplitude" valueReference="5" description="Amplitude of the harmonic profile (profile = 1)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.01"/>
    <Float64 name="harmonic.wavelength" valueReference="6" description="Wavelength of the harmonic profile (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="6"/>
    <Int32 name="iso8608.class" valueReference="7" description="ISO 8608 road class 1..8 = A..H (used while iso8608.Gd0 = 0)" causality="parameter" variability="fixed" initial="exact" start="3" min="1" max="8"/>
    <Float64 name="iso8608.Gd0" valueReference="8" description="Gd(n0) of the ISO 8608 road at n0 = 0.1 cycles/m; &gt; 0 overrides the class" causality="parameter" variability="fixed" initial="exact" declaredType="DisplacementSpectralDensity" start="0" min="0"/>
    <Float64 name="iso8608.waviness" valueReference="9" description="Waviness w of Gd(n) = Gd(n0) (n/n0)^-w (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="DimensionlessRatio" start="2"/>
    <Float64 name="iso8608.nMin" valueReference="10" description="Lowest spatial frequency of the random road, cycles/m (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="SpatialFrequency" start="0.011"/>
    <Float64 name="iso8608.nMax" valueReference="11" description="Highest spatial frequency of the random road, cycles/m (below 1/(2 iso8608.spacing)) (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="SpatialFrequency" start="2.83"/>
    <Float64 name="iso8608.spacing" valueReference="12" description="Distance between the random road&apos;s samples; it is linear in between (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.01"/>
    <Float64 name="iso8608.length" valueReference="13" description="Least length of the random road: it repeats after the next power of two of length/spacing samples (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="10000"/>
    <Int32 name="seed" valueReference="14" description="Seed of the random road: the same seed gives the same road" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Int32 name="tracks" valueReference="15" description="Left and right tracks of the random road: 1 identical, 2 independent, 3 isotropic surface" causality="parameter" variability="fixed" initial="exact" start="3" min="1" max="3"/>
    <Float64 name="bump.height" valueReference="16" description="Height of the half-sine bump (profile = 3)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.08"/>
    <Float64 name="bump.length" valueReference="17" description="Length of the bump along the road (&gt; 0)" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="0.5"/>
    <Float64 name="bump.distance" valueReference="18" description="Distance along the road where the bump starts" causality="parameter" variability="fixed" initial="exact" declaredType="Length" start="10"/>
    <String name="file" valueReference="19" description="Measured profile (profile = 4): CSV distance,left[,right] in m, or an OpenCRG file (LRFI/LDFI text); relative paths from the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="front.left.z" valueReference="20" description="Road elevation under the front.left wheel (front axle), positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.left.v" valueReference="21" description="Vertical velocity of the road under the front.left wheel: the time derivative of front.left.z" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="front.right.z" valueReference="22" description="Road elevation under the front.right wheel (front axle), positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="front.right.v" valueReference="23" description="Vertical velocity of the road under the front.right wheel: the time derivative of front.right.z" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.left.z" valueReference="24" description="Road elevation under the rear.left wheel (rear axle, wheelbase behind the front), positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.left.v" valueReference="25" description="Vertical velocity of the road under the rear.left wheel: the time derivative of rear.left.z" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="rear.right.z" valueReference="26" description="Road elevation under the rear.right wheel (rear axle, wheelbase behind the front), positive up" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="rear.right.v" valueReference="27" description="Vertical velocity of the road under the rear.right wheel: the time derivative of rear.right.z" causality="output" variability="continuous" initial="calculated" declaredType="Velocity"/>
    <Float64 name="distance" valueReference="28" description="Distance of the front axle along the road" causality="output" variability="continuous" initial="calculated" declaredType="Length"/>
    <Float64 name="der(distance)" valueReference="29" description="Time derivative of distance: the speed" causality="local" variability="continuous" initial="calculated" declaredType="Velocity" derivative="28"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="20" dependencies="5 6 8 9 10 11 12 13 16 17 18 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="21" dependencies="0 5 6 8 9 10 11 12 13 16 17 18 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="22" dependencies="2 5 6 8 9 10 11 12 13 16 17 18 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="23" dependencies="0 2 5 6 8 9 10 11 12 13 16 17 18 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="24" dependencies="1 5 6 8 9 10 11 12 13 16 17 18 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="25" dependencies="0 1 5 6 8 9 10 11 12 13 16 17 18 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="26" dependencies="1 2 5 6 8 9 10 11 12 13 16 17 18 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="27" dependencies="0 1 2 5 6 8 9 10 11 12 13 16 17 18 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="28" dependencies="28" dependenciesKind="constant"/>
    <ContinuousStateDerivative valueReference="29" dependencies="0" dependenciesKind="constant"/>
    <InitialUnknown valueReference="20" dependencies="3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19"/>
    <InitialUnknown valueReference="21" dependencies="0 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19"/>
    <InitialUnknown valueReference="22" dependencies="2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="23" dependencies="0 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="24" dependencies="1 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19"/>
    <InitialUnknown valueReference="25" dependencies="0 1 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19"/>
    <InitialUnknown valueReference="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="27" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19"/>
    <InitialUnknown valueReference="28" dependencies="3"/>
    <InitialUnknown valueReference="29" dependencies="0"/>
  </ModelStructure>
</fmiModelDescription>
