<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ServicerPlanner" instantiationToken="{a6644002-7946-5aef-8d40-dba1259e7e4e}" description="Polynomial path planner for Servicer: joint paths whose zero-momentum base rotation ends exactly on a 3D target attitude" version="0.1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="ServicerPlanner" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="ServicerPlanner" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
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
    <Float64Type name="H" unit="H"/>
    <Float64Type name="N.m.s/rad" unit="N.m.s/rad"/>
    <Float64Type name="N.m/A" unit="N.m/A"/>
    <Float64Type name="Ohm" unit="Ohm"/>
    <Float64Type name="V" unit="V"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="rad" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="rad/s2" unit="rad/s2" displayUnit="deg/s2"/>
    <Float64Type name="rad/s3" unit="rad/s3" displayUnit="deg/s3"/>
    <Float64Type name="rad/s4" unit="rad/s4" displayUnit="deg/s4"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad arguments, refused values"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusFatal" description="Fatal errors (a panic inside the FMU)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logModel" description="Model messages: the solve&apos;s residual, iterations and T_min"/>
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
    <Float64 name="V_max" valueReference="186" description="motor voltage limit of the servo (T_min keeps the feedforward within it)" causality="parameter" variability="fixed" declaredType="V" min="0.0" start="48.0"/>
    <Float64 name="t_start" valueReference="187" description="start of the motion" causality="parameter" variability="fixed" declaredType="s" start="0.0"/>
    <Float64 name="T" valueReference="188" description="duration of the motion (at least T_min)" causality="parameter" variability="fixed" declaredType="s" min="0.0" start="20.0"/>
    <Int32 name="planner.terms" valueReference="189" description="polynomial shape terms per joint (the unknowns of the solve)" causality="parameter" variability="fixed" min="2" max="4" start="3"/>
    <Float64 name="base.roll_start" valueReference="190" description="base attitude at the start: roll of the ZYX angles" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="base.pitch_start" valueReference="191" description="base attitude at the start: pitch of the ZYX angles" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="base.theta_start" valueReference="192" description="base attitude at the start: yaw of the ZYX angles" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="base.roll_final" valueReference="193" description="base attitude at the end: roll of the ZYX angles" causality="parameter" variability="fixed" declaredType="rad" start="0.06509292"/>
    <Float64 name="base.pitch_final" valueReference="194" description="base attitude at the end: pitch of the ZYX angles" causality="parameter" variability="fixed" declaredType="rad" start="0.11262736"/>
    <Float64 name="base.theta_final" valueReference="195" description="base attitude at the end: yaw of the ZYX angles" causality="parameter" variability="fixed" declaredType="rad" start="0.12019034"/>
    <Float64 name="grapple.q_start[1]" valueReference="196" description="angle of joint grapple_shoulder_yaw at the start; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="grapple.q_final[1]" valueReference="197" description="angle of joint grapple_shoulder_yaw at the end (free joints: ignored); URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" declaredType="rad" start="0.3"/>
    <Boolean name="grapple.free[1]" valueReference="198" description="the final angle of joint grapple_shoulder_yaw is left to the solver (a reaction wheel); URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="grapple.q_start[2]" valueReference="199" description="angle of joint grapple_shoulder_pitch at the start; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="rad" start="-0.4"/>
    <Float64 name="grapple.q_final[2]" valueReference="200" description="angle of joint grapple_shoulder_pitch at the end (free joints: ignored); URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" declaredType="rad" start="-0.6"/>
    <Boolean name="grapple.free[2]" valueReference="201" description="the final angle of joint grapple_shoulder_pitch is left to the solver (a reaction wheel); URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="grapple.q_start[3]" valueReference="202" description="angle of joint grapple_elbow at the start; URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="rad" start="1.1"/>
    <Float64 name="grapple.q_final[3]" valueReference="203" description="angle of joint grapple_elbow at the end (free joints: ignored); URDF joint grapple_elbow" causality="parameter" variability="fixed" declaredType="rad" start="1.5"/>
    <Boolean name="grapple.free[3]" valueReference="204" description="the final angle of joint grapple_elbow is left to the solver (a reaction wheel); URDF joint grapple_elbow" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="grapple.q_start[4]" valueReference="205" description="angle of joint grapple_wrist_roll at the start; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="grapple.q_final[4]" valueReference="206" description="angle of joint grapple_wrist_roll at the end (free joints: ignored); URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Boolean name="grapple.free[4]" valueReference="207" description="the final angle of joint grapple_wrist_roll is left to the solver (a reaction wheel); URDF joint grapple_wrist_roll" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="tool.q_start[1]" valueReference="208" description="angle of joint tool_roll at the start; URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="tool.q_final[1]" valueReference="209" description="angle of joint tool_roll at the end (free joints: ignored); URDF joint tool_roll" causality="parameter" variability="fixed" declaredType="rad" start="0.2"/>
    <Boolean name="tool.free[1]" valueReference="210" description="the final angle of joint tool_roll is left to the solver (a reaction wheel); URDF joint tool_roll" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="tool.q_start[2]" valueReference="211" description="angle of joint tool_pitch at the start; URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="rad" start="0.6"/>
    <Float64 name="tool.q_final[2]" valueReference="212" description="angle of joint tool_pitch at the end (free joints: ignored); URDF joint tool_pitch" causality="parameter" variability="fixed" declaredType="rad" start="0.7"/>
    <Boolean name="tool.free[2]" valueReference="213" description="the final angle of joint tool_pitch is left to the solver (a reaction wheel); URDF joint tool_pitch" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="tool.q_start[3]" valueReference="214" description="angle of joint tool_yaw at the start; URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="rad" start="-0.3"/>
    <Float64 name="tool.q_final[3]" valueReference="215" description="angle of joint tool_yaw at the end (free joints: ignored); URDF joint tool_yaw" causality="parameter" variability="fixed" declaredType="rad" start="-0.4"/>
    <Boolean name="tool.free[3]" valueReference="216" description="the final angle of joint tool_yaw is left to the solver (a reaction wheel); URDF joint tool_yaw" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="boom.q_start[1]" valueReference="217" description="angle of joint boom_base at the start; URDF joint boom_base" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="boom.q_final[1]" valueReference="218" description="angle of joint boom_base at the end (free joints: ignored); URDF joint boom_base" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Boolean name="boom.free[1]" valueReference="219" description="the final angle of joint boom_base is left to the solver (a reaction wheel); URDF joint boom_base" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="boom.q_start[2]" valueReference="220" description="angle of joint boom_hinge at the start; URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="rad" start="0.2"/>
    <Float64 name="boom.q_final[2]" valueReference="221" description="angle of joint boom_hinge at the end (free joints: ignored); URDF joint boom_hinge" causality="parameter" variability="fixed" declaredType="rad" start="0.2"/>
    <Boolean name="boom.free[2]" valueReference="222" description="the final angle of joint boom_hinge is left to the solver (a reaction wheel); URDF joint boom_hinge" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="boom.q_start[3]" valueReference="223" description="angle of joint boom_pan at the start; URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="boom.q_final[3]" valueReference="224" description="angle of joint boom_pan at the end (free joints: ignored); URDF joint boom_pan" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Boolean name="boom.free[3]" valueReference="225" description="the final angle of joint boom_pan is left to the solver (a reaction wheel); URDF joint boom_pan" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="planner.residual" valueReference="226" description="final base attitude error of the plan (at most 1e-10)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Int32 name="planner.iterations" valueReference="227" description="Gauss-Newton iterations of the solve" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="planner.sigma_min" valueReference="228" description="smallest singular value of the weighted attitude Jacobian (0: an axis the joints cannot turn the base about)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="T_min" valueReference="229" description="shortest duration at which the feedforward voltage stays within V_max" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="s"/>
    <Float64 name="grapple.q_final_used[1]" valueReference="230" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint grapple_shoulder_yaw" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="grapple.q_final_used[2]" valueReference="231" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint grapple_shoulder_pitch" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="grapple.q_final_used[3]" valueReference="232" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint grapple_elbow" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="grapple.q_final_used[4]" valueReference="233" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint grapple_wrist_roll" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="tool.q_final_used[1]" valueReference="234" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint tool_roll" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="tool.q_final_used[2]" valueReference="235" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint tool_pitch" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="tool.q_final_used[3]" valueReference="236" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint tool_yaw" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="boom.q_final_used[1]" valueReference="237" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint boom_base" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="boom.q_final_used[2]" valueReference="238" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint boom_hinge" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="boom.q_final_used[3]" valueReference="239" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint boom_pan" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="grapple.q_ref[1]" valueReference="240" description="reference joint angle of joint grapple_shoulder_yaw; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="grapple.q_ref[2]" valueReference="241" description="reference joint angle of joint grapple_shoulder_pitch; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="grapple.q_ref[3]" valueReference="242" description="reference joint angle of joint grapple_elbow; URDF joint grapple_elbow" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="grapple.q_ref[4]" valueReference="243" description="reference joint angle of joint grapple_wrist_roll; URDF joint grapple_wrist_roll" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="tool.q_ref[1]" valueReference="244" description="reference joint angle of joint tool_roll; URDF joint tool_roll" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="tool.q_ref[2]" valueReference="245" description="reference joint angle of joint tool_pitch; URDF joint tool_pitch" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="tool.q_ref[3]" valueReference="246" description="reference joint angle of joint tool_yaw; URDF joint tool_yaw" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="boom.q_ref[1]" valueReference="247" description="reference joint angle of joint boom_base; URDF joint boom_base" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="boom.q_ref[2]" valueReference="248" description="reference joint angle of joint boom_hinge; URDF joint boom_hinge" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="boom.q_ref[3]" valueReference="249" description="reference joint angle of joint boom_pan; URDF joint boom_pan" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="grapple.dq_ref[1]" valueReference="250" description="reference joint rate of joint grapple_shoulder_yaw; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="grapple.dq_ref[2]" valueReference="251" description="reference joint rate of joint grapple_shoulder_pitch; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="grapple.dq_ref[3]" valueReference="252" description="reference joint rate of joint grapple_elbow; URDF joint grapple_elbow" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="grapple.dq_ref[4]" valueReference="253" description="reference joint rate of joint grapple_wrist_roll; URDF joint grapple_wrist_roll" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="tool.dq_ref[1]" valueReference="254" description="reference joint rate of joint tool_roll; URDF joint tool_roll" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="tool.dq_ref[2]" valueReference="255" description="reference joint rate of joint tool_pitch; URDF joint tool_pitch" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="tool.dq_ref[3]" valueReference="256" description="reference joint rate of joint tool_yaw; URDF joint tool_yaw" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="boom.dq_ref[1]" valueReference="257" description="reference joint rate of joint boom_base; URDF joint boom_base" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="boom.dq_ref[2]" valueReference="258" description="reference joint rate of joint boom_hinge; URDF joint boom_hinge" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="boom.dq_ref[3]" valueReference="259" description="reference joint rate of joint boom_pan; URDF joint boom_pan" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="grapple.ddq_ref[1]" valueReference="260" description="reference joint acceleration of joint grapple_shoulder_yaw; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="grapple.ddq_ref[2]" valueReference="261" description="reference joint acceleration of joint grapple_shoulder_pitch; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="grapple.ddq_ref[3]" valueReference="262" description="reference joint acceleration of joint grapple_elbow; URDF joint grapple_elbow" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="grapple.ddq_ref[4]" valueReference="263" description="reference joint acceleration of joint grapple_wrist_roll; URDF joint grapple_wrist_roll" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="tool.ddq_ref[1]" valueReference="264" description="reference joint acceleration of joint tool_roll; URDF joint tool_roll" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="tool.ddq_ref[2]" valueReference="265" description="reference joint acceleration of joint tool_pitch; URDF joint tool_pitch" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="tool.ddq_ref[3]" valueReference="266" description="reference joint acceleration of joint tool_yaw; URDF joint tool_yaw" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="boom.ddq_ref[1]" valueReference="267" description="reference joint acceleration of joint boom_base; URDF joint boom_base" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="boom.ddq_ref[2]" valueReference="268" description="reference joint acceleration of joint boom_hinge; URDF joint boom_hinge" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="boom.ddq_ref[3]" valueReference="269" description="reference joint acceleration of joint boom_pan; URDF joint boom_pan" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="grapple.dddq_ref[1]" valueReference="270" description="reference joint jerk of joint grapple_shoulder_yaw; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="grapple.dddq_ref[2]" valueReference="271" description="reference joint jerk of joint grapple_shoulder_pitch; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="grapple.dddq_ref[3]" valueReference="272" description="reference joint jerk of joint grapple_elbow; URDF joint grapple_elbow" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="grapple.dddq_ref[4]" valueReference="273" description="reference joint jerk of joint grapple_wrist_roll; URDF joint grapple_wrist_roll" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="tool.dddq_ref[1]" valueReference="274" description="reference joint jerk of joint tool_roll; URDF joint tool_roll" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="tool.dddq_ref[2]" valueReference="275" description="reference joint jerk of joint tool_pitch; URDF joint tool_pitch" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="tool.dddq_ref[3]" valueReference="276" description="reference joint jerk of joint tool_yaw; URDF joint tool_yaw" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="boom.dddq_ref[1]" valueReference="277" description="reference joint jerk of joint boom_base; URDF joint boom_base" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="boom.dddq_ref[2]" valueReference="278" description="reference joint jerk of joint boom_hinge; URDF joint boom_hinge" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="boom.dddq_ref[3]" valueReference="279" description="reference joint jerk of joint boom_pan; URDF joint boom_pan" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="grapple.ddddq_ref[1]" valueReference="280" description="reference joint snap of joint grapple_shoulder_yaw; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="grapple.ddddq_ref[2]" valueReference="281" description="reference joint snap of joint grapple_shoulder_pitch; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="grapple.ddddq_ref[3]" valueReference="282" description="reference joint snap of joint grapple_elbow; URDF joint grapple_elbow" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="grapple.ddddq_ref[4]" valueReference="283" description="reference joint snap of joint grapple_wrist_roll; URDF joint grapple_wrist_roll" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="tool.ddddq_ref[1]" valueReference="284" description="reference joint snap of joint tool_roll; URDF joint tool_roll" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="tool.ddddq_ref[2]" valueReference="285" description="reference joint snap of joint tool_pitch; URDF joint tool_pitch" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="tool.ddddq_ref[3]" valueReference="286" description="reference joint snap of joint tool_yaw; URDF joint tool_yaw" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="boom.ddddq_ref[1]" valueReference="287" description="reference joint snap of joint boom_base; URDF joint boom_base" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="boom.ddddq_ref[2]" valueReference="288" description="reference joint snap of joint boom_hinge; URDF joint boom_hinge" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="boom.ddddq_ref[3]" valueReference="289" description="reference joint snap of joint boom_pan; URDF joint boom_pan" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="base.quaternion_plan.w" valueReference="290" description="planned base attitude quaternion (base to inertial), w" causality="output" variability="continuous" declaredType="1"/>
    <Float64 name="base.quaternion_plan.x" valueReference="291" description="planned base attitude quaternion (base to inertial), x" causality="output" variability="continuous" declaredType="1"/>
    <Float64 name="base.quaternion_plan.y" valueReference="292" description="planned base attitude quaternion (base to inertial), y" causality="output" variability="continuous" declaredType="1"/>
    <Float64 name="base.quaternion_plan.z" valueReference="293" description="planned base attitude quaternion (base to inertial), z" causality="output" variability="continuous" declaredType="1"/>
    <Float64 name="base.roll_plan" valueReference="294" description="planned base attitude: roll of the ZYX angles" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="base.pitch_plan" valueReference="295" description="planned base attitude: pitch of the ZYX angles" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="base.theta_plan" valueReference="296" description="planned base attitude: yaw of the ZYX angles" causality="output" variability="continuous" declaredType="rad"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="240" dependencies="0"/>
    <Output valueReference="241" dependencies="0"/>
    <Output valueReference="242" dependencies="0"/>
    <Output valueReference="243" dependencies="0"/>
    <Output valueReference="244" dependencies="0"/>
    <Output valueReference="245" dependencies="0"/>
    <Output valueReference="246" dependencies="0"/>
    <Output valueReference="247" dependencies="0"/>
    <Output valueReference="248" dependencies="0"/>
    <Output valueReference="249" dependencies="0"/>
    <Output valueReference="250" dependencies="0"/>
    <Output valueReference="251" dependencies="0"/>
    <Output valueReference="252" dependencies="0"/>
    <Output valueReference="253" dependencies="0"/>
    <Output valueReference="254" dependencies="0"/>
    <Output valueReference="255" dependencies="0"/>
    <Output valueReference="256" dependencies="0"/>
    <Output valueReference="257" dependencies="0"/>
    <Output valueReference="258" dependencies="0"/>
    <Output valueReference="259" dependencies="0"/>
    <Output valueReference="260" dependencies="0"/>
    <Output valueReference="261" dependencies="0"/>
    <Output valueReference="262" dependencies="0"/>
    <Output valueReference="263" dependencies="0"/>
    <Output valueReference="264" dependencies="0"/>
    <Output valueReference="265" dependencies="0"/>
    <Output valueReference="266" dependencies="0"/>
    <Output valueReference="267" dependencies="0"/>
    <Output valueReference="268" dependencies="0"/>
    <Output valueReference="269" dependencies="0"/>
    <Output valueReference="270" dependencies="0"/>
    <Output valueReference="271" dependencies="0"/>
    <Output valueReference="272" dependencies="0"/>
    <Output valueReference="273" dependencies="0"/>
    <Output valueReference="274" dependencies="0"/>
    <Output valueReference="275" dependencies="0"/>
    <Output valueReference="276" dependencies="0"/>
    <Output valueReference="277" dependencies="0"/>
    <Output valueReference="278" dependencies="0"/>
    <Output valueReference="279" dependencies="0"/>
    <Output valueReference="280" dependencies="0"/>
    <Output valueReference="281" dependencies="0"/>
    <Output valueReference="282" dependencies="0"/>
    <Output valueReference="283" dependencies="0"/>
    <Output valueReference="284" dependencies="0"/>
    <Output valueReference="285" dependencies="0"/>
    <Output valueReference="286" dependencies="0"/>
    <Output valueReference="287" dependencies="0"/>
    <Output valueReference="288" dependencies="0"/>
    <Output valueReference="289" dependencies="0"/>
    <Output valueReference="290" dependencies="0"/>
    <Output valueReference="291" dependencies="0"/>
    <Output valueReference="292" dependencies="0"/>
    <Output valueReference="293" dependencies="0"/>
    <Output valueReference="294" dependencies="0"/>
    <Output valueReference="295" dependencies="0"/>
    <Output valueReference="296" dependencies="0"/>
    <InitialUnknown valueReference="226"/>
    <InitialUnknown valueReference="227"/>
    <InitialUnknown valueReference="228"/>
    <InitialUnknown valueReference="229"/>
    <InitialUnknown valueReference="230"/>
    <InitialUnknown valueReference="231"/>
    <InitialUnknown valueReference="232"/>
    <InitialUnknown valueReference="233"/>
    <InitialUnknown valueReference="234"/>
    <InitialUnknown valueReference="235"/>
    <InitialUnknown valueReference="236"/>
    <InitialUnknown valueReference="237"/>
    <InitialUnknown valueReference="238"/>
    <InitialUnknown valueReference="239"/>
    <InitialUnknown valueReference="240"/>
    <InitialUnknown valueReference="241"/>
    <InitialUnknown valueReference="242"/>
    <InitialUnknown valueReference="243"/>
    <InitialUnknown valueReference="244"/>
    <InitialUnknown valueReference="245"/>
    <InitialUnknown valueReference="246"/>
    <InitialUnknown valueReference="247"/>
    <InitialUnknown valueReference="248"/>
    <InitialUnknown valueReference="249"/>
    <InitialUnknown valueReference="250"/>
    <InitialUnknown valueReference="251"/>
    <InitialUnknown valueReference="252"/>
    <InitialUnknown valueReference="253"/>
    <InitialUnknown valueReference="254"/>
    <InitialUnknown valueReference="255"/>
    <InitialUnknown valueReference="256"/>
    <InitialUnknown valueReference="257"/>
    <InitialUnknown valueReference="258"/>
    <InitialUnknown valueReference="259"/>
    <InitialUnknown valueReference="260"/>
    <InitialUnknown valueReference="261"/>
    <InitialUnknown valueReference="262"/>
    <InitialUnknown valueReference="263"/>
    <InitialUnknown valueReference="264"/>
    <InitialUnknown valueReference="265"/>
    <InitialUnknown valueReference="266"/>
    <InitialUnknown valueReference="267"/>
    <InitialUnknown valueReference="268"/>
    <InitialUnknown valueReference="269"/>
    <InitialUnknown valueReference="270"/>
    <InitialUnknown valueReference="271"/>
    <InitialUnknown valueReference="272"/>
    <InitialUnknown valueReference="273"/>
    <InitialUnknown valueReference="274"/>
    <InitialUnknown valueReference="275"/>
    <InitialUnknown valueReference="276"/>
    <InitialUnknown valueReference="277"/>
    <InitialUnknown valueReference="278"/>
    <InitialUnknown valueReference="279"/>
    <InitialUnknown valueReference="280"/>
    <InitialUnknown valueReference="281"/>
    <InitialUnknown valueReference="282"/>
    <InitialUnknown valueReference="283"/>
    <InitialUnknown valueReference="284"/>
    <InitialUnknown valueReference="285"/>
    <InitialUnknown valueReference="286"/>
    <InitialUnknown valueReference="287"/>
    <InitialUnknown valueReference="288"/>
    <InitialUnknown valueReference="289"/>
    <InitialUnknown valueReference="290"/>
    <InitialUnknown valueReference="291"/>
    <InitialUnknown valueReference="292"/>
    <InitialUnknown valueReference="293"/>
    <InitialUnknown valueReference="294"/>
    <InitialUnknown valueReference="295"/>
    <InitialUnknown valueReference="296"/>
  </ModelStructure>
</fmiModelDescription>
