<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="SpaceRobot" instantiationToken="{0a9afef9-07e6-5d5e-b091-0b9402359851}" description="Free-floating dual-arm space robot (Rathee &amp; Pathak 2015, Table 2) driven by armature-controlled DC motors (eq. 26, Table 1)" version="0.1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="SpaceRobot" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="SpaceRobot" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
  <DefaultExperiment startTime="0.0" stopTime="10.0" tolerance="1e-10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <Float64 name="base.m" valueReference="1" description="base mass" causality="parameter" variability="fixed" declaredType="kg" start="4.0"/>
    <Float64 name="base.I.xx" valueReference="2" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.4"/>
    <Float64 name="base.I.yy" valueReference="3" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.4"/>
    <Float64 name="base.I.zz" valueReference="4" description="base moment of inertia about its CM, base frame" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.4"/>
    <Float64 name="mission.m[1]" valueReference="5" description="link mass; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="kg" start="0.2942"/>
    <Float64 name="mission.a[1]" valueReference="6" description="link length: x of the next joint (or the tip) in the link frame; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="m" start="0.4"/>
    <Float64 name="mission.l[1]" valueReference="7" description="x of the link CM in the link frame (distance from its proximal joint); URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="m" start="0.2"/>
    <Float64 name="mission.I[1]" valueReference="8" description="link moment of inertia about its CM about the joint axis; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.03"/>
    <Float64 name="mission.m[2]" valueReference="9" description="link mass; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="kg" start="0.2942"/>
    <Float64 name="mission.a[2]" valueReference="10" description="link length: x of the next joint (or the tip) in the link frame; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="m" start="0.3"/>
    <Float64 name="mission.l[2]" valueReference="11" description="x of the link CM in the link frame (distance from its proximal joint); URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="m" start="0.15"/>
    <Float64 name="mission.I[2]" valueReference="12" description="link moment of inertia about its CM about the joint axis; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.02"/>
    <Float64 name="balance.m[1]" valueReference="13" description="link mass; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="kg" start="0.2942"/>
    <Float64 name="balance.a[1]" valueReference="14" description="link length: x of the next joint (or the tip) in the link frame; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="m" start="0.4"/>
    <Float64 name="balance.l[1]" valueReference="15" description="x of the link CM in the link frame (distance from its proximal joint); URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="m" start="0.2"/>
    <Float64 name="balance.I[1]" valueReference="16" description="link moment of inertia about its CM about the joint axis; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.03"/>
    <Float64 name="balance.m[2]" valueReference="17" description="link mass; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="kg" start="0.2942"/>
    <Float64 name="balance.a[2]" valueReference="18" description="link length: x of the next joint (or the tip) in the link frame; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="m" start="0.3"/>
    <Float64 name="balance.l[2]" valueReference="19" description="x of the link CM in the link frame (distance from its proximal joint); URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="m" start="0.15"/>
    <Float64 name="balance.I[2]" valueReference="20" description="link moment of inertia about its CM about the joint axis; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.02"/>
    <Float64 name="mission.mount.x" valueReference="21" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.5"/>
    <Float64 name="mission.mount.y" valueReference="22" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="balance.mount.x" valueReference="23" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="-0.5"/>
    <Float64 name="balance.mount.y" valueReference="24" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="mission.motor.J[1]" valueReference="25" description="rotor moment of inertia about its axis; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01"/>
    <Float64 name="mission.motor.b[1]" valueReference="26" description="viscous friction on the rotor; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="0.0001"/>
    <Float64 name="mission.motor.K[1]" valueReference="27" description="torque constant = back-EMF constant; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.01"/>
    <Float64 name="mission.motor.R[1]" valueReference="28" description="armature resistance; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="Ohm" start="0.1"/>
    <Float64 name="mission.motor.L[1]" valueReference="29" description="armature inductance; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="H" start="0.5"/>
    <Float64 name="mission.motor.N[1]" valueReference="30" description="gear ratio: rotor rate / joint rate; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="1" start="1.0"/>
    <Float64 name="mission.motor.J[2]" valueReference="31" description="rotor moment of inertia about its axis; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01"/>
    <Float64 name="mission.motor.b[2]" valueReference="32" description="viscous friction on the rotor; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="0.0001"/>
    <Float64 name="mission.motor.K[2]" valueReference="33" description="torque constant = back-EMF constant; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.01"/>
    <Float64 name="mission.motor.R[2]" valueReference="34" description="armature resistance; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="Ohm" start="0.1"/>
    <Float64 name="mission.motor.L[2]" valueReference="35" description="armature inductance; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="H" start="0.5"/>
    <Float64 name="mission.motor.N[2]" valueReference="36" description="gear ratio: rotor rate / joint rate; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="1" start="1.0"/>
    <Float64 name="balance.motor.J[1]" valueReference="37" description="rotor moment of inertia about its axis; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01"/>
    <Float64 name="balance.motor.b[1]" valueReference="38" description="viscous friction on the rotor; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="0.0001"/>
    <Float64 name="balance.motor.K[1]" valueReference="39" description="torque constant = back-EMF constant; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.01"/>
    <Float64 name="balance.motor.R[1]" valueReference="40" description="armature resistance; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="Ohm" start="0.1"/>
    <Float64 name="balance.motor.L[1]" valueReference="41" description="armature inductance; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="H" start="0.5"/>
    <Float64 name="balance.motor.N[1]" valueReference="42" description="gear ratio: rotor rate / joint rate; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="1" start="1.0"/>
    <Float64 name="balance.motor.J[2]" valueReference="43" description="rotor moment of inertia about its axis; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01"/>
    <Float64 name="balance.motor.b[2]" valueReference="44" description="viscous friction on the rotor; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="0.0001"/>
    <Float64 name="balance.motor.K[2]" valueReference="45" description="torque constant = back-EMF constant; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.01"/>
    <Float64 name="balance.motor.R[2]" valueReference="46" description="armature resistance; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="Ohm" start="0.1"/>
    <Float64 name="balance.motor.L[2]" valueReference="47" description="armature inductance; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="H" start="0.5"/>
    <Float64 name="balance.motor.N[2]" valueReference="48" description="gear ratio: rotor rate / joint rate; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="1" start="1.0"/>
    <Boolean name="mission.lock[1]" valueReference="49" description="hold this joint rigidly at its start angle; URDF joint mission_shoulder" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="mission.lock[2]" valueReference="50" description="hold this joint rigidly at its start angle; URDF joint mission_elbow" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="balance.lock[1]" valueReference="51" description="hold this joint rigidly at its start angle; URDF joint balance_shoulder" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="balance.lock[2]" valueReference="52" description="hold this joint rigidly at its start angle; URDF joint balance_elbow" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="drive" valueReference="53" description="1 = voltage drive (inputs V), 2 = servo drive (inputs q_ref, dq_ref, ddq_ref)" causality="parameter" variability="fixed" min="1" max="2" start="1"/>
    <Float64 name="servo.kp" valueReference="54" description="servo position gain" causality="parameter" variability="fixed" declaredType="1/s2" min="0.0" start="100.0"/>
    <Float64 name="servo.kd" valueReference="55" description="servo rate gain" causality="parameter" variability="fixed" declaredType="1/s" min="0.0" start="20.0"/>
    <Float64 name="servo.kc" valueReference="56" description="servo current-loop bandwidth: V = R i_d + K N dq + L kc (i_d - i)" causality="parameter" variability="fixed" declaredType="1/s" min="0.0" start="200.0"/>
    <Float64 name="V_max" valueReference="57" description="motor voltage limit (servo drive)" causality="parameter" variability="fixed" declaredType="V" min="0.0" start="24.0"/>
    <Float64 name="servo.ref_tol" valueReference="58" description="servo: new references that part from the extrapolation of those in use by at most ref_tol (1 rad + |q_ref|) over 4 ms continue the integrator&apos;s step; 0 = only references held bit for bit do" causality="parameter" variability="fixed" declaredType="1" min="0.0" start="1e-14"/>
    <Float64 name="solver.rtol" valueReference="59" description="relative tolerance of the integrator; 0 = the fmi2SetupExperiment tolerance if defined, else 1e-10" causality="parameter" variability="fixed" declaredType="1" min="0.0" start="0.0"/>
    <Float64 name="solver.atol" valueReference="60" description="absolute tolerance of the integrator (state units)" causality="parameter" variability="fixed" declaredType="1" min="0.0" start="1e-12"/>
    <Float64 name="base.x" valueReference="61" description="base CM x (inertial)" causality="output" variability="continuous" initial="exact" declaredType="m" start="0.0"/>
    <Float64 name="base.y" valueReference="62" description="base CM y (inertial)" causality="output" variability="continuous" initial="exact" declaredType="m" start="0.0"/>
    <Float64 name="base.theta" valueReference="63" description="base attitude about z" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.0"/>
    <Float64 name="mission.q[1]" valueReference="64" description="joint angle: link 1 to the base x axis, link 2 to link 1 (the URDF joint&apos;s coordinate); URDF joint mission_shoulder" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.0"/>
    <Float64 name="mission.q[2]" valueReference="65" description="joint angle: link 1 to the base x axis, link 2 to link 1 (the URDF joint&apos;s coordinate); URDF joint mission_elbow" causality="output" variability="continuous" initial="exact" declaredType="rad" start="0.5235987755982988"/>
    <Float64 name="balance.q[1]" valueReference="66" description="joint angle: link 1 to the base x axis, link 2 to link 1 (the URDF joint&apos;s coordinate); URDF joint balance_shoulder" causality="output" variability="continuous" initial="exact" declaredType="rad" start="3.141592653589793"/>
    <Float64 name="balance.q[2]" valueReference="67" description="joint angle: link 1 to the base x axis, link 2 to link 1 (the URDF joint&apos;s coordinate); URDF joint balance_elbow" causality="output" variability="continuous" initial="exact" declaredType="rad" start="-0.5235987755982988"/>
    <Float64 name="mission.dq[1]" valueReference="68" description="joint rate; URDF joint mission_shoulder" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="mission.dq[2]" valueReference="69" description="joint rate; URDF joint mission_elbow" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="balance.dq[1]" valueReference="70" description="joint rate; URDF joint balance_shoulder" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="balance.dq[2]" valueReference="71" description="joint rate; URDF joint balance_elbow" causality="output" variability="continuous" initial="exact" declaredType="rad/s" start="0.0"/>
    <Float64 name="mission.V[1]" valueReference="72" description="motor voltage (voltage drive); URDF joint mission_shoulder" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="mission.V[2]" valueReference="73" description="motor voltage (voltage drive); URDF joint mission_elbow" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="balance.V[1]" valueReference="74" description="motor voltage (voltage drive); URDF joint balance_shoulder" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="balance.V[2]" valueReference="75" description="motor voltage (voltage drive); URDF joint balance_elbow" causality="input" variability="continuous" declaredType="V" start="0.0"/>
    <Float64 name="mission.q_ref[1]" valueReference="76" description="reference joint angle (servo drive); URDF joint mission_shoulder" causality="input" variability="continuous" declaredType="rad" start="0.0"/>
    <Float64 name="mission.q_ref[2]" valueReference="77" description="reference joint angle (servo drive); URDF joint mission_elbow" causality="input" variability="continuous" declaredType="rad" start="0.5235987755982988"/>
    <Float64 name="balance.q_ref[1]" valueReference="78" description="reference joint angle (servo drive); URDF joint balance_shoulder" causality="input" variability="continuous" declaredType="rad" start="3.141592653589793"/>
    <Float64 name="balance.q_ref[2]" valueReference="79" description="reference joint angle (servo drive); URDF joint balance_elbow" causality="input" variability="continuous" declaredType="rad" start="-0.5235987755982988"/>
    <Float64 name="mission.dq_ref[1]" valueReference="80" description="reference joint rate (servo drive); URDF joint mission_shoulder" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="mission.dq_ref[2]" valueReference="81" description="reference joint rate (servo drive); URDF joint mission_elbow" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="balance.dq_ref[1]" valueReference="82" description="reference joint rate (servo drive); URDF joint balance_shoulder" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="balance.dq_ref[2]" valueReference="83" description="reference joint rate (servo drive); URDF joint balance_elbow" causality="input" variability="continuous" declaredType="rad/s" start="0.0"/>
    <Float64 name="mission.ddq_ref[1]" valueReference="84" description="reference joint acceleration (servo drive); URDF joint mission_shoulder" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="mission.ddq_ref[2]" valueReference="85" description="reference joint acceleration (servo drive); URDF joint mission_elbow" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="balance.ddq_ref[1]" valueReference="86" description="reference joint acceleration (servo drive); URDF joint balance_shoulder" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="balance.ddq_ref[2]" valueReference="87" description="reference joint acceleration (servo drive); URDF joint balance_elbow" causality="input" variability="continuous" declaredType="rad/s2" start="0.0"/>
    <Float64 name="mission.dddq_ref[1]" valueReference="88" description="reference joint jerk (servo drive); URDF joint mission_shoulder" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="mission.dddq_ref[2]" valueReference="89" description="reference joint jerk (servo drive); URDF joint mission_elbow" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="balance.dddq_ref[1]" valueReference="90" description="reference joint jerk (servo drive); URDF joint balance_shoulder" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="balance.dddq_ref[2]" valueReference="91" description="reference joint jerk (servo drive); URDF joint balance_elbow" causality="input" variability="continuous" declaredType="rad/s3" start="0.0"/>
    <Float64 name="mission.ddddq_ref[1]" valueReference="92" description="reference joint snap (servo drive); URDF joint mission_shoulder" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="mission.ddddq_ref[2]" valueReference="93" description="reference joint snap (servo drive); URDF joint mission_elbow" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="balance.ddddq_ref[1]" valueReference="94" description="reference joint snap (servo drive); URDF joint balance_shoulder" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="balance.ddddq_ref[2]" valueReference="95" description="reference joint snap (servo drive); URDF joint balance_elbow" causality="input" variability="continuous" declaredType="rad/s4" start="0.0"/>
    <Float64 name="base.z" valueReference="96" description="base CM z (inertial)" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="base.omega" valueReference="97" description="base angular rate about z" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="system.cm.x" valueReference="98" description="system CM x" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="system.cm.y" valueReference="99" description="system CM y" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="system.p.x" valueReference="100" description="linear momentum x" causality="output" variability="continuous" declaredType="kg.m/s"/>
    <Float64 name="system.p.y" valueReference="101" description="linear momentum y" causality="output" variability="continuous" declaredType="kg.m/s"/>
    <Float64 name="system.L.z" valueReference="102" description="angular momentum about the system CM, rotors included, z" causality="output" variability="continuous" declaredType="kg.m2/s"/>
    <Float64 name="system.energy" valueReference="103" description="kinetic energy, rotors included" causality="output" variability="continuous" declaredType="J"/>
    <Float64 name="mission.theta[1]" valueReference="104" description="absolute link angle from the inertial x axis; URDF joint mission_shoulder" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.theta[2]" valueReference="105" description="absolute link angle from the inertial x axis; URDF joint mission_elbow" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.theta[1]" valueReference="106" description="absolute link angle from the inertial x axis; URDF joint balance_shoulder" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.theta[2]" valueReference="107" description="absolute link angle from the inertial x axis; URDF joint balance_elbow" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.current[1]" valueReference="108" description="armature current; URDF joint mission_shoulder" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="mission.current[2]" valueReference="109" description="armature current; URDF joint mission_elbow" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="balance.current[1]" valueReference="110" description="armature current; URDF joint balance_shoulder" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="balance.current[2]" valueReference="111" description="armature current; URDF joint balance_elbow" causality="output" variability="continuous" declaredType="A"/>
    <Float64 name="mission.torque[1]" valueReference="112" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint mission_shoulder" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="mission.torque[2]" valueReference="113" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint mission_elbow" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="balance.torque[1]" valueReference="114" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint balance_shoulder" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="balance.torque[2]" valueReference="115" description="joint torque on the link (motor through the gear, minus rotor friction; constraint torque when locked); URDF joint balance_elbow" causality="output" variability="continuous" declaredType="N.m"/>
    <Float64 name="mission.voltage[1]" valueReference="116" description="voltage applied to the motor; URDF joint mission_shoulder" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="mission.voltage[2]" valueReference="117" description="voltage applied to the motor; URDF joint mission_elbow" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="balance.voltage[1]" valueReference="118" description="voltage applied to the motor; URDF joint balance_shoulder" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="balance.voltage[2]" valueReference="119" description="voltage applied to the motor; URDF joint balance_elbow" causality="output" variability="continuous" declaredType="V"/>
    <Float64 name="mission.tip.x" valueReference="120" description="tip (distal end of the last link) x" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="mission.tip.y" valueReference="121" description="tip y" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="mission.tip.vx" valueReference="122" description="tip velocity x" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="mission.tip.vy" valueReference="123" description="tip velocity y" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="balance.tip.x" valueReference="124" description="tip (distal end of the last link) x" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="balance.tip.y" valueReference="125" description="tip y" causality="output" variability="continuous" declaredType="m"/>
    <Float64 name="balance.tip.vx" valueReference="126" description="tip velocity x" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="balance.tip.vy" valueReference="127" description="tip velocity y" causality="output" variability="continuous" declaredType="m/s"/>
    <Float64 name="base.attitude.w" valueReference="128" description="base attitude quaternion (base to inertial) as integrated, w (the outputs use it normalized)" causality="local" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="base.attitude.x" valueReference="129" description="base attitude quaternion as integrated, x" causality="local" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="base.attitude.y" valueReference="130" description="base attitude quaternion as integrated, y" causality="local" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="base.attitude.z" valueReference="131" description="base attitude quaternion as integrated, z" causality="local" variability="continuous" initial="calculated" declaredType="1"/>
    <Float64 name="base.body.omega.x" valueReference="132" description="base angular velocity in the base frame, x" causality="local" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="base.body.omega.y" valueReference="133" description="base angular velocity in the base frame, y" causality="local" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="base.body.omega.z" valueReference="134" description="base angular velocity in the base frame, z" causality="local" variability="continuous" initial="calculated" declaredType="rad/s"/>
    <Float64 name="base.body.v.x" valueReference="135" description="velocity of the base CM in the base frame, x" causality="local" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="base.body.v.y" valueReference="136" description="velocity of the base CM in the base frame, y" causality="local" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="base.body.v.z" valueReference="137" description="velocity of the base CM in the base frame, z" causality="local" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="der(base.x)" valueReference="138" description="time derivative of base.x" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="61"/>
    <Float64 name="der(base.y)" valueReference="139" description="time derivative of base.y" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="62"/>
    <Float64 name="der(base.z)" valueReference="140" description="time derivative of base.z" causality="local" variability="continuous" initial="calculated" declaredType="m/s" derivative="96"/>
    <Float64 name="der(base.attitude.w)" valueReference="141" description="time derivative of base.attitude.w" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="128"/>
    <Float64 name="der(base.attitude.x)" valueReference="142" description="time derivative of base.attitude.x" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="129"/>
    <Float64 name="der(base.attitude.y)" valueReference="143" description="time derivative of base.attitude.y" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="130"/>
    <Float64 name="der(base.attitude.z)" valueReference="144" description="time derivative of base.attitude.z" causality="local" variability="continuous" initial="calculated" declaredType="1/s" derivative="131"/>
    <Float64 name="der(base.body.omega.x)" valueReference="145" description="time derivative of base.body.omega.x" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="132"/>
    <Float64 name="der(base.body.omega.y)" valueReference="146" description="time derivative of base.body.omega.y" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="133"/>
    <Float64 name="der(base.body.omega.z)" valueReference="147" description="time derivative of base.body.omega.z" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="134"/>
    <Float64 name="der(base.body.v.x)" valueReference="148" description="time derivative of base.body.v.x" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="135"/>
    <Float64 name="der(base.body.v.y)" valueReference="149" description="time derivative of base.body.v.y" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="136"/>
    <Float64 name="der(base.body.v.z)" valueReference="150" description="time derivative of base.body.v.z" causality="local" variability="continuous" initial="calculated" declaredType="m/s2" derivative="137"/>
    <Float64 name="der(mission.q[1])" valueReference="151" description="time derivative of mission.q[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="64"/>
    <Float64 name="der(mission.q[2])" valueReference="152" description="time derivative of mission.q[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="65"/>
    <Float64 name="der(balance.q[1])" valueReference="153" description="time derivative of balance.q[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="66"/>
    <Float64 name="der(balance.q[2])" valueReference="154" description="time derivative of balance.q[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s" derivative="67"/>
    <Float64 name="der(mission.dq[1])" valueReference="155" description="time derivative of mission.dq[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="68"/>
    <Float64 name="der(mission.dq[2])" valueReference="156" description="time derivative of mission.dq[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="69"/>
    <Float64 name="der(balance.dq[1])" valueReference="157" description="time derivative of balance.dq[1]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="70"/>
    <Float64 name="der(balance.dq[2])" valueReference="158" description="time derivative of balance.dq[2]" causality="local" variability="continuous" initial="calculated" declaredType="rad/s2" derivative="71"/>
    <Float64 name="der(mission.current[1])" valueReference="159" description="time derivative of mission.current[1]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="108"/>
    <Float64 name="der(mission.current[2])" valueReference="160" description="time derivative of mission.current[2]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="109"/>
    <Float64 name="der(balance.current[1])" valueReference="161" description="time derivative of balance.current[1]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="110"/>
    <Float64 name="der(balance.current[2])" valueReference="162" description="time derivative of balance.current[2]" causality="local" variability="continuous" initial="calculated" declaredType="A/s" derivative="111"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="61" dependencies="61"/>
    <Output valueReference="62" dependencies="62"/>
    <Output valueReference="63" dependencies="128 129 130 131"/>
    <Output valueReference="64" dependencies="64"/>
    <Output valueReference="65" dependencies="65"/>
    <Output valueReference="66" dependencies="66"/>
    <Output valueReference="67" dependencies="67"/>
    <Output valueReference="68" dependencies="68"/>
    <Output valueReference="69" dependencies="69"/>
    <Output valueReference="70" dependencies="70"/>
    <Output valueReference="71" dependencies="71"/>
    <Output valueReference="96" dependencies="96"/>
    <Output valueReference="97" dependencies="128 129 130 131 132 133 134"/>
    <Output valueReference="98" dependencies="61 64 65 66 67 128 129 130 131"/>
    <Output valueReference="99" dependencies="62 64 65 66 67 128 129 130 131"/>
    <Output valueReference="100" dependencies="64 65 66 67 68 69 70 71 128 129 130 131 132 133 134 135 136 137"/>
    <Output valueReference="101" dependencies="64 65 66 67 68 69 70 71 128 129 130 131 132 133 134 135 136 137"/>
    <Output valueReference="102" dependencies="64 65 66 67 68 69 70 71 128 129 130 131 132 133 134"/>
    <Output valueReference="103" dependencies="64 65 66 67 68 69 70 71 132 133 134 135 136 137"/>
    <Output valueReference="104" dependencies="64 128 129 130 131"/>
    <Output valueReference="105" dependencies="64 65 128 129 130 131"/>
    <Output valueReference="106" dependencies="66 128 129 130 131"/>
    <Output valueReference="107" dependencies="66 67 128 129 130 131"/>
    <Output valueReference="108" dependencies="108"/>
    <Output valueReference="109" dependencies="109"/>
    <Output valueReference="110" dependencies="110"/>
    <Output valueReference="111" dependencies="111"/>
    <Output valueReference="112" dependencies="68 108"/>
    <Output valueReference="113" dependencies="69 109"/>
    <Output valueReference="114" dependencies="70 110"/>
    <Output valueReference="115" dependencies="71 111"/>
    <Output valueReference="116" dependencies="64 65 66 67 68 69 70 71 72 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 108"/>
    <Output valueReference="117" dependencies="64 65 66 67 68 69 70 71 73 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109"/>
    <Output valueReference="118" dependencies="64 65 66 67 68 69 70 71 74 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 110"/>
    <Output valueReference="119" dependencies="64 65 66 67 68 69 70 71 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 111"/>
    <Output valueReference="120" dependencies="61 64 65 128 129 130 131"/>
    <Output valueReference="121" dependencies="62 64 65 128 129 130 131"/>
    <Output valueReference="122" dependencies="64 65 68 69 128 129 130 131 132 133 134 135 136 137"/>
    <Output valueReference="123" dependencies="64 65 68 69 128 129 130 131 132 133 134 135 136 137"/>
    <Output valueReference="124" dependencies="61 66 67 128 129 130 131"/>
    <Output valueReference="125" dependencies="62 66 67 128 129 130 131"/>
    <Output valueReference="126" dependencies="66 67 70 71 128 129 130 131 132 133 134 135 136 137"/>
    <Output valueReference="127" dependencies="66 67 70 71 128 129 130 131 132 133 134 135 136 137"/>
    <ContinuousStateDerivative valueReference="138" dependencies="128 129 130 131 135 136 137"/>
    <ContinuousStateDerivative valueReference="139" dependencies="128 129 130 131 135 136 137"/>
    <ContinuousStateDerivative valueReference="140" dependencies="128 129 130 131 135 136 137"/>
    <ContinuousStateDerivative valueReference="141" dependencies="128 129 130 131 132 133 134"/>
    <ContinuousStateDerivative valueReference="142" dependencies="128 129 130 131 132 133 134"/>
    <ContinuousStateDerivative valueReference="143" dependencies="128 129 130 131 132 133 134"/>
    <ContinuousStateDerivative valueReference="144" dependencies="128 129 130 131 132 133 134"/>
    <ContinuousStateDerivative valueReference="145" dependencies="64 65 66 67 68 69 70 71 132 133 134 135 136"/>
    <ContinuousStateDerivative valueReference="146" dependencies="64 65 66 67 68 69 70 71 132 133 134 135 136"/>
    <ContinuousStateDerivative valueReference="147" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
    <ContinuousStateDerivative valueReference="148" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
    <ContinuousStateDerivative valueReference="149" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
    <ContinuousStateDerivative valueReference="150" dependencies="64 65 66 67 68 69 70 71 132 133 134 135 136"/>
    <ContinuousStateDerivative valueReference="151" dependencies="68"/>
    <ContinuousStateDerivative valueReference="152" dependencies="69"/>
    <ContinuousStateDerivative valueReference="153" dependencies="70"/>
    <ContinuousStateDerivative valueReference="154" dependencies="71"/>
    <ContinuousStateDerivative valueReference="155" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
    <ContinuousStateDerivative valueReference="156" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
    <ContinuousStateDerivative valueReference="157" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
    <ContinuousStateDerivative valueReference="158" dependencies="64 65 66 67 68 69 70 71 108 109 110 111 132 133 134 135 136 137"/>
    <ContinuousStateDerivative valueReference="159" dependencies="64 65 66 67 68 69 70 71 72 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 108"/>
    <ContinuousStateDerivative valueReference="160" dependencies="64 65 66 67 68 69 70 71 73 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109"/>
    <ContinuousStateDerivative valueReference="161" dependencies="64 65 66 67 68 69 70 71 74 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 110"/>
    <ContinuousStateDerivative valueReference="162" dependencies="64 65 66 67 68 69 70 71 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 111"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
  </ModelStructure>
</fmiModelDescription>
