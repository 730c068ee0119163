<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PolynomialPlanner" instantiationToken="{b84fa5b7-6f19-5911-89c9-d7382e2cf7a7}" description="Polynomial path planner for the planar dual-arm free-floating robot (Rathee &amp; Pathak 2015 section 3, after Papadopoulos et al. 2005)" version="0.1.0" license="MIT OR Apache-2.0" generationTool="spacerobot-fmu 0.1.0" variableNamingConvention="structured">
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
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="1" unit="1"/>
    <Float64Type name="kg" unit="kg"/>
    <Float64Type name="kg.m2" unit="kg.m2"/>
    <Float64Type name="m" unit="m"/>
    <Float64Type name="rad" unit="rad" displayUnit="deg"/>
    <Float64Type name="rad/s" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="rad/s2" unit="rad/s2" displayUnit="deg/s2"/>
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
    <Float64 name="mission.m[1]" valueReference="5" description="link mass" causality="parameter" variability="fixed" declaredType="kg" start="0.2942"/>
    <Float64 name="mission.a[1]" valueReference="6" description="link length: x of the next joint (or the tip) in the link frame" causality="parameter" variability="fixed" declaredType="m" start="0.4"/>
    <Float64 name="mission.l[1]" valueReference="7" description="x of the link CM in the link frame (distance from its proximal joint)" causality="parameter" variability="fixed" declaredType="m" start="0.2"/>
    <Float64 name="mission.I[1]" valueReference="8" description="link moment of inertia about its CM about the joint axis" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.03"/>
    <Float64 name="mission.m[2]" valueReference="9" description="link mass" causality="parameter" variability="fixed" declaredType="kg" start="0.2942"/>
    <Float64 name="mission.a[2]" valueReference="10" description="link length: x of the next joint (or the tip) in the link frame" causality="parameter" variability="fixed" declaredType="m" start="0.3"/>
    <Float64 name="mission.l[2]" valueReference="11" description="x of the link CM in the link frame (distance from its proximal joint)" causality="parameter" variability="fixed" declaredType="m" start="0.15"/>
    <Float64 name="mission.I[2]" valueReference="12" description="link moment of inertia about its CM about the joint axis" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.02"/>
    <Float64 name="balance.m[1]" valueReference="13" description="link mass" causality="parameter" variability="fixed" declaredType="kg" start="0.2942"/>
    <Float64 name="balance.a[1]" valueReference="14" description="link length: x of the next joint (or the tip) in the link frame" causality="parameter" variability="fixed" declaredType="m" start="0.4"/>
    <Float64 name="balance.l[1]" valueReference="15" description="x of the link CM in the link frame (distance from its proximal joint)" causality="parameter" variability="fixed" declaredType="m" start="0.2"/>
    <Float64 name="balance.I[1]" valueReference="16" description="link moment of inertia about its CM about the joint axis" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.03"/>
    <Float64 name="balance.m[2]" valueReference="17" description="link mass" causality="parameter" variability="fixed" declaredType="kg" start="0.2942"/>
    <Float64 name="balance.a[2]" valueReference="18" description="link length: x of the next joint (or the tip) in the link frame" causality="parameter" variability="fixed" declaredType="m" start="0.3"/>
    <Float64 name="balance.l[2]" valueReference="19" description="x of the link CM in the link frame (distance from its proximal joint)" causality="parameter" variability="fixed" declaredType="m" start="0.15"/>
    <Float64 name="balance.I[2]" valueReference="20" description="link moment of inertia about its CM about the joint axis" causality="parameter" variability="fixed" declaredType="kg.m2" start="0.02"/>
    <Float64 name="t_start" valueReference="21" description="start of the motion" causality="parameter" variability="fixed" declaredType="s" start="0.0"/>
    <Float64 name="T" valueReference="22" description="duration of the motion" causality="parameter" variability="fixed" declaredType="s" min="0.0" start="10.0"/>
    <Float64 name="base.theta_start" valueReference="23" description="base attitude at the start" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="base.theta_final" valueReference="24" description="desired base attitude at the end" causality="parameter" variability="fixed" declaredType="rad" start="0.08726646259971647"/>
    <Boolean name="split_auto" valueReference="25" description="split the base rotation between the arms automatically (largest feasibility margin); false: use &lt;arm&gt;.share" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="mission.theta_start[1]" valueReference="26" description="absolute link angle at the start" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="mission.theta_start[2]" valueReference="27" description="absolute link angle at the start" causality="parameter" variability="fixed" declaredType="rad" start="0.5235987755982988"/>
    <Float64 name="mission.theta_final[1]" valueReference="28" description="absolute link angle at the end" causality="parameter" variability="fixed" declaredType="rad" start="0.5235987755982988"/>
    <Float64 name="mission.theta_final[2]" valueReference="29" description="absolute link angle at the end" causality="parameter" variability="fixed" declaredType="rad" start="1.0471975511965976"/>
    <Boolean name="mission.b4_auto" valueReference="30" description="choose b4 by the paper&apos;s rule (largest range of final base attitudes); false: use b4" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="mission.b4" valueReference="31" description="leading coefficient of the quartic u = g(w)" causality="parameter" variability="fixed" declaredType="kg.m2" start="20.0"/>
    <Float64 name="mission.share" valueReference="32" description="this arm&apos;s share of the base rotation when split_auto = false" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="balance.theta_start[1]" valueReference="33" description="absolute link angle at the start" causality="parameter" variability="fixed" declaredType="rad" start="3.141592653589793"/>
    <Float64 name="balance.theta_start[2]" valueReference="34" description="absolute link angle at the start" causality="parameter" variability="fixed" declaredType="rad" start="2.6179938779914944"/>
    <Float64 name="balance.theta_final[1]" valueReference="35" description="absolute link angle at the end" causality="parameter" variability="fixed" declaredType="rad" start="2.443460952792061"/>
    <Float64 name="balance.theta_final[2]" valueReference="36" description="absolute link angle at the end" causality="parameter" variability="fixed" declaredType="rad" start="1.7453292519943295"/>
    <Boolean name="balance.b4_auto" valueReference="37" description="choose b4 by the paper&apos;s rule (largest range of final base attitudes); false: use b4" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="balance.b4" valueReference="38" description="leading coefficient of the quartic u = g(w)" causality="parameter" variability="fixed" declaredType="kg.m2" start="20.0"/>
    <Float64 name="balance.share" valueReference="39" description="this arm&apos;s share of the base rotation when split_auto = false" causality="parameter" variability="fixed" declaredType="rad" start="0.0"/>
    <Float64 name="mission.b4_used" valueReference="40" description="b4 used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg.m2"/>
    <Float64 name="mission.share_used" valueReference="41" description="this arm&apos;s share of the base rotation used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="balance.b4_used" valueReference="42" description="b4 used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="kg.m2"/>
    <Float64 name="balance.share_used" valueReference="43" description="this arm&apos;s share of the base rotation used by the plan" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="base.theta_final_min" valueReference="44" description="smallest reachable final base attitude" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="base.theta_final_max" valueReference="45" description="largest reachable final base attitude" causality="calculatedParameter" variability="fixed" initial="calculated" declaredType="rad"/>
    <Float64 name="mission.q_ref[1]" valueReference="46" description="reference relative joint angle" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.q_ref[2]" valueReference="47" description="reference relative joint angle" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.q_ref[1]" valueReference="48" description="reference relative joint angle" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.q_ref[2]" valueReference="49" description="reference relative joint angle" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.dq_ref[1]" valueReference="50" description="reference relative joint rate" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="mission.dq_ref[2]" valueReference="51" description="reference relative joint rate" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="balance.dq_ref[1]" valueReference="52" description="reference relative joint rate" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="balance.dq_ref[2]" valueReference="53" description="reference relative joint rate" causality="output" variability="continuous" declaredType="rad/s"/>
    <Float64 name="mission.ddq_ref[1]" valueReference="54" description="reference relative joint acceleration" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="mission.ddq_ref[2]" valueReference="55" description="reference relative joint acceleration" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="balance.ddq_ref[1]" valueReference="56" description="reference relative joint acceleration" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="balance.ddq_ref[2]" valueReference="57" description="reference relative joint acceleration" causality="output" variability="continuous" declaredType="rad/s2"/>
    <Float64 name="mission.theta_ref[1]" valueReference="58" description="planned absolute link angle" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.theta_ref[2]" valueReference="59" description="planned absolute link angle" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.theta_ref[1]" valueReference="60" description="planned absolute link angle" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.theta_ref[2]" valueReference="61" description="planned absolute link angle" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="base.theta_plan" valueReference="62" description="planned base attitude (both arms&apos; contributions)" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.theta0_share" valueReference="63" description="this arm&apos;s contribution to the base rotation so far" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="mission.c" valueReference="64" description="argument of acos in eq. (23); must stay in [-1, 1]" causality="output" variability="continuous" declaredType="1"/>
    <Float64 name="balance.theta0_share" valueReference="65" description="this arm&apos;s contribution to the base rotation so far" causality="output" variability="continuous" declaredType="rad"/>
    <Float64 name="balance.c" valueReference="66" description="argument of acos in eq. (23); must stay in [-1, 1]" causality="output" variability="continuous" declaredType="1"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="46" dependencies="0"/>
    <Output valueReference="47" dependencies="0"/>
    <Output valueReference="48" dependencies="0"/>
    <Output valueReference="49" dependencies="0"/>
    <Output valueReference="50" dependencies="0"/>
    <Output valueReference="51" dependencies="0"/>
    <Output valueReference="52" dependencies="0"/>
    <Output valueReference="53" dependencies="0"/>
    <Output valueReference="54" dependencies="0"/>
    <Output valueReference="55" dependencies="0"/>
    <Output valueReference="56" dependencies="0"/>
    <Output valueReference="57" dependencies="0"/>
    <Output valueReference="58" dependencies="0"/>
    <Output valueReference="59" dependencies="0"/>
    <Output valueReference="60" dependencies="0"/>
    <Output valueReference="61" dependencies="0"/>
    <Output valueReference="62" dependencies="0"/>
    <Output valueReference="63" dependencies="0"/>
    <Output valueReference="64" dependencies="0"/>
    <Output valueReference="65" dependencies="0"/>
    <Output valueReference="66" dependencies="0"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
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
  </ModelStructure>
</fmiModelDescription>
