<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Servicer" guid="{b582062d-4d8c-5c13-bbb8-8edd8a537761}" description="Servicing spacecraft with a grapple arm, a tool arm and a camera boom (3D example robot of spacerobot-fmu)" version="0.1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Servicer" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Servicer" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  <LogCategories>
    <Category name="logStatusError" description="Errors: illegal calls, bad arguments, refused values"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusFatal" description="Fatal errors (a panic inside the FMU)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
    <Category name="logModel" description="Model messages: parameter checks, integrator statistics"/>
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
    <ScalarVariable name="grapple.lock[1]" valueReference="0" description="hold this joint rigidly at its start angle; URDF joint grapple_shoulder_yaw" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="grapple.lock[2]" valueReference="1" description="hold this joint rigidly at its start angle; URDF joint grapple_shoulder_pitch" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="grapple.lock[3]" valueReference="2" description="hold this joint rigidly at its start angle; URDF joint grapple_elbow" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="grapple.lock[4]" valueReference="3" description="hold this joint rigidly at its start angle; URDF joint grapple_wrist_roll" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="tool.lock[1]" valueReference="4" description="hold this joint rigidly at its start angle; URDF joint tool_roll" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="tool.lock[2]" valueReference="5" description="hold this joint rigidly at its start angle; URDF joint tool_pitch" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="tool.lock[3]" valueReference="6" description="hold this joint rigidly at its start angle; URDF joint tool_yaw" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="boom.lock[1]" valueReference="7" description="hold this joint rigidly at its start angle; URDF joint boom_base" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="boom.lock[2]" valueReference="8" description="hold this joint rigidly at its start angle; URDF joint boom_hinge" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="boom.lock[3]" valueReference="9" description="hold this joint rigidly at its start angle; URDF joint boom_pan" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="drive" valueReference="0" description="1 = voltage drive (inputs V), 2 = servo drive (inputs q_ref, dq_ref, ddq_ref)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="servo.kp" valueReference="185" description="servo position gain" causality="parameter" variability="fixed">
      <Real unit="1/s2" min="0.0" start="25.0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="servo.kd" valueReference="186" description="servo rate gain" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="servo.kc" valueReference="187" description="servo current-loop bandwidth: V = R i_d + K N dq + L kc (i_d - i)" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="V_max" valueReference="188" description="motor voltage limit (servo drive)" causality="parameter" variability="fixed">
      <Real unit="V" min="0.0" start="48.0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="servo.ref_tol" valueReference="189" description="servo: new references that part from the extrapolation of those in use by at most ref_tol (1 rad + |q_ref|) over 4 ms continue the integrator&apos;s step; 0 = only references held bit for bit do" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="1e-14"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="solver.rtol" valueReference="190" description="relative tolerance of the integrator; 0 = the fmi2SetupExperiment tolerance if defined, else 1e-10" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="solver.atol" valueReference="191" description="absolute tolerance of the integrator (state units)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="1e-12"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="base.x" valueReference="192" description="base CM x (inertial)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="base.y" valueReference="193" description="base CM y (inertial)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="base.z" valueReference="194" description="base CM z (inertial)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="base.roll" valueReference="195" description="base attitude: roll of the ZYX angles" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="base.pitch" valueReference="196" description="base attitude: pitch of the ZYX angles" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="base.theta" valueReference="197" description="base attitude: yaw of the ZYX angles (about z)" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="grapple.q[1]" valueReference="198" description="joint angle (the URDF joint&apos;s coordinate); URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="grapple.q[2]" valueReference="199" description="joint angle (the URDF joint&apos;s coordinate); URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.4"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="grapple.q[3]" valueReference="200" description="joint angle (the URDF joint&apos;s coordinate); URDF joint grapple_elbow" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.1"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="grapple.q[4]" valueReference="201" description="joint angle (the URDF joint&apos;s coordinate); URDF joint grapple_wrist_roll" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="tool.q[1]" valueReference="202" description="joint angle (the URDF joint&apos;s coordinate); URDF joint tool_roll" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="tool.q[2]" valueReference="203" description="joint angle (the URDF joint&apos;s coordinate); URDF joint tool_pitch" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="tool.q[3]" valueReference="204" description="joint angle (the URDF joint&apos;s coordinate); URDF joint tool_yaw" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.3"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="boom.q[1]" valueReference="205" description="joint angle (the URDF joint&apos;s coordinate); URDF joint boom_base" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="boom.q[2]" valueReference="206" description="joint angle (the URDF joint&apos;s coordinate); URDF joint boom_hinge" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="boom.q[3]" valueReference="207" description="joint angle (the URDF joint&apos;s coordinate); URDF joint boom_pan" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="grapple.dq[1]" valueReference="208" description="joint rate; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="grapple.dq[2]" valueReference="209" description="joint rate; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="grapple.dq[3]" valueReference="210" description="joint rate; URDF joint grapple_elbow" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="grapple.dq[4]" valueReference="211" description="joint rate; URDF joint grapple_wrist_roll" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="tool.dq[1]" valueReference="212" description="joint rate; URDF joint tool_roll" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="tool.dq[2]" valueReference="213" description="joint rate; URDF joint tool_pitch" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="tool.dq[3]" valueReference="214" description="joint rate; URDF joint tool_yaw" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="boom.dq[1]" valueReference="215" description="joint rate; URDF joint boom_base" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="boom.dq[2]" valueReference="216" description="joint rate; URDF joint boom_hinge" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="boom.dq[3]" valueReference="217" description="joint rate; URDF joint boom_pan" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="grapple.V[1]" valueReference="218" description="motor voltage (voltage drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="grapple.V[2]" valueReference="219" description="motor voltage (voltage drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="grapple.V[3]" valueReference="220" description="motor voltage (voltage drive); URDF joint grapple_elbow" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="grapple.V[4]" valueReference="221" description="motor voltage (voltage drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="tool.V[1]" valueReference="222" description="motor voltage (voltage drive); URDF joint tool_roll" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="tool.V[2]" valueReference="223" description="motor voltage (voltage drive); URDF joint tool_pitch" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="tool.V[3]" valueReference="224" description="motor voltage (voltage drive); URDF joint tool_yaw" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="boom.V[1]" valueReference="225" description="motor voltage (voltage drive); URDF joint boom_base" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="boom.V[2]" valueReference="226" description="motor voltage (voltage drive); URDF joint boom_hinge" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="boom.V[3]" valueReference="227" description="motor voltage (voltage drive); URDF joint boom_pan" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="grapple.q_ref[1]" valueReference="228" description="reference joint angle (servo drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="grapple.q_ref[2]" valueReference="229" description="reference joint angle (servo drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-0.4"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="grapple.q_ref[3]" valueReference="230" description="reference joint angle (servo drive); URDF joint grapple_elbow" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="1.1"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="grapple.q_ref[4]" valueReference="231" description="reference joint angle (servo drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="tool.q_ref[1]" valueReference="232" description="reference joint angle (servo drive); URDF joint tool_roll" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="tool.q_ref[2]" valueReference="233" description="reference joint angle (servo drive); URDF joint tool_pitch" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.6"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="tool.q_ref[3]" valueReference="234" description="reference joint angle (servo drive); URDF joint tool_yaw" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-0.3"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="boom.q_ref[1]" valueReference="235" description="reference joint angle (servo drive); URDF joint boom_base" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="boom.q_ref[2]" valueReference="236" description="reference joint angle (servo drive); URDF joint boom_hinge" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.2"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="boom.q_ref[3]" valueReference="237" description="reference joint angle (servo drive); URDF joint boom_pan" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="grapple.dq_ref[1]" valueReference="238" description="reference joint rate (servo drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="grapple.dq_ref[2]" valueReference="239" description="reference joint rate (servo drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="grapple.dq_ref[3]" valueReference="240" description="reference joint rate (servo drive); URDF joint grapple_elbow" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="grapple.dq_ref[4]" valueReference="241" description="reference joint rate (servo drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="tool.dq_ref[1]" valueReference="242" description="reference joint rate (servo drive); URDF joint tool_roll" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="tool.dq_ref[2]" valueReference="243" description="reference joint rate (servo drive); URDF joint tool_pitch" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="tool.dq_ref[3]" valueReference="244" description="reference joint rate (servo drive); URDF joint tool_yaw" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="boom.dq_ref[1]" valueReference="245" description="reference joint rate (servo drive); URDF joint boom_base" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="boom.dq_ref[2]" valueReference="246" description="reference joint rate (servo drive); URDF joint boom_hinge" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="boom.dq_ref[3]" valueReference="247" description="reference joint rate (servo drive); URDF joint boom_pan" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="grapple.ddq_ref[1]" valueReference="248" description="reference joint acceleration (servo drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="grapple.ddq_ref[2]" valueReference="249" description="reference joint acceleration (servo drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="grapple.ddq_ref[3]" valueReference="250" description="reference joint acceleration (servo drive); URDF joint grapple_elbow" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="grapple.ddq_ref[4]" valueReference="251" description="reference joint acceleration (servo drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="tool.ddq_ref[1]" valueReference="252" description="reference joint acceleration (servo drive); URDF joint tool_roll" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="tool.ddq_ref[2]" valueReference="253" description="reference joint acceleration (servo drive); URDF joint tool_pitch" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="tool.ddq_ref[3]" valueReference="254" description="reference joint acceleration (servo drive); URDF joint tool_yaw" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="boom.ddq_ref[1]" valueReference="255" description="reference joint acceleration (servo drive); URDF joint boom_base" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="boom.ddq_ref[2]" valueReference="256" description="reference joint acceleration (servo drive); URDF joint boom_hinge" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="boom.ddq_ref[3]" valueReference="257" description="reference joint acceleration (servo drive); URDF joint boom_pan" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="grapple.dddq_ref[1]" valueReference="258" description="reference joint jerk (servo drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="grapple.dddq_ref[2]" valueReference="259" description="reference joint jerk (servo drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="grapple.dddq_ref[3]" valueReference="260" description="reference joint jerk (servo drive); URDF joint grapple_elbow" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="grapple.dddq_ref[4]" valueReference="261" description="reference joint jerk (servo drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="tool.dddq_ref[1]" valueReference="262" description="reference joint jerk (servo drive); URDF joint tool_roll" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="tool.dddq_ref[2]" valueReference="263" description="reference joint jerk (servo drive); URDF joint tool_pitch" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="tool.dddq_ref[3]" valueReference="264" description="reference joint jerk (servo drive); URDF joint tool_yaw" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="boom.dddq_ref[1]" valueReference="265" description="reference joint jerk (servo drive); URDF joint boom_base" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="boom.dddq_ref[2]" valueReference="266" description="reference joint jerk (servo drive); URDF joint boom_hinge" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="boom.dddq_ref[3]" valueReference="267" description="reference joint jerk (servo drive); URDF joint boom_pan" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="grapple.ddddq_ref[1]" valueReference="268" description="reference joint snap (servo drive); URDF joint grapple_shoulder_yaw" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="grapple.ddddq_ref[2]" valueReference="269" description="reference joint snap (servo drive); URDF joint grapple_shoulder_pitch" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="grapple.ddddq_ref[3]" valueReference="270" description="reference joint snap (servo drive); URDF joint grapple_elbow" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="grapple.ddddq_ref[4]" valueReference="271" description="reference joint snap (servo drive); URDF joint grapple_wrist_roll" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="tool.ddddq_ref[1]" valueReference="272" description="reference joint snap (servo drive); URDF joint tool_roll" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="tool.ddddq_ref[2]" valueReference="273" description="reference joint snap (servo drive); URDF joint tool_pitch" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="tool.ddddq_ref[3]" valueReference="274" description="reference joint snap (servo drive); URDF joint tool_yaw" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="boom.ddddq_ref[1]" valueReference="275" description="reference joint snap (servo drive); URDF joint boom_base" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="boom.ddddq_ref[2]" valueReference="276" description="reference joint snap (servo drive); URDF joint boom_hinge" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="boom.ddddq_ref[3]" valueReference="277" description="reference joint snap (servo drive); URDF joint boom_pan" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="base.quaternion.w" valueReference="278" description="base attitude quaternion (base to inertial), w" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="base.quaternion.x" valueReference="279" description="base attitude quaternion, x" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="base.quaternion.y" valueReference="280" description="base attitude quaternion, y" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="base.quaternion.z" valueReference="281" description="base attitude quaternion, z" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="base.omega.x" valueReference="282" description="base angular velocity (inertial) x" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="base.omega.y" valueReference="283" description="base angular velocity (inertial) y" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="base.omega.z" valueReference="284" description="base angular velocity (inertial) z" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="system.cm.x" valueReference="285" description="system CM x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="system.cm.y" valueReference="286" description="system CM y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="system.cm.z" valueReference="287" description="system CM z" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="system.p.x" valueReference="288" description="linear momentum x" causality="output" variability="continuous">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="system.p.y" valueReference="289" description="linear momentum y" causality="output" variability="continuous">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="system.p.z" valueReference="290" description="linear momentum z" causality="output" variability="continuous">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="system.L.x" valueReference="291" description="angular momentum about the system CM, rotors included, x" causality="output" variability="continuous">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="system.L.y" valueReference="292" description="angular momentum about the system CM, y" causality="output" variability="continuous">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="system.L.z" valueReference="293" description="angular momentum about the system CM, z" causality="output" variability="continuous">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="system.energy" valueReference="294" description="kinetic energy, rotors included" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="grapple.current[1]" valueReference="295" description="armature current; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="grapple.current[2]" valueReference="296" description="armature current; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="grapple.current[3]" valueReference="297" description="armature current; URDF joint grapple_elbow" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="grapple.current[4]" valueReference="298" description="armature current; URDF joint grapple_wrist_roll" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="tool.current[1]" valueReference="299" description="armature current; URDF joint tool_roll" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="tool.current[2]" valueReference="300" description="armature current; URDF joint tool_pitch" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="tool.current[3]" valueReference="301" description="armature current; URDF joint tool_yaw" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="boom.current[1]" valueReference="302" description="armature current; URDF joint boom_base" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="boom.current[2]" valueReference="303" description="armature current; URDF joint boom_hinge" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="boom.current[3]" valueReference="304" description="armature current; URDF joint boom_pan" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="grapple.torque[1]" valueReference="305" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint grapple_shoulder_yaw" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="grapple.torque[2]" valueReference="306" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint grapple_shoulder_pitch" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="grapple.torque[3]" valueReference="307" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint grapple_elbow" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="grapple.torque[4]" valueReference="308" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint grapple_wrist_roll" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="tool.torque[1]" valueReference="309" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint tool_roll" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="tool.torque[2]" valueReference="310" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint tool_pitch" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="tool.torque[3]" valueReference="311" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint tool_yaw" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="boom.torque[1]" valueReference="312" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint boom_base" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="boom.torque[2]" valueReference="313" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint boom_hinge" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="boom.torque[3]" valueReference="314" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint boom_pan" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="grapple.voltage[1]" valueReference="315" description="voltage applied to the motor; URDF joint grapple_shoulder_yaw" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="grapple.voltage[2]" valueReference="316" description="voltage applied to the motor; URDF joint grapple_shoulder_pitch" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="grapple.voltage[3]" valueReference="317" description="voltage applied to the motor; URDF joint grapple_elbow" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="grapple.voltage[4]" valueReference="318" description="voltage applied to the motor; URDF joint grapple_wrist_roll" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="tool.voltage[1]" valueReference="319" description="voltage applied to the motor; URDF joint tool_roll" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="tool.voltage[2]" valueReference="320" description="voltage applied to the motor; URDF joint tool_pitch" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="tool.voltage[3]" valueReference="321" description="voltage applied to the motor; URDF joint tool_yaw" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="boom.voltage[1]" valueReference="322" description="voltage applied to the motor; URDF joint boom_base" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="boom.voltage[2]" valueReference="323" description="voltage applied to the motor; URDF joint boom_hinge" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="boom.voltage[3]" valueReference="324" description="voltage applied to the motor; URDF joint boom_pan" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="grapple.tip.x" valueReference="325" description="tip (the arm&apos;s end point) x, inertial" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="grapple.tip.y" valueReference="326" description="tip y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="grapple.tip.z" valueReference="327" description="tip z" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="grapple.tip.vx" valueReference="328" description="tip velocity x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="grapple.tip.vy" valueReference="329" description="tip velocity y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="grapple.tip.vz" valueReference="330" description="tip velocity z" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="tool.tip.x" valueReference="331" description="tip (the arm&apos;s end point) x, inertial" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="tool.tip.y" valueReference="332" description="tip y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="tool.tip.z" valueReference="333" description="tip z" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="tool.tip.vx" valueReference="334" description="tip velocity x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="tool.tip.vy" valueReference="335" description="tip velocity y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="tool.tip.vz" valueReference="336" description="tip velocity z" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="boom.tip.x" valueReference="337" description="tip (the arm&apos;s end point) x, inertial" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="boom.tip.y" valueReference="338" description="tip y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="boom.tip.z" valueReference="339" description="tip z" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="boom.tip.vx" valueReference="340" description="tip velocity x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="boom.tip.vy" valueReference="341" description="tip velocity y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="boom.tip.vz" valueReference="342" description="tip velocity z" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="base.attitude.w" valueReference="343" description="base attitude quaternion (base to inertial) as integrated, w (the outputs use it normalized)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="base.attitude.x" valueReference="344" description="base attitude quaternion as integrated, x" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="base.attitude.y" valueReference="345" description="base attitude quaternion as integrated, y" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="base.attitude.z" valueReference="346" description="base attitude quaternion as integrated, z" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="base.body.omega.x" valueReference="347" description="base angular velocity in the base frame, x" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="base.body.omega.y" valueReference="348" description="base angular velocity in the base frame, y" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="base.body.omega.z" valueReference="349" description="base angular velocity in the base frame, z" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="base.body.v.x" valueReference="350" description="velocity of the base CM in the base frame, x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="base.body.v.y" valueReference="351" description="velocity of the base CM in the base frame, y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="base.body.v.z" valueReference="352" description="velocity of the base CM in the base frame, z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="der(base.x)" valueReference="353" description="time derivative of base.x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="204" unit="m/s"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="der(base.y)" valueReference="354" description="time derivative of base.y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="205" unit="m/s"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="der(base.z)" valueReference="355" description="time derivative of base.z" causality="local" variability="continuous" initial="calculated">
      <Real derivative="206" unit="m/s"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="der(base.attitude.w)" valueReference="356" description="time derivative of base.attitude.w" causality="local" variability="continuous" initial="calculated">
      <Real derivative="355" unit="1/s"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="der(base.attitude.x)" valueReference="357" description="time derivative of base.attitude.x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="356" unit="1/s"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="der(base.attitude.y)" valueReference="358" description="time derivative of base.attitude.y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="357" unit="1/s"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="der(base.attitude.z)" valueReference="359" description="time derivative of base.attitude.z" causality="local" variability="continuous" initial="calculated">
      <Real derivative="358" unit="1/s"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="der(base.body.omega.x)" valueReference="360" description="time derivative of base.body.omega.x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="359" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="der(base.body.omega.y)" valueReference="361" description="time derivative of base.body.omega.y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="360" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="der(base.body.omega.z)" valueReference="362" description="time derivative of base.body.omega.z" causality="local" variability="continuous" initial="calculated">
      <Real derivative="361" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="der(base.body.v.x)" valueReference="363" description="time derivative of base.body.v.x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="362" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="der(base.body.v.y)" valueReference="364" description="time derivative of base.body.v.y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="363" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="der(base.body.v.z)" valueReference="365" description="time derivative of base.body.v.z" causality="local" variability="continuous" initial="calculated">
      <Real derivative="364" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="der(grapple.q[1])" valueReference="366" description="time derivative of grapple.q[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="210" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="der(grapple.q[2])" valueReference="367" description="time derivative of grapple.q[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="211" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="der(grapple.q[3])" valueReference="368" description="time derivative of grapple.q[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="212" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="der(grapple.q[4])" valueReference="369" description="time derivative of grapple.q[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="213" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="der(tool.q[1])" valueReference="370" description="time derivative of tool.q[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="214" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="der(tool.q[2])" valueReference="371" description="time derivative of tool.q[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="215" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="der(tool.q[3])" valueReference="372" description="time derivative of tool.q[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="216" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="der(boom.q[1])" valueReference="373" description="time derivative of boom.q[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="217" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="der(boom.q[2])" valueReference="374" description="time derivative of boom.q[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="218" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="der(boom.q[3])" valueReference="375" description="time derivative of boom.q[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="219" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="der(grapple.dq[1])" valueReference="376" description="time derivative of grapple.dq[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="220" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="der(grapple.dq[2])" valueReference="377" description="time derivative of grapple.dq[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="221" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="der(grapple.dq[3])" valueReference="378" description="time derivative of grapple.dq[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="222" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="der(grapple.dq[4])" valueReference="379" description="time derivative of grapple.dq[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="223" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="der(tool.dq[1])" valueReference="380" description="time derivative of tool.dq[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="224" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="der(tool.dq[2])" valueReference="381" description="time derivative of tool.dq[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="225" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="der(tool.dq[3])" valueReference="382" description="time derivative of tool.dq[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="226" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="der(boom.dq[1])" valueReference="383" description="time derivative of boom.dq[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="227" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="der(boom.dq[2])" valueReference="384" description="time derivative of boom.dq[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="228" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="der(boom.dq[3])" valueReference="385" description="time derivative of boom.dq[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="229" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="der(grapple.current[1])" valueReference="386" description="time derivative of grapple.current[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="307" unit="A/s"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="der(grapple.current[2])" valueReference="387" description="time derivative of grapple.current[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="308" unit="A/s"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="der(grapple.current[3])" valueReference="388" description="time derivative of grapple.current[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="309" unit="A/s"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="der(grapple.current[4])" valueReference="389" description="time derivative of grapple.current[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="310" unit="A/s"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="der(tool.current[1])" valueReference="390" description="time derivative of tool.current[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="311" unit="A/s"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="der(tool.current[2])" valueReference="391" description="time derivative of tool.current[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="312" unit="A/s"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="der(tool.current[3])" valueReference="392" description="time derivative of tool.current[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="313" unit="A/s"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="der(boom.current[1])" valueReference="393" description="time derivative of boom.current[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="314" unit="A/s"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="der(boom.current[2])" valueReference="394" description="time derivative of boom.current[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="315" unit="A/s"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="der(boom.current[3])" valueReference="395" description="time derivative of boom.current[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="316" unit="A/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="204" dependencies="204"/>
      <Unknown index="205" dependencies="205"/>
      <Unknown index="206" dependencies="206"/>
      <Unknown index="207" dependencies="355 356 357 358"/>
      <Unknown index="208" dependencies="355 356 357 358"/>
      <Unknown index="209" dependencies="355 356 357 358"/>
      <Unknown index="210" dependencies="210"/>
      <Unknown index="211" dependencies="211"/>
      <Unknown index="212" dependencies="212"/>
      <Unknown index="213" dependencies="213"/>
      <Unknown index="214" dependencies="214"/>
      <Unknown index="215" dependencies="215"/>
      <Unknown index="216" dependencies="216"/>
      <Unknown index="217" dependencies="217"/>
      <Unknown index="218" dependencies="218"/>
      <Unknown index="219" dependencies="219"/>
      <Unknown index="220" dependencies="220"/>
      <Unknown index="221" dependencies="221"/>
      <Unknown index="222" dependencies="222"/>
      <Unknown index="223" dependencies="223"/>
      <Unknown index="224" dependencies="224"/>
      <Unknown index="225" dependencies="225"/>
      <Unknown index="226" dependencies="226"/>
      <Unknown index="227" dependencies="227"/>
      <Unknown index="228" dependencies="228"/>
      <Unknown index="229" dependencies="229"/>
      <Unknown index="290" dependencies="355 356 357 358"/>
      <Unknown index="291" dependencies="355 356 357 358"/>
      <Unknown index="292" dependencies="355 356 357 358"/>
      <Unknown index="293" dependencies="355 356 357 358"/>
      <Unknown index="294" dependencies="355 356 357 358 359 360 361"/>
      <Unknown index="295" dependencies="355 356 357 358 359 360 361"/>
      <Unknown index="296" dependencies="355 356 357 358 359 360 361"/>
      <Unknown index="297" dependencies="204 210 211 212 213 214 215 216 217 218 219 355 356 357 358"/>
      <Unknown index="298" dependencies="205 210 211 212 213 214 215 216 217 218 219 355 356 357 358"/>
      <Unknown index="299" dependencies="206 210 211 212 213 214 215 216 217 218 219 355 356 357 358"/>
      <Unknown index="300" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="301" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="302" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="303" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361"/>
      <Unknown index="304" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361"/>
      <Unknown index="305" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 355 356 357 358 359 360 361"/>
      <Unknown index="306" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 359 360 361 362 363 364"/>
      <Unknown index="307" dependencies="307"/>
      <Unknown index="308" dependencies="308"/>
      <Unknown index="309" dependencies="309"/>
      <Unknown index="310" dependencies="310"/>
      <Unknown index="311" dependencies="311"/>
      <Unknown index="312" dependencies="312"/>
      <Unknown index="313" dependencies="313"/>
      <Unknown index="314" dependencies="314"/>
      <Unknown index="315" dependencies="315"/>
      <Unknown index="316" dependencies="316"/>
      <Unknown index="317" dependencies="220 307"/>
      <Unknown index="318" dependencies="221 308"/>
      <Unknown index="319" dependencies="222 309"/>
      <Unknown index="320" dependencies="223 310"/>
      <Unknown index="321" dependencies="224 311"/>
      <Unknown index="322" dependencies="225 312"/>
      <Unknown index="323" dependencies="226 313"/>
      <Unknown index="324" dependencies="227 314"/>
      <Unknown index="325" dependencies="228 315"/>
      <Unknown index="326" dependencies="229 316"/>
      <Unknown index="327" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 307"/>
      <Unknown index="328" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 231 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 308"/>
      <Unknown index="329" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 232 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 309"/>
      <Unknown index="330" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 233 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 310"/>
      <Unknown index="331" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 234 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 311"/>
      <Unknown index="332" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 235 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 312"/>
      <Unknown index="333" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 236 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 313"/>
      <Unknown index="334" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 237 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 314"/>
      <Unknown index="335" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 238 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 315"/>
      <Unknown index="336" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 316"/>
      <Unknown index="337" dependencies="204 210 211 212 355 356 357 358"/>
      <Unknown index="338" dependencies="205 210 211 212 355 356 357 358"/>
      <Unknown index="339" dependencies="206 210 211 212 355 356 357 358"/>
      <Unknown index="340" dependencies="210 211 212 220 221 222 223 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="341" dependencies="210 211 212 220 221 222 223 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="342" dependencies="210 211 212 220 221 222 223 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="343" dependencies="204 214 215 216 355 356 357 358"/>
      <Unknown index="344" dependencies="205 214 215 216 355 356 357 358"/>
      <Unknown index="345" dependencies="206 214 215 216 355 356 357 358"/>
      <Unknown index="346" dependencies="214 215 216 224 225 226 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="347" dependencies="214 215 216 224 225 226 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="348" dependencies="214 215 216 224 225 226 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="349" dependencies="204 217 218 219 355 356 357 358"/>
      <Unknown index="350" dependencies="205 217 218 219 355 356 357 358"/>
      <Unknown index="351" dependencies="206 217 218 219 355 356 357 358"/>
      <Unknown index="352" dependencies="217 218 219 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="353" dependencies="217 218 219 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
      <Unknown index="354" dependencies="217 218 219 227 228 229 355 356 357 358 359 360 361 362 363 364"/>
    </Outputs>
    <Derivatives>
      <Unknown index="365" dependencies="355 356 357 358 362 363 364"/>
      <Unknown index="366" dependencies="355 356 357 358 362 363 364"/>
      <Unknown index="367" dependencies="355 356 357 358 362 363 364"/>
      <Unknown index="368" dependencies="355 356 357 358 359 360 361"/>
      <Unknown index="369" dependencies="355 356 357 358 359 360 361"/>
      <Unknown index="370" dependencies="355 356 357 358 359 360 361"/>
      <Unknown index="371" dependencies="355 356 357 358 359 360 361"/>
      <Unknown index="372" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="373" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="374" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="375" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="376" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="377" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="378" dependencies="220"/>
      <Unknown index="379" dependencies="221"/>
      <Unknown index="380" dependencies="222"/>
      <Unknown index="381" dependencies="223"/>
      <Unknown index="382" dependencies="224"/>
      <Unknown index="383" dependencies="225"/>
      <Unknown index="384" dependencies="226"/>
      <Unknown index="385" dependencies="227"/>
      <Unknown index="386" dependencies="228"/>
      <Unknown index="387" dependencies="229"/>
      <Unknown index="388" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="389" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="390" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="391" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="392" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="393" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="394" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="395" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="396" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="397" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 307 308 309 310 311 312 313 314 315 316 359 360 361 362 363 364"/>
      <Unknown index="398" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 307"/>
      <Unknown index="399" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 231 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 308"/>
      <Unknown index="400" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 232 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 309"/>
      <Unknown index="401" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 233 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 310"/>
      <Unknown index="402" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 234 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 311"/>
      <Unknown index="403" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 235 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 312"/>
      <Unknown index="404" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 236 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 313"/>
      <Unknown index="405" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 237 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 314"/>
      <Unknown index="406" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 238 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 315"/>
      <Unknown index="407" dependencies="210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 316"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
