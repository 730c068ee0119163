<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SpaceRobot" guid="{0a9afef9-07e6-5d5e-b091-0b9402359851}" description="Free-floating dual-arm space robot (Rathee &amp; Pathak 2015, Table 2) driven by armature-controlled DC motors (eq. 26, Table 1)" version="0.1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="SpaceRobot" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="SpaceRobot" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-10" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="base.m" valueReference="0" description="base mass" causality="parameter" variability="fixed">
      <Real unit="kg" start="4.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="base.I.xx" valueReference="1" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.4"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="base.I.yy" valueReference="2" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.4"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="base.I.zz" valueReference="3" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.4"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="mission.m[1]" valueReference="4" description="link mass; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="kg" start="0.2942"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="mission.a[1]" valueReference="5" description="link length: x of the next joint (or the tip) in the link frame; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="mission.l[1]" valueReference="6" description="x of the link CM in the link frame (distance from its proximal joint); URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="mission.I[1]" valueReference="7" description="link moment of inertia about its CM about the joint axis; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.03"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="mission.m[2]" valueReference="8" description="link mass; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="kg" start="0.2942"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="mission.a[2]" valueReference="9" description="link length: x of the next joint (or the tip) in the link frame; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="mission.l[2]" valueReference="10" description="x of the link CM in the link frame (distance from its proximal joint); URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="m" start="0.15"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="mission.I[2]" valueReference="11" description="link moment of inertia about its CM about the joint axis; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.02"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="balance.m[1]" valueReference="12" description="link mass; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="kg" start="0.2942"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="balance.a[1]" valueReference="13" description="link length: x of the next joint (or the tip) in the link frame; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="m" start="0.4"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="balance.l[1]" valueReference="14" description="x of the link CM in the link frame (distance from its proximal joint); URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="balance.I[1]" valueReference="15" description="link moment of inertia about its CM about the joint axis; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.03"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="balance.m[2]" valueReference="16" description="link mass; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="kg" start="0.2942"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="balance.a[2]" valueReference="17" description="link length: x of the next joint (or the tip) in the link frame; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="balance.l[2]" valueReference="18" description="x of the link CM in the link frame (distance from its proximal joint); URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="m" start="0.15"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="balance.I[2]" valueReference="19" description="link moment of inertia about its CM about the joint axis; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.02"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="mission.mount.x" valueReference="20" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="mission.mount.y" valueReference="21" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="balance.mount.x" valueReference="22" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.5"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="balance.mount.y" valueReference="23" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="mission.motor.J[1]" valueReference="24" description="rotor moment of inertia about its axis; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="mission.motor.b[1]" valueReference="25" description="viscous friction on the rotor; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0001"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="mission.motor.K[1]" valueReference="26" description="torque constant = back-EMF constant; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.01"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="mission.motor.R[1]" valueReference="27" description="armature resistance; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="0.1"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="mission.motor.L[1]" valueReference="28" description="armature inductance; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="H" start="0.5"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="mission.motor.N[1]" valueReference="29" description="gear ratio: rotor rate / joint rate; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="mission.motor.J[2]" valueReference="30" description="rotor moment of inertia about its axis; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="mission.motor.b[2]" valueReference="31" description="viscous friction on the rotor; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0001"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="mission.motor.K[2]" valueReference="32" description="torque constant = back-EMF constant; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.01"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="mission.motor.R[2]" valueReference="33" description="armature resistance; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="0.1"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="mission.motor.L[2]" valueReference="34" description="armature inductance; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="H" start="0.5"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="mission.motor.N[2]" valueReference="35" description="gear ratio: rotor rate / joint rate; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="balance.motor.J[1]" valueReference="36" description="rotor moment of inertia about its axis; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="balance.motor.b[1]" valueReference="37" description="viscous friction on the rotor; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0001"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="balance.motor.K[1]" valueReference="38" description="torque constant = back-EMF constant; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.01"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="balance.motor.R[1]" valueReference="39" description="armature resistance; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="0.1"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="balance.motor.L[1]" valueReference="40" description="armature inductance; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="H" start="0.5"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="balance.motor.N[1]" valueReference="41" description="gear ratio: rotor rate / joint rate; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="balance.motor.J[2]" valueReference="42" description="rotor moment of inertia about its axis; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="balance.motor.b[2]" valueReference="43" description="viscous friction on the rotor; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0001"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="balance.motor.K[2]" valueReference="44" description="torque constant = back-EMF constant; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.01"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="balance.motor.R[2]" valueReference="45" description="armature resistance; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="0.1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="balance.motor.L[2]" valueReference="46" description="armature inductance; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="H" start="0.5"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="balance.motor.N[2]" valueReference="47" description="gear ratio: rotor rate / joint rate; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="mission.lock[1]" valueReference="0" description="hold this joint rigidly at its start angle; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="mission.lock[2]" valueReference="1" description="hold this joint rigidly at its start angle; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="balance.lock[1]" valueReference="2" description="hold this joint rigidly at its start angle; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="balance.lock[2]" valueReference="3" description="hold this joint rigidly at its start angle; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="drive" valueReference="0" description="1 = voltage drive (inputs V), 2 = servo drive (inputs q_ref, dq_ref, ddq_ref)" causality="parameter" variability="fixed">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="servo.kp" valueReference="48" description="servo position gain" causality="parameter" variability="fixed">
      <Real unit="1/s2" min="0.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="servo.kd" valueReference="49" description="servo rate gain" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.0" start="20.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="servo.kc" valueReference="50" description="servo current-loop bandwidth: V = R i_d + K N dq + L kc (i_d - i)" causality="parameter" variability="fixed">
      <Real unit="1/s" min="0.0" start="200.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="V_max" valueReference="51" description="motor voltage limit (servo drive)" causality="parameter" variability="fixed">
      <Real unit="V" min="0.0" start="24.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="servo.ref_tol" valueReference="52" description="servo: new references that part from the extrapolation of those in use by at most ref_tol (1 rad + |q_ref|) over 4 ms continue the integrator&apos;s step; 0 = only references held bit for bit do" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="1e-14"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="solver.rtol" valueReference="53" description="relative tolerance of the integrator; 0 = the fmi2SetupExperiment tolerance if defined, else 1e-10" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="solver.atol" valueReference="54" description="absolute tolerance of the integrator (state units)" causality="parameter" variability="fixed">
      <Real unit="1" min="0.0" start="1e-12"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="base.x" valueReference="55" description="base CM x (inertial)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="base.y" valueReference="56" description="base CM y (inertial)" causality="output" variability="continuous" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="base.theta" valueReference="57" description="base attitude about z" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="mission.q[1]" valueReference="58" description="joint angle: link 1 to the base x axis, link 2 to link 1 (the URDF joint&apos;s coordinate); URDF joint mission_shoulder" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="mission.q[2]" valueReference="59" description="joint angle: link 1 to the base x axis, link 2 to link 1 (the URDF joint&apos;s coordinate); URDF joint mission_elbow" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="balance.q[1]" valueReference="60" description="joint angle: link 1 to the base x axis, link 2 to link 1 (the URDF joint&apos;s coordinate); URDF joint balance_shoulder" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="balance.q[2]" valueReference="61" description="joint angle: link 1 to the base x axis, link 2 to link 1 (the URDF joint&apos;s coordinate); URDF joint balance_elbow" causality="output" variability="continuous" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.5235987755982988"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="mission.dq[1]" valueReference="62" description="joint rate; URDF joint mission_shoulder" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="mission.dq[2]" valueReference="63" description="joint rate; URDF joint mission_elbow" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="balance.dq[1]" valueReference="64" description="joint rate; URDF joint balance_shoulder" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="balance.dq[2]" valueReference="65" description="joint rate; URDF joint balance_elbow" causality="output" variability="continuous" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="mission.V[1]" valueReference="66" description="motor voltage (voltage drive); URDF joint mission_shoulder" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="mission.V[2]" valueReference="67" description="motor voltage (voltage drive); URDF joint mission_elbow" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="balance.V[1]" valueReference="68" description="motor voltage (voltage drive); URDF joint balance_shoulder" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="balance.V[2]" valueReference="69" description="motor voltage (voltage drive); URDF joint balance_elbow" causality="input" variability="continuous">
      <Real unit="V" start="0.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="mission.q_ref[1]" valueReference="70" description="reference joint angle (servo drive); URDF joint mission_shoulder" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="mission.q_ref[2]" valueReference="71" description="reference joint angle (servo drive); URDF joint mission_elbow" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="balance.q_ref[1]" valueReference="72" description="reference joint angle (servo drive); URDF joint balance_shoulder" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="balance.q_ref[2]" valueReference="73" description="reference joint angle (servo drive); URDF joint balance_elbow" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="-0.5235987755982988"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="mission.dq_ref[1]" valueReference="74" description="reference joint rate (servo drive); URDF joint mission_shoulder" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="mission.dq_ref[2]" valueReference="75" description="reference joint rate (servo drive); URDF joint mission_elbow" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="balance.dq_ref[1]" valueReference="76" description="reference joint rate (servo drive); URDF joint balance_shoulder" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="balance.dq_ref[2]" valueReference="77" description="reference joint rate (servo drive); URDF joint balance_elbow" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="mission.ddq_ref[1]" valueReference="78" description="reference joint acceleration (servo drive); URDF joint mission_shoulder" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="mission.ddq_ref[2]" valueReference="79" description="reference joint acceleration (servo drive); URDF joint mission_elbow" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="balance.ddq_ref[1]" valueReference="80" description="reference joint acceleration (servo drive); URDF joint balance_shoulder" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="balance.ddq_ref[2]" valueReference="81" description="reference joint acceleration (servo drive); URDF joint balance_elbow" causality="input" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2" start="0.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="mission.dddq_ref[1]" valueReference="82" description="reference joint jerk (servo drive); URDF joint mission_shoulder" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="mission.dddq_ref[2]" valueReference="83" description="reference joint jerk (servo drive); URDF joint mission_elbow" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="balance.dddq_ref[1]" valueReference="84" description="reference joint jerk (servo drive); URDF joint balance_shoulder" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="balance.dddq_ref[2]" valueReference="85" description="reference joint jerk (servo drive); URDF joint balance_elbow" causality="input" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3" start="0.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="mission.ddddq_ref[1]" valueReference="86" description="reference joint snap (servo drive); URDF joint mission_shoulder" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="mission.ddddq_ref[2]" valueReference="87" description="reference joint snap (servo drive); URDF joint mission_elbow" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="balance.ddddq_ref[1]" valueReference="88" description="reference joint snap (servo drive); URDF joint balance_shoulder" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="balance.ddddq_ref[2]" valueReference="89" description="reference joint snap (servo drive); URDF joint balance_elbow" causality="input" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4" start="0.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="base.z" valueReference="90" description="base CM z (inertial)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="base.omega" valueReference="91" description="base angular rate about z" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="system.cm.x" valueReference="92" description="system CM x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="system.cm.y" valueReference="93" description="system CM y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="system.p.x" valueReference="94" description="linear momentum x" causality="output" variability="continuous">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="system.p.y" valueReference="95" description="linear momentum y" causality="output" variability="continuous">
      <Real unit="kg.m/s"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="system.L.z" valueReference="96" description="angular momentum about the system CM, rotors included, z" causality="output" variability="continuous">
      <Real unit="kg.m2/s"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="system.energy" valueReference="97" description="kinetic energy, rotors included" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="mission.theta[1]" valueReference="98" description="absolute link angle from the inertial x axis; URDF joint mission_shoulder" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="mission.theta[2]" valueReference="99" description="absolute link angle from the inertial x axis; URDF joint mission_elbow" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="balance.theta[1]" valueReference="100" description="absolute link angle from the inertial x axis; URDF joint balance_shoulder" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="balance.theta[2]" valueReference="101" description="absolute link angle from the inertial x axis; URDF joint balance_elbow" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="mission.current[1]" valueReference="102" description="armature current; URDF joint mission_shoulder" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="mission.current[2]" valueReference="103" description="armature current; URDF joint mission_elbow" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="balance.current[1]" valueReference="104" description="armature current; URDF joint balance_shoulder" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="balance.current[2]" valueReference="105" description="armature current; URDF joint balance_elbow" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="mission.torque[1]" valueReference="106" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint mission_shoulder" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="mission.torque[2]" valueReference="107" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint mission_elbow" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="balance.torque[1]" valueReference="108" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint balance_shoulder" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="balance.torque[2]" valueReference="109" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint balance_elbow" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="mission.voltage[1]" valueReference="110" description="voltage applied to the motor; URDF joint mission_shoulder" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="mission.voltage[2]" valueReference="111" description="voltage applied to the motor; URDF joint mission_elbow" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="balance.voltage[1]" valueReference="112" description="voltage applied to the motor; URDF joint balance_shoulder" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="balance.voltage[2]" valueReference="113" description="voltage applied to the motor; URDF joint balance_elbow" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="mission.tip.x" valueReference="114" description="tip (distal end of the last link) x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="mission.tip.y" valueReference="115" description="tip y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="mission.tip.vx" valueReference="116" description="tip velocity x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="mission.tip.vy" valueReference="117" description="tip velocity y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="balance.tip.x" valueReference="118" description="tip (distal end of the last link) x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="balance.tip.y" valueReference="119" description="tip y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="balance.tip.vx" valueReference="120" description="tip velocity x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="balance.tip.vy" valueReference="121" description="tip velocity y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="base.attitude.w" valueReference="122" description="base attitude quaternion (base to inertial) as integrated, w (the outputs use it normalized)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="base.attitude.x" valueReference="123" description="base attitude quaternion as integrated, x" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="base.attitude.y" valueReference="124" description="base attitude quaternion as integrated, y" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="base.attitude.z" valueReference="125" description="base attitude quaternion as integrated, z" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="base.body.omega.x" valueReference="126" description="base angular velocity in the base frame, x" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="base.body.omega.y" valueReference="127" description="base angular velocity in the base frame, y" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="base.body.omega.z" valueReference="128" description="base angular velocity in the base frame, z" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="base.body.v.x" valueReference="129" description="velocity of the base CM in the base frame, x" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="base.body.v.y" valueReference="130" description="velocity of the base CM in the base frame, y" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="base.body.v.z" valueReference="131" description="velocity of the base CM in the base frame, z" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="der(base.x)" valueReference="132" description="time derivative of base.x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="61" unit="m/s"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="der(base.y)" valueReference="133" description="time derivative of base.y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="62" unit="m/s"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="der(base.z)" valueReference="134" description="time derivative of base.z" causality="local" variability="continuous" initial="calculated">
      <Real derivative="96" unit="m/s"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="der(base.attitude.w)" valueReference="135" description="time derivative of base.attitude.w" causality="local" variability="continuous" initial="calculated">
      <Real derivative="128" unit="1/s"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="der(base.attitude.x)" valueReference="136" description="time derivative of base.attitude.x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="129" unit="1/s"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="der(base.attitude.y)" valueReference="137" description="time derivative of base.attitude.y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="130" unit="1/s"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="der(base.attitude.z)" valueReference="138" description="time derivative of base.attitude.z" causality="local" variability="continuous" initial="calculated">
      <Real derivative="131" unit="1/s"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="der(base.body.omega.x)" valueReference="139" description="time derivative of base.body.omega.x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="132" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="der(base.body.omega.y)" valueReference="140" description="time derivative of base.body.omega.y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="133" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="der(base.body.omega.z)" valueReference="141" description="time derivative of base.body.omega.z" causality="local" variability="continuous" initial="calculated">
      <Real derivative="134" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="der(base.body.v.x)" valueReference="142" description="time derivative of base.body.v.x" causality="local" variability="continuous" initial="calculated">
      <Real derivative="135" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="der(base.body.v.y)" valueReference="143" description="time derivative of base.body.v.y" causality="local" variability="continuous" initial="calculated">
      <Real derivative="136" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="der(base.body.v.z)" valueReference="144" description="time derivative of base.body.v.z" causality="local" variability="continuous" initial="calculated">
      <Real derivative="137" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="der(mission.q[1])" valueReference="145" description="time derivative of mission.q[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="64" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="der(mission.q[2])" valueReference="146" description="time derivative of mission.q[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="65" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="der(balance.q[1])" valueReference="147" description="time derivative of balance.q[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="66" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="der(balance.q[2])" valueReference="148" description="time derivative of balance.q[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="67" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="der(mission.dq[1])" valueReference="149" description="time derivative of mission.dq[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="68" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="der(mission.dq[2])" valueReference="150" description="time derivative of mission.dq[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="69" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="der(balance.dq[1])" valueReference="151" description="time derivative of balance.dq[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="70" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="der(balance.dq[2])" valueReference="152" description="time derivative of balance.dq[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="71" unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="der(mission.current[1])" valueReference="153" description="time derivative of mission.current[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="108" unit="A/s"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="der(mission.current[2])" valueReference="154" description="time derivative of mission.current[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="109" unit="A/s"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="der(balance.current[1])" valueReference="155" description="time derivative of balance.current[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="110" unit="A/s"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="der(balance.current[2])" valueReference="156" description="time derivative of balance.current[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="111" unit="A/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="61" dependencies="61"/>
      <Unknown index="62" dependencies="62"/>
      <Unknown index="63" dependencies="128 129 130 131"/>
      <Unknown index="64" dependencies="64"/>
      <Unknown index="65" dependencies="65"/>
      <Unknown index="66" dependencies="66"/>
      <Unknown index="67" dependencies="67"/>
      <Unknown index="68" dependencies="68"/>
      <Unknown index="69" dependencies="69"/>
      <Unknown index="70" dependencies="70"/>
      <Unknown index="71" dependencies="71"/>
      <Unknown index="96" dependencies="96"/>
      <Unknown index="97" dependencies="128 129 130 131 132 133 134"/>
      <Unknown index="98" dependencies="61 64 65 66 67 128 129 130 131"/>
      <Unknown index="99" dependencies="62 64 65 66 67 128 129 130 131"/>
      <Unknown index="100" dependencies="64 65 66 67 68 69 70 71 128 129 130 131 132 133 134 135 136 137"/>
      <Unknown index="101" dependencies="64 65 66 67 68 69 70 71 128 129 130 131 132 133 134 135 136 137"/>
      <Unknown index="102" dependencies="64 65 66 67 68 69 70 71 128 129 130 131 132 133 134"/>
      <Unknown index="103" dependencies="64 65 66 67 68 69 70 71 132 133 134 135 136 137"/>
      <Unknown index="104" dependencies="64 128 129 130 131"/>
      <Unknown index="105" dependencies="64 65 128 129 130 131"/>
      <Unknown index="106" dependencies="66 128 129 130 131"/>
      <Unknown index="107" dependencies="66 67 128 129 130 131"/>
      <Unknown index="108" dependencies="108"/>
      <Unknown index="109" dependencies="109"/>
      <Unknown index="110" dependencies="110"/>
      <Unknown index="111" dependencies="111"/>
      <Unknown index="112" dependencies="68 108"/>
      <Unknown index="113" dependencies="69 109"/>
      <Unknown index="114" dependencies="70 110"/>
      <Unknown index="115" dependencies="71 111"/>
      <Unknown index="116" dependencies="64 65 66 67 68 69 70 71 72 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 108"/>
      <Unknown index="117" dependencies="64 65 66 67 68 69 70 71 73 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109"/>
      <Unknown index="118" dependencies="64 65 66 67 68 69 70 71 74 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 110"/>
      <Unknown index="119" dependencies="64 65 66 67 68 69 70 71 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 111"/>
      <Unknown index="120" dependencies="61 64 65 128 129 130 131"/>
      <Unknown index="121" dependencies="62 64 65 128 129 130 131"/>
      <Unknown index="122" dependencies="64 65 68 69 128 129 130 131 132 133 134 135 136 137"/>
      <Unknown index="123" dependencies="64 65 68 69 128 129 130 131 132 133 134 135 136 137"/>
      <Unknown index="124" dependencies="61 66 67 128 129 130 131"/>
      <Unknown index="125" dependencies="62 66 67 128 129 130 131"/>
      <Unknown index="126" dependencies="66 67 70 71 128 129 130 131 132 133 134 135 136 137"/>
      <Unknown index="127" dependencies="66 67 70 71 128 129 130 131 132 133 134 135 136 137"/>
    </Outputs>
    <Derivatives>
      <Unknown index="138" dependencies="128 129 130 131 135 136 137"/>
      <Unknown index="139" dependencies="128 129 130 131 135 136 137"/>
      <Unknown index="140" dependencies="128 129 130 131 135 136 137"/>
      <Unknown index="141" dependencies="128 129 130 131 132 133 134"/>
      <Unknown index="142" dependencies="128 129 130 131 132 133 134"/>
      <Unknown index="143" dependencies="128 129 130 131 132 133 134"/>
      <Unknown index="144" dependencies="128 129 130 131 132 133 134"/>
      <Unknown index="145" dependencies="64 65 66 67 68 69 70 71 132 133 134 135 136"/>
      <Unknown index="146" dependencies="64 65 66 67 68 69 70 71 132 133 134 135 136"/>
      <Unknown index="147" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
      <Unknown index="148" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
      <Unknown index="149" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
      <Unknown index="150" dependencies="64 65 66 67 68 69 70 71 132 133 134 135 136"/>
      <Unknown index="151" dependencies="68"/>
      <Unknown index="152" dependencies="69"/>
      <Unknown index="153" dependencies="70"/>
      <Unknown index="154" dependencies="71"/>
      <Unknown index="155" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
      <Unknown index="156" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
      <Unknown index="157" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
      <Unknown index="158" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
      <Unknown index="159" dependencies="64 65 66 67 68 69 70 71 72 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 108"/>
      <Unknown index="160" dependencies="64 65 66 67 68 69 70 71 73 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109"/>
      <Unknown index="161" dependencies="64 65 66 67 68 69 70 71 74 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 110"/>
      <Unknown index="162" dependencies="64 65 66 67 68 69 70 71 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 111"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
