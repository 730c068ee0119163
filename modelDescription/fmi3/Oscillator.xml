<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Oscillator" instantiationToken="{7ac58021-cc7d-5d17-8f65-736570868327}" description="Damped spring-mass oscillator m x&apos;&apos; + c x&apos; + k x = F, solved exactly over each communication step" version="1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Oscillator" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="Oscillator" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  <TypeDefinitions>
    <Float64Type name="N" unit="N"/>
    <Float64Type name="N.s/m" unit="N.s/m"/>
    <Float64Type name="N/m" unit="N/m"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad arguments, refused values"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusFatal" description="Fatal errors (a panic inside the FMU)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-9" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="m" valueReference="1" description="Mass (&gt; 0)" causality="parameter" variability="fixed" declaredType="kg" min="0.0" start="1.0"/>
    <Float64 name="c" valueReference="2" description="Viscous damping (&gt;= 0)" causality="parameter" variability="tunable" declaredType="N.s/m" min="0.0" start="0.5"/>
    <Float64 name="k" valueReference="3" description="Spring stiffness (&gt; 0)" causality="parameter" variability="fixed" declaredType="N/m" min="0.0" start="4.0"/>
    <Float64 name="x0" valueReference="4" description="Initial position" causality="parameter" variability="fixed" declaredType="m" start="1.0"/>
    <Float64 name="v0" valueReference="5" description="Initial velocity" causality="parameter" variability="fixed" declaredType="m/s" start="0.0"/>
    <Float64 name="F" valueReference="6" description="External force, held constant over each step" causality="input" variability="continuous" declaredType="N" start="0.0"/>
    <Float64 name="x" valueReference="7" description="Position" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Float64 name="v" valueReference="8" description="Velocity" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Int32 name="steps" valueReference="9" description="Number of communication steps taken" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="der(x)" valueReference="10" description="time derivative of x" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="7"/>
    <Float64 name="der(v)" valueReference="11" description="time derivative of v" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="8"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies="7 8"/>
    <Output valueReference="8" dependencies="7 8"/>
    <Output valueReference="9" dependencies="7 8"/>
    <ContinuousStateDerivative valueReference="10"/>
    <ContinuousStateDerivative valueReference="11"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
  </ModelStructure>
</fmiModelDescription>
