<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SuspensionController" instantiationToken="{182500bc-7b21-86af-b728-c6f06b505695}" description="Suspension controller for one corner: off, ideal skyhook, semi-active skyhook, groundhook or acceleration-driven damper" generationTool="ridefmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="SuspensionController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="false" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="SuspensionController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" recommendedIntermediateInputSmoothness="0" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="TranslationalDampingConstant" quantity="TranslationalDampingConstant" unit="N.s/m"/>
    <Float64Type name="Time" quantity="Time" unit="s"/>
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
    <Float64 name="time" valueReference="11" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="body.v" valueReference="0" description="Vertical velocity of the body point above the corner" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="body.a" valueReference="1" description="Vertical acceleration of the body point above the corner" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Acceleration" start="0"/>
    <Float64 name="wheel.v" valueReference="2" description="Vertical velocity of the corner&apos;s wheel" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Float64 name="suspension.velocity" valueReference="3" description="Extension rate of the corner&apos;s suspension (the damper&apos;s velocity), positive extending" causality="input" variability="continuous" intermediateUpdate="true" declaredType="Velocity" start="0"/>
    <Int32 name="law" valueReference="4" description="Control law: 0 off, 1 ideal skyhook, 2 semi-active skyhook, 3 groundhook, 4 acceleration-driven damper" causality="parameter" variability="tunable" initial="exact" start="2" min="0" max="4"/>
    <Float64 name="skyhook.damping" valueReference="5" description="Skyhook damping c_sky: the ideal law&apos;s force is -c_sky body.v" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="2500" min="0"/>
    <Float64 name="groundhook.damping" valueReference="6" description="Groundhook damping c_ground: the ideal law&apos;s force on the wheel is -c_ground wheel.v" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="1000" min="0"/>
    <Float64 name="damper.min" valueReference="7" description="Least damping of the semi-active damper" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="200" min="0"/>
    <Float64 name="damper.max" valueReference="8" description="Most damping of the semi-active damper" causality="parameter" variability="tunable" initial="exact" declaredType="TranslationalDampingConstant" start="4000" min="0"/>
    <Float64 name="force" valueReference="9" description="Actuator force, positive extending the suspension: wire it to the car&apos;s suspension.force" causality="output" variability="continuous" initial="calculated" declaredType="Force"/>
    <Float64 name="damping" valueReference="10" description="Damping the semi-active laws command (within damper.min to damper.max); 0 for the other laws" causality="output" variability="continuous" initial="calculated" declaredType="TranslationalDampingConstant"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="9" dependencies="0 1 2 3 5 6 7 8" dependenciesKind="dependent dependent tunable dependent dependent dependent dependent dependent"/>
    <Output valueReference="10" dependencies="0 1 3 5 7 8" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="9" dependencies="0 1 2 3 4 5 6 7 8"/>
    <InitialUnknown valueReference="10" dependencies="0 1 3 4 5 7 8"/>
  </ModelStructure>
</fmiModelDescription>
