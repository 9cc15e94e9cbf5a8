<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-dem soil DEM" guid="{40ffe5d8-947a-eca8-ab93-e3f82b5998e8}" description="Soil DEM (Hertz-Mindlin spheres) with kinematic tool bodies; tool loads averaged over the step" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
      <Real unit="kg/m3" start="1950" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.youngs_modulus" valueReference="2" description="Soil particle Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="6825000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.poisson" valueReference="3" description="Soil particle Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.25" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="tool.density" valueReference="4" description="Tool density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7850" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.youngs_modulus" valueReference="5" description="Tool Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="206000000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.poisson" valueReference="6" description="Tool Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="wall.density" valueReference="7" description="Container wall density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7850" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wall.youngs_modulus" valueReference="8" description="Container wall Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="206000000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wall.poisson" valueReference="9" description="Container wall Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.restitution" valueReference="10" description="Soil-soil coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.friction" valueReference="11" description="Soil-soil static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.rolling_friction" valueReference="12" description="Soil-soil rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.03" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.cohesion.surface_energy" valueReference="13" description="Soil-soil JKR surface energy [J/m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/m2" start="0.55" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.restitution" valueReference="14" description="Soil-tool coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.friction" valueReference="15" description="Soil-tool static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.rolling_friction" valueReference="16" description="Soil-tool rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.restitution" valueReference="17" description="Soil-wall coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.friction" valueReference="18" description="Soil-wall static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.rolling_friction" valueReference="19" description="Soil-wall rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.radius" valueReference="20" description="Nominal particle radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.spread" valueReference="21" description="Relative size spread (uniform half width or normal std dev; 0 = monodisperse) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0" max="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="bed.count" valueReference="22" description="Number of particles (0 = use bed.fill_height) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="2147483647.5"/>
    </ScalarVariable>
    <ScalarVariable name="bed.fill_height" valueReference="23" description="Target settled bed height above the floor (0 = use bed.count) [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.065" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.seed" valueReference="24" description="Random seed of the bed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="2000" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_time" valueReference="25" description="Settling time limit [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.8" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_speed" valueReference="26" description="Settled when the largest particle speed is below this [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.02" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.lattice_gap" valueReference="27" description="Initial lattice gap relative to the largest diameter [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt" valueReference="28" description="Time step (0 = use dt_fraction_of_rayleigh) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.00006" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt_fraction_of_rayleigh" valueReference="29" description="Time step as a fraction of the Rayleigh time (0 = use dt) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.max_speed" valueReference="30" description="Blow-up bound on particle speed [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="100" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.gravity" valueReference="31" description="Gravitational acceleration (along -z) [m/s2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.skin" valueReference="32" description="Neighbour-list skin [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="container.removal_margin" valueReference="33" description="Particles farther outside the container are removed [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.shape.diameter" valueReference="34" description="Tool `disc_l` generated shape: diameter [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.shape.sphere_radius" valueReference="35" description="Tool `disc_l` generated shape: sphere_radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.shape.thickness" valueReference="36" description="Tool `disc_l` generated shape: thickness [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.004" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.shape.open_angle_deg" valueReference="37" description="Tool `disc_l` generated shape: open_angle_deg [deg]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.shape.tilt_deg" valueReference="38" description="Tool `disc_l` generated shape: tilt_deg [deg]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.shape.segments" valueReference="39" description="Tool `disc_l` generated shape: segments [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="48" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.shape.rings" valueReference="40" description="Tool `disc_l` generated shape: rings [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="8" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.shape.diameter" valueReference="41" description="Tool `disc_r` generated shape: diameter [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.shape.sphere_radius" valueReference="42" description="Tool `disc_r` generated shape: sphere_radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.shape.thickness" valueReference="43" description="Tool `disc_r` generated shape: thickness [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.004" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.shape.open_angle_deg" valueReference="44" description="Tool `disc_r` generated shape: open_angle_deg [deg]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.shape.tilt_deg" valueReference="45" description="Tool `disc_r` generated shape: tilt_deg [deg]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.shape.segments" valueReference="46" description="Tool `disc_r` generated shape: segments [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="48" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.shape.rings" valueReference="47" description="Tool `disc_r` generated shape: rings [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="8" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.count" valueReference="48" description="Factory `seed1`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.mass" valueReference="49" description="Factory `seed1`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.rate" valueReference="50" description="Factory `seed1`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.start_time" valueReference="51" description="Factory `seed1`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.seed" valueReference="52" description="Factory `seed1`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="11" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.coarse_graining" valueReference="53" description="Factory `seed1`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.size.value" valueReference="54" description="Factory `seed1`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.region.min.x" valueReference="55" description="Factory `seed1`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.34"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.region.min.y" valueReference="56" description="Factory `seed1`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.215"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.region.min.z" valueReference="57" description="Factory `seed1`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.region.max.x" valueReference="58" description="Factory `seed1`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.36"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.region.max.y" valueReference="59" description="Factory `seed1`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.235"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.region.max.z" valueReference="60" description="Factory `seed1`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.velocity.x" valueReference="61" description="Factory `seed1`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.velocity.y" valueReference="62" description="Factory `seed1`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed1.factory.velocity.z" valueReference="63" description="Factory `seed1`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.count" valueReference="64" description="Factory `seed2`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.mass" valueReference="65" description="Factory `seed2`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.rate" valueReference="66" description="Factory `seed2`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.start_time" valueReference="67" description="Factory `seed2`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.seed" valueReference="68" description="Factory `seed2`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="12" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.coarse_graining" valueReference="69" description="Factory `seed2`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.size.value" valueReference="70" description="Factory `seed2`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.region.min.x" valueReference="71" description="Factory `seed2`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.64"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.region.min.y" valueReference="72" description="Factory `seed2`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.215"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.region.min.z" valueReference="73" description="Factory `seed2`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.region.max.x" valueReference="74" description="Factory `seed2`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.66"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.region.max.y" valueReference="75" description="Factory `seed2`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.235"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.region.max.z" valueReference="76" description="Factory `seed2`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.12"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.velocity.x" valueReference="77" description="Factory `seed2`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.velocity.y" valueReference="78" description="Factory `seed2`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed2.factory.velocity.z" valueReference="79" description="Factory `seed2`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_every" valueReference="80" description="VTK snapshot every N communication steps (0 = off) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_interval" valueReference="81" description="VTK snapshot every T seconds of simulation time (0 = off) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.pos.x" valueReference="82" description="Tool disc_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.pos.y" valueReference="83" description="Tool disc_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.325"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.pos.z" valueReference="84" description="Tool disc_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.225"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.quat.w" valueReference="85" description="Tool disc_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0.7071067811865476"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.quat.x" valueReference="86" description="Tool disc_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.quat.y" valueReference="87" description="Tool disc_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.quat.z" valueReference="88" description="Tool disc_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="-0.7071067811865476"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.vel.x" valueReference="89" description="Tool disc_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.vel.y" valueReference="90" description="Tool disc_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.vel.z" valueReference="91" description="Tool disc_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.omega.x" valueReference="92" description="Tool disc_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.omega.y" valueReference="93" description="Tool disc_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.omega.z" valueReference="94" description="Tool disc_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.pos.x" valueReference="95" description="Tool disc_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.pos.y" valueReference="96" description="Tool disc_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.pos.z" valueReference="97" description="Tool disc_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.225"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.quat.w" valueReference="98" description="Tool disc_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0.7071067811865476"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.quat.x" valueReference="99" description="Tool disc_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.quat.y" valueReference="100" description="Tool disc_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.quat.z" valueReference="101" description="Tool disc_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="-0.7071067811865476"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.vel.x" valueReference="102" description="Tool disc_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.vel.y" valueReference="103" description="Tool disc_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.vel.z" valueReference="104" description="Tool disc_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.omega.x" valueReference="105" description="Tool disc_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.omega.y" valueReference="106" description="Tool disc_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.omega.z" valueReference="107" description="Tool disc_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.x" valueReference="108" description="Tool roller: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.48"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.y" valueReference="109" description="Tool roller: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.225"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.z" valueReference="110" description="Tool roller: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.19"/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.w" valueReference="111" description="Tool roller: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.x" valueReference="112" description="Tool roller: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.y" valueReference="113" description="Tool roller: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.z" valueReference="114" description="Tool roller: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.x" valueReference="115" description="Tool roller: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.y" valueReference="116" description="Tool roller: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.z" valueReference="117" description="Tool roller: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.x" valueReference="118" description="Tool roller: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.y" valueReference="119" description="Tool roller: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.z" valueReference="120" description="Tool roller: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force.x" valueReference="121" description="Tool disc_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force.y" valueReference="122" description="Tool disc_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force.z" valueReference="123" description="Tool disc_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque.x" valueReference="124" description="Tool disc_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque.y" valueReference="125" description="Tool disc_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque.z" valueReference="126" description="Tool disc_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force_inst.x" valueReference="127" description="Tool disc_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force_inst.y" valueReference="128" description="Tool disc_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force_inst.z" valueReference="129" description="Tool disc_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque_inst.x" valueReference="130" description="Tool disc_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque_inst.y" valueReference="131" description="Tool disc_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque_inst.z" valueReference="132" description="Tool disc_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force.x" valueReference="133" description="Tool disc_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force.y" valueReference="134" description="Tool disc_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force.z" valueReference="135" description="Tool disc_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque.x" valueReference="136" description="Tool disc_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque.y" valueReference="137" description="Tool disc_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque.z" valueReference="138" description="Tool disc_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force_inst.x" valueReference="139" description="Tool disc_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force_inst.y" valueReference="140" description="Tool disc_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force_inst.z" valueReference="141" description="Tool disc_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque_inst.x" valueReference="142" description="Tool disc_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque_inst.y" valueReference="143" description="Tool disc_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque_inst.z" valueReference="144" description="Tool disc_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.x" valueReference="145" description="Tool roller: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.y" valueReference="146" description="Tool roller: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.z" valueReference="147" description="Tool roller: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.x" valueReference="148" description="Tool roller: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.y" valueReference="149" description="Tool roller: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.z" valueReference="150" description="Tool roller: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force_inst.x" valueReference="151" description="Tool roller: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force_inst.y" valueReference="152" description="Tool roller: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force_inst.z" valueReference="153" description="Tool roller: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque_inst.x" valueReference="154" description="Tool roller: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque_inst.y" valueReference="155" description="Tool roller: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque_inst.z" valueReference="156" description="Tool roller: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.kinetic_energy" valueReference="157" description="Kinetic energy of the particles, translational + rotational" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="dem.particle_count" valueReference="158" description="Number of particles in the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed" valueReference="159" description="Largest particle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dem.removed_count" valueReference="160" description="Particles removed for leaving the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bed.surface_z" valueReference="161" description="Bed surface height over the container (mean of column tops; the floor height without particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed_peak" valueReference="162" description="Largest particle speed since the start of the run" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="bonds.intact" valueReference="163" description="Intact bonds (straw, listed pairs)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bonds.broken" valueReference="164" description="Bonds broken so far" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zone.heap.mass" valueReference="165" description="Particle mass in zone heap" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zone.heap.count" valueReference="166" description="Particles in zone heap" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zone.row.mass" valueReference="167" description="Particle mass in zone row" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zone.row.count" valueReference="168" description="Particles in zone row" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zones.mass_mean" valueReference="169" description="Mean particle mass over the zones" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zones.mass_cv" valueReference="170" description="Coefficient of variation of the zone masses [%] (sample std)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed1.x" valueReference="171" description="Tracked particle seed1: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed1.y" valueReference="172" description="Tracked particle seed1: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed1.z" valueReference="173" description="Tracked particle seed1: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed1.dx" valueReference="174" description="Tracked particle seed1: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed1.dy" valueReference="175" description="Tracked particle seed1: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed1.dz" valueReference="176" description="Tracked particle seed1: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed1.depth" valueReference="177" description="Tracked particle seed1: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed1.depth_change" valueReference="178" description="Tracked particle seed1: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed2.x" valueReference="179" description="Tracked particle seed2: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed2.y" valueReference="180" description="Tracked particle seed2: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed2.z" valueReference="181" description="Tracked particle seed2: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed2.dx" valueReference="182" description="Tracked particle seed2: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed2.dy" valueReference="183" description="Tracked particle seed2: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed2.dz" valueReference="184" description="Tracked particle seed2: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed2.depth" valueReference="185" description="Tracked particle seed2: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.seed2.depth_change" valueReference="186" description="Tracked particle seed2: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force_peak" valueReference="187" description="Tool disc_l: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.force_mean" valueReference="188" description="Tool disc_l: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque_peak" valueReference="189" description="Tool disc_l: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_l.torque_mean" valueReference="190" description="Tool disc_l: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force_peak" valueReference="191" description="Tool disc_r: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.force_mean" valueReference="192" description="Tool disc_r: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque_peak" valueReference="193" description="Tool disc_r: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="disc_r.torque_mean" valueReference="194" description="Tool disc_r: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force_peak" valueReference="195" description="Tool roller: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force_mean" valueReference="196" description="Tool roller: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque_peak" valueReference="197" description="Tool roller: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque_mean" valueReference="198" description="Tool roller: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
