<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Servicer" instantiationToken="{b582062d-4d8c-5c13-bbb8-8edd8a537761}" description="Servicing spacecraft with a grapple arm, a tool arm and a camera boom (3D example robot of spacerobot-fmu)" version="0.1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Servicer" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="Servicer" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s3">
      <BaseUnit s="-3" rad="1"/>
      <DisplayUnit name="deg/s3" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s4">
      <BaseUnit s="-4" rad="1"/>
      <DisplayUnit name="deg/s4" factor="57.29577951308232"/>
    </Unit>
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
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg.m/s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2/s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="A">
      <BaseUnit A="1"/>
    </Unit>
    <Unit name="A/s">
      <BaseUnit s="-1" A="1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="H">
      <BaseUnit kg="1" m="2" s="-2" A="-2"/>
    </Unit>
    <Unit name="N.m/A">
      <BaseUnit kg="1" m="2" s="-2" A="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="1" unit="1"/>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="1/s2" unit="1/s2"/>
    <Float64Type name="A" unit="A"/>
    <Float64Type name="A/s" unit="A/s"/>
    <Float64Type name="H" unit="H"/>
    <Float64Type name="J" unit="J"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="N.m/A" unit="N.m/A"/>
    <Float64Type name="Ohm" unit="Ohm"/>
    <Float64Type name="V" unit="V"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m/s" unit="kg.m/s"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="kg.m2/s" unit="kg.m2/s"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="rad" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="rad/s2" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64Type name="rad/s3" unit="rad/s3" displayUnit="deg/s3"/>
    <Float64Type name="rad/s4" unit="rad/s4" displayUnit="deg/s4"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad arguments, refused values"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusFatal" description="Fatal errors (a panic inside the FMU)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logModel" description="Model messages: parameter checks, integrator statistics"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" tolerance="1e-10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="base.m" valueReference="1" description="base mass" causality="parameter" variability="fixed" declaredType="kg" start="152.5"/>
    <Float64 name="base.I.xx" valueReference="2" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed" declaredType="kg.m2" start="22.881548542012432"/>
    <Float64 name="base.I.yy" valueReference="3" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed" declaredType="kg.m2" start="26.73763716471422"/>
    <Float64 name="base.I.zz" valueReference="4" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed" declaredType="kg.m2" start="18.631511105930464"/>
    <Float64 name="base.I.xy" valueReference="5" description="base product of inertia about its CM, base frame" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.2906833211247397"/>
    <Float64 name="base.I.xz" valueReference="6" description="base product of inertia about its CM, base frame" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.11250903544967383"/>
    <Float64 name="base.I.yz" valueReference="7" description="base product of inertia about its CM, base frame" causality="parameter" variability="fixed" declaredType="kg.m2" start="-0.09471743412187339"/>
    <Float64 name="grapple.m[1]" valueReference="8" description="link mass; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="kg" start="4.0"/>
    <Float64 name="grapple.cm[1].x" valueReference="9" description="link CM in the link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="m" start="0.05"/>
    <Float64 name="grapple.cm[1].y" valueReference="10" description="link CM in the link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="grapple.cm[1].z" valueReference="11" description="link CM in the link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="m" start="0.04"/>
    <Float64 name="grapple.I[1].xx" valueReference="12" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.02"/>
    <Float64 name="grapple.I[1].yy" valueReference="13" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.025"/>
    <Float64 name="grapple.I[1].zz" valueReference="14" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.018"/>
    <Float64 name="grapple.I[1].xy" valueReference="15" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.001"/>
    <Float64 name="grapple.I[1].xz" valueReference="16" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="grapple.I[1].yz" valueReference="17" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="grapple.m[2]" valueReference="18" description="link mass; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="kg" start="5.0"/>
    <Float64 name="grapple.cm[2].x" valueReference="19" description="link CM in the link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="m" start="0.3"/>
    <Float64 name="grapple.cm[2].y" valueReference="20" description="link CM in the link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="m" start="0.01"/>
    <Float64 name="grapple.cm[2].z" valueReference="21" description="link CM in the link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="grapple.I[2].xx" valueReference="22" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.010175020770854413"/>
    <Float64 name="grapple.I[2].yy" valueReference="23" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.15982497922914563"/>
    <Float64 name="grapple.I[2].zz" valueReference="24" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.16000000000000006"/>
    <Float64 name="grapple.I[2].xy" valueReference="25" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="-0.00549749791795606"/>
    <Float64 name="grapple.I[2].xz" valueReference="26" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0009987502603949667"/>
    <Float64 name="grapple.I[2].yz" valueReference="27" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="4.997916927067834e-5"/>
    <Float64 name="grapple.m[3]" valueReference="28" description="link mass; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="kg" start="4.3"/>
    <Float64 name="grapple.cm[3].x" valueReference="29" description="link CM in the link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="m" start="0.2582027155100974"/>
    <Float64 name="grapple.cm[3].y" valueReference="30" description="link CM in the link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="grapple.cm[3].z" valueReference="31" description="link CM in the link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="m" start="0.02285706600604877"/>
    <Float64 name="grapple.I[3].xx" valueReference="32" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01209231781345674"/>
    <Float64 name="grapple.I[3].yy" valueReference="33" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.08537557469344183"/>
    <Float64 name="grapple.I[3].zz" valueReference="34" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.08208325687998509"/>
    <Float64 name="grapple.I[3].xy" valueReference="35" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="grapple.I[3].xz" valueReference="36" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="-0.000927555707497409"/>
    <Float64 name="grapple.I[3].yz" valueReference="37" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="grapple.m[4]" valueReference="38" description="link mass; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="kg" start="2.0"/>
    <Float64 name="grapple.cm[4].x" valueReference="39" description="link CM in the link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="m" start="0.08"/>
    <Float64 name="grapple.cm[4].y" valueReference="40" description="link CM in the link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="grapple.cm[4].z" valueReference="41" description="link CM in the link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="grapple.I[4].xx" valueReference="42" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.006"/>
    <Float64 name="grapple.I[4].yy" valueReference="43" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.005"/>
    <Float64 name="grapple.I[4].zz" valueReference="44" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.005"/>
    <Float64 name="grapple.I[4].xy" valueReference="45" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="grapple.I[4].xz" valueReference="46" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="grapple.I[4].yz" valueReference="47" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0005"/>
    <Float64 name="tool.m[1]" valueReference="48" description="link mass; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="kg" start="3.0"/>
    <Float64 name="tool.cm[1].x" valueReference="49" description="link CM in the link frame; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="m" start="0.06"/>
    <Float64 name="tool.cm[1].y" valueReference="50" description="link CM in the link frame; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="tool.cm[1].z" valueReference="51" description="link CM in the link frame; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="tool.I[1].xx" valueReference="52" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.012"/>
    <Float64 name="tool.I[1].yy" valueReference="53" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01"/>
    <Float64 name="tool.I[1].zz" valueReference="54" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01"/>
    <Float64 name="tool.I[1].xy" valueReference="55" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="tool.I[1].xz" valueReference="56" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="tool.I[1].yz" valueReference="57" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="tool.m[2]" valueReference="58" description="link mass; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="kg" start="3.0"/>
    <Float64 name="tool.cm[2].x" valueReference="59" description="link CM in the link frame; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="m" start="0.2"/>
    <Float64 name="tool.cm[2].y" valueReference="60" description="link CM in the link frame; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="tool.cm[2].z" valueReference="61" description="link CM in the link frame; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="m" start="0.02"/>
    <Float64 name="tool.I[2].xx" valueReference="62" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.006"/>
    <Float64 name="tool.I[2].yy" valueReference="63" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.05"/>
    <Float64 name="tool.I[2].zz" valueReference="64" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.05"/>
    <Float64 name="tool.I[2].xy" valueReference="65" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="tool.I[2].xz" valueReference="66" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.002"/>
    <Float64 name="tool.I[2].yz" valueReference="67" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="tool.m[3]" valueReference="68" description="link mass; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="kg" start="2.0"/>
    <Float64 name="tool.cm[3].x" valueReference="69" description="link CM in the link frame; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="m" start="0.15"/>
    <Float64 name="tool.cm[3].y" valueReference="70" description="link CM in the link frame; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="m" start="0.01"/>
    <Float64 name="tool.cm[3].z" valueReference="71" description="link CM in the link frame; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="tool.I[3].xx" valueReference="72" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.004"/>
    <Float64 name="tool.I[3].yy" valueReference="73" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.02"/>
    <Float64 name="tool.I[3].zz" valueReference="74" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.021"/>
    <Float64 name="tool.I[3].xy" valueReference="75" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0005"/>
    <Float64 name="tool.I[3].xz" valueReference="76" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="tool.I[3].yz" valueReference="77" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="boom.m[1]" valueReference="78" description="link mass; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="kg" start="1.5"/>
    <Float64 name="boom.cm[1].x" valueReference="79" description="link CM in the link frame; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="boom.cm[1].y" valueReference="80" description="link CM in the link frame; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="boom.cm[1].z" valueReference="81" description="link CM in the link frame; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="m" start="0.05"/>
    <Float64 name="boom.I[1].xx" valueReference="82" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.004"/>
    <Float64 name="boom.I[1].yy" valueReference="83" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.004"/>
    <Float64 name="boom.I[1].zz" valueReference="84" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.003"/>
    <Float64 name="boom.I[1].xy" valueReference="85" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="boom.I[1].xz" valueReference="86" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="boom.I[1].yz" valueReference="87" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="boom.m[2]" valueReference="88" description="link mass; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="kg" start="2.0"/>
    <Float64 name="boom.cm[2].x" valueReference="89" description="link CM in the link frame; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="boom.cm[2].y" valueReference="90" description="link CM in the link frame; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="boom.cm[2].z" valueReference="91" description="link CM in the link frame; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="m" start="0.35"/>
    <Float64 name="boom.I[2].xx" valueReference="92" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.08"/>
    <Float64 name="boom.I[2].yy" valueReference="93" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.08"/>
    <Float64 name="boom.I[2].zz" valueReference="94" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.002"/>
    <Float64 name="boom.I[2].xy" valueReference="95" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="boom.I[2].xz" valueReference="96" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="boom.I[2].yz" valueReference="97" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="boom.m[3]" valueReference="98" description="link mass; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="kg" start="1.2"/>
    <Float64 name="boom.cm[3].x" valueReference="99" description="link CM in the link frame; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="m" start="0.03"/>
    <Float64 name="boom.cm[3].y" valueReference="100" description="link CM in the link frame; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="boom.cm[3].z" valueReference="101" description="link CM in the link frame; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="m" start="0.05"/>
    <Float64 name="boom.I[3].xx" valueReference="102" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.003"/>
    <Float64 name="boom.I[3].yy" valueReference="103" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.004"/>
    <Float64 name="boom.I[3].zz" valueReference="104" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.002"/>
    <Float64 name="boom.I[3].xy" valueReference="105" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="boom.I[3].xz" valueReference="106" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0003"/>
    <Float64 name="boom.I[3].yz" valueReference="107" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="grapple.mount.x" valueReference="108" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.5848529298863899"/>
    <Float64 name="grapple.mount.y" valueReference="109" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.10327868852459017"/>
    <Float64 name="grapple.mount.z" valueReference="110" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.14272329298205708"/>
    <Float64 name="grapple.mount.roll" valueReference="111" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="grapple.mount.pitch" valueReference="112" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="grapple.mount.yaw" valueReference="113" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="tool.mount.x" valueReference="114" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="-0.61514707011361"/>
    <Float64 name="tool.mount.y" valueReference="115" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="-0.09672131147540984"/>
    <Float64 name="tool.mount.z" valueReference="116" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.04272329298205707"/>
    <Float64 name="tool.mount.roll" valueReference="117" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="tool.mount.pitch" valueReference="118" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="tool.mount.yaw" valueReference="119" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed" declaredType="rad" start="3.141592653589793"/>
    <Float64 name="boom.mount.x" valueReference="120" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="-0.015147070113610004"/>
    <Float64 name="boom.mount.y" valueReference="121" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.5532786885245902"/>
    <Float64 name="boom.mount.z" valueReference="122" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.24272329298205705"/>
    <Float64 name="boom.mount.roll" valueReference="123" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed" declaredType="rad" start="-1.5707963267948966"/>
    <Float64 name="boom.mount.pitch" valueReference="124" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="boom.mount.yaw" valueReference="125" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed" declaredType="rad" start="0.2"/>
    <Float64 name="grapple.motor.J[1]" valueReference="126" description="rotor moment of inertia about its axis; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="5e-5"/>
    <Float64 name="grapple.motor.b[1]" valueReference="127" description="viscous friction on the rotor; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="1e-5"/>
    <Float64 name="grapple.motor.K[1]" valueReference="128" description="torque constant = back-EMF constant; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.05"/>
    <Float64 name="grapple.motor.R[1]" valueReference="129" description="armature resistance; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="Ohm" start="1.0"/>
    <Float64 name="grapple.motor.L[1]" valueReference="130" description="armature inductance; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="H" start="0.01"/>
    <Float64 name="grapple.motor.N[1]" valueReference="131" description="gear ratio: rotor rate / joint rate; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="1" start="50.0"/>
    <Float64 name="grapple.motor.J[2]" valueReference="132" description="rotor moment of inertia about its axis; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="5e-5"/>
    <Float64 name="grapple.motor.b[2]" valueReference="133" description="viscous friction on the rotor; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="1e-5"/>
    <Float64 name="grapple.motor.K[2]" valueReference="134" description="torque constant = back-EMF constant; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.05"/>
    <Float64 name="grapple.motor.R[2]" valueReference="135" description="armature resistance; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="Ohm" start="1.0"/>
    <Float64 name="grapple.motor.L[2]" valueReference="136" description="armature inductance; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="H" start="0.01"/>
    <Float64 name="grapple.motor.N[2]" valueReference="137" description="gear ratio: rotor rate / joint rate; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="1" start="50.0"/>
    <Float64 name="grapple.motor.J[3]" valueReference="138" description="rotor moment of inertia about its axis; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="5e-5"/>
    <Float64 name="grapple.motor.b[3]" valueReference="139" description="viscous friction on the rotor; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="1e-5"/>
    <Float64 name="grapple.motor.K[3]" valueReference="140" description="torque constant = back-EMF constant; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.05"/>
    <Float64 name="grapple.motor.R[3]" valueReference="141" description="armature resistance; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="Ohm" start="1.0"/>
    <Float64 name="grapple.motor.L[3]" valueReference="142" description="armature inductance; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="H" start="0.01"/>
    <Float64 name="grapple.motor.N[3]" valueReference="143" description="gear ratio: rotor rate / joint rate; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="1" start="100.0"/>
    <Float64 name="grapple.motor.J[4]" valueReference="144" description="rotor moment of inertia about its axis; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="5e-5"/>
    <Float64 name="grapple.motor.b[4]" valueReference="145" description="viscous friction on the rotor; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="1e-5"/>
    <Float64 name="grapple.motor.K[4]" valueReference="146" description="torque constant = back-EMF constant; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.05"/>
    <Float64 name="grapple.motor.R[4]" valueReference="147" description="armature resistance; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="Ohm" start="1.0"/>
    <Float64 name="grapple.motor.L[4]" valueReference="148" description="armature inductance; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="H" start="0.01"/>
    <Float64 name="grapple.motor.N[4]" valueReference="149" description="gear ratio: rotor rate / joint rate; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="1" start="50.0"/>
    <Float64 name="tool.motor.J[1]" valueReference="150" description="rotor moment of inertia about its axis; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="kg.m2" start="5e-5"/>
    <Float64 name="tool.motor.b[1]" valueReference="151" description="viscous friction on the rotor; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="1e-5"/>
    <Float64 name="tool.motor.K[1]" valueReference="152" description="torque constant = back-EMF constant; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.05"/>
    <Float64 name="tool.motor.R[1]" valueReference="153" description="armature resistance; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="Ohm" start="1.0"/>
    <Float64 name="tool.motor.L[1]" valueReference="154" description="armature inductance; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="H" start="0.01"/>
    <Float64 name="tool.motor.N[1]" valueReference="155" description="gear ratio: rotor rate / joint rate; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="1" start="50.0"/>
    <Float64 name="tool.motor.J[2]" valueReference="156" description="rotor moment of inertia about its axis; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="kg.m2" start="5e-5"/>
    <Float64 name="tool.motor.b[2]" valueReference="157" description="viscous friction on the rotor; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="1e-5"/>
    <Float64 name="tool.motor.K[2]" valueReference="158" description="torque constant = back-EMF constant; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.05"/>
    <Float64 name="tool.motor.R[2]" valueReference="159" description="armature resistance; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="Ohm" start="1.0"/>
    <Float64 name="tool.motor.L[2]" valueReference="160" description="armature inductance; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="H" start="0.01"/>
    <Float64 name="tool.motor.N[2]" valueReference="161" description="gear ratio: rotor rate / joint rate; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="1" start="50.0"/>
    <Float64 name="tool.motor.J[3]" valueReference="162" description="rotor moment of inertia about its axis; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="kg.m2" start="5e-5"/>
    <Float64 name="tool.motor.b[3]" valueReference="163" description="viscous friction on the rotor; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="1e-5"/>
    <Float64 name="tool.motor.K[3]" valueReference="164" description="torque constant = back-EMF constant; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.05"/>
    <Float64 name="tool.motor.R[3]" valueReference="165" description="armature resistance; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="Ohm" start="1.0"/>
    <Float64 name="tool.motor.L[3]" valueReference="166" description="armature inductance; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="H" start="0.01"/>
    <Float64 name="tool.motor.N[3]" valueReference="167" description="gear ratio: rotor rate / joint rate; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="1" start="50.0"/>
    <Float64 name="boom.motor.J[1]" valueReference="168" description="rotor moment of inertia about its axis; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="kg.m2" start="5e-5"/>
    <Float64 name="boom.motor.b[1]" valueReference="169" description="viscous friction on the rotor; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="1e-5"/>
    <Float64 name="boom.motor.K[1]" valueReference="170" description="torque constant = back-EMF constant; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.05"/>
    <Float64 name="boom.motor.R[1]" valueReference="171" description="armature resistance; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="Ohm" start="1.0"/>
    <Float64 name="boom.motor.L[1]" valueReference="172" description="armature inductance; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="H" start="0.01"/>
    <Float64 name="boom.motor.N[1]" valueReference="173" description="gear ratio: rotor rate / joint rate; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="1" start="50.0"/>
    <Float64 name="boom.motor.J[2]" valueReference="174" description="rotor moment of inertia about its axis; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.0"/>
    <Float64 name="boom.motor.b[2]" valueReference="175" description="viscous friction on the rotor; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="1e-5"/>
    <Float64 name="boom.motor.K[2]" valueReference="176" description="torque constant = back-EMF constant; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.5"/>
    <Float64 name="boom.motor.R[2]" valueReference="177" description="armature resistance; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="Ohm" start="1.0"/>
    <Float64 name="boom.motor.L[2]" valueReference="178" description="armature inductance; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="H" start="0.01"/>
    <Float64 name="boom.motor.N[2]" valueReference="179" description="gear ratio: rotor rate / joint rate; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="1" start="1.0"/>
    <Float64 name="boom.motor.J[3]" valueReference="180" description="rotor moment of inertia about its axis; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="kg.m2" start="5e-5"/>
    <Float64 name="boom.motor.b[3]" valueReference="181" description="viscous friction on the rotor; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="1e-5"/>
    <Float64 name="boom.motor.K[3]" valueReference="182" description="torque constant = back-EMF constant; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.05"/>
    <Float64 name="boom.motor.R[3]" valueReference="183" description="armature resistance; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="Ohm" start="1.0"/>
    <Float64 name="boom.motor.L[3]" valueReference="184" description="armature inductance; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="H" start="0.01"/>
    <Float64 name="boom.motor.N[3]" valueReference="185" description="gear ratio: rotor rate / joint rate; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="1" start="50.0"/>
    <Boolean name="grapple.lock[1]" valueReference="186" description="hold this joint rigidly at its start angle; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="grapple.lock[2]" valueReference="187" description="hold this joint rigidly at its start angle; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="grapple.lock[3]" valueReference="188" description="hold this joint rigidly at its start angle; URDF joint grapple_elbow" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="grapple.lock[4]" valueReference="189" description="hold this joint rigidly at its start angle; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="tool.lock[1]" valueReference="190" description="hold this joint rigidly at its start angle; URDF joint tool_roll" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="tool.lock[2]" valueReference="191" description="hold this joint rigidly at its start angle; URDF joint tool_pitch" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="tool.lock[3]" valueReference="192" description="hold this joint rigidly at its start angle; URDF joint tool_yaw" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="boom.lock[1]" valueReference="193" description="hold this joint rigidly at its start angle; URDF joint boom_base" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="boom.lock[2]" valueReference="194" description="hold this joint rigidly at its start angle; URDF joint boom_hinge" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="boom.lock[3]" valueReference="195" description="hold this joint rigidly at its start angle; URDF joint boom_pan" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="drive" valueReference="196" description="1 = voltage drive (inputs V), 2 = servo drive (inputs q_ref, dq_ref, ddq_ref)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Float64 name="servo.kp" valueReference="197" description="servo position gain" causality="parameter" variability="fixed" declaredType="1/s2" min="0.0" start="25.0"/>
    <Float64 name="servo.kd" valueReference="198" description="servo rate gain" causality="parameter" variability="fixed" declaredType="1/s" min="0.0" start="10.0"/>
    <Float64 name="servo.kc" valueReference="199" description="servo current-loop bandwidth: V = R i_d + K N dq + L kc (i_d - i)" causality="parameter" variability="fixed" declaredType="1/s" min="0.0" start="200.0"/>
    <Float64 name="V_max" valueReference="200" description="motor voltage limit (servo drive)" causality="parameter" variability="fixed" declaredType="V" min="0.0" start="48.0"/>
    <Float64 name="servo.ref_tol" valueReference="201" description="servo: new references that part from the extrapolation of those in use by at most ref_tol (1 rad + |q_ref|) over 4 ms continue the integrator&apos;s step; 0 = only references held bit for bit do" causality="parameter" variability="fixed" declaredType="1" min="0.0" start="1e-14"/>
    <Float64 name="solver.rtol" valueReference="202" description="relative tolerance of the integrator; 0 = the fmi2SetupExperiment tolerance if defined, else 1e-10" causality="parameter" variability="fixed" declaredType="1" min="0.0" start="0.0"/>
    <Float64 name="solver.atol" valueReference="203" description="absolute tolerance of the integrator (state units)" causality="parameter" variability="fixed" declaredType="1" min="0.0" start="1e-12"/>
    <Float64 name="base.x" valueReference="204" description="base CM x (inertial)" causality="output" variability="continuous" initial="exact" declaredType="m" start="0.0"/>
    <Float64 name="base.y" valueReference="205" description="base CM y (inertial)" causality="output" variability="continuous" initial="exact" declaredType="m" start="0.0"/>
    <Float64 name="base.z" valueReference="206" description="base CM z (inertial)" causality="output" variability="continuous" initial="exact" declaredType="m" start="0.0"/>
    <Float64 name="base.roll" valueReference="207" description="base attitude: roll of the ZYX angles" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.0"/>
    <Float64 name="base.pitch" valueReference="208" description="base attitude: pitch of the ZYX angles" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.0"/>
    <Float64 name="base.theta" valueReference="209" description="base attitude: yaw of the ZYX angles (about z)" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.0"/>
    <Float64 name="grapple.q[1]" valueReference="210" description="joint angle (the URDF joint&apos;s coordinate); URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.0"/>
    <Float64 name="grapple.q[2]" valueReference="211" description="joint angle (the URDF joint&apos;s coordinate); URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" initial="exact" declaredType="rad" start="-0.4"/>
    <Float64 name="grapple.q[3]" valueReference="212" description="joint angle (the URDF joint&apos;s coordinate); URDF joint grapple_elbow" causality="output" variability="continuous" initial="exact" declaredType="rad" start="1.1"/>
    <Float64 name="grapple.q[4]" valueReference="213" description="joint angle (the URDF joint&apos;s coordinate); URDF joint grapple_wrist_roll" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.0"/>
    <Float64 name="tool.q[1]" valueReference="214" description="joint angle (the URDF joint&apos;s coordinate); URDF joint tool_roll" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.0"/>
    <Float64 name="tool.q[2]" valueReference="215" description="joint angle (the URDF joint&apos;s coordinate); URDF joint tool_pitch" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.6"/>
    <Float64 name="tool.q[3]" valueReference="216" description="joint angle (the URDF joint&apos;s coordinate); URDF joint tool_yaw" causality="output" variability="continuous" initial="exact" declaredType="rad" start="-0.3"/>
    <Float64 name="boom.q[1]" valueReference="217" description="joint angle (the URDF joint&apos;s coordinate); URDF joint boom_base" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.0"/>
    <Float64 name="boom.q[2]" valueReference="218" description="joint angle (the URDF joint&apos;s coordinate); URDF joint boom_hinge" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.2"/>
    <Float64 name="boom.q[3]" valueReference="219" description="joint angle (the URDF joint&apos;s coordinate); URDF joint boom_pan" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.0"/>
    <Float64 name="grapple.dq[1]" valueReference="220" description="joint rate; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="grapple.dq[2]" valueReference="221" description="joint rate; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="grapple.dq[3]" valueReference="222" description="joint rate; URDF joint grapple_elbow" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="grapple.dq[4]" valueReference="223" description="joint rate; URDF joint grapple_wrist_roll" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="tool.dq[1]" valueReference="224" description="joint rate; URDF joint tool_roll" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="tool.dq[2]" valueReference="225" description="joint rate; URDF joint tool_pitch" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="tool.dq[3]" valueReference="226" description="joint rate; URDF joint tool_yaw" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="boom.dq[1]" valueReference="227" description="joint rate; URDF joint boom_base" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="boom.dq[2]" valueReference="228" description="joint rate; URDF joint boom_hinge" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="boom.dq[3]" valueReference="229" description="joint rate; URDF joint boom_pan" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="grapple.V[1]" valueReference="230" description="motor voltage (voltage drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="grapple.V[2]" valueReference="231" description="motor voltage (voltage drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="grapple.V[3]" valueReference="232" description="motor voltage (voltage drive); URDF joint grapple_elbow" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="grapple.V[4]" valueReference="233" description="motor voltage (voltage drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="tool.V[1]" valueReference="234" description="motor voltage (voltage drive); URDF joint tool_roll" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="tool.V[2]" valueReference="235" description="motor voltage (voltage drive); URDF joint tool_pitch" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="tool.V[3]" valueReference="236" description="motor voltage (voltage drive); URDF joint tool_yaw" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="boom.V[1]" valueReference="237" description="motor voltage (voltage drive); URDF joint boom_base" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="boom.V[2]" valueReference="238" description="motor voltage (voltage drive); URDF joint boom_hinge" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="boom.V[3]" valueReference="239" description="motor voltage (voltage drive); URDF joint boom_pan" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="grapple.q_ref[1]" valueReference="240" description="reference joint angle (servo drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous" declaredType="rad" start="0.0"/>
    <Float64 name="grapple.q_ref[2]" valueReference="241" description="reference joint angle (servo drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous" declaredType="rad" start="-0.4"/>
    <Float64 name="grapple.q_ref[3]" valueReference="242" description="reference joint angle (servo drive); URDF joint grapple_elbow" causality="input" variability="continuous" declaredType="rad" start="1.1"/>
    <Float64 name="grapple.q_ref[4]" valueReference="243" description="reference joint angle (servo drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous" declaredType="rad" start="0.0"/>
    <Float64 name="tool.q_ref[1]" valueReference="244" description="reference joint angle (servo drive); URDF joint tool_roll" causality="input" variability="continuous" declaredType="rad" start="0.0"/>
    <Float64 name="tool.q_ref[2]" valueReference="245" description="reference joint angle (servo drive); URDF joint tool_pitch" causality="input" variability="continuous" declaredType="rad" start="0.6"/>
    <Float64 name="tool.q_ref[3]" valueReference="246" description="reference joint angle (servo drive); URDF joint tool_yaw" causality="input" variability="continuous" declaredType="rad" start="-0.3"/>
    <Float64 name="boom.q_ref[1]" valueReference="247" description="reference joint angle (servo drive); URDF joint boom_base" causality="input" variability="continuous" declaredType="rad" start="0.0"/>
    <Float64 name="boom.q_ref[2]" valueReference="248" description="reference joint angle (servo drive); URDF joint boom_hinge" causality="input" variability="continuous" declaredType="rad" start="0.2"/>
    <Float64 name="boom.q_ref[3]" valueReference="249" description="reference joint angle (servo drive); URDF joint boom_pan" causality="input" variability="continuous" declaredType="rad" start="0.0"/>
    <Float64 name="grapple.dq_ref[1]" valueReference="250" description="reference joint rate (servo drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="grapple.dq_ref[2]" valueReference="251" description="reference joint rate (servo drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="grapple.dq_ref[3]" valueReference="252" description="reference joint rate (servo drive); URDF joint grapple_elbow" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="grapple.dq_ref[4]" valueReference="253" description="reference joint rate (servo drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="tool.dq_ref[1]" valueReference="254" description="reference joint rate (servo drive); URDF joint tool_roll" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="tool.dq_ref[2]" valueReference="255" description="reference joint rate (servo drive); URDF joint tool_pitch" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="tool.dq_ref[3]" valueReference="256" description="reference joint rate (servo drive); URDF joint tool_yaw" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="boom.dq_ref[1]" valueReference="257" description="reference joint rate (servo drive); URDF joint boom_base" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="boom.dq_ref[2]" valueReference="258" description="reference joint rate (servo drive); URDF joint boom_hinge" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="boom.dq_ref[3]" valueReference="259" description="reference joint rate (servo drive); URDF joint boom_pan" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="grapple.ddq_ref[1]" valueReference="260" description="reference joint acceleration (servo drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="grapple.ddq_ref[2]" valueReference="261" description="reference joint acceleration (servo drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="grapple.ddq_ref[3]" valueReference="262" description="reference joint acceleration (servo drive); URDF joint grapple_elbow" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="grapple.ddq_ref[4]" valueReference="263" description="reference joint acceleration (servo drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="tool.ddq_ref[1]" valueReference="264" description="reference joint acceleration (servo drive); URDF joint tool_roll" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="tool.ddq_ref[2]" valueReference="265" description="reference joint acceleration (servo drive); URDF joint tool_pitch" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="tool.ddq_ref[3]" valueReference="266" description="reference joint acceleration (servo drive); URDF joint tool_yaw" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="boom.ddq_ref[1]" valueReference="267" description="reference joint acceleration (servo drive); URDF joint boom_base" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="boom.ddq_ref[2]" valueReference="268" description="reference joint acceleration (servo drive); URDF joint boom_hinge" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="boom.ddq_ref[3]" valueReference="269" description="reference joint acceleration (servo drive); URDF joint boom_pan" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="grapple.dddq_ref[1]" valueReference="270" description="reference joint jerk (servo drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="grapple.dddq_ref[2]" valueReference="271" description="reference joint jerk (servo drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="grapple.dddq_ref[3]" valueReference="272" description="reference joint jerk (servo drive); URDF joint grapple_elbow" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="grapple.dddq_ref[4]" valueReference="273" description="reference joint jerk (servo drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="tool.dddq_ref[1]" valueReference="274" description="reference joint jerk (servo drive); URDF joint tool_roll" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="tool.dddq_ref[2]" valueReference="275" description="reference joint jerk (servo drive); URDF joint tool_pitch" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="tool.dddq_ref[3]" valueReference="276" description="reference joint jerk (servo drive); URDF joint tool_yaw" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="boom.dddq_ref[1]" valueReference="277" description="reference joint jerk (servo drive); URDF joint boom_base" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="boom.dddq_ref[2]" valueReference="278" description="reference joint jerk (servo drive); URDF joint boom_hinge" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="boom.dddq_ref[3]" valueReference="279" description="reference joint jerk (servo drive); URDF joint boom_pan" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="grapple.ddddq_ref[1]" valueReference="280" description="reference joint snap (servo drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="grapple.ddddq_ref[2]" valueReference="281" description="reference joint snap (servo drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="grapple.ddddq_ref[3]" valueReference="282" description="reference joint snap (servo drive); URDF joint grapple_elbow" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="grapple.ddddq_ref[4]" valueReference="283" description="reference joint snap (servo drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="tool.ddddq_ref[1]" valueReference="284" description="reference joint snap (servo drive); URDF joint tool_roll" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="tool.ddddq_ref[2]" valueReference="285" description="reference joint snap (servo drive); URDF joint tool_pitch" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="tool.ddddq_ref[3]" valueReference="286" description="reference joint snap (servo drive); URDF joint tool_yaw" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="boom.ddddq_ref[1]" valueReference="287" description="reference joint snap (servo drive); URDF joint boom_base" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="boom.ddddq_ref[2]" valueReference="288" description="reference joint snap (servo drive); URDF joint boom_hinge" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="boom.ddddq_ref[3]" valueReference="289" description="reference joint snap (servo drive); URDF joint boom_pan" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="base.quaternion.w" valueReference="290" description="base attitude quaternion (base to inertial), w" causality="output" variability="continuous" declaredType="1"/>
    <Float64 name="base.quaternion.x" valueReference="291" description="base attitude quaternion, x" causality="output" variability="continuous" declaredType="1"/>
    <Float64 name="base.quaternion.y" valueReference="292" description="base attitude quaternion, y" causality="output" variability="continuous" declaredType="1"/>
    <Float64 name="base.quaternion.z" valueReference="293" description="base attitude quaternion, z" causality="output" variability="continuous" declaredType="1"/>
    <Float64 name="base.omega.x" valueReference="294" description="base angular velocity (inertial) x" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="base.omega.y" valueReference="295" description="base angular velocity (inertial) y" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="base.omega.z" valueReference="296" description="base angular velocity (inertial) z" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="system.cm.x" valueReference="297" description="system CM x" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="system.cm.y" valueReference="298" description="system CM y" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="system.cm.z" valueReference="299" description="system CM z" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="system.p.x" valueReference="300" description="linear momentum x" causality="output" variability="continuous" declaredType="kg.m/s"/>
    <Float64 name="system.p.y" valueReference="301" description="linear momentum y" causality="output" variability="continuous" declaredType="kg.m/s"/>
    <Float64 name="system.p.z" valueReference="302" description="linear momentum z" causality="output" variability="continuous" declaredType="kg.m/s"/>
    <Float64 name="system.L.x" valueReference="303" description="angular momentum about the system CM, rotors included, x" causality="output" variability="continuous" declaredType="kg.m2/s"/>
    <Float64 name="system.L.y" valueReference="304" description="angular momentum about the system CM, y" causality="output" variability="continuous" declaredType="kg.m2/s"/>
    <Float64 name="system.L.z" valueReference="305" description="angular momentum about the system CM, z" causality="output" variability="continuous" declaredType="kg.m2/s"/>
    <Float64 name="system.energy" valueReference="306" description="kinetic energy, rotors included" causality="output" variability="continuous" declaredType="J"/>
    <Float64 name="grapple.current[1]" valueReference="307" description="armature current; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="grapple.current[2]" valueReference="308" description="armature current; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="grapple.current[3]" valueReference="309" description="armature current; URDF joint grapple_elbow" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="grapple.current[4]" valueReference="310" description="armature current; URDF joint grapple_wrist_roll" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="tool.current[1]" valueReference="311" description="armature current; URDF joint tool_roll" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="tool.current[2]" valueReference="312" description="armature current; URDF joint tool_pitch" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="tool.current[3]" valueReference="313" description="armature current; URDF joint tool_yaw" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="boom.current[1]" valueReference="314" description="armature current; URDF joint boom_base" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="boom.current[2]" valueReference="315" description="armature current; URDF joint boom_hinge" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="boom.current[3]" valueReference="316" description="armature current; URDF joint boom_pan" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="grapple.torque[1]" valueReference="317" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="grapple.torque[2]" valueReference="318" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="grapple.torque[3]" valueReference="319" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint grapple_elbow" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="grapple.torque[4]" valueReference="320" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint grapple_wrist_roll" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="tool.torque[1]" valueReference="321" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint tool_roll" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="tool.torque[2]" valueReference="322" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint tool_pitch" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="tool.torque[3]" valueReference="323" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint tool_yaw" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="boom.torque[1]" valueReference="324" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint boom_base" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="boom.torque[2]" valueReference="325" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint boom_hinge" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="boom.torque[3]" valueReference="326" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint boom_pan" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="grapple.voltage[1]" valueReference="327" description="voltage applied to the motor; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="grapple.voltage[2]" valueReference="328" description="voltage applied to the motor; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="grapple.voltage[3]" valueReference="329" description="voltage applied to the motor; URDF joint grapple_elbow" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="grapple.voltage[4]" valueReference="330" description="voltage applied to the motor; URDF joint grapple_wrist_roll" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="tool.voltage[1]" valueReference="331" description="voltage applied to the motor; URDF joint tool_roll" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="tool.voltage[2]" valueReference="332" description="voltage applied to the motor; URDF joint tool_pitch" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="tool.voltage[3]" valueReference="333" description="voltage applied to the motor; URDF joint tool_yaw" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="boom.voltage[1]" valueReference="334" description="voltage applied to the motor; URDF joint boom_base" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="boom.voltage[2]" valueReference="335" description="voltage applied to the motor; URDF joint boom_hinge" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="boom.voltage[3]" valueReference="336" description="voltage applied to the motor; URDF joint boom_pan" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="grapple.tip.x" valueReference="337" description="tip (the arm&apos;s end point) x, inertial" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="grapple.tip.y" valueReference="338" description="tip y" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="grapple.tip.z" valueReference="339" description="tip z" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="grapple.tip.vx" valueReference="340" description="tip velocity x" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="grapple.tip.vy" valueReference="341" description="tip velocity y" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="grapple.tip.vz" valueReference="342" description="tip velocity z" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="tool.tip.x" valueReference="343" description="tip (the arm&apos;s end point) x, inertial" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="tool.tip.y" valueReference="344" description="tip y" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="tool.tip.z" valueReference="345" description="tip z" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="tool.tip.vx" valueReference="346" description="tip velocity x" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="tool.tip.vy" valueReference="347" description="tip velocity y" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="tool.tip.vz" valueReference="348" description="tip velocity z" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="boom.tip.x" valueReference="349" description="tip (the arm&apos;s end point) x, inertial" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="boom.tip.y" valueReference="350" description="tip y" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="boom.tip.z" valueReference="351" description="tip z" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="boom.tip.vx" valueReference="352" description="tip velocity x" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="boom.tip.vy" valueReference="353" description="tip velocity y" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="boom.tip.vz" valueReference="354" description="tip velocity z" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="base.attitude.w" valueReference="355" description="base attitude quaternion (base to inertial) as integrated, w (the outputs use it normalized)" causality="local" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="base.attitude.x" valueReference="356" description="base attitude quaternion as integrated, x" causality="local" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="base.attitude.y" valueReference="357" description="base attitude quaternion as integrated, y" causality="local" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="base.attitude.z" valueReference="358" description="base attitude quaternion as integrated, z" causality="local" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="base.body.omega.x" valueReference="359" description="base angular velocity in the base frame, x" causality="local" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="base.body.omega.y" valueReference="360" description="base angular velocity in the base frame, y" causality="local" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="base.body.omega.z" valueReference="361" description="base angular velocity in the base frame, z" causality="local" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="base.body.v.x" valueReference="362" description="velocity of the base CM in the base frame, x" causality="local" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="base.body.v.y" valueReference="363" description="velocity of the base CM in the base frame, y" causality="local" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="base.body.v.z" valueReference="364" description="velocity of the base CM in the base frame, z" causality="local" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="der(base.x)" valueReference="365" description="time derivative of base.x" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="204"/>
    <Float64 name="der(base.y)" valueReference="366" description="time derivative of base.y" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="205"/>
    <Float64 name="der(base.z)" valueReference="367" description="time derivative of base.z" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="206"/>
    <Float64 name="der(base.attitude.w)" valueReference="368" description="time derivative of base.attitude.w" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="355"/>
    <Float64 name="der(base.attitude.x)" valueReference="369" description="time derivative of base.attitude.x" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="356"/>
    <Float64 name="der(base.attitude.y)" valueReference="370" description="time derivative of base.attitude.y" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="357"/>
    <Float64 name="der(base.attitude.z)" valueReference="371" description="time derivative of base.attitude.z" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="358"/>
    <Float64 name="der(base.body.omega.x)" valueReference="372" description="time derivative of base.body.omega.x" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="359"/>
    <Float64 name="der(base.body.omega.y)" valueReference="373" description="time derivative of base.body.omega.y" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="360"/>
    <Float64 name="der(base.body.omega.z)" valueReference="374" description="time derivative of base.body.omega.z" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="361"/>
    <Float64 name="der(base.body.v.x)" valueReference="375" description="time derivative of base.body.v.x" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="362"/>
    <Float64 name="der(base.body.v.y)" valueReference="376" description="time derivative of base.body.v.y" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="363"/>
    <Float64 name="der(base.body.v.z)" valueReference="377" description="time derivative of base.body.v.z" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="364"/>
    <Float64 name="der(grapple.q[1])" valueReference="378" description="time derivative of grapple.q[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="210"/>
    <Float64 name="der(grapple.q[2])" valueReference="379" description="time derivative of grapple.q[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="211"/>
    <Float64 name="der(grapple.q[3])" valueReference="380" description="time derivative of grapple.q[3]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="212"/>
    <Float64 name="der(grapple.q[4])" valueReference="381" description="time derivative of grapple.q[4]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="213"/>
    <Float64 name="der(tool.q[1])" valueReference="382" description="time derivative of tool.q[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="214"/>
    <Float64 name="der(tool.q[2])" valueReference="383" description="time derivative of tool.q[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="215"/>
    <Float64 name="der(tool.q[3])" valueReference="384" description="time derivative of tool.q[3]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="216"/>
    <Float64 name="der(boom.q[1])" valueReference="385" description="time derivative of boom.q[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="217"/>
    <Float64 name="der(boom.q[2])" valueReference="386" description="time derivative of boom.q[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="218"/>
    <Float64 name="der(boom.q[3])" valueReference="387" description="time derivative of boom.q[3]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="219"/>
    <Float64 name="der(grapple.dq[1])" valueReference="388" description="time derivative of grapple.dq[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="220"/>
    <Float64 name="der(grapple.dq[2])" valueReference="389" description="time derivative of grapple.dq[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="221"/>
    <Float64 name="der(grapple.dq[3])" valueReference="390" description="time derivative of grapple.dq[3]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="222"/>
    <Float64 name="der(grapple.dq[4])" valueReference="391" description="time derivative of grapple.dq[4]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="223"/>
    <Float64 name="der(tool.dq[1])" valueReference="392" description="time derivative of tool.dq[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="224"/>
    <Float64 name="der(tool.dq[2])" valueReference="393" description="time derivative of tool.dq[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="225"/>
    <Float64 name="der(tool.dq[3])" valueReference="394" description="time derivative of tool.dq[3]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="226"/>
    <Float64 name="der(boom.dq[1])" valueReference="395" description="time derivative of boom.dq[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="227"/>
    <Float64 name="der(boom.dq[2])" valueReference="396" description="time derivative of boom.dq[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="228"/>
    <Float64 name="der(boom.dq[3])" valueReference="397" description="time derivative of boom.dq[3]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="229"/>
    <Float64 name="der(grapple.current[1])" valueReference="398" description="time derivative of grapple.current[1]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="307"/>
    <Float64 name="der(grapple.current[2])" valueReference="399" description="time derivative of grapple.current[2]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="308"/>
    <Float64 name="der(grapple.current[3])" valueReference="400" description="time derivative of grapple.current[3]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="309"/>
    <Float64 name="der(grapple.current[4])" valueReference="401" description="time derivative of grapple.current[4]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="310"/>
    <Float64 name="der(tool.current[1])" valueReference="402" description="time derivative of tool.current[1]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="311"/>
    <Float64 name="der(tool.current[2])" valueReference="403" description="time derivative of tool.current[2]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="312"/>
    <Float64 name="der(tool.current[3])" valueReference="404" description="time derivative of tool.current[3]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="313"/>
    <Float64 name="der(boom.current[1])" valueReference="405" description="time derivative of boom.current[1]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="314"/>
    <Float64 name="der(boom.current[2])" valueReference="406" description="time derivative of boom.current[2]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="315"/>
    <Float64 name="der(boom.current[3])" valueReference="407" description="time derivative of boom.current[3]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="316"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="204" dependencies="204"/>
    <Output valueReference="205" dependencies="205"/>
    <Output valueReference="206" dependencies="206"/>
    <Output valueReference="207" dependencies="355 356 357 358"/>
    <Output valueReference="208" dependencies="355 356 357 358"/>
    <Output valueReference="209" dependencies="355 356 357 358"/>
    <Output valueReference="210" dependencies="210"/>
    <Output valueReference="211" dependencies="211"/>
    <Output valueReference="212" dependencies="212"/>
    <Output valueReference="213" dependencies="213"/>
    <Output valueReference="214" dependencies="214"/>
    <Output valueReference="215" dependencies="215"/>
    <Output valueReference="216" dependencies="216"/>
    <Output valueReference="217" dependencies="217"/>
    <Output valueReference="218" dependencies="218"/>
    <Output valueReference="219" dependencies="219"/>
    <Output valueReference="220" dependencies="220"/>
    <Output valueReference="221" dependencies="221"/>
    <Output valueReference="222" dependencies="222"/>
    <Output valueReference="223" dependencies="223"/>
    <Output valueReference="224" dependencies="224"/>
    <Output valueReference="225" dependencies="225"/>
    <Output valueReference="226" dependencies="226"/>
    <Output valueReference="227" dependencies="227"/>
    <Output valueReference="228" dependencies="228"/>
    <Output valueReference="229" dependencies="229"/>
    <Output valueReference="290" dependencies="355 356 357 358"/>
    <Output valueReference="291" dependencies="355 356 357 358"/>
    <Output valueReference="292" dependencies="355 356 357 358"/>
    <Output valueReference="293" dependencies="355 356 357 358"/>
    <Output valueReference="294" dependencies="355 356 357 358 359 360 361"/>
    <Output valueReference="295" dependencies="355 356 357 358 359 360 361"/>
    <Output valueReference="296" dependencies="355 356 357 358 359 360 361"/>
    <Output valueReference="297" dependencies="204 210 211 212 213 214 215 216 217 218 219 355 356 357 358"/>
    <Output valueReference="298" dependencies="205 210 211 212 213 214 215 216 217 218 219 355 356 357 358"/>
    <Output valueReference="299" dependencies="206 210 211 212 213 214 215 216 217 218 219 355 356 357 358"/>
    <Output valueReference="300" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="301" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="302" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="303" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361"/>
    <Output valueReference="304" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361"/>
    <Output valueReference="305" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361"/>
    <Output valueReference="306" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 359 360 361 362 363 364"/>
    <Output valueReference="307" dependencies="307"/>
    <Output valueReference="308" dependencies="308"/>
    <Output valueReference="309" dependencies="309"/>
    <Output valueReference="310" dependencies="310"/>
    <Output valueReference="311" dependencies="311"/>
    <Output valueReference="312" dependencies="312"/>
    <Output valueReference="313" dependencies="313"/>
    <Output valueReference="314" dependencies="314"/>
    <Output valueReference="315" dependencies="315"/>
    <Output valueReference="316" dependencies="316"/>
    <Output valueReference="317" dependencies="220 307"/>
    <Output valueReference="318" dependencies="221 308"/>
    <Output valueReference="319" dependencies="222 309"/>
    <Output valueReference="320" dependencies="223 310"/>
    <Output valueReference="321" dependencies="224 311"/>
    <Output valueReference="322" dependencies="225 312"/>
    <Output valueReference="323" dependencies="226 313"/>
    <Output valueReference="324" dependencies="227 314"/>
    <Output valueReference="325" dependencies="228 315"/>
    <Output valueReference="326" dependencies="229 316"/>
    <Output valueReference="327" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 307"/>
    <Output valueReference="328" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 231 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 308"/>
    <Output valueReference="329" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 232 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 309"/>
    <Output valueReference="330" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 233 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 310"/>
    <Output valueReference="331" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 234 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 311"/>
    <Output valueReference="332" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 235 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 312"/>
    <Output valueReference="333" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 236 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 313"/>
    <Output valueReference="334" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 237 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 314"/>
    <Output valueReference="335" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 238 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 315"/>
    <Output valueReference="336" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 316"/>
    <Output valueReference="337" dependencies="204 210 211 212 355 356 357 358"/>
    <Output valueReference="338" dependencies="205 210 211 212 355 356 357 358"/>
    <Output valueReference="339" dependencies="206 210 211 212 355 356 357 358"/>
    <Output valueReference="340" dependencies="210 211 212 220 221 222 223 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="341" dependencies="210 211 212 220 221 222 223 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="342" dependencies="210 211 212 220 221 222 223 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="343" dependencies="204 214 215 216 355 356 357 358"/>
    <Output valueReference="344" dependencies="205 214 215 216 355 356 357 358"/>
    <Output valueReference="345" dependencies="206 214 215 216 355 356 357 358"/>
    <Output valueReference="346" dependencies="214 215 216 224 225 226 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="347" dependencies="214 215 216 224 225 226 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="348" dependencies="214 215 216 224 225 226 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="349" dependencies="204 217 218 219 355 356 357 358"/>
    <Output valueReference="350" dependencies="205 217 218 219 355 356 357 358"/>
    <Output valueReference="351" dependencies="206 217 218 219 355 356 357 358"/>
    <Output valueReference="352" dependencies="217 218 219 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="353" dependencies="217 218 219 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
    <Output valueReference="354" dependencies="217 218 219 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="365" dependencies="355 356 357 358 362 363 364"/>
    <ContinuousStateDerivative valueReference="366" dependencies="355 356 357 358 362 363 364"/>
    <ContinuousStateDerivative valueReference="367" dependencies="355 356 357 358 362 363 364"/>
    <ContinuousStateDerivative valueReference="368" dependencies="355 356 357 358 359 360 361"/>
    <ContinuousStateDerivative valueReference="369" dependencies="355 356 357 358 359 360 361"/>
    <ContinuousStateDerivative valueReference="370" dependencies="355 356 357 358 359 360 361"/>
    <ContinuousStateDerivative valueReference="371" dependencies="355 356 357 358 359 360 361"/>
    <ContinuousStateDerivative valueReference="372" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="373" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="374" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="375" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="376" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="377" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="378" dependencies="220"/>
    <ContinuousStateDerivative valueReference="379" dependencies="221"/>
    <ContinuousStateDerivative valueReference="380" dependencies="222"/>
    <ContinuousStateDerivative valueReference="381" dependencies="223"/>
    <ContinuousStateDerivative valueReference="382" dependencies="224"/>
    <ContinuousStateDerivative valueReference="383" dependencies="225"/>
    <ContinuousStateDerivative valueReference="384" dependencies="226"/>
    <ContinuousStateDerivative valueReference="385" dependencies="227"/>
    <ContinuousStateDerivative valueReference="386" dependencies="228"/>
    <ContinuousStateDerivative valueReference="387" dependencies="229"/>
    <ContinuousStateDerivative valueReference="388" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="389" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="390" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="391" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="392" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="393" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="394" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="395" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="396" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="397" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
    <ContinuousStateDerivative valueReference="398" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 307"/>
    <ContinuousStateDerivative valueReference="399" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 231 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 308"/>
    <ContinuousStateDerivative valueReference="400" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 232 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 309"/>
    <ContinuousStateDerivative valueReference="401" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 233 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 310"/>
    <ContinuousStateDerivative valueReference="402" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 234 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 311"/>
    <ContinuousStateDerivative valueReference="403" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 235 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 312"/>
    <ContinuousStateDerivative valueReference="404" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 236 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 313"/>
    <ContinuousStateDerivative valueReference="405" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 237 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 314"/>
    <ContinuousStateDerivative valueReference="406" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 238 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 315"/>
    <ContinuousStateDerivative valueReference="407" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 316"/>
    <InitialUnknown valueReference="290"/>
    <InitialUnknown valueReference="291"/>
    <InitialUnknown valueReference="292"/>
    <InitialUnknown valueReference="293"/>
    <InitialUnknown valueReference="294"/>
    <InitialUnknown valueReference="295"/>
    <InitialUnknown valueReference="296"/>
    <InitialUnknown valueReference="297"/>
    <InitialUnknown valueReference="298"/>
    <InitialUnknown valueReference="299"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="305"/>
    <InitialUnknown valueReference="306"/>
    <InitialUnknown valueReference="307"/>
    <InitialUnknown valueReference="308"/>
    <InitialUnknown valueReference="309"/>
    <InitialUnknown valueReference="310"/>
    <InitialUnknown valueReference="311"/>
    <InitialUnknown valueReference="312"/>
    <InitialUnknown valueReference="313"/>
    <InitialUnknown valueReference="314"/>
    <InitialUnknown valueReference="315"/>
    <InitialUnknown valueReference="316"/>
    <InitialUnknown valueReference="317"/>
    <InitialUnknown valueReference="318"/>
    <InitialUnknown valueReference="319"/>
    <InitialUnknown valueReference="320"/>
    <InitialUnknown valueReference="321"/>
    <InitialUnknown valueReference="322"/>
    <InitialUnknown valueReference="323"/>
    <InitialUnknown valueReference="324"/>
    <InitialUnknown valueReference="325"/>
    <InitialUnknown valueReference="326"/>
    <InitialUnknown valueReference="327"/>
    <InitialUnknown valueReference="328"/>
    <InitialUnknown valueReference="329"/>
    <InitialUnknown valueReference="330"/>
    <InitialUnknown valueReference="331"/>
    <InitialUnknown valueReference="332"/>
    <InitialUnknown valueReference="333"/>
    <InitialUnknown valueReference="334"/>
    <InitialUnknown valueReference="335"/>
    <InitialUnknown valueReference="336"/>
    <InitialUnknown valueReference="337"/>
    <InitialUnknown valueReference="338"/>
    <InitialUnknown valueReference="339"/>
    <InitialUnknown valueReference="340"/>
    <InitialUnknown valueReference="341"/>
    <InitialUnknown valueReference="342"/>
    <InitialUnknown valueReference="343"/>
    <InitialUnknown valueReference="344"/>
    <InitialUnknown valueReference="345"/>
    <InitialUnknown valueReference="346"/>
    <InitialUnknown valueReference="347"/>
    <InitialUnknown valueReference="348"/>
    <InitialUnknown valueReference="349"/>
    <InitialUnknown valueReference="350"/>
    <InitialUnknown valueReference="351"/>
    <InitialUnknown valueReference="352"/>
    <InitialUnknown valueReference="353"/>
    <InitialUnknown valueReference="354"/>
    <InitialUnknown valueReference="355"/>
    <InitialUnknown valueReference="356"/>
    <InitialUnknown valueReference="357"/>
    <InitialUnknown valueReference="358"/>
    <InitialUnknown valueReference="359"/>
    <InitialUnknown valueReference="360"/>
    <InitialUnknown valueReference="361"/>
    <InitialUnknown valueReference="362"/>
    <InitialUnknown valueReference="363"/>
    <InitialUnknown valueReference="364"/>
    <InitialUnknown valueReference="365"/>
    <InitialUnknown valueReference="366"/>
    <InitialUnknown valueReference="367"/>
    <InitialUnknown valueReference="368"/>
    <InitialUnknown valueReference="369"/>
    <InitialUnknown valueReference="370"/>
    <InitialUnknown valueReference="371"/>
    <InitialUnknown valueReference="372"/>
    <InitialUnknown valueReference="373"/>
    <InitialUnknown valueReference="374"/>
    <InitialUnknown valueReference="375"/>
    <InitialUnknown valueReference="376"/>
    <InitialUnknown valueReference="377"/>
    <InitialUnknown valueReference="378"/>
    <InitialUnknown valueReference="379"/>
    <InitialUnknown valueReference="380"/>
    <InitialUnknown valueReference="381"/>
    <InitialUnknown valueReference="382"/>
    <InitialUnknown valueReference="383"/>
    <InitialUnknown valueReference="384"/>
    <InitialUnknown valueReference="385"/>
    <InitialUnknown valueReference="386"/>
    <InitialUnknown valueReference="387"/>
    <InitialUnknown valueReference="388"/>
    <InitialUnknown valueReference="389"/>
    <InitialUnknown valueReference="390"/>
    <InitialUnknown valueReference="391"/>
    <InitialUnknown valueReference="392"/>
    <InitialUnknown valueReference="393"/>
    <InitialUnknown valueReference="394"/>
    <InitialUnknown valueReference="395"/>
    <InitialUnknown valueReference="396"/>
    <InitialUnknown valueReference="397"/>
    <InitialUnknown valueReference="398"/>
    <InitialUnknown valueReference="399"/>
    <InitialUnknown valueReference="400"/>
    <InitialUnknown valueReference="401"/>
    <InitialUnknown valueReference="402"/>
    <InitialUnknown valueReference="403"/>
    <InitialUnknown valueReference="404"/>
    <InitialUnknown valueReference="405"/>
    <InitialUnknown valueReference="406"/>
    <InitialUnknown valueReference="407"/>
  </ModelStructure>
</fmiModelDescription>
