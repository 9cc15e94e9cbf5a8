<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-dem soil DEM" guid="{2d890a64-1e8f-5579-2ecd-26e31629f566}" description="Soil DEM (Hertz-Mindlin spheres) with kinematic tool bodies; tool loads averaged over the step" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="fmu_dem" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="J/m2">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="soil.density" valueReference="1" description="Soil particle density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="2670" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.youngs_modulus" valueReference="2" description="Soil particle Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="125000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.poisson" valueReference="3" description="Soil particle Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.25" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="tool.density" valueReference="4" description="Tool density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7860" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.youngs_modulus" valueReference="5" description="Tool Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="203260000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.poisson" valueReference="6" description="Tool Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.28" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="wall.density" valueReference="7" description="Container wall density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7860" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wall.youngs_modulus" valueReference="8" description="Container wall Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="203260000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wall.poisson" valueReference="9" description="Container wall Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.28" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.restitution" valueReference="10" description="Soil-soil coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.51" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.friction" valueReference="11" description="Soil-soil static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.63" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.rolling_friction" valueReference="12" description="Soil-soil rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.34" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.normal.plasticity_ratio" valueReference="13" description="Soil-soil EEPA contact plasticity ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.normal.tensile_exponent" valueReference="14" description="Soil-soil EEPA tensile exponent [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.69" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.normal.surface_energy" valueReference="15" description="Soil-soil EEPA surface energy [J/m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/m2" start="76" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.normal.pull_off_force" valueReference="16" description="Soil-soil EEPA constant pull-off force (&lt;= 0, attractive) [N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" max="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.normal.tangential_stiffness_multiplier" valueReference="17" description="Soil-soil EEPA tangential stiffness multiplier [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.59" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.restitution" valueReference="18" description="Soil-tool coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.56" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.friction" valueReference="19" description="Soil-tool static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.58" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.rolling_friction" valueReference="20" description="Soil-tool rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.44" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.restitution" valueReference="21" description="Soil-wall coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.56" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.friction" valueReference="22" description="Soil-wall static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.58" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.rolling_friction" valueReference="23" description="Soil-wall rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.44" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.radius" valueReference="24" description="Nominal particle radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.007" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.spread" valueReference="25" description="Relative size spread (uniform half width or normal std dev; 0 = monodisperse) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0" max="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="bed.count" valueReference="26" description="Number of particles (0 = use bed.fill_height) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="2147483647.5"/>
    </ScalarVariable>
    <ScalarVariable name="bed.fill_height" valueReference="27" description="Target settled bed height above the floor (0 = use bed.count) [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.14" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.seed" valueReference="28" description="Random seed of the bed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="2025" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_time" valueReference="29" description="Settling time limit [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.8" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_speed" valueReference="30" description="Settled when the largest particle speed is below this [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.02" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.lattice_gap" valueReference="31" description="Initial lattice gap relative to the largest diameter [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt" valueReference="32" description="Time step (0 = use dt_fraction_of_rayleigh) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt_fraction_of_rayleigh" valueReference="33" description="Time step as a fraction of the Rayleigh time (0 = use dt) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2" min="0" max="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.max_speed" valueReference="34" description="Blow-up bound on particle speed [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="100" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.gravity" valueReference="35" description="Gravitational acceleration (along -z) [m/s2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.skin" valueReference="36" description="Neighbour-list skin [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.00175" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="container.removal_margin" valueReference="37" description="Particles farther outside the container are removed [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.shape.diameter" valueReference="38" description="Tool `wheel_l` generated shape: diameter [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.shape.width" valueReference="39" description="Tool `wheel_l` generated shape: width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.shape.inclination_deg" valueReference="40" description="Tool `wheel_l` generated shape: inclination_deg [deg]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.shape.segments" valueReference="41" description="Tool `wheel_l` generated shape: segments [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="48" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.shape.diameter" valueReference="42" description="Tool `wheel_r` generated shape: diameter [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.shape.width" valueReference="43" description="Tool `wheel_r` generated shape: width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.shape.inclination_deg" valueReference="44" description="Tool `wheel_r` generated shape: inclination_deg [deg]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.shape.segments" valueReference="45" description="Tool `wheel_r` generated shape: segments [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="48" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_every" valueReference="46" description="VTK snapshot every N communication steps (0 = off) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_interval" valueReference="47" description="VTK snapshot every T seconds of simulation time (0 = off) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.x" valueReference="48" description="Tool wheel_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.y" valueReference="49" description="Tool wheel_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.z" valueReference="50" description="Tool wheel_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.w" valueReference="51" description="Tool wheel_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.x" valueReference="52" description="Tool wheel_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.y" valueReference="53" description="Tool wheel_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.z" valueReference="54" description="Tool wheel_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.x" valueReference="55" description="Tool wheel_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.y" valueReference="56" description="Tool wheel_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.z" valueReference="57" description="Tool wheel_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.x" valueReference="58" description="Tool wheel_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.y" valueReference="59" description="Tool wheel_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.z" valueReference="60" description="Tool wheel_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.x" valueReference="61" description="Tool wheel_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.y" valueReference="62" description="Tool wheel_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.z" valueReference="63" description="Tool wheel_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.w" valueReference="64" description="Tool wheel_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.x" valueReference="65" description="Tool wheel_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.y" valueReference="66" description="Tool wheel_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.z" valueReference="67" description="Tool wheel_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.x" valueReference="68" description="Tool wheel_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.y" valueReference="69" description="Tool wheel_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.z" valueReference="70" description="Tool wheel_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.x" valueReference="71" description="Tool wheel_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.y" valueReference="72" description="Tool wheel_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.z" valueReference="73" description="Tool wheel_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.pos.x" valueReference="74" description="Tool opener: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.55"/>
    </ScalarVariable>
    <ScalarVariable name="opener.pos.y" valueReference="75" description="Tool opener: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="opener.pos.z" valueReference="76" description="Tool opener: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.6"/>
    </ScalarVariable>
    <ScalarVariable name="opener.quat.w" valueReference="77" description="Tool opener: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="opener.quat.x" valueReference="78" description="Tool opener: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.quat.y" valueReference="79" description="Tool opener: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.quat.z" valueReference="80" description="Tool opener: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.vel.x" valueReference="81" description="Tool opener: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.vel.y" valueReference="82" description="Tool opener: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.vel.z" valueReference="83" description="Tool opener: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.omega.x" valueReference="84" description="Tool opener: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.omega.y" valueReference="85" description="Tool opener: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="opener.omega.z" valueReference="86" description="Tool opener: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.x" valueReference="87" description="Tool wheel_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.y" valueReference="88" description="Tool wheel_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.z" valueReference="89" description="Tool wheel_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.x" valueReference="90" description="Tool wheel_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.y" valueReference="91" description="Tool wheel_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.z" valueReference="92" description="Tool wheel_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force_inst.x" valueReference="93" description="Tool wheel_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force_inst.y" valueReference="94" description="Tool wheel_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force_inst.z" valueReference="95" description="Tool wheel_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque_inst.x" valueReference="96" description="Tool wheel_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque_inst.y" valueReference="97" description="Tool wheel_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque_inst.z" valueReference="98" description="Tool wheel_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.x" valueReference="99" description="Tool wheel_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.y" valueReference="100" description="Tool wheel_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.z" valueReference="101" description="Tool wheel_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.x" valueReference="102" description="Tool wheel_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.y" valueReference="103" description="Tool wheel_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.z" valueReference="104" description="Tool wheel_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force_inst.x" valueReference="105" description="Tool wheel_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force_inst.y" valueReference="106" description="Tool wheel_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force_inst.z" valueReference="107" description="Tool wheel_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque_inst.x" valueReference="108" description="Tool wheel_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque_inst.y" valueReference="109" description="Tool wheel_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque_inst.z" valueReference="110" description="Tool wheel_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force.x" valueReference="111" description="Tool opener: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force.y" valueReference="112" description="Tool opener: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force.z" valueReference="113" description="Tool opener: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque.x" valueReference="114" description="Tool opener: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque.y" valueReference="115" description="Tool opener: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque.z" valueReference="116" description="Tool opener: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force_inst.x" valueReference="117" description="Tool opener: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force_inst.y" valueReference="118" description="Tool opener: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force_inst.z" valueReference="119" description="Tool opener: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque_inst.x" valueReference="120" description="Tool opener: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque_inst.y" valueReference="121" description="Tool opener: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque_inst.z" valueReference="122" description="Tool opener: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.kinetic_energy" valueReference="123" description="Kinetic energy of the particles, translational + rotational" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="dem.particle_count" valueReference="124" description="Number of particles in the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed" valueReference="125" description="Largest particle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dem.removed_count" valueReference="126" description="Particles removed for leaving the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bed.surface_z" valueReference="127" description="Bed surface height over the container (mean of column tops; the floor height without particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed_peak" valueReference="128" description="Largest particle speed since the start of the run" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="bonds.intact" valueReference="129" description="Intact bonds (straw, listed pairs)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bonds.broken" valueReference="130" description="Bonds broken so far" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="penetrometer.mean_resistance" valueReference="131" description="Mean penetration resistance at cvsc_depth (0 before the measurement)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="penetrometer.cvsc" valueReference="132" description="Coefficient of variation of soil compaction at cvsc_depth [%]" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force_peak" valueReference="133" description="Tool wheel_l: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force_mean" valueReference="134" description="Tool wheel_l: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque_peak" valueReference="135" description="Tool wheel_l: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque_mean" valueReference="136" description="Tool wheel_l: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force_peak" valueReference="137" description="Tool wheel_r: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force_mean" valueReference="138" description="Tool wheel_r: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque_peak" valueReference="139" description="Tool wheel_r: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque_mean" valueReference="140" description="Tool wheel_r: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force_peak" valueReference="141" description="Tool opener: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="opener.force_mean" valueReference="142" description="Tool opener: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque_peak" valueReference="143" description="Tool opener: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="opener.torque_mean" valueReference="144" description="Tool opener: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
