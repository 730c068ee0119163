<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ServicerPlanner" guid="{a6644002-7946-5aef-8d40-dba1259e7e4e}" description="Polynomial path planner for Servicer: joint paths whose zero-momentum base rotation ends exactly on a 3D target attitude" version="0.1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="ServicerPlanner" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="ServicerPlanner" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad arguments, refused values"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusFatal" description="Fatal errors (a panic inside the FMU)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logModel" description="Model messages: the solve&apos;s residual, iterations and T_min"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" tolerance="1e-10" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="base.m" valueReference="0" description="base mass" causality="parameter" variability="fixed">
      <Real unit="kg" start="152.5"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="base.I.xx" valueReference="1" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="22.881548542012432"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="base.I.yy" valueReference="2" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="26.73763716471422"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="base.I.zz" valueReference="3" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="18.631511105930464"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="base.I.xy" valueReference="4" description="base product of inertia about its CM, base frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.2906833211247397"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="base.I.xz" valueReference="5" description="base product of inertia about its CM, base frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.11250903544967383"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="base.I.yz" valueReference="6" description="base product of inertia about its CM, base frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="-0.09471743412187339"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="grapple.m[1]" valueReference="7" description="link mass; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="kg" start="4.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="grapple.cm[1].x" valueReference="8" description="link CM in the link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="grapple.cm[1].y" valueReference="9" description="link CM in the link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="grapple.cm[1].z" valueReference="10" description="link CM in the link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="m" start="0.04"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="grapple.I[1].xx" valueReference="11" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.02"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="grapple.I[1].yy" valueReference="12" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.025"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="grapple.I[1].zz" valueReference="13" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.018"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="grapple.I[1].xy" valueReference="14" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.001"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="grapple.I[1].xz" valueReference="15" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="grapple.I[1].yz" valueReference="16" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="grapple.m[2]" valueReference="17" description="link mass; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="kg" start="5.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="grapple.cm[2].x" valueReference="18" description="link CM in the link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="grapple.cm[2].y" valueReference="19" description="link CM in the link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="grapple.cm[2].z" valueReference="20" description="link CM in the link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="grapple.I[2].xx" valueReference="21" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.010175020770854413"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="grapple.I[2].yy" valueReference="22" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.15982497922914563"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="grapple.I[2].zz" valueReference="23" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.16000000000000006"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="grapple.I[2].xy" valueReference="24" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="-0.00549749791795606"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="grapple.I[2].xz" valueReference="25" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0009987502603949667"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="grapple.I[2].yz" valueReference="26" description="link inertia tensor about its CM, link frame; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="4.997916927067834e-5"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="grapple.m[3]" valueReference="27" description="link mass; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="kg" start="4.3"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="grapple.cm[3].x" valueReference="28" description="link CM in the link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="m" start="0.2582027155100974"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="grapple.cm[3].y" valueReference="29" description="link CM in the link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="grapple.cm[3].z" valueReference="30" description="link CM in the link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="m" start="0.02285706600604877"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="grapple.I[3].xx" valueReference="31" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01209231781345674"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="grapple.I[3].yy" valueReference="32" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.08537557469344183"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="grapple.I[3].zz" valueReference="33" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.08208325687998509"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="grapple.I[3].xy" valueReference="34" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="grapple.I[3].xz" valueReference="35" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="-0.000927555707497409"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="grapple.I[3].yz" valueReference="36" description="link inertia tensor about its CM, link frame; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="grapple.m[4]" valueReference="37" description="link mass; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="kg" start="2.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="grapple.cm[4].x" valueReference="38" description="link CM in the link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="m" start="0.08"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="grapple.cm[4].y" valueReference="39" description="link CM in the link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="grapple.cm[4].z" valueReference="40" description="link CM in the link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="grapple.I[4].xx" valueReference="41" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.006"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="grapple.I[4].yy" valueReference="42" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.005"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="grapple.I[4].zz" valueReference="43" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.005"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="grapple.I[4].xy" valueReference="44" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="grapple.I[4].xz" valueReference="45" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="grapple.I[4].yz" valueReference="46" description="link inertia tensor about its CM, link frame; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0005"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="tool.m[1]" valueReference="47" description="link mass; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="kg" start="3.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="tool.cm[1].x" valueReference="48" description="link CM in the link frame; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="m" start="0.06"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="tool.cm[1].y" valueReference="49" description="link CM in the link frame; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="tool.cm[1].z" valueReference="50" description="link CM in the link frame; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="tool.I[1].xx" valueReference="51" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.012"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="tool.I[1].yy" valueReference="52" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="tool.I[1].zz" valueReference="53" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="tool.I[1].xy" valueReference="54" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="tool.I[1].xz" valueReference="55" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="tool.I[1].yz" valueReference="56" description="link inertia tensor about its CM, link frame; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="tool.m[2]" valueReference="57" description="link mass; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="kg" start="3.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="tool.cm[2].x" valueReference="58" description="link CM in the link frame; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="tool.cm[2].y" valueReference="59" description="link CM in the link frame; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="tool.cm[2].z" valueReference="60" description="link CM in the link frame; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="tool.I[2].xx" valueReference="61" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.006"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="tool.I[2].yy" valueReference="62" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.05"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="tool.I[2].zz" valueReference="63" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.05"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="tool.I[2].xy" valueReference="64" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="tool.I[2].xz" valueReference="65" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.002"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="tool.I[2].yz" valueReference="66" description="link inertia tensor about its CM, link frame; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="tool.m[3]" valueReference="67" description="link mass; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="kg" start="2.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="tool.cm[3].x" valueReference="68" description="link CM in the link frame; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="m" start="0.15"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="tool.cm[3].y" valueReference="69" description="link CM in the link frame; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="tool.cm[3].z" valueReference="70" description="link CM in the link frame; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="tool.I[3].xx" valueReference="71" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.004"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="tool.I[3].yy" valueReference="72" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.02"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="tool.I[3].zz" valueReference="73" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.021"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="tool.I[3].xy" valueReference="74" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0005"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="tool.I[3].xz" valueReference="75" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="tool.I[3].yz" valueReference="76" description="link inertia tensor about its CM, link frame; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="boom.m[1]" valueReference="77" description="link mass; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="kg" start="1.5"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="boom.cm[1].x" valueReference="78" description="link CM in the link frame; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="boom.cm[1].y" valueReference="79" description="link CM in the link frame; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="boom.cm[1].z" valueReference="80" description="link CM in the link frame; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="boom.I[1].xx" valueReference="81" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.004"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="boom.I[1].yy" valueReference="82" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.004"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="boom.I[1].zz" valueReference="83" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.003"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="boom.I[1].xy" valueReference="84" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="boom.I[1].xz" valueReference="85" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="boom.I[1].yz" valueReference="86" description="link inertia tensor about its CM, link frame; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="boom.m[2]" valueReference="87" description="link mass; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="kg" start="2.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="boom.cm[2].x" valueReference="88" description="link CM in the link frame; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="boom.cm[2].y" valueReference="89" description="link CM in the link frame; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="boom.cm[2].z" valueReference="90" description="link CM in the link frame; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="m" start="0.35"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="boom.I[2].xx" valueReference="91" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.08"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="boom.I[2].yy" valueReference="92" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.08"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="boom.I[2].zz" valueReference="93" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.002"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="boom.I[2].xy" valueReference="94" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="boom.I[2].xz" valueReference="95" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="boom.I[2].yz" valueReference="96" description="link inertia tensor about its CM, link frame; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="boom.m[3]" valueReference="97" description="link mass; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="kg" start="1.2"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="boom.cm[3].x" valueReference="98" description="link CM in the link frame; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="m" start="0.03"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="boom.cm[3].y" valueReference="99" description="link CM in the link frame; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="boom.cm[3].z" valueReference="100" description="link CM in the link frame; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="boom.I[3].xx" valueReference="101" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.003"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="boom.I[3].yy" valueReference="102" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.004"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="boom.I[3].zz" valueReference="103" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.002"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="boom.I[3].xy" valueReference="104" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="boom.I[3].xz" valueReference="105" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0003"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="boom.I[3].yz" valueReference="106" description="link inertia tensor about its CM, link frame; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="grapple.mount.x" valueReference="107" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.5848529298863899"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="grapple.mount.y" valueReference="108" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.10327868852459017"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="grapple.mount.z" valueReference="109" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.14272329298205708"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="grapple.mount.roll" valueReference="110" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="grapple.mount.pitch" valueReference="111" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="grapple.mount.yaw" valueReference="112" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="tool.mount.x" valueReference="113" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.61514707011361"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="tool.mount.y" valueReference="114" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.09672131147540984"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="tool.mount.z" valueReference="115" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.04272329298205707"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="tool.mount.roll" valueReference="116" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="tool.mount.pitch" valueReference="117" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="tool.mount.yaw" valueReference="118" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="boom.mount.x" valueReference="119" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.015147070113610004"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="boom.mount.y" valueReference="120" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.5532786885245902"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="boom.mount.z" valueReference="121" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.24272329298205705"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="boom.mount.roll" valueReference="122" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="boom.mount.pitch" valueReference="123" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="boom.mount.yaw" valueReference="124" description="shoulder joint frame orientation in the base frame (URDF rpy)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="grapple.motor.J[1]" valueReference="125" description="rotor moment of inertia about its axis; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="5e-5"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="grapple.motor.b[1]" valueReference="126" description="viscous friction on the rotor; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="1e-5"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="grapple.motor.K[1]" valueReference="127" description="torque constant = back-EMF constant; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.05"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="grapple.motor.R[1]" valueReference="128" description="armature resistance; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="1.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="grapple.motor.L[1]" valueReference="129" description="armature inductance; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="H" start="0.01"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="grapple.motor.N[1]" valueReference="130" description="gear ratio: rotor rate / joint rate; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="1" start="50.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="grapple.motor.J[2]" valueReference="131" description="rotor moment of inertia about its axis; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="5e-5"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="grapple.motor.b[2]" valueReference="132" description="viscous friction on the rotor; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="1e-5"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="grapple.motor.K[2]" valueReference="133" description="torque constant = back-EMF constant; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.05"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="grapple.motor.R[2]" valueReference="134" description="armature resistance; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="1.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="grapple.motor.L[2]" valueReference="135" description="armature inductance; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="H" start="0.01"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="grapple.motor.N[2]" valueReference="136" description="gear ratio: rotor rate / joint rate; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="1" start="50.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="grapple.motor.J[3]" valueReference="137" description="rotor moment of inertia about its axis; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="5e-5"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="grapple.motor.b[3]" valueReference="138" description="viscous friction on the rotor; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="1e-5"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="grapple.motor.K[3]" valueReference="139" description="torque constant = back-EMF constant; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.05"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="grapple.motor.R[3]" valueReference="140" description="armature resistance; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="1.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="grapple.motor.L[3]" valueReference="141" description="armature inductance; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="H" start="0.01"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="grapple.motor.N[3]" valueReference="142" description="gear ratio: rotor rate / joint rate; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="1" start="100.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="grapple.motor.J[4]" valueReference="143" description="rotor moment of inertia about its axis; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="5e-5"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="grapple.motor.b[4]" valueReference="144" description="viscous friction on the rotor; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="1e-5"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="grapple.motor.K[4]" valueReference="145" description="torque constant = back-EMF constant; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.05"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="grapple.motor.R[4]" valueReference="146" description="armature resistance; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="1.0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="grapple.motor.L[4]" valueReference="147" description="armature inductance; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="H" start="0.01"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="grapple.motor.N[4]" valueReference="148" description="gear ratio: rotor rate / joint rate; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="1" start="50.0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="tool.motor.J[1]" valueReference="149" description="rotor moment of inertia about its axis; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="5e-5"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="tool.motor.b[1]" valueReference="150" description="viscous friction on the rotor; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="1e-5"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="tool.motor.K[1]" valueReference="151" description="torque constant = back-EMF constant; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.05"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="tool.motor.R[1]" valueReference="152" description="armature resistance; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="1.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="tool.motor.L[1]" valueReference="153" description="armature inductance; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="H" start="0.01"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="tool.motor.N[1]" valueReference="154" description="gear ratio: rotor rate / joint rate; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="1" start="50.0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="tool.motor.J[2]" valueReference="155" description="rotor moment of inertia about its axis; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="5e-5"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="tool.motor.b[2]" valueReference="156" description="viscous friction on the rotor; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="1e-5"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="tool.motor.K[2]" valueReference="157" description="torque constant = back-EMF constant; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.05"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="tool.motor.R[2]" valueReference="158" description="armature resistance; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="1.0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="tool.motor.L[2]" valueReference="159" description="armature inductance; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="H" start="0.01"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="tool.motor.N[2]" valueReference="160" description="gear ratio: rotor rate / joint rate; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="1" start="50.0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="tool.motor.J[3]" valueReference="161" description="rotor moment of inertia about its axis; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="5e-5"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="tool.motor.b[3]" valueReference="162" description="viscous friction on the rotor; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="1e-5"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="tool.motor.K[3]" valueReference="163" description="torque constant = back-EMF constant; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.05"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="tool.motor.R[3]" valueReference="164" description="armature resistance; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="1.0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="tool.motor.L[3]" valueReference="165" description="armature inductance; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="H" start="0.01"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="tool.motor.N[3]" valueReference="166" description="gear ratio: rotor rate / joint rate; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="1" start="50.0"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="boom.motor.J[1]" valueReference="167" description="rotor moment of inertia about its axis; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="5e-5"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="boom.motor.b[1]" valueReference="168" description="viscous friction on the rotor; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="1e-5"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="boom.motor.K[1]" valueReference="169" description="torque constant = back-EMF constant; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.05"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="boom.motor.R[1]" valueReference="170" description="armature resistance; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="1.0"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="boom.motor.L[1]" valueReference="171" description="armature inductance; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="H" start="0.01"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="boom.motor.N[1]" valueReference="172" description="gear ratio: rotor rate / joint rate; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="1" start="50.0"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="boom.motor.J[2]" valueReference="173" description="rotor moment of inertia about its axis; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="boom.motor.b[2]" valueReference="174" description="viscous friction on the rotor; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="1e-5"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="boom.motor.K[2]" valueReference="175" description="torque constant = back-EMF constant; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.5"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="boom.motor.R[2]" valueReference="176" description="armature resistance; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="1.0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="boom.motor.L[2]" valueReference="177" description="armature inductance; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="H" start="0.01"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="boom.motor.N[2]" valueReference="178" description="gear ratio: rotor rate / joint rate; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="boom.motor.J[3]" valueReference="179" description="rotor moment of inertia about its axis; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="5e-5"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="boom.motor.b[3]" valueReference="180" description="viscous friction on the rotor; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="1e-5"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="boom.motor.K[3]" valueReference="181" description="torque constant = back-EMF constant; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.05"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="boom.motor.R[3]" valueReference="182" description="armature resistance; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="1.0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="boom.motor.L[3]" valueReference="183" description="armature inductance; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="H" start="0.01"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="boom.motor.N[3]" valueReference="184" description="gear ratio: rotor rate / joint rate; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="1" start="50.0"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="V_max" valueReference="185" description="motor voltage limit of the servo (T_min keeps the feedforward within it)" causality="parameter" variability="fixed">
      <Real unit="V" min="0.0" start="48.0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="t_start" valueReference="186" description="start of the motion" causality="parameter" variability="fixed">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="T" valueReference="187" description="duration of the motion (at least T_min)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="planner.terms" valueReference="0" description="polynomial shape terms per joint (the unknowns of the solve)" causality="parameter" variability="fixed">
      <Integer min="2" max="4" start="3"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="base.roll_start" valueReference="188" description="base attitude at the start: roll of the ZYX angles" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="base.pitch_start" valueReference="189" description="base attitude at the start: pitch of the ZYX angles" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="base.theta_start" valueReference="190" description="base attitude at the start: yaw of the ZYX angles" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="base.roll_final" valueReference="191" description="base attitude at the end: roll of the ZYX angles" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.06509292"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="base.pitch_final" valueReference="192" description="base attitude at the end: pitch of the ZYX angles" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.11262736"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="base.theta_final" valueReference="193" description="base attitude at the end: yaw of the ZYX angles" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.12019034"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="grapple.q_start[1]" valueReference="194" description="angle of joint grapple_shoulder_yaw at the start; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="grapple.q_final[1]" valueReference="195" description="angle of joint grapple_shoulder_yaw at the end (free joints: ignored); URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.3"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="grapple.free[1]" valueReference="0" description="the final angle of joint grapple_shoulder_yaw is left to the solver (a reaction wheel); URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="grapple.q_start[2]" valueReference="196" description="angle of joint grapple_shoulder_pitch at the start; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-0.4"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="grapple.q_final[2]" valueReference="197" description="angle of joint grapple_shoulder_pitch at the end (free joints: ignored); URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-0.6"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="grapple.free[2]" valueReference="1" description="the final angle of joint grapple_shoulder_pitch is left to the solver (a reaction wheel); URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="grapple.q_start[3]" valueReference="198" description="angle of joint grapple_elbow at the start; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.1"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="grapple.q_final[3]" valueReference="199" description="angle of joint grapple_elbow at the end (free joints: ignored); URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.5"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="grapple.free[3]" valueReference="2" description="the final angle of joint grapple_elbow is left to the solver (a reaction wheel); URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="grapple.q_start[4]" valueReference="200" description="angle of joint grapple_wrist_roll at the start; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="grapple.q_final[4]" valueReference="201" description="angle of joint grapple_wrist_roll at the end (free joints: ignored); URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="grapple.free[4]" valueReference="3" description="the final angle of joint grapple_wrist_roll is left to the solver (a reaction wheel); URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="tool.q_start[1]" valueReference="202" description="angle of joint tool_roll at the start; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="tool.q_final[1]" valueReference="203" description="angle of joint tool_roll at the end (free joints: ignored); URDF joint tool_roll" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="tool.free[1]" valueReference="4" description="the final angle of joint tool_roll is left to the solver (a reaction wheel); URDF joint tool_roll" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="tool.q_start[2]" valueReference="204" description="angle of joint tool_pitch at the start; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.6"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="tool.q_final[2]" valueReference="205" description="angle of joint tool_pitch at the end (free joints: ignored); URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.7"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="tool.free[2]" valueReference="5" description="the final angle of joint tool_pitch is left to the solver (a reaction wheel); URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="tool.q_start[3]" valueReference="206" description="angle of joint tool_yaw at the start; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-0.3"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="tool.q_final[3]" valueReference="207" description="angle of joint tool_yaw at the end (free joints: ignored); URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="-0.4"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="tool.free[3]" valueReference="6" description="the final angle of joint tool_yaw is left to the solver (a reaction wheel); URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="boom.q_start[1]" valueReference="208" description="angle of joint boom_base at the start; URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="boom.q_final[1]" valueReference="209" description="angle of joint boom_base at the end (free joints: ignored); URDF joint boom_base" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="boom.free[1]" valueReference="7" description="the final angle of joint boom_base is left to the solver (a reaction wheel); URDF joint boom_base" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="boom.q_start[2]" valueReference="210" description="angle of joint boom_hinge at the start; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="boom.q_final[2]" valueReference="211" description="angle of joint boom_hinge at the end (free joints: ignored); URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="boom.free[2]" valueReference="8" description="the final angle of joint boom_hinge is left to the solver (a reaction wheel); URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="boom.q_start[3]" valueReference="212" description="angle of joint boom_pan at the start; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="boom.q_final[3]" valueReference="213" description="angle of joint boom_pan at the end (free joints: ignored); URDF joint boom_pan" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="boom.free[3]" valueReference="9" description="the final angle of joint boom_pan is left to the solver (a reaction wheel); URDF joint boom_pan" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="planner.residual" valueReference="214" description="final base attitude error of the plan (at most 1e-10)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="planner.iterations" valueReference="1" description="Gauss-Newton iterations of the solve" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="planner.sigma_min" valueReference="215" description="smallest singular value of the weighted attitude Jacobian (0: an axis the joints cannot turn the base about)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="T_min" valueReference="216" description="shortest duration at which the feedforward voltage stays within V_max" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="grapple.q_final_used[1]" valueReference="217" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint grapple_shoulder_yaw" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="grapple.q_final_used[2]" valueReference="218" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint grapple_shoulder_pitch" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="grapple.q_final_used[3]" valueReference="219" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint grapple_elbow" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="grapple.q_final_used[4]" valueReference="220" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint grapple_wrist_roll" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="tool.q_final_used[1]" valueReference="221" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint tool_roll" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="tool.q_final_used[2]" valueReference="222" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint tool_pitch" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="tool.q_final_used[3]" valueReference="223" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint tool_yaw" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="boom.q_final_used[1]" valueReference="224" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint boom_base" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="boom.q_final_used[2]" valueReference="225" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint boom_hinge" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="boom.q_final_used[3]" valueReference="226" description="final angle of the plan (a free joint&apos;s: the solver&apos;s); URDF joint boom_pan" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="grapple.q_ref[1]" valueReference="227" description="reference joint angle of joint grapple_shoulder_yaw; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="grapple.q_ref[2]" valueReference="228" description="reference joint angle of joint grapple_shoulder_pitch; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="grapple.q_ref[3]" valueReference="229" description="reference joint angle of joint grapple_elbow; URDF joint grapple_elbow" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="grapple.q_ref[4]" valueReference="230" description="reference joint angle of joint grapple_wrist_roll; URDF joint grapple_wrist_roll" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="tool.q_ref[1]" valueReference="231" description="reference joint angle of joint tool_roll; URDF joint tool_roll" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="tool.q_ref[2]" valueReference="232" description="reference joint angle of joint tool_pitch; URDF joint tool_pitch" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="tool.q_ref[3]" valueReference="233" description="reference joint angle of joint tool_yaw; URDF joint tool_yaw" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="boom.q_ref[1]" valueReference="234" description="reference joint angle of joint boom_base; URDF joint boom_base" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="boom.q_ref[2]" valueReference="235" description="reference joint angle of joint boom_hinge; URDF joint boom_hinge" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="boom.q_ref[3]" valueReference="236" description="reference joint angle of joint boom_pan; URDF joint boom_pan" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="grapple.dq_ref[1]" valueReference="237" description="reference joint rate of joint grapple_shoulder_yaw; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="grapple.dq_ref[2]" valueReference="238" description="reference joint rate of joint grapple_shoulder_pitch; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="grapple.dq_ref[3]" valueReference="239" description="reference joint rate of joint grapple_elbow; URDF joint grapple_elbow" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="grapple.dq_ref[4]" valueReference="240" description="reference joint rate of joint grapple_wrist_roll; URDF joint grapple_wrist_roll" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="tool.dq_ref[1]" valueReference="241" description="reference joint rate of joint tool_roll; URDF joint tool_roll" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="tool.dq_ref[2]" valueReference="242" description="reference joint rate of joint tool_pitch; URDF joint tool_pitch" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="tool.dq_ref[3]" valueReference="243" description="reference joint rate of joint tool_yaw; URDF joint tool_yaw" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="boom.dq_ref[1]" valueReference="244" description="reference joint rate of joint boom_base; URDF joint boom_base" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="boom.dq_ref[2]" valueReference="245" description="reference joint rate of joint boom_hinge; URDF joint boom_hinge" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="boom.dq_ref[3]" valueReference="246" description="reference joint rate of joint boom_pan; URDF joint boom_pan" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="grapple.ddq_ref[1]" valueReference="247" description="reference joint acceleration of joint grapple_shoulder_yaw; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="grapple.ddq_ref[2]" valueReference="248" description="reference joint acceleration of joint grapple_shoulder_pitch; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="grapple.ddq_ref[3]" valueReference="249" description="reference joint acceleration of joint grapple_elbow; URDF joint grapple_elbow" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="grapple.ddq_ref[4]" valueReference="250" description="reference joint acceleration of joint grapple_wrist_roll; URDF joint grapple_wrist_roll" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="tool.ddq_ref[1]" valueReference="251" description="reference joint acceleration of joint tool_roll; URDF joint tool_roll" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="tool.ddq_ref[2]" valueReference="252" description="reference joint acceleration of joint tool_pitch; URDF joint tool_pitch" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="tool.ddq_ref[3]" valueReference="253" description="reference joint acceleration of joint tool_yaw; URDF joint tool_yaw" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="boom.ddq_ref[1]" valueReference="254" description="reference joint acceleration of joint boom_base; URDF joint boom_base" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="boom.ddq_ref[2]" valueReference="255" description="reference joint acceleration of joint boom_hinge; URDF joint boom_hinge" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="boom.ddq_ref[3]" valueReference="256" description="reference joint acceleration of joint boom_pan; URDF joint boom_pan" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="grapple.dddq_ref[1]" valueReference="257" description="reference joint jerk of joint grapple_shoulder_yaw; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="grapple.dddq_ref[2]" valueReference="258" description="reference joint jerk of joint grapple_shoulder_pitch; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="grapple.dddq_ref[3]" valueReference="259" description="reference joint jerk of joint grapple_elbow; URDF joint grapple_elbow" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="grapple.dddq_ref[4]" valueReference="260" description="reference joint jerk of joint grapple_wrist_roll; URDF joint grapple_wrist_roll" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="tool.dddq_ref[1]" valueReference="261" description="reference joint jerk of joint tool_roll; URDF joint tool_roll" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="tool.dddq_ref[2]" valueReference="262" description="reference joint jerk of joint tool_pitch; URDF joint tool_pitch" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="tool.dddq_ref[3]" valueReference="263" description="reference joint jerk of joint tool_yaw; URDF joint tool_yaw" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="boom.dddq_ref[1]" valueReference="264" description="reference joint jerk of joint boom_base; URDF joint boom_base" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="boom.dddq_ref[2]" valueReference="265" description="reference joint jerk of joint boom_hinge; URDF joint boom_hinge" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="boom.dddq_ref[3]" valueReference="266" description="reference joint jerk of joint boom_pan; URDF joint boom_pan" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="grapple.ddddq_ref[1]" valueReference="267" description="reference joint snap of joint grapple_shoulder_yaw; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="grapple.ddddq_ref[2]" valueReference="268" description="reference joint snap of joint grapple_shoulder_pitch; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="grapple.ddddq_ref[3]" valueReference="269" description="reference joint snap of joint grapple_elbow; URDF joint grapple_elbow" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="grapple.ddddq_ref[4]" valueReference="270" description="reference joint snap of joint grapple_wrist_roll; URDF joint grapple_wrist_roll" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="tool.ddddq_ref[1]" valueReference="271" description="reference joint snap of joint tool_roll; URDF joint tool_roll" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="tool.ddddq_ref[2]" valueReference="272" description="reference joint snap of joint tool_pitch; URDF joint tool_pitch" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="tool.ddddq_ref[3]" valueReference="273" description="reference joint snap of joint tool_yaw; URDF joint tool_yaw" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="boom.ddddq_ref[1]" valueReference="274" description="reference joint snap of joint boom_base; URDF joint boom_base" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="boom.ddddq_ref[2]" valueReference="275" description="reference joint snap of joint boom_hinge; URDF joint boom_hinge" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="boom.ddddq_ref[3]" valueReference="276" description="reference joint snap of joint boom_pan; URDF joint boom_pan" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="base.quaternion_plan.w" valueReference="277" description="planned base attitude quaternion (base to inertial), w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="base.quaternion_plan.x" valueReference="278" description="planned base attitude quaternion (base to inertial), x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="base.quaternion_plan.y" valueReference="279" description="planned base attitude quaternion (base to inertial), y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="base.quaternion_plan.z" valueReference="280" description="planned base attitude quaternion (base to inertial), z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="base.roll_plan" valueReference="281" description="planned base attitude: roll of the ZYX angles" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="base.pitch_plan" valueReference="282" description="planned base attitude: pitch of the ZYX angles" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="base.theta_plan" valueReference="283" description="planned base attitude: yaw of the ZYX angles" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
