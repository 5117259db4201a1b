<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SuspensionController" guid="{182500bc-7b21-86af-b728-c6f06b505695}" description="Suspension controller for one corner: off, ideal skyhook, semi-active skyhook, groundhook or acceleration-driven damper" generationTool="ridefmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="SuspensionController" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="SuspensionController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="body.v" valueReference="0" description="Vertical velocity of the body point above the corner" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="body.a" valueReference="1" description="Vertical acceleration of the body point above the corner" causality="input" variability="continuous">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.v" valueReference="2" description="Vertical velocity of the corner&apos;s wheel" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="suspension.velocity" valueReference="3" description="Extension rate of the corner&apos;s suspension (the damper&apos;s velocity), positive extending" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="law" valueReference="4" description="Control law: 0 off, 1 ideal skyhook, 2 semi-active skyhook, 3 groundhook, 4 acceleration-driven damper" causality="parameter" variability="tunable" initial="exact">
      <Integer start="2" min="0" max="4"/>
    </ScalarVariable>
    <ScalarVariable name="skyhook.damping" valueReference="5" description="Skyhook damping c_sky: the ideal law&apos;s force is -c_sky body.v" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2500" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groundhook.damping" valueReference="6" description="Groundhook damping c_ground: the ideal law&apos;s force on the wheel is -c_ground wheel.v" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.min" valueReference="7" description="Least damping of the semi-active damper" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="200" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.max" valueReference="8" description="Most damping of the semi-active damper" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="4000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="force" valueReference="9" description="Actuator force, positive extending the suspension: wire it to the car&apos;s suspension.force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="damping" valueReference="10" description="Damping the semi-active laws command (within damper.min to damper.max); 0 for the other laws" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies="1 2 3 4" dependenciesKind="dependent dependent tunable dependent"/>
      <Unknown index="11" dependencies="1 2 4" dependenciesKind="dependent dependent dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8 9"/>
      <Unknown index="11" dependencies="1 2 4 5 6 8 9"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
