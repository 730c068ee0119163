<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PolynomialPlanner" instantiationToken="{e1b085d7-406c-5b08-af82-c6429bf7bb55}" description="Polynomial path planner for the planar dual-arm free-floating robot (Rathee &amp; Pathak 2015 section 3, after Papadopoulos et al. 2005)" version="0.1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="PolynomialPlanner" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" needsCompletedIntegratorStep="true" providesEvaluateDiscreteStates="false"/>
  <CoSimulation modelIdentifier="PolynomialPlanner" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Category name="logModel" description="Model messages: feasibility analysis, chosen b4 and split"/>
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
    <Int32 name="planning_model" valueReference="21" description="1 = the paper&apos;s simplified model (eq. 17: each arm alone, shoulder at the base CM, no rotors); 2 = exact: the full robot&apos;s zero-momentum map (arms coupled, mounts, CM offsets, rotors and gears), the real base ends on base.theta_final; 3 = the general method (the planner of every robot): polynomial joint paths solved on the exact map, C4-smooth at both ends" causality="parameter" variability="fixed" min="1" max="3" start="2"/>
    <Float64 name="mission.mount.x" valueReference="22" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.5"/>
    <Float64 name="mission.mount.y" valueReference="23" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="balance.mount.x" valueReference="24" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="-0.5"/>
    <Float64 name="balance.mount.y" valueReference="25" description="shoulder joint position in the base frame, from the base CM" causality="parameter" variability="fixed" declaredType="m" start="0.0"/>
    <Float64 name="mission.motor.J[1]" valueReference="26" description="rotor moment of inertia about its axis; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01"/>
    <Float64 name="mission.motor.N[1]" valueReference="27" description="gear ratio: rotor rate / joint rate; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="1" start="1.0"/>
    <Float64 name="mission.motor.J[2]" valueReference="28" description="rotor moment of inertia about its axis; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01"/>
    <Float64 name="mission.motor.N[2]" valueReference="29" description="gear ratio: rotor rate / joint rate; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="1" start="1.0"/>
    <Float64 name="balance.motor.J[1]" valueReference="30" description="rotor moment of inertia about its axis; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01"/>
    <Float64 name="balance.motor.N[1]" valueReference="31" description="gear ratio: rotor rate / joint rate; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="1" start="1.0"/>
    <Float64 name="balance.motor.J[2]" valueReference="32" description="rotor moment of inertia about its axis; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.01"/>
    <Float64 name="balance.motor.N[2]" valueReference="33" description="gear ratio: rotor rate / joint rate; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="1" start="1.0"/>
    <Float64 name="t_start" valueReference="34" description="start of the motion" causality="parameter" variability="fixed" declaredType="s" start="0.0"/>
    <Float64 name="T" valueReference="35" description="duration of the motion" causality="parameter" variability="fixed" declaredType="s" min="0.0" start="10.0"/>
    <Float64 name="base.theta_start" valueReference="36" description="base attitude at the start" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="base.theta_final" valueReference="37" description="desired base attitude at the end" causality="parameter" variability="fixed" declaredType="rad" start="0.08726646259971647"/>
    <Boolean name="split_auto" valueReference="38" description="split the base rotation between the arms automatically (largest feasibility margin); false: use &lt;arm&gt;.share" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="mission.theta_start[1]" valueReference="39" description="absolute link angle at the start; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="mission.theta_start[2]" valueReference="40" description="absolute link angle at the start; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="rad" start="0.5235987755982988"/>
    <Float64 name="mission.theta_final[1]" valueReference="41" description="absolute link angle at the end; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="rad" start="0.5235987755982988"/>
    <Float64 name="mission.theta_final[2]" valueReference="42" description="absolute link angle at the end; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="rad" start="1.0471975511965976"/>
    <Boolean name="mission.b4_auto" valueReference="43" description="choose b4 by the paper&apos;s rule (largest range of final base attitudes); false: use b4" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="mission.b4" valueReference="44" description="leading coefficient of the quartic u = g(w)" causality="parameter" variability="fixed" declaredType="kg.m2" start="20.0"/>
    <Float64 name="mission.share" valueReference="45" description="this arm&apos;s share of the base rotation when split_auto = false" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="balance.theta_start[1]" valueReference="46" description="absolute link angle at the start; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="rad" start="3.141592653589793"/>
    <Float64 name="balance.theta_start[2]" valueReference="47" description="absolute link angle at the start; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="rad" start="2.6179938779914944"/>
    <Float64 name="balance.theta_final[1]" valueReference="48" description="absolute link angle at the end; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="rad" start="2.443460952792061"/>
    <Float64 name="balance.theta_final[2]" valueReference="49" description="absolute link angle at the end; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="rad" start="1.7453292519943295"/>
    <Boolean name="balance.b4_auto" valueReference="50" description="choose b4 by the paper&apos;s rule (largest range of final base attitudes); false: use b4" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="balance.b4" valueReference="51" description="leading coefficient of the quartic u = g(w)" causality="parameter" variability="fixed" declaredType="kg.m2" start="20.0"/>
    <Float64 name="balance.share" valueReference="52" description="this arm&apos;s share of the base rotation when split_auto = false" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="mission.b4_used" valueReference="53" description="b4 used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg.m2"/>
    <Float64 name="mission.share_used" valueReference="54" description="this arm&apos;s share of the base rotation used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="balance.b4_used" valueReference="55" description="b4 used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg.m2"/>
    <Float64 name="balance.share_used" valueReference="56" description="this arm&apos;s share of the base rotation used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="base.theta_final_min" valueReference="57" description="smallest reachable final base attitude (in the planning model)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="base.theta_final_max" valueReference="58" description="largest reachable final base attitude (in the planning model)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="mission.q_ref[1]" valueReference="59" description="reference relative joint angle; URDF joint mission_shoulder" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.q_ref[2]" valueReference="60" description="reference relative joint angle; URDF joint mission_elbow" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.q_ref[1]" valueReference="61" description="reference relative joint angle; URDF joint balance_shoulder" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.q_ref[2]" valueReference="62" description="reference relative joint angle; URDF joint balance_elbow" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.dq_ref[1]" valueReference="63" description="reference relative joint rate; URDF joint mission_shoulder" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="mission.dq_ref[2]" valueReference="64" description="reference relative joint rate; URDF joint mission_elbow" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="balance.dq_ref[1]" valueReference="65" description="reference relative joint rate; URDF joint balance_shoulder" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="balance.dq_ref[2]" valueReference="66" description="reference relative joint rate; URDF joint balance_elbow" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="mission.ddq_ref[1]" valueReference="67" description="reference relative joint acceleration; URDF joint mission_shoulder" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="mission.ddq_ref[2]" valueReference="68" description="reference relative joint acceleration; URDF joint mission_elbow" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="balance.ddq_ref[1]" valueReference="69" description="reference relative joint acceleration; URDF joint balance_shoulder" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="balance.ddq_ref[2]" valueReference="70" description="reference relative joint acceleration; URDF joint balance_elbow" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="mission.dddq_ref[1]" valueReference="71" description="reference relative joint jerk; URDF joint mission_shoulder" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="mission.dddq_ref[2]" valueReference="72" description="reference relative joint jerk; URDF joint mission_elbow" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="balance.dddq_ref[1]" valueReference="73" description="reference relative joint jerk; URDF joint balance_shoulder" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="balance.dddq_ref[2]" valueReference="74" description="reference relative joint jerk; URDF joint balance_elbow" causality="output" variability="continuous" declaredType="rad/s3"/>
    <Float64 name="mission.ddddq_ref[1]" valueReference="75" description="reference relative joint snap; URDF joint mission_shoulder" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="mission.ddddq_ref[2]" valueReference="76" description="reference relative joint snap; URDF joint mission_elbow" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="balance.ddddq_ref[1]" valueReference="77" description="reference relative joint snap; URDF joint balance_shoulder" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="balance.ddddq_ref[2]" valueReference="78" description="reference relative joint snap; URDF joint balance_elbow" causality="output" variability="continuous" declaredType="rad/s4"/>
    <Float64 name="mission.theta_ref[1]" valueReference="79" description="planned absolute link angle; URDF joint mission_shoulder" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.theta_ref[2]" valueReference="80" description="planned absolute link angle; URDF joint mission_elbow" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.theta_ref[1]" valueReference="81" description="planned absolute link angle; URDF joint balance_shoulder" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.theta_ref[2]" valueReference="82" description="planned absolute link angle; URDF joint balance_elbow" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="base.theta_plan" valueReference="83" description="planned base attitude (model 2: the exact one along the planned motion)" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.theta0_share" valueReference="84" description="this arm&apos;s contribution to the base rotation so far (model 2: the base rate its joint rates cause through the coupled momentum map; model 1: its share in the paper model)" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.c" valueReference="85" description="argument of acos in eq. (23); must stay in [-1, 1]" causality="output" variability="continuous" declaredType="1"/>
    <Float64 name="balance.theta0_share" valueReference="86" description="this arm&apos;s contribution to the base rotation so far (model 2: the base rate its joint rates cause through the coupled momentum map; model 1: its share in the paper model)" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.c" valueReference="87" description="argument of acos in eq. (23); must stay in [-1, 1]" causality="output" variability="continuous" declaredType="1"/>
    <Int32 name="planner.terms" valueReference="88" description="planning model 3: polynomial shape terms per joint" causality="parameter" variability="fixed" min="2" max="4" start="3"/>
    <Float64 name="V_max" valueReference="89" description="planning model 3: motor voltage limit of the servo (for T_min)" causality="parameter" variability="fixed" declaredType="V" min="0.0" start="24.0"/>
    <Float64 name="mission.motor.b[1]" valueReference="90" description="viscous friction on the rotor; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="0.0001"/>
    <Float64 name="mission.motor.K[1]" valueReference="91" description="torque constant = back-EMF constant; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.01"/>
    <Float64 name="mission.motor.R[1]" valueReference="92" description="armature resistance; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="Ohm" start="0.1"/>
    <Float64 name="mission.motor.L[1]" valueReference="93" description="armature inductance; URDF joint mission_shoulder" causality="parameter" variability="fixed" declaredType="H" start="0.5"/>
    <Float64 name="mission.motor.b[2]" valueReference="94" description="viscous friction on the rotor; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="0.0001"/>
    <Float64 name="mission.motor.K[2]" valueReference="95" description="torque constant = back-EMF constant; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.01"/>
    <Float64 name="mission.motor.R[2]" valueReference="96" description="armature resistance; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="Ohm" start="0.1"/>
    <Float64 name="mission.motor.L[2]" valueReference="97" description="armature inductance; URDF joint mission_elbow" causality="parameter" variability="fixed" declaredType="H" start="0.5"/>
    <Float64 name="balance.motor.b[1]" valueReference="98" description="viscous friction on the rotor; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="0.0001"/>
    <Float64 name="balance.motor.K[1]" valueReference="99" description="torque constant = back-EMF constant; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.01"/>
    <Float64 name="balance.motor.R[1]" valueReference="100" description="armature resistance; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="Ohm" start="0.1"/>
    <Float64 name="balance.motor.L[1]" valueReference="101" description="armature inductance; URDF joint balance_shoulder" causality="parameter" variability="fixed" declaredType="H" start="0.5"/>
    <Float64 name="balance.motor.b[2]" valueReference="102" description="viscous friction on the rotor; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="N.m.s/rad" start="0.0001"/>
    <Float64 name="balance.motor.K[2]" valueReference="103" description="torque constant = back-EMF constant; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="N.m/A" start="0.01"/>
    <Float64 name="balance.motor.R[2]" valueReference="104" description="armature resistance; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="Ohm" start="0.1"/>
    <Float64 name="balance.motor.L[2]" valueReference="105" description="armature inductance; URDF joint balance_elbow" causality="parameter" variability="fixed" declaredType="H" start="0.5"/>
    <Float64 name="planner.residual" valueReference="106" description="planning model 3: final base attitude error of the plan (0 in models 1 and 2)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="planner.sigma_min" valueReference="107" description="planning model 3: smallest singular value of the attitude Jacobian (0 here: roll and pitch of a planar robot cannot be turned) (0 in models 1 and 2)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="T_min" valueReference="108" description="planning model 3: shortest duration at which the feedforward voltage stays within V_max (0 in models 1 and 2)" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="s"/>
    <Int32 name="planner.iterations" valueReference="109" description="planning model 3: Gauss-Newton iterations of the solve (0 in models 1 and 2)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="59" dependencies="0"/>
    <Output valueReference="60" dependencies="0"/>
    <Output valueReference="61" dependencies="0"/>
    <Output valueReference="62" dependencies="0"/>
    <Output valueReference="63" dependencies="0"/>
    <Output valueReference="64" dependencies="0"/>
    <Output valueReference="65" dependencies="0"/>
    <Output valueReference="66" dependencies="0"/>
    <Output valueReference="67" dependencies="0"/>
    <Output valueReference="68" dependencies="0"/>
    <Output valueReference="69" dependencies="0"/>
    <Output valueReference="70" dependencies="0"/>
    <Output valueReference="71" dependencies="0"/>
    <Output valueReference="72" dependencies="0"/>
    <Output valueReference="73" dependencies="0"/>
    <Output valueReference="74" dependencies="0"/>
    <Output valueReference="75" dependencies="0"/>
    <Output valueReference="76" dependencies="0"/>
    <Output valueReference="77" dependencies="0"/>
    <Output valueReference="78" dependencies="0"/>
    <Output valueReference="79" dependencies="0"/>
    <Output valueReference="80" dependencies="0"/>
    <Output valueReference="81" dependencies="0"/>
    <Output valueReference="82" dependencies="0"/>
    <Output valueReference="83" dependencies="0"/>
    <Output valueReference="84" dependencies="0"/>
    <Output valueReference="85" dependencies="0"/>
    <Output valueReference="86" dependencies="0"/>
    <Output valueReference="87" dependencies="0"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
  </ModelStructure>
</fmiModelDescription>
