<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PolynomialPlanner" guid="{e1b085d7-406c-5b08-af82-c6429bf7bb55}" description="Polynomial path planner for the planar dual-arm free-floating robot (Rathee &amp; Pathak 2015 section 3, after Papadopoulos et al. 2005)" version="0.1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="PolynomialPlanner" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <CoSimulation modelIdentifier="PolynomialPlanner" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <Category name="logModel" description="Model messages: feasibility analysis, chosen b4 and split"/>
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
    <ScalarVariable name="planning_model" valueReference="0" description="1 = the paper&apos;s simplified model (eq. 17: each arm alone, shoulder at the base CM, no rotors); 2 = exact: the full robot&apos;s zero-momentum map (arms coupled, mounts, CM offsets, rotors and gears), the real base ends on base.theta_final; 3 = the general method (the planner of every robot): polynomial joint paths solved on the exact map, C4-smooth at both ends" causality="parameter" variability="fixed">
      <Integer min="1" max="3" start="2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="mission.mount.x" valueReference="20" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="mission.mount.y" valueReference="21" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="balance.mount.x" valueReference="22" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.5"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="balance.mount.y" valueReference="23" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="mission.motor.J[1]" valueReference="24" description="rotor moment of inertia about its axis; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="mission.motor.N[1]" valueReference="25" description="gear ratio: rotor rate / joint rate; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="mission.motor.J[2]" valueReference="26" description="rotor moment of inertia about its axis; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="mission.motor.N[2]" valueReference="27" description="gear ratio: rotor rate / joint rate; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="balance.motor.J[1]" valueReference="28" description="rotor moment of inertia about its axis; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="balance.motor.N[1]" valueReference="29" description="gear ratio: rotor rate / joint rate; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="balance.motor.J[2]" valueReference="30" description="rotor moment of inertia about its axis; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0.01"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="balance.motor.N[2]" valueReference="31" description="gear ratio: rotor rate / joint rate; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="1" start="1.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="t_start" valueReference="32" description="start of the motion" causality="parameter" variability="fixed">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="T" valueReference="33" description="duration of the motion" causality="parameter" variability="fixed">
      <Real unit="s" min="0.0" start="10.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="base.theta_start" valueReference="34" description="base attitude at the start" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="base.theta_final" valueReference="35" description="desired base attitude at the end" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.08726646259971647"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="split_auto" valueReference="0" description="split the base rotation between the arms automatically (largest feasibility margin); false: use &lt;arm&gt;.share" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="mission.theta_start[1]" valueReference="36" description="absolute link angle at the start; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="mission.theta_start[2]" valueReference="37" description="absolute link angle at the start; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="mission.theta_final[1]" valueReference="38" description="absolute link angle at the end; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.5235987755982988"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="mission.theta_final[2]" valueReference="39" description="absolute link angle at the end; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.0471975511965976"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="mission.b4_auto" valueReference="1" description="choose b4 by the paper&apos;s rule (largest range of final base attitudes); false: use b4" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="mission.b4" valueReference="40" description="leading coefficient of the quartic u = g(w)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="20.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="mission.share" valueReference="41" description="this arm&apos;s share of the base rotation when split_auto = false" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="balance.theta_start[1]" valueReference="42" description="absolute link angle at the start; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="3.141592653589793"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="balance.theta_start[2]" valueReference="43" description="absolute link angle at the start; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="2.6179938779914944"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="balance.theta_final[1]" valueReference="44" description="absolute link angle at the end; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="2.443460952792061"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="balance.theta_final[2]" valueReference="45" description="absolute link angle at the end; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.7453292519943295"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="balance.b4_auto" valueReference="2" description="choose b4 by the paper&apos;s rule (largest range of final base attitudes); false: use b4" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="balance.b4" valueReference="46" description="leading coefficient of the quartic u = g(w)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="20.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="balance.share" valueReference="47" description="this arm&apos;s share of the base rotation when split_auto = false" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="mission.b4_used" valueReference="48" description="b4 used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="mission.share_used" valueReference="49" description="this arm&apos;s share of the base rotation used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="balance.b4_used" valueReference="50" description="b4 used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="balance.share_used" valueReference="51" description="this arm&apos;s share of the base rotation used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="base.theta_final_min" valueReference="52" description="smallest reachable final base attitude (in the planning model)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="base.theta_final_max" valueReference="53" description="largest reachable final base attitude (in the planning model)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="mission.q_ref[1]" valueReference="54" description="reference relative joint angle; URDF joint mission_shoulder" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="mission.q_ref[2]" valueReference="55" description="reference relative joint angle; URDF joint mission_elbow" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="balance.q_ref[1]" valueReference="56" description="reference relative joint angle; URDF joint balance_shoulder" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="balance.q_ref[2]" valueReference="57" description="reference relative joint angle; URDF joint balance_elbow" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="mission.dq_ref[1]" valueReference="58" description="reference relative joint rate; URDF joint mission_shoulder" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="mission.dq_ref[2]" valueReference="59" description="reference relative joint rate; URDF joint mission_elbow" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="balance.dq_ref[1]" valueReference="60" description="reference relative joint rate; URDF joint balance_shoulder" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="balance.dq_ref[2]" valueReference="61" description="reference relative joint rate; URDF joint balance_elbow" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="mission.ddq_ref[1]" valueReference="62" description="reference relative joint acceleration; URDF joint mission_shoulder" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="mission.ddq_ref[2]" valueReference="63" description="reference relative joint acceleration; URDF joint mission_elbow" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="balance.ddq_ref[1]" valueReference="64" description="reference relative joint acceleration; URDF joint balance_shoulder" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="balance.ddq_ref[2]" valueReference="65" description="reference relative joint acceleration; URDF joint balance_elbow" causality="output" variability="continuous">
      <Real unit="rad/s2" displayUnit="deg/s2"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="mission.dddq_ref[1]" valueReference="66" description="reference relative joint jerk; URDF joint mission_shoulder" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="mission.dddq_ref[2]" valueReference="67" description="reference relative joint jerk; URDF joint mission_elbow" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="balance.dddq_ref[1]" valueReference="68" description="reference relative joint jerk; URDF joint balance_shoulder" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="balance.dddq_ref[2]" valueReference="69" description="reference relative joint jerk; URDF joint balance_elbow" causality="output" variability="continuous">
      <Real unit="rad/s3" displayUnit="deg/s3"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="mission.ddddq_ref[1]" valueReference="70" description="reference relative joint snap; URDF joint mission_shoulder" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="mission.ddddq_ref[2]" valueReference="71" description="reference relative joint snap; URDF joint mission_elbow" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="balance.ddddq_ref[1]" valueReference="72" description="reference relative joint snap; URDF joint balance_shoulder" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="balance.ddddq_ref[2]" valueReference="73" description="reference relative joint snap; URDF joint balance_elbow" causality="output" variability="continuous">
      <Real unit="rad/s4" displayUnit="deg/s4"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="mission.theta_ref[1]" valueReference="74" description="planned absolute link angle; URDF joint mission_shoulder" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="mission.theta_ref[2]" valueReference="75" description="planned absolute link angle; URDF joint mission_elbow" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="balance.theta_ref[1]" valueReference="76" description="planned absolute link angle; URDF joint balance_shoulder" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="balance.theta_ref[2]" valueReference="77" description="planned absolute link angle; URDF joint balance_elbow" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="base.theta_plan" valueReference="78" description="planned base attitude (model 2: the exact one along the planned motion)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="mission.theta0_share" valueReference="79" description="this arm&apos;s contribution to the base rotation so far (model 2: the base rate its joint rates cause through the coupled momentum map; model 1: its share in the paper model)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="mission.c" valueReference="80" description="argument of acos in eq. (23); must stay in [-1, 1]" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="balance.theta0_share" valueReference="81" description="this arm&apos;s contribution to the base rotation so far (model 2: the base rate its joint rates cause through the coupled momentum map; model 1: its share in the paper model)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="balance.c" valueReference="82" description="argument of acos in eq. (23); must stay in [-1, 1]" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="planner.terms" valueReference="1" description="planning model 3: polynomial shape terms per joint" causality="parameter" variability="fixed">
      <Integer min="2" max="4" start="3"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="V_max" valueReference="83" description="planning model 3: motor voltage limit of the servo (for T_min)" causality="parameter" variability="fixed">
      <Real unit="V" min="0.0" start="24.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="mission.motor.b[1]" valueReference="84" description="viscous friction on the rotor; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0001"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="mission.motor.K[1]" valueReference="85" description="torque constant = back-EMF constant; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.01"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="mission.motor.R[1]" valueReference="86" description="armature resistance; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="0.1"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="mission.motor.L[1]" valueReference="87" description="armature inductance; URDF joint mission_shoulder" causality="parameter" variability="fixed">
      <Real unit="H" start="0.5"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="mission.motor.b[2]" valueReference="88" description="viscous friction on the rotor; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0001"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="mission.motor.K[2]" valueReference="89" description="torque constant = back-EMF constant; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.01"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="mission.motor.R[2]" valueReference="90" description="armature resistance; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="0.1"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="mission.motor.L[2]" valueReference="91" description="armature inductance; URDF joint mission_elbow" causality="parameter" variability="fixed">
      <Real unit="H" start="0.5"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="balance.motor.b[1]" valueReference="92" description="viscous friction on the rotor; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0001"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="balance.motor.K[1]" valueReference="93" description="torque constant = back-EMF constant; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.01"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="balance.motor.R[1]" valueReference="94" description="armature resistance; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="0.1"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="balance.motor.L[1]" valueReference="95" description="armature inductance; URDF joint balance_shoulder" causality="parameter" variability="fixed">
      <Real unit="H" start="0.5"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="balance.motor.b[2]" valueReference="96" description="viscous friction on the rotor; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0.0001"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="balance.motor.K[2]" valueReference="97" description="torque constant = back-EMF constant; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="N.m/A" start="0.01"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="balance.motor.R[2]" valueReference="98" description="armature resistance; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="Ohm" start="0.1"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="balance.motor.L[2]" valueReference="99" description="armature inductance; URDF joint balance_elbow" causality="parameter" variability="fixed">
      <Real unit="H" start="0.5"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="planner.residual" valueReference="100" description="planning model 3: final base attitude error of the plan (0 in models 1 and 2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="planner.sigma_min" valueReference="101" description="planning model 3: smallest singular value of the attitude Jacobian (0 here: roll and pitch of a planar robot cannot be turned) (0 in models 1 and 2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="T_min" valueReference="102" description="planning model 3: shortest duration at which the feedforward voltage stays within V_max (0 in models 1 and 2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="s"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="planner.iterations" valueReference="2" description="planning model 3: Gauss-Newton iterations of the solve (0 in models 1 and 2)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
