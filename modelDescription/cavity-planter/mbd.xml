<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-mbd multibody dynamics" guid="{61d4760d-5026-3cfd-314d-57ecceb3ac37}" description="Rigid multibody dynamics (joints, drivers, spring-dampers; generalized-alpha index-3) with coupled bodies taking external loads" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="sled.mass" valueReference="6" description="mass of body sled" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="frame.mass" valueReference="7" description="mass of body frame" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="20" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.mass" valueReference="8" description="mass of body wheel_l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.mass" valueReference="9" description="mass of body wheel_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="shaft.mass" valueReference="10" description="mass of body shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="crank_l.mass" valueReference="11" description="mass of body crank_l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.mass" valueReference="12" description="mass of body former_l" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="crank_r.mass" valueReference="13" description="mass of body crank_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.mass" valueReference="14" description="mass of body former_r" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="axle_l.speed" valueReference="15" description="driven speed of joint axle_l after its ramp" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" start="3.2"/>
    </ScalarVariable>
    <ScalarVariable name="input.speed" valueReference="16" description="driven speed of joint input after its ramp" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" start="11.5"/>
    </ScalarVariable>
    <ScalarVariable name="guide.stiffness" valueReference="17" description="vertical contact stiffness of road guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="20000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="guide.damping" valueReference="18" description="vertical contact damping of road guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="400" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="guide.free_height" valueReference="19" description="height of the wheel marker above road guide at zero contact force" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.312"/>
    </ScalarVariable>
    <ScalarVariable name="guide.offset" valueReference="20" description="travel distance on road guide at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="guide.scale" valueReference="21" description="multiplier of the profile heights of road guide (1: as given, 0: flat)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="guide.grain" valueReference="22" description="diameter of the particles of road guide's surface (0: a continuum)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="guide.wheel_radius" valueReference="23" description="radius of the wheel rolling over the particles of road guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.312" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.efficiency" valueReference="24" description="efficiency of coupler axle (driven side)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="chain_l.efficiency" valueReference="25" description="efficiency of coupler chain_l (driven side)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="chain_r.efficiency" valueReference="26" description="efficiency of coupler chain_r (driven side)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="gear_l.efficiency" valueReference="27" description="efficiency of coupler gear_l (driven side)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="gear_r.efficiency" valueReference="28" description="efficiency of coupler gear_r (driven side)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.x" valueReference="29" description="external force on wheel_l at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.y" valueReference="30" description="external force on wheel_l at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.z" valueReference="31" description="external force on wheel_l at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.x" valueReference="32" description="external torque on wheel_l, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.y" valueReference="33" description="external torque on wheel_l, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.z" valueReference="34" description="external torque on wheel_l, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.x" valueReference="35" description="external force on wheel_r at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.y" valueReference="36" description="external force on wheel_r at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.z" valueReference="37" description="external force on wheel_r at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.x" valueReference="38" description="external torque on wheel_r, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.y" valueReference="39" description="external torque on wheel_r, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.z" valueReference="40" description="external torque on wheel_r, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force.x" valueReference="41" description="external force on former_l at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force.y" valueReference="42" description="external force on former_l at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force.z" valueReference="43" description="external force on former_l at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque.x" valueReference="44" description="external torque on former_l, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque.y" valueReference="45" description="external torque on former_l, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque.z" valueReference="46" description="external torque on former_l, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force.x" valueReference="47" description="external force on former_r at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force.y" valueReference="48" description="external force on former_r at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force.z" valueReference="49" description="external force on former_r at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque.x" valueReference="50" description="external torque on former_r, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque.y" valueReference="51" description="external torque on former_r, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque.z" valueReference="52" description="external torque on former_r, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.x" valueReference="53" description="position of the centre of mass of wheel_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.y" valueReference="54" description="position of the centre of mass of wheel_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.z" valueReference="55" description="position of the centre of mass of wheel_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.w" valueReference="56" description="orientation quaternion of wheel_l (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.x" valueReference="57" description="orientation quaternion of wheel_l (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.y" valueReference="58" description="orientation quaternion of wheel_l (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.z" valueReference="59" description="orientation quaternion of wheel_l (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.x" valueReference="60" description="velocity of the centre of mass of wheel_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.y" valueReference="61" description="velocity of the centre of mass of wheel_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.z" valueReference="62" description="velocity of the centre of mass of wheel_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.x" valueReference="63" description="angular velocity of wheel_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.y" valueReference="64" description="angular velocity of wheel_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.z" valueReference="65" description="angular velocity of wheel_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.x" valueReference="66" description="position of the centre of mass of wheel_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.y" valueReference="67" description="position of the centre of mass of wheel_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.z" valueReference="68" description="position of the centre of mass of wheel_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.w" valueReference="69" description="orientation quaternion of wheel_r (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.x" valueReference="70" description="orientation quaternion of wheel_r (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.y" valueReference="71" description="orientation quaternion of wheel_r (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.z" valueReference="72" description="orientation quaternion of wheel_r (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.x" valueReference="73" description="velocity of the centre of mass of wheel_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.y" valueReference="74" description="velocity of the centre of mass of wheel_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.z" valueReference="75" description="velocity of the centre of mass of wheel_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.x" valueReference="76" description="angular velocity of wheel_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.y" valueReference="77" description="angular velocity of wheel_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.z" valueReference="78" description="angular velocity of wheel_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.pos.x" valueReference="79" description="position of the centre of mass of former_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.pos.y" valueReference="80" description="position of the centre of mass of former_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.pos.z" valueReference="81" description="position of the centre of mass of former_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.quat.w" valueReference="82" description="orientation quaternion of former_l (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="former_l.quat.x" valueReference="83" description="orientation quaternion of former_l (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="former_l.quat.y" valueReference="84" description="orientation quaternion of former_l (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="former_l.quat.z" valueReference="85" description="orientation quaternion of former_l (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="former_l.vel.x" valueReference="86" description="velocity of the centre of mass of former_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.vel.y" valueReference="87" description="velocity of the centre of mass of former_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.vel.z" valueReference="88" description="velocity of the centre of mass of former_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.omega.x" valueReference="89" description="angular velocity of former_l, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.omega.y" valueReference="90" description="angular velocity of former_l, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.omega.z" valueReference="91" description="angular velocity of former_l, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.pos.x" valueReference="92" description="position of the centre of mass of former_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.pos.y" valueReference="93" description="position of the centre of mass of former_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.pos.z" valueReference="94" description="position of the centre of mass of former_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.quat.w" valueReference="95" description="orientation quaternion of former_r (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="former_r.quat.x" valueReference="96" description="orientation quaternion of former_r (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="former_r.quat.y" valueReference="97" description="orientation quaternion of former_r (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="former_r.quat.z" valueReference="98" description="orientation quaternion of former_r (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="former_r.vel.x" valueReference="99" description="velocity of the centre of mass of former_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.vel.y" valueReference="100" description="velocity of the centre of mass of former_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.vel.z" valueReference="101" description="velocity of the centre of mass of former_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.omega.x" valueReference="102" description="angular velocity of former_r, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.omega.y" valueReference="103" description="angular velocity of former_r, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.omega.z" valueReference="104" description="angular velocity of former_r, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="travel.q" valueReference="105" description="coordinate of prismatic joint travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="lift.q" valueReference="106" description="coordinate of prismatic joint lift" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="axle_l.q" valueReference="107" description="coordinate of revolute joint axle_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="axle_l.effort" valueReference="108" description="force or torque the driver of axle_l applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="axle_r.q" valueReference="109" description="coordinate of revolute joint axle_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="input.q" valueReference="110" description="coordinate of revolute joint input" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="input.effort" valueReference="111" description="force or torque the driver of input applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_l.q" valueReference="112" description="coordinate of revolute joint hinge_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="hinge_r.q" valueReference="113" description="coordinate of revolute joint hinge_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pin_l.q" valueReference="114" description="coordinate of revolute joint pin_l" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="pin_r.q" valueReference="115" description="coordinate of revolute joint pin_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="axle.effort" valueReference="116" description="generalized force of coupler axle on its output joint" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chain_l.effort" valueReference="117" description="generalized force of coupler chain_l on its output joint" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="chain_r.effort" valueReference="118" description="generalized force of coupler chain_r on its output joint" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="gear_l.effort" valueReference="119" description="generalized force of coupler gear_l on its output joint" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="gear_r.effort" valueReference="120" description="generalized force of coupler gear_r on its output joint" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="guide.height" valueReference="121" description="height of road guide under the wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="guide.force" valueReference="122" description="vertical contact force of road guide on the wheel (up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="guide.distance" valueReference="123" description="travel distance on road guide" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.energy" valueReference="124" description="mechanical energy: kinetic + gravitational + spring" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.drift" valueReference="125" description="largest constraint violation |Φ| (m or rad)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
