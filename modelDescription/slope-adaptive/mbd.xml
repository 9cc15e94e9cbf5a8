<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-mbd multibody dynamics" guid="{9ed77614-07ec-e936-142e-95b2edf3cdfd}" description="Rigid multibody dynamics (joints, drivers, spring-dampers; generalized-alpha index-3) with coupled bodies taking external loads" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="carriage.mass" valueReference="6" description="mass of body carriage" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="50" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mast.mass" valueReference="7" description="mass of body mast" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="frame.mass" valueReference="8" description="mass of body frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="20" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.mass" valueReference="9" description="mass of body opener" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bar.mass" valueReference="10" description="mass of body bar" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="arm_l.mass" valueReference="11" description="mass of body arm_l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="arm_r.mass" valueReference="12" description="mass of body arm_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_l.mass" valueReference="13" description="mass of body hinge_l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_r.mass" valueReference="14" description="mass of body hinge_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="fork_l.mass" valueReference="15" description="mass of body fork_l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="fork_r.mass" valueReference="16" description="mass of body fork_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.mass" valueReference="17" description="mass of body wheel_l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="4" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.mass" valueReference="18" description="mass of body wheel_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="4" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="travel.scale" valueReference="19" description="multiplier of the prescribed velocity of joint travel" causality="parameter" variability="tunable" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="roll.scale" valueReference="20" description="multiplier of the prescribed velocity of joint roll" causality="parameter" variability="tunable" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="lky.scale" valueReference="21" description="multiplier of the prescribed velocity of joint lky" causality="parameter" variability="tunable" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="lkz_l.scale" valueReference="22" description="multiplier of the prescribed velocity of joint lkz_l" causality="parameter" variability="tunable" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="tilt_l.scale" valueReference="23" description="multiplier of the prescribed velocity of joint tilt_l" causality="parameter" variability="tunable" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="spring_l.stiffness" valueReference="24" description="stiffness of spring-damper spring_l" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring_l.damping" valueReference="25" description="damping of spring-damper spring_l" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="300" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring_l.free_length" valueReference="26" description="free length of spring-damper spring_l" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.3006" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring_l.preload" valueReference="27" description="preload of spring-damper spring_l (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring_r.stiffness" valueReference="28" description="stiffness of spring-damper spring_r" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="10000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring_r.damping" valueReference="29" description="damping of spring-damper spring_r" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="300" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring_r.free_length" valueReference="30" description="free length of spring-damper spring_r" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.3006" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring_r.preload" valueReference="31" description="preload of spring-damper spring_r (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop_l.damping" valueReference="32" description="damping of spring-damper stop_l" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop_l.free_length" valueReference="33" description="free length of spring-damper stop_l" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.2088" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop_l.preload" valueReference="34" description="preload of spring-damper stop_l (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop_r.damping" valueReference="35" description="damping of spring-damper stop_r" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop_r.free_length" valueReference="36" description="free length of spring-damper stop_r" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.2088" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="stop_r.preload" valueReference="37" description="preload of spring-damper stop_r (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="lkz_same.efficiency" valueReference="38" description="efficiency of coupler lkz_same (driven side)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="tilt_same.efficiency" valueReference="39" description="efficiency of coupler tilt_same (driven side)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.x" valueReference="40" description="external force on wheel_l at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.y" valueReference="41" description="external force on wheel_l at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.z" valueReference="42" description="external force on wheel_l at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.x" valueReference="43" description="external torque on wheel_l, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.y" valueReference="44" description="external torque on wheel_l, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.z" valueReference="45" description="external torque on wheel_l, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.x" valueReference="46" description="external force on wheel_r at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.y" valueReference="47" description="external force on wheel_r at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.z" valueReference="48" description="external force on wheel_r at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.x" valueReference="49" description="external torque on wheel_r, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.y" valueReference="50" description="external torque on wheel_r, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.z" valueReference="51" description="external torque on wheel_r, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force.x" valueReference="52" description="external force on opener at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force.y" valueReference="53" description="external force on opener at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force.z" valueReference="54" description="external force on opener at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque.x" valueReference="55" description="external torque on opener, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque.y" valueReference="56" description="external torque on opener, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque.z" valueReference="57" description="external torque on opener, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.x" valueReference="58" description="position of the centre of mass of wheel_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.y" valueReference="59" description="position of the centre of mass of wheel_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.z" valueReference="60" description="position of the centre of mass of wheel_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.w" valueReference="61" description="orientation quaternion of wheel_l (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.x" valueReference="62" description="orientation quaternion of wheel_l (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.y" valueReference="63" description="orientation quaternion of wheel_l (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.z" valueReference="64" description="orientation quaternion of wheel_l (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.x" valueReference="65" description="velocity of the centre of mass of wheel_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.y" valueReference="66" description="velocity of the centre of mass of wheel_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.z" valueReference="67" description="velocity of the centre of mass of wheel_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.x" valueReference="68" description="angular velocity of wheel_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.y" valueReference="69" description="angular velocity of wheel_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.z" valueReference="70" description="angular velocity of wheel_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.x" valueReference="71" description="position of the centre of mass of wheel_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.y" valueReference="72" description="position of the centre of mass of wheel_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.z" valueReference="73" description="position of the centre of mass of wheel_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.w" valueReference="74" description="orientation quaternion of wheel_r (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.x" valueReference="75" description="orientation quaternion of wheel_r (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.y" valueReference="76" description="orientation quaternion of wheel_r (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.z" valueReference="77" description="orientation quaternion of wheel_r (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.x" valueReference="78" description="velocity of the centre of mass of wheel_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.y" valueReference="79" description="velocity of the centre of mass of wheel_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.z" valueReference="80" description="velocity of the centre of mass of wheel_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.x" valueReference="81" description="angular velocity of wheel_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.y" valueReference="82" description="angular velocity of wheel_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.z" valueReference="83" description="angular velocity of wheel_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="opener.pos.x" valueReference="84" description="position of the centre of mass of opener, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.pos.y" valueReference="85" description="position of the centre of mass of opener, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.pos.z" valueReference="86" description="position of the centre of mass of opener, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.quat.w" valueReference="87" description="orientation quaternion of opener (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="opener.quat.x" valueReference="88" description="orientation quaternion of opener (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="opener.quat.y" valueReference="89" description="orientation quaternion of opener (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="opener.quat.z" valueReference="90" description="orientation quaternion of opener (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="opener.vel.x" valueReference="91" description="velocity of the centre of mass of opener, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="opener.vel.y" valueReference="92" description="velocity of the centre of mass of opener, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="opener.vel.z" valueReference="93" description="velocity of the centre of mass of opener, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="opener.omega.x" valueReference="94" description="angular velocity of opener, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="opener.omega.y" valueReference="95" description="angular velocity of opener, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="opener.omega.z" valueReference="96" description="angular velocity of opener, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="spring_l.length" valueReference="97" description="length of spring-damper spring_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="spring_l.force" valueReference="98" description="force of spring-damper spring_l (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="spring_r.length" valueReference="99" description="length of spring-damper spring_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="spring_r.force" valueReference="100" description="force of spring-damper spring_r (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stop_l.length" valueReference="101" description="length of spring-damper stop_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stop_l.force" valueReference="102" description="force of spring-damper stop_l (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="stop_r.length" valueReference="103" description="length of spring-damper stop_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stop_r.force" valueReference="104" description="force of spring-damper stop_r (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="travel.q" valueReference="105" description="coordinate of prismatic joint travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="travel.effort" valueReference="106" description="force or torque the driver of travel applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lower.q" valueReference="107" description="coordinate of prismatic joint lower" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="lower.effort" valueReference="108" description="force or torque the driver of lower applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roll.q" valueReference="109" description="coordinate of revolute joint roll" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="roll.effort" valueReference="110" description="force or torque the driver of roll applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="lky.q" valueReference="111" description="coordinate of prismatic joint lky" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="lky.effort" valueReference="112" description="force or torque the driver of lky applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="pivot_l.q" valueReference="113" description="coordinate of revolute joint pivot_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pivot_r.q" valueReference="114" description="coordinate of revolute joint pivot_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="lkz_l.q" valueReference="115" description="coordinate of prismatic joint lkz_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="lkz_l.effort" valueReference="116" description="force or torque the driver of lkz_l applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lkz_r.q" valueReference="117" description="coordinate of prismatic joint lkz_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tilt_l.q" valueReference="118" description="coordinate of revolute joint tilt_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="tilt_l.effort" valueReference="119" description="force or torque the driver of tilt_l applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="tilt_r.q" valueReference="120" description="coordinate of revolute joint tilt_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="axle_l.q" valueReference="121" description="coordinate of revolute joint axle_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="axle_r.q" valueReference="122" description="coordinate of revolute joint axle_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="lkz_same.effort" valueReference="123" description="generalized force of coupler lkz_same on its output joint" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tilt_same.effort" valueReference="124" description="generalized force of coupler tilt_same on its output joint" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.energy" valueReference="125" description="mechanical energy: kinetic + gravitational + spring" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.drift" valueReference="126" description="largest constraint violation |Φ| (m or rad)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
