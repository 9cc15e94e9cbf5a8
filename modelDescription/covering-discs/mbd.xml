<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-mbd multibody dynamics" guid="{472aa539-8084-0a9c-5873-f3e29de09dd6}" description="Rigid multibody dynamics (joints, drivers, spring-dampers; generalized-alpha index-3) with coupled bodies taking external loads" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="fmu_mbd" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Informative messages: initialization, settling, step statistics"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors: refused calls, invalid values, failed steps"/>
    <Category name="logStatusFatal" description="Fatal errors: internal faults"/>
    <Category name="logAll" description="All messages"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="mbd.gravity.x" valueReference="1" description="gravitational acceleration, world x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.gravity.y" valueReference="2" description="gravitational acceleration, world y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.gravity.z" valueReference="3" description="gravitational acceleration, world z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s2" start="-9.81"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.dt_max" valueReference="4" description="largest internal integration step" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.00025" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.rho_inf" valueReference="5" description="spectral radius at infinity of generalized-alpha (1 = no numerical damping)" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.8" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="front_beam.mass" valueReference="6" description="mass of body front_beam" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="20" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="beam.mass" valueReference="7" description="mass of body beam" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="12" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="link.mass" valueReference="8" description="mass of body link" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="yoke_l.mass" valueReference="9" description="mass of body yoke_l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="yoke_r.mass" valueReference="10" description="mass of body yoke_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.mass" valueReference="11" description="mass of body disc_l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.mass" valueReference="12" description="mass of body disc_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.mass" valueReference="13" description="mass of body roller" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="8" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="travel.scale" valueReference="14" description="multiplier of the prescribed velocity of joint travel" causality="parameter" variability="tunable" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="open_l.scale" valueReference="15" description="multiplier of the prescribed velocity of joint open_l" causality="parameter" variability="tunable" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="spring1.stiffness" valueReference="16" description="stiffness of spring-damper spring1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="16700" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring1.damping" valueReference="17" description="damping of spring-damper spring1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="200" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring1.free_length" valueReference="18" description="free length of spring-damper spring1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.28397" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring1.preload" valueReference="19" description="preload of spring-damper spring1 (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring2.stiffness" valueReference="20" description="stiffness of spring-damper spring2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="16700" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring2.damping" valueReference="21" description="damping of spring-damper spring2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="100" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring2.free_length" valueReference="22" description="free length of spring-damper spring2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.09712" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring2.preload" valueReference="23" description="preload of spring-damper spring2 (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop1.damping" valueReference="24" description="damping of spring-damper stop1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop1.free_length" valueReference="25" description="free length of spring-damper stop1" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.27397" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop1.preload" valueReference="26" description="preload of spring-damper stop1 (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop2.damping" valueReference="27" description="damping of spring-damper stop2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop2.free_length" valueReference="28" description="free length of spring-damper stop2" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.09112" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop2.preload" valueReference="29" description="preload of spring-damper stop2 (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="open_same.efficiency" valueReference="30" description="efficiency of coupler open_same (driven side)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force.x" valueReference="31" description="external force on disc_l at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force.y" valueReference="32" description="external force on disc_l at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force.z" valueReference="33" description="external force on disc_l at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque.x" valueReference="34" description="external torque on disc_l, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque.y" valueReference="35" description="external torque on disc_l, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque.z" valueReference="36" description="external torque on disc_l, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force.x" valueReference="37" description="external force on disc_r at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force.y" valueReference="38" description="external force on disc_r at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force.z" valueReference="39" description="external force on disc_r at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque.x" valueReference="40" description="external torque on disc_r, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque.y" valueReference="41" description="external torque on disc_r, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque.z" valueReference="42" description="external torque on disc_r, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.x" valueReference="43" description="external force on roller at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.y" valueReference="44" description="external force on roller at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.z" valueReference="45" description="external force on roller at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.x" valueReference="46" description="external torque on roller, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.y" valueReference="47" description="external torque on roller, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.z" valueReference="48" description="external torque on roller, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.pos.x" valueReference="49" description="position of the centre of mass of disc_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.pos.y" valueReference="50" description="position of the centre of mass of disc_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.pos.z" valueReference="51" description="position of the centre of mass of disc_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.quat.w" valueReference="52" description="orientation quaternion of disc_l (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.quat.x" valueReference="53" description="orientation quaternion of disc_l (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.quat.y" valueReference="54" description="orientation quaternion of disc_l (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.quat.z" valueReference="55" description="orientation quaternion of disc_l (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.vel.x" valueReference="56" description="velocity of the centre of mass of disc_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.vel.y" valueReference="57" description="velocity of the centre of mass of disc_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.vel.z" valueReference="58" description="velocity of the centre of mass of disc_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.omega.x" valueReference="59" description="angular velocity of disc_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.omega.y" valueReference="60" description="angular velocity of disc_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.omega.z" valueReference="61" description="angular velocity of disc_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.pos.x" valueReference="62" description="position of the centre of mass of disc_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.pos.y" valueReference="63" description="position of the centre of mass of disc_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.pos.z" valueReference="64" description="position of the centre of mass of disc_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.quat.w" valueReference="65" description="orientation quaternion of disc_r (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.quat.x" valueReference="66" description="orientation quaternion of disc_r (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.quat.y" valueReference="67" description="orientation quaternion of disc_r (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.quat.z" valueReference="68" description="orientation quaternion of disc_r (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.vel.x" valueReference="69" description="velocity of the centre of mass of disc_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.vel.y" valueReference="70" description="velocity of the centre of mass of disc_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.vel.z" valueReference="71" description="velocity of the centre of mass of disc_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.omega.x" valueReference="72" description="angular velocity of disc_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.omega.y" valueReference="73" description="angular velocity of disc_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.omega.z" valueReference="74" description="angular velocity of disc_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.x" valueReference="75" description="position of the centre of mass of roller, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.y" valueReference="76" description="position of the centre of mass of roller, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.z" valueReference="77" description="position of the centre of mass of roller, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.w" valueReference="78" description="orientation quaternion of roller (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.x" valueReference="79" description="orientation quaternion of roller (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.y" valueReference="80" description="orientation quaternion of roller (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.z" valueReference="81" description="orientation quaternion of roller (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.x" valueReference="82" description="velocity of the centre of mass of roller, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.y" valueReference="83" description="velocity of the centre of mass of roller, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.z" valueReference="84" description="velocity of the centre of mass of roller, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.x" valueReference="85" description="angular velocity of roller, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.y" valueReference="86" description="angular velocity of roller, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.z" valueReference="87" description="angular velocity of roller, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="spring1.length" valueReference="88" description="length of spring-damper spring1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="spring1.force" valueReference="89" description="force of spring-damper spring1 (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="spring2.length" valueReference="90" description="length of spring-damper spring2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="spring2.force" valueReference="91" description="force of spring-damper spring2 (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stop1.length" valueReference="92" description="length of spring-damper stop1" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stop1.force" valueReference="93" description="force of spring-damper stop1 (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stop2.length" valueReference="94" description="length of spring-damper stop2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stop2.force" valueReference="95" description="force of spring-damper stop2 (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="travel.q" valueReference="96" description="coordinate of prismatic joint travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="travel.effort" valueReference="97" description="force or torque the driver of travel applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="Joint_2.q" valueReference="98" description="coordinate of revolute joint Joint_2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="Joint_3.q" valueReference="99" description="coordinate of revolute joint Joint_3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="open_l.q" valueReference="100" description="coordinate of revolute joint open_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="open_l.effort" valueReference="101" description="force or torque the driver of open_l applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="open_r.q" valueReference="102" description="coordinate of revolute joint open_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="spin_l.q" valueReference="103" description="coordinate of revolute joint spin_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="spin_r.q" valueReference="104" description="coordinate of revolute joint spin_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="Joint_5.q" valueReference="105" description="coordinate of revolute joint Joint_5" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="open_same.effort" valueReference="106" description="generalized force of coupler open_same on its output joint" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.energy" valueReference="107" description="mechanical energy: kinetic + gravitational + spring" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.drift" valueReference="108" description="largest constraint violation |Φ| (m or rad)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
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
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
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
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
