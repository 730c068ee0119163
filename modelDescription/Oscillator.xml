<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Oscillator" guid="{7ac58021-cc7d-5d17-8f65-736570868327}" description="Damped spring-mass oscillator m x&apos;&apos; + c x&apos; + k x = F, solved exactly over each communication step" version="1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Oscillator" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Oscillator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad arguments, refused values"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusFatal" description="Fatal errors (a panic inside the FMU)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-9" stepSize="0.01"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="m" valueReference="0" description="Mass (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="c" valueReference="1" description="Viscous damping (&gt;= 0)" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="k" valueReference="2" description="Spring stiffness (&gt; 0)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="x0" valueReference="3" description="Initial position" causality="parameter" variability="fixed">
      <Real unit="m" start="1.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="v0" valueReference="4" description="Initial velocity" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="F" valueReference="5" description="External force, held constant over each step" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="x" valueReference="6" description="Position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="v" valueReference="7" description="Velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="steps" valueReference="0" description="Number of communication steps taken" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="der(x)" valueReference="8" description="time derivative of x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="7" unit="m/s"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="der(v)" valueReference="9" description="time derivative of v" causality="local" variability="continuous" initial="calculated">
      <Real derivative="8" unit="m/s2"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="7 8"/>
      <Unknown index="8" dependencies="7 8"/>
      <Unknown index="9" dependencies="7 8"/>
    </Outputs>
    <Derivatives>
      <Unknown index="10"/>
      <Unknown index="11"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
