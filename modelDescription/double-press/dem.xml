<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-dem soil DEM" guid="{8de9d9f8-7781-142c-514e-c123bacc7710}" description="Soil DEM (Hertz-Mindlin spheres) with kinematic tool bodies; tool loads averaged over the step" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
      <Real unit="kg/m3" start="2009" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.youngs_modulus" valueReference="2" description="Soil particle Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="2760000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.poisson" valueReference="3" description="Soil particle Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.38" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="tool.density" valueReference="4" description="Tool density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7865" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.youngs_modulus" valueReference="5" description="Tool Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="205400000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.poisson" valueReference="6" description="Tool Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="wall.density" valueReference="7" description="Container wall density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7865" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wall.youngs_modulus" valueReference="8" description="Container wall Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="205400000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wall.poisson" valueReference="9" description="Container wall Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.restitution" valueReference="10" description="Soil-soil coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.friction" valueReference="11" description="Soil-soil static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.45" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.rolling_friction" valueReference="12" description="Soil-soil rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.normal.plasticity_ratio" valueReference="13" description="Soil-soil EEPA contact plasticity ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.64" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.normal.tensile_exponent" valueReference="14" description="Soil-soil EEPA tensile exponent [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.25" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.normal.surface_energy" valueReference="15" description="Soil-soil EEPA surface energy [J/m2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="J/m2" start="12.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.normal.pull_off_force" valueReference="16" description="Soil-soil EEPA constant pull-off force (&lt;= 0, attractive) [N]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0" max="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_soil.normal.tangential_stiffness_multiplier" valueReference="17" description="Soil-soil EEPA tangential stiffness multiplier [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.63" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.restitution" valueReference="18" description="Soil-tool coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.45" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.friction" valueReference="19" description="Soil-tool static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.31" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.rolling_friction" valueReference="20" description="Soil-tool rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.125" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.restitution" valueReference="21" description="Soil-wall coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.45" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.friction" valueReference="22" description="Soil-wall static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.31" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.rolling_friction" valueReference="23" description="Soil-wall rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.125" min="0"/>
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
      <Real unit="m" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.seed" valueReference="28" description="Random seed of the bed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="2001" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_time" valueReference="29" description="Settling time limit [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_speed" valueReference="30" description="Settled when the largest particle speed is below this [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.03" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.lattice_gap" valueReference="31" description="Initial lattice gap relative to the largest diameter [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt" valueReference="32" description="Time step (0 = use dt_fraction_of_rayleigh) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt_fraction_of_rayleigh" valueReference="33" description="Time step as a fraction of the Rayleigh time (0 = use dt) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.max_speed" valueReference="34" description="Blow-up bound on particle speed [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="40" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.gravity" valueReference="35" description="Gravitational acceleration (along -z) [m/s2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.skin" valueReference="36" description="Neighbour-list skin [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.00175" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="container.removal_margin" valueReference="37" description="Particles farther outside the container are removed [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.shape.diameter" valueReference="38" description="Tool `groover` generated shape: diameter [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.shape.width" valueReference="39" description="Tool `groover` generated shape: width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.225" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.shape.protrusion_height" valueReference="40" description="Tool `groover` generated shape: protrusion_height [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.029" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.shape.protrusion_count" valueReference="41" description="Tool `groover` generated shape: protrusion_count [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.shape.protrusion_spacing" valueReference="42" description="Tool `groover` generated shape: protrusion_spacing [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.225" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.shape.protrusion_base_width" valueReference="43" description="Tool `groover` generated shape: protrusion_base_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.shape.protrusion_top_width" valueReference="44" description="Tool `groover` generated shape: protrusion_top_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.shape.segments" valueReference="45" description="Tool `groover` generated shape: segments [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="72" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.shape.rotation_radius" valueReference="46" description="Tool `blade1` generated shape: rotation_radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.195" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.shape.working_width" valueReference="47" description="Tool `blade1` generated shape: working_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.035" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.shape.bend_deg" valueReference="48" description="Tool `blade1` generated shape: bend_deg [deg]" causality="parameter" variability="fixed" initial="exact">
      <Real start="90"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.shape.thickness" valueReference="49" description="Tool `blade1` generated shape: thickness [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.shape.strip_width" valueReference="50" description="Tool `blade1` generated shape: strip_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.04" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.shape.flange_radius" valueReference="51" description="Tool `blade1` generated shape: flange_radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.shape.rotation_radius" valueReference="52" description="Tool `blade2` generated shape: rotation_radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.195" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.shape.working_width" valueReference="53" description="Tool `blade2` generated shape: working_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.035" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.shape.bend_deg" valueReference="54" description="Tool `blade2` generated shape: bend_deg [deg]" causality="parameter" variability="fixed" initial="exact">
      <Real start="90"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.shape.thickness" valueReference="55" description="Tool `blade2` generated shape: thickness [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.shape.strip_width" valueReference="56" description="Tool `blade2` generated shape: strip_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.04" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.shape.flange_radius" valueReference="57" description="Tool `blade2` generated shape: flange_radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.shape.rotation_radius" valueReference="58" description="Tool `blade3` generated shape: rotation_radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.195" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.shape.working_width" valueReference="59" description="Tool `blade3` generated shape: working_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.035" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.shape.bend_deg" valueReference="60" description="Tool `blade3` generated shape: bend_deg [deg]" causality="parameter" variability="fixed" initial="exact">
      <Real start="90"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.shape.thickness" valueReference="61" description="Tool `blade3` generated shape: thickness [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.shape.strip_width" valueReference="62" description="Tool `blade3` generated shape: strip_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.04" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.shape.flange_radius" valueReference="63" description="Tool `blade3` generated shape: flange_radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.shape.rotation_radius" valueReference="64" description="Tool `blade4` generated shape: rotation_radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.195" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.shape.working_width" valueReference="65" description="Tool `blade4` generated shape: working_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.035" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.shape.bend_deg" valueReference="66" description="Tool `blade4` generated shape: bend_deg [deg]" causality="parameter" variability="fixed" initial="exact">
      <Real start="90"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.shape.thickness" valueReference="67" description="Tool `blade4` generated shape: thickness [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.shape.strip_width" valueReference="68" description="Tool `blade4` generated shape: strip_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.04" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.shape.flange_radius" valueReference="69" description="Tool `blade4` generated shape: flange_radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_every" valueReference="70" description="VTK snapshot every N communication steps (0 = off) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_interval" valueReference="71" description="VTK snapshot every T seconds of simulation time (0 = off) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.pos.x" valueReference="72" description="Tool groover: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="groover.pos.y" valueReference="73" description="Tool groover: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1125"/>
    </ScalarVariable>
    <ScalarVariable name="groover.pos.z" valueReference="74" description="Tool groover: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="groover.quat.w" valueReference="75" description="Tool groover: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="groover.quat.x" valueReference="76" description="Tool groover: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.quat.y" valueReference="77" description="Tool groover: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.quat.z" valueReference="78" description="Tool groover: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.vel.x" valueReference="79" description="Tool groover: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.vel.y" valueReference="80" description="Tool groover: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.vel.z" valueReference="81" description="Tool groover: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.omega.x" valueReference="82" description="Tool groover: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.omega.y" valueReference="83" description="Tool groover: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.omega.z" valueReference="84" description="Tool groover: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.pos.x" valueReference="85" description="Tool blade1: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.pos.y" valueReference="86" description="Tool blade1: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1725"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.pos.z" valueReference="87" description="Tool blade1: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.quat.w" valueReference="88" description="Tool blade1: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.quat.x" valueReference="89" description="Tool blade1: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.quat.y" valueReference="90" description="Tool blade1: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.quat.z" valueReference="91" description="Tool blade1: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.vel.x" valueReference="92" description="Tool blade1: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.vel.y" valueReference="93" description="Tool blade1: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.vel.z" valueReference="94" description="Tool blade1: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.omega.x" valueReference="95" description="Tool blade1: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.omega.y" valueReference="96" description="Tool blade1: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.omega.z" valueReference="97" description="Tool blade1: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.pos.x" valueReference="98" description="Tool blade2: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.pos.y" valueReference="99" description="Tool blade2: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.0525"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.pos.z" valueReference="100" description="Tool blade2: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.quat.w" valueReference="101" description="Tool blade2: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.quat.x" valueReference="102" description="Tool blade2: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.quat.y" valueReference="103" description="Tool blade2: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.quat.z" valueReference="104" description="Tool blade2: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.vel.x" valueReference="105" description="Tool blade2: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.vel.y" valueReference="106" description="Tool blade2: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.vel.z" valueReference="107" description="Tool blade2: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.omega.x" valueReference="108" description="Tool blade2: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.omega.y" valueReference="109" description="Tool blade2: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.omega.z" valueReference="110" description="Tool blade2: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.pos.x" valueReference="111" description="Tool blade3: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.pos.y" valueReference="112" description="Tool blade3: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1725"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.pos.z" valueReference="113" description="Tool blade3: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.quat.w" valueReference="114" description="Tool blade3: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.quat.x" valueReference="115" description="Tool blade3: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.quat.y" valueReference="116" description="Tool blade3: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.quat.z" valueReference="117" description="Tool blade3: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.vel.x" valueReference="118" description="Tool blade3: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.vel.y" valueReference="119" description="Tool blade3: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.vel.z" valueReference="120" description="Tool blade3: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.omega.x" valueReference="121" description="Tool blade3: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.omega.y" valueReference="122" description="Tool blade3: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.omega.z" valueReference="123" description="Tool blade3: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.pos.x" valueReference="124" description="Tool blade4: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.pos.y" valueReference="125" description="Tool blade4: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.0525"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.pos.z" valueReference="126" description="Tool blade4: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.quat.w" valueReference="127" description="Tool blade4: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.quat.x" valueReference="128" description="Tool blade4: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.quat.y" valueReference="129" description="Tool blade4: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.quat.z" valueReference="130" description="Tool blade4: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.vel.x" valueReference="131" description="Tool blade4: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.vel.y" valueReference="132" description="Tool blade4: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.vel.z" valueReference="133" description="Tool blade4: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.omega.x" valueReference="134" description="Tool blade4: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.omega.y" valueReference="135" description="Tool blade4: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.omega.z" valueReference="136" description="Tool blade4: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.pos.x" valueReference="137" description="Tool hood: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.4"/>
    </ScalarVariable>
    <ScalarVariable name="hood.pos.y" valueReference="138" description="Tool hood: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1125"/>
    </ScalarVariable>
    <ScalarVariable name="hood.pos.z" valueReference="139" description="Tool hood: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="hood.quat.w" valueReference="140" description="Tool hood: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="hood.quat.x" valueReference="141" description="Tool hood: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.quat.y" valueReference="142" description="Tool hood: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.quat.z" valueReference="143" description="Tool hood: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.vel.x" valueReference="144" description="Tool hood: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.vel.y" valueReference="145" description="Tool hood: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.vel.z" valueReference="146" description="Tool hood: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.omega.x" valueReference="147" description="Tool hood: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.omega.y" valueReference="148" description="Tool hood: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.omega.z" valueReference="149" description="Tool hood: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.pos.x" valueReference="150" description="Tool rear: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.55"/>
    </ScalarVariable>
    <ScalarVariable name="rear.pos.y" valueReference="151" description="Tool rear: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1125"/>
    </ScalarVariable>
    <ScalarVariable name="rear.pos.z" valueReference="152" description="Tool rear: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="rear.quat.w" valueReference="153" description="Tool rear: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="rear.quat.x" valueReference="154" description="Tool rear: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.quat.y" valueReference="155" description="Tool rear: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.quat.z" valueReference="156" description="Tool rear: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.vel.x" valueReference="157" description="Tool rear: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.vel.y" valueReference="158" description="Tool rear: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.vel.z" valueReference="159" description="Tool rear: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.omega.x" valueReference="160" description="Tool rear: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.omega.y" valueReference="161" description="Tool rear: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.omega.z" valueReference="162" description="Tool rear: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force.x" valueReference="163" description="Tool groover: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force.y" valueReference="164" description="Tool groover: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force.z" valueReference="165" description="Tool groover: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque.x" valueReference="166" description="Tool groover: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque.y" valueReference="167" description="Tool groover: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque.z" valueReference="168" description="Tool groover: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force_inst.x" valueReference="169" description="Tool groover: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force_inst.y" valueReference="170" description="Tool groover: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force_inst.z" valueReference="171" description="Tool groover: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque_inst.x" valueReference="172" description="Tool groover: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque_inst.y" valueReference="173" description="Tool groover: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque_inst.z" valueReference="174" description="Tool groover: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force.x" valueReference="175" description="Tool blade1: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force.y" valueReference="176" description="Tool blade1: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force.z" valueReference="177" description="Tool blade1: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque.x" valueReference="178" description="Tool blade1: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque.y" valueReference="179" description="Tool blade1: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque.z" valueReference="180" description="Tool blade1: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force_inst.x" valueReference="181" description="Tool blade1: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force_inst.y" valueReference="182" description="Tool blade1: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force_inst.z" valueReference="183" description="Tool blade1: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque_inst.x" valueReference="184" description="Tool blade1: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque_inst.y" valueReference="185" description="Tool blade1: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque_inst.z" valueReference="186" description="Tool blade1: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force.x" valueReference="187" description="Tool blade2: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force.y" valueReference="188" description="Tool blade2: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force.z" valueReference="189" description="Tool blade2: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque.x" valueReference="190" description="Tool blade2: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque.y" valueReference="191" description="Tool blade2: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque.z" valueReference="192" description="Tool blade2: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force_inst.x" valueReference="193" description="Tool blade2: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force_inst.y" valueReference="194" description="Tool blade2: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force_inst.z" valueReference="195" description="Tool blade2: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque_inst.x" valueReference="196" description="Tool blade2: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque_inst.y" valueReference="197" description="Tool blade2: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque_inst.z" valueReference="198" description="Tool blade2: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force.x" valueReference="199" description="Tool blade3: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force.y" valueReference="200" description="Tool blade3: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force.z" valueReference="201" description="Tool blade3: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque.x" valueReference="202" description="Tool blade3: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque.y" valueReference="203" description="Tool blade3: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque.z" valueReference="204" description="Tool blade3: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force_inst.x" valueReference="205" description="Tool blade3: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force_inst.y" valueReference="206" description="Tool blade3: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force_inst.z" valueReference="207" description="Tool blade3: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque_inst.x" valueReference="208" description="Tool blade3: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque_inst.y" valueReference="209" description="Tool blade3: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque_inst.z" valueReference="210" description="Tool blade3: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force.x" valueReference="211" description="Tool blade4: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force.y" valueReference="212" description="Tool blade4: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force.z" valueReference="213" description="Tool blade4: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque.x" valueReference="214" description="Tool blade4: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque.y" valueReference="215" description="Tool blade4: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque.z" valueReference="216" description="Tool blade4: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force_inst.x" valueReference="217" description="Tool blade4: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force_inst.y" valueReference="218" description="Tool blade4: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force_inst.z" valueReference="219" description="Tool blade4: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque_inst.x" valueReference="220" description="Tool blade4: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque_inst.y" valueReference="221" description="Tool blade4: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque_inst.z" valueReference="222" description="Tool blade4: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force.x" valueReference="223" description="Tool hood: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force.y" valueReference="224" description="Tool hood: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force.z" valueReference="225" description="Tool hood: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque.x" valueReference="226" description="Tool hood: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque.y" valueReference="227" description="Tool hood: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque.z" valueReference="228" description="Tool hood: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force_inst.x" valueReference="229" description="Tool hood: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force_inst.y" valueReference="230" description="Tool hood: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force_inst.z" valueReference="231" description="Tool hood: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque_inst.x" valueReference="232" description="Tool hood: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque_inst.y" valueReference="233" description="Tool hood: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque_inst.z" valueReference="234" description="Tool hood: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force.x" valueReference="235" description="Tool rear: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force.y" valueReference="236" description="Tool rear: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force.z" valueReference="237" description="Tool rear: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque.x" valueReference="238" description="Tool rear: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque.y" valueReference="239" description="Tool rear: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque.z" valueReference="240" description="Tool rear: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force_inst.x" valueReference="241" description="Tool rear: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force_inst.y" valueReference="242" description="Tool rear: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force_inst.z" valueReference="243" description="Tool rear: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque_inst.x" valueReference="244" description="Tool rear: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque_inst.y" valueReference="245" description="Tool rear: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque_inst.z" valueReference="246" description="Tool rear: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.kinetic_energy" valueReference="247" description="Kinetic energy of the particles, translational + rotational" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="dem.particle_count" valueReference="248" description="Number of particles in the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed" valueReference="249" description="Largest particle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dem.removed_count" valueReference="250" description="Particles removed for leaving the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bed.surface_z" valueReference="251" description="Bed surface height over the container (mean of column tops; the floor height without particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed_peak" valueReference="252" description="Largest particle speed since the start of the run" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="bonds.intact" valueReference="253" description="Intact bonds (straw, listed pairs)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bonds.broken" valueReference="254" description="Bonds broken so far" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zone.c1.mass" valueReference="255" description="Particle mass in zone c1" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zone.c1.count" valueReference="256" description="Particles in zone c1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zone.c2.mass" valueReference="257" description="Particle mass in zone c2" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zone.c2.count" valueReference="258" description="Particles in zone c2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zone.c3.mass" valueReference="259" description="Particle mass in zone c3" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zone.c3.count" valueReference="260" description="Particles in zone c3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zones.mass_mean" valueReference="261" description="Mean particle mass over the zones" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zones.mass_cv" valueReference="262" description="Coefficient of variation of the zone masses [%] (sample std)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.x" valueReference="263" description="Tracked particle s1: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.y" valueReference="264" description="Tracked particle s1: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.z" valueReference="265" description="Tracked particle s1: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.dx" valueReference="266" description="Tracked particle s1: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.dy" valueReference="267" description="Tracked particle s1: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.dz" valueReference="268" description="Tracked particle s1: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.depth" valueReference="269" description="Tracked particle s1: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.depth_change" valueReference="270" description="Tracked particle s1: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.x" valueReference="271" description="Tracked particle s2: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.y" valueReference="272" description="Tracked particle s2: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.z" valueReference="273" description="Tracked particle s2: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.dx" valueReference="274" description="Tracked particle s2: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.dy" valueReference="275" description="Tracked particle s2: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.dz" valueReference="276" description="Tracked particle s2: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.depth" valueReference="277" description="Tracked particle s2: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.depth_change" valueReference="278" description="Tracked particle s2: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.x" valueReference="279" description="Tracked particle s3: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.y" valueReference="280" description="Tracked particle s3: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.z" valueReference="281" description="Tracked particle s3: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.dx" valueReference="282" description="Tracked particle s3: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.dy" valueReference="283" description="Tracked particle s3: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.dz" valueReference="284" description="Tracked particle s3: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.depth" valueReference="285" description="Tracked particle s3: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.depth_change" valueReference="286" description="Tracked particle s3: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.x" valueReference="287" description="Tracked particle s4: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.y" valueReference="288" description="Tracked particle s4: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.z" valueReference="289" description="Tracked particle s4: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.dx" valueReference="290" description="Tracked particle s4: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.dy" valueReference="291" description="Tracked particle s4: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.dz" valueReference="292" description="Tracked particle s4: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.depth" valueReference="293" description="Tracked particle s4: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.depth_change" valueReference="294" description="Tracked particle s4: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.x" valueReference="295" description="Tracked particle s5: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.y" valueReference="296" description="Tracked particle s5: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.z" valueReference="297" description="Tracked particle s5: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.dx" valueReference="298" description="Tracked particle s5: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.dy" valueReference="299" description="Tracked particle s5: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.dz" valueReference="300" description="Tracked particle s5: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.depth" valueReference="301" description="Tracked particle s5: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.depth_change" valueReference="302" description="Tracked particle s5: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.x" valueReference="303" description="Tracked particle s6: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.y" valueReference="304" description="Tracked particle s6: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.z" valueReference="305" description="Tracked particle s6: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.dx" valueReference="306" description="Tracked particle s6: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.dy" valueReference="307" description="Tracked particle s6: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.dz" valueReference="308" description="Tracked particle s6: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.depth" valueReference="309" description="Tracked particle s6: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.depth_change" valueReference="310" description="Tracked particle s6: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.x" valueReference="311" description="Tracked particle s7: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.y" valueReference="312" description="Tracked particle s7: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.z" valueReference="313" description="Tracked particle s7: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.dx" valueReference="314" description="Tracked particle s7: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.dy" valueReference="315" description="Tracked particle s7: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.dz" valueReference="316" description="Tracked particle s7: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.depth" valueReference="317" description="Tracked particle s7: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.depth_change" valueReference="318" description="Tracked particle s7: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.x" valueReference="319" description="Tracked particle s8: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.y" valueReference="320" description="Tracked particle s8: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.z" valueReference="321" description="Tracked particle s8: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.dx" valueReference="322" description="Tracked particle s8: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.dy" valueReference="323" description="Tracked particle s8: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.dz" valueReference="324" description="Tracked particle s8: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.depth" valueReference="325" description="Tracked particle s8: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.depth_change" valueReference="326" description="Tracked particle s8: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.x" valueReference="327" description="Tracked particle s9: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.y" valueReference="328" description="Tracked particle s9: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.z" valueReference="329" description="Tracked particle s9: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.dx" valueReference="330" description="Tracked particle s9: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.dy" valueReference="331" description="Tracked particle s9: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.dz" valueReference="332" description="Tracked particle s9: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.depth" valueReference="333" description="Tracked particle s9: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.depth_change" valueReference="334" description="Tracked particle s9: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.x" valueReference="335" description="Tracked particle s10: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.y" valueReference="336" description="Tracked particle s10: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.z" valueReference="337" description="Tracked particle s10: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.dx" valueReference="338" description="Tracked particle s10: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.dy" valueReference="339" description="Tracked particle s10: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.dz" valueReference="340" description="Tracked particle s10: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.depth" valueReference="341" description="Tracked particle s10: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.depth_change" valueReference="342" description="Tracked particle s10: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.x" valueReference="343" description="Tracked particle s11: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.y" valueReference="344" description="Tracked particle s11: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.z" valueReference="345" description="Tracked particle s11: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.dx" valueReference="346" description="Tracked particle s11: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.dy" valueReference="347" description="Tracked particle s11: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.dz" valueReference="348" description="Tracked particle s11: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.depth" valueReference="349" description="Tracked particle s11: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.depth_change" valueReference="350" description="Tracked particle s11: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.x" valueReference="351" description="Tracked particle s12: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.y" valueReference="352" description="Tracked particle s12: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.z" valueReference="353" description="Tracked particle s12: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.dx" valueReference="354" description="Tracked particle s12: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.dy" valueReference="355" description="Tracked particle s12: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.dz" valueReference="356" description="Tracked particle s12: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.depth" valueReference="357" description="Tracked particle s12: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.depth_change" valueReference="358" description="Tracked particle s12: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.x" valueReference="359" description="Tracked particle s13: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.y" valueReference="360" description="Tracked particle s13: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.z" valueReference="361" description="Tracked particle s13: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.dx" valueReference="362" description="Tracked particle s13: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.dy" valueReference="363" description="Tracked particle s13: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.dz" valueReference="364" description="Tracked particle s13: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.depth" valueReference="365" description="Tracked particle s13: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.depth_change" valueReference="366" description="Tracked particle s13: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.x" valueReference="367" description="Tracked particle s14: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.y" valueReference="368" description="Tracked particle s14: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.z" valueReference="369" description="Tracked particle s14: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.dx" valueReference="370" description="Tracked particle s14: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.dy" valueReference="371" description="Tracked particle s14: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.dz" valueReference="372" description="Tracked particle s14: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.depth" valueReference="373" description="Tracked particle s14: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.depth_change" valueReference="374" description="Tracked particle s14: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.x" valueReference="375" description="Tracked particle s15: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.y" valueReference="376" description="Tracked particle s15: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.z" valueReference="377" description="Tracked particle s15: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.dx" valueReference="378" description="Tracked particle s15: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.dy" valueReference="379" description="Tracked particle s15: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.dz" valueReference="380" description="Tracked particle s15: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.depth" valueReference="381" description="Tracked particle s15: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.depth_change" valueReference="382" description="Tracked particle s15: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.x" valueReference="383" description="Tracked particle s16: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.y" valueReference="384" description="Tracked particle s16: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.z" valueReference="385" description="Tracked particle s16: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.dx" valueReference="386" description="Tracked particle s16: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.dy" valueReference="387" description="Tracked particle s16: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.dz" valueReference="388" description="Tracked particle s16: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.depth" valueReference="389" description="Tracked particle s16: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.depth_change" valueReference="390" description="Tracked particle s16: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.x" valueReference="391" description="Tracked particle s17: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.y" valueReference="392" description="Tracked particle s17: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.z" valueReference="393" description="Tracked particle s17: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.dx" valueReference="394" description="Tracked particle s17: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.dy" valueReference="395" description="Tracked particle s17: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.dz" valueReference="396" description="Tracked particle s17: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.depth" valueReference="397" description="Tracked particle s17: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.depth_change" valueReference="398" description="Tracked particle s17: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.x" valueReference="399" description="Tracked particle s18: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.y" valueReference="400" description="Tracked particle s18: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.z" valueReference="401" description="Tracked particle s18: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.dx" valueReference="402" description="Tracked particle s18: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.dy" valueReference="403" description="Tracked particle s18: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.dz" valueReference="404" description="Tracked particle s18: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.depth" valueReference="405" description="Tracked particle s18: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.depth_change" valueReference="406" description="Tracked particle s18: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.x" valueReference="407" description="Tracked particle s19: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.y" valueReference="408" description="Tracked particle s19: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.z" valueReference="409" description="Tracked particle s19: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.dx" valueReference="410" description="Tracked particle s19: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.dy" valueReference="411" description="Tracked particle s19: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.dz" valueReference="412" description="Tracked particle s19: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.depth" valueReference="413" description="Tracked particle s19: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.depth_change" valueReference="414" description="Tracked particle s19: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.x" valueReference="415" description="Tracked particle s20: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.y" valueReference="416" description="Tracked particle s20: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.z" valueReference="417" description="Tracked particle s20: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.dx" valueReference="418" description="Tracked particle s20: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.dy" valueReference="419" description="Tracked particle s20: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.dz" valueReference="420" description="Tracked particle s20: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.depth" valueReference="421" description="Tracked particle s20: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.depth_change" valueReference="422" description="Tracked particle s20: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.x" valueReference="423" description="Tracked particle s21: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.y" valueReference="424" description="Tracked particle s21: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.z" valueReference="425" description="Tracked particle s21: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.dx" valueReference="426" description="Tracked particle s21: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.dy" valueReference="427" description="Tracked particle s21: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.dz" valueReference="428" description="Tracked particle s21: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.depth" valueReference="429" description="Tracked particle s21: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.depth_change" valueReference="430" description="Tracked particle s21: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.x" valueReference="431" description="Tracked particle s22: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.y" valueReference="432" description="Tracked particle s22: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.z" valueReference="433" description="Tracked particle s22: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.dx" valueReference="434" description="Tracked particle s22: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.dy" valueReference="435" description="Tracked particle s22: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.dz" valueReference="436" description="Tracked particle s22: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.depth" valueReference="437" description="Tracked particle s22: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.depth_change" valueReference="438" description="Tracked particle s22: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.x" valueReference="439" description="Tracked particle s23: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.y" valueReference="440" description="Tracked particle s23: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.z" valueReference="441" description="Tracked particle s23: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.dx" valueReference="442" description="Tracked particle s23: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.dy" valueReference="443" description="Tracked particle s23: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.dz" valueReference="444" description="Tracked particle s23: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.depth" valueReference="445" description="Tracked particle s23: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.depth_change" valueReference="446" description="Tracked particle s23: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.x" valueReference="447" description="Tracked particle s24: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.y" valueReference="448" description="Tracked particle s24: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.z" valueReference="449" description="Tracked particle s24: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.dx" valueReference="450" description="Tracked particle s24: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.dy" valueReference="451" description="Tracked particle s24: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.dz" valueReference="452" description="Tracked particle s24: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.depth" valueReference="453" description="Tracked particle s24: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.depth_change" valueReference="454" description="Tracked particle s24: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.depth_mean" valueReference="455" description="Mean depth of the tracked particles below the surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.depth_std" valueReference="456" description="Sample standard deviation of the tracked depths" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.qualified" valueReference="457" description="Share of tracked particles with depth in measure.depth_band [%]" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="groover.force_peak" valueReference="458" description="Tool groover: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force_mean" valueReference="459" description="Tool groover: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque_peak" valueReference="460" description="Tool groover: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque_mean" valueReference="461" description="Tool groover: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force_peak" valueReference="462" description="Tool blade1: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force_mean" valueReference="463" description="Tool blade1: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque_peak" valueReference="464" description="Tool blade1: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque_mean" valueReference="465" description="Tool blade1: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force_peak" valueReference="466" description="Tool blade2: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force_mean" valueReference="467" description="Tool blade2: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque_peak" valueReference="468" description="Tool blade2: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque_mean" valueReference="469" description="Tool blade2: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force_peak" valueReference="470" description="Tool blade3: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force_mean" valueReference="471" description="Tool blade3: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque_peak" valueReference="472" description="Tool blade3: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque_mean" valueReference="473" description="Tool blade3: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force_peak" valueReference="474" description="Tool blade4: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force_mean" valueReference="475" description="Tool blade4: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque_peak" valueReference="476" description="Tool blade4: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque_mean" valueReference="477" description="Tool blade4: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force_peak" valueReference="478" description="Tool hood: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force_mean" valueReference="479" description="Tool hood: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque_peak" valueReference="480" description="Tool hood: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque_mean" valueReference="481" description="Tool hood: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force_peak" valueReference="482" description="Tool rear: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force_mean" valueReference="483" description="Tool rear: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque_peak" valueReference="484" description="Tool rear: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque_mean" valueReference="485" description="Tool rear: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
      <Unknown index="216" dependencies=""/>
      <Unknown index="217" dependencies=""/>
      <Unknown index="218" dependencies=""/>
      <Unknown index="219" dependencies=""/>
      <Unknown index="220" dependencies=""/>
      <Unknown index="221" dependencies=""/>
      <Unknown index="222" dependencies=""/>
      <Unknown index="223" dependencies=""/>
      <Unknown index="224" dependencies=""/>
      <Unknown index="225" dependencies=""/>
      <Unknown index="226" dependencies=""/>
      <Unknown index="227" dependencies=""/>
      <Unknown index="228" dependencies=""/>
      <Unknown index="229" dependencies=""/>
      <Unknown index="230" dependencies=""/>
      <Unknown index="231" dependencies=""/>
      <Unknown index="232" dependencies=""/>
      <Unknown index="233" dependencies=""/>
      <Unknown index="234" dependencies=""/>
      <Unknown index="235" dependencies=""/>
      <Unknown index="236" dependencies=""/>
      <Unknown index="237" dependencies=""/>
      <Unknown index="238" dependencies=""/>
      <Unknown index="239" dependencies=""/>
      <Unknown index="240" dependencies=""/>
      <Unknown index="241" dependencies=""/>
      <Unknown index="242" dependencies=""/>
      <Unknown index="243" dependencies=""/>
      <Unknown index="244" dependencies=""/>
      <Unknown index="245" dependencies=""/>
      <Unknown index="246" dependencies=""/>
      <Unknown index="247" dependencies=""/>
      <Unknown index="248" dependencies=""/>
      <Unknown index="249" dependencies=""/>
      <Unknown index="250" dependencies=""/>
      <Unknown index="251" dependencies=""/>
      <Unknown index="252" dependencies=""/>
      <Unknown index="253" dependencies=""/>
      <Unknown index="254" dependencies=""/>
      <Unknown index="255" dependencies=""/>
      <Unknown index="256" dependencies=""/>
      <Unknown index="257" dependencies=""/>
      <Unknown index="258" dependencies=""/>
      <Unknown index="259" dependencies=""/>
      <Unknown index="260" dependencies=""/>
      <Unknown index="261" dependencies=""/>
      <Unknown index="262" dependencies=""/>
      <Unknown index="263" dependencies=""/>
      <Unknown index="264" dependencies=""/>
      <Unknown index="265" dependencies=""/>
      <Unknown index="266" dependencies=""/>
      <Unknown index="267" dependencies=""/>
      <Unknown index="268" dependencies=""/>
      <Unknown index="269" dependencies=""/>
      <Unknown index="270" dependencies=""/>
      <Unknown index="271" dependencies=""/>
      <Unknown index="272" dependencies=""/>
      <Unknown index="273" dependencies=""/>
      <Unknown index="274" dependencies=""/>
      <Unknown index="275" dependencies=""/>
      <Unknown index="276" dependencies=""/>
      <Unknown index="277" dependencies=""/>
      <Unknown index="278" dependencies=""/>
      <Unknown index="279" dependencies=""/>
      <Unknown index="280" dependencies=""/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies=""/>
      <Unknown index="289" dependencies=""/>
      <Unknown index="290" dependencies=""/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies=""/>
      <Unknown index="293" dependencies=""/>
      <Unknown index="294" dependencies=""/>
      <Unknown index="295" dependencies=""/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies=""/>
      <Unknown index="298" dependencies=""/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies=""/>
      <Unknown index="312" dependencies=""/>
      <Unknown index="313" dependencies=""/>
      <Unknown index="314" dependencies=""/>
      <Unknown index="315" dependencies=""/>
      <Unknown index="316" dependencies=""/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies=""/>
      <Unknown index="325" dependencies=""/>
      <Unknown index="326" dependencies=""/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies=""/>
      <Unknown index="329" dependencies=""/>
      <Unknown index="330" dependencies=""/>
      <Unknown index="331" dependencies=""/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies=""/>
      <Unknown index="334" dependencies=""/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies=""/>
      <Unknown index="348" dependencies=""/>
      <Unknown index="349" dependencies=""/>
      <Unknown index="350" dependencies=""/>
      <Unknown index="351" dependencies=""/>
      <Unknown index="352" dependencies=""/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies=""/>
      <Unknown index="361" dependencies=""/>
      <Unknown index="362" dependencies=""/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies=""/>
      <Unknown index="365" dependencies=""/>
      <Unknown index="366" dependencies=""/>
      <Unknown index="367" dependencies=""/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies=""/>
      <Unknown index="370" dependencies=""/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies=""/>
      <Unknown index="384" dependencies=""/>
      <Unknown index="385" dependencies=""/>
      <Unknown index="386" dependencies=""/>
      <Unknown index="387" dependencies=""/>
      <Unknown index="388" dependencies=""/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies=""/>
      <Unknown index="397" dependencies=""/>
      <Unknown index="398" dependencies=""/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies=""/>
      <Unknown index="401" dependencies=""/>
      <Unknown index="402" dependencies=""/>
      <Unknown index="403" dependencies=""/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies=""/>
      <Unknown index="406" dependencies=""/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies=""/>
      <Unknown index="432" dependencies=""/>
      <Unknown index="433" dependencies=""/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies=""/>
      <Unknown index="436" dependencies=""/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies=""/>
      <Unknown index="440" dependencies=""/>
      <Unknown index="441" dependencies=""/>
      <Unknown index="442" dependencies=""/>
      <Unknown index="443" dependencies=""/>
      <Unknown index="444" dependencies=""/>
      <Unknown index="445" dependencies=""/>
      <Unknown index="446" dependencies=""/>
      <Unknown index="447" dependencies=""/>
      <Unknown index="448" dependencies=""/>
      <Unknown index="449" dependencies=""/>
      <Unknown index="450" dependencies=""/>
      <Unknown index="451" dependencies=""/>
      <Unknown index="452" dependencies=""/>
      <Unknown index="453" dependencies=""/>
      <Unknown index="454" dependencies=""/>
      <Unknown index="455" dependencies=""/>
      <Unknown index="456" dependencies=""/>
      <Unknown index="457" dependencies=""/>
      <Unknown index="458" dependencies=""/>
      <Unknown index="459" dependencies=""/>
      <Unknown index="460" dependencies=""/>
      <Unknown index="461" dependencies=""/>
      <Unknown index="462" dependencies=""/>
      <Unknown index="463" dependencies=""/>
      <Unknown index="464" dependencies=""/>
      <Unknown index="465" dependencies=""/>
      <Unknown index="466" dependencies=""/>
      <Unknown index="467" dependencies=""/>
      <Unknown index="468" dependencies=""/>
      <Unknown index="469" dependencies=""/>
      <Unknown index="470" dependencies=""/>
      <Unknown index="471" dependencies=""/>
      <Unknown index="472" dependencies=""/>
      <Unknown index="473" dependencies=""/>
      <Unknown index="474" dependencies=""/>
      <Unknown index="475" dependencies=""/>
      <Unknown index="476" dependencies=""/>
      <Unknown index="477" dependencies=""/>
      <Unknown index="478" dependencies=""/>
      <Unknown index="479" dependencies=""/>
      <Unknown index="480" dependencies=""/>
      <Unknown index="481" dependencies=""/>
      <Unknown index="482" dependencies=""/>
      <Unknown index="483" dependencies=""/>
      <Unknown index="484" dependencies=""/>
      <Unknown index="485" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
      <Unknown index="441"/>
      <Unknown index="442"/>
      <Unknown index="443"/>
      <Unknown index="444"/>
      <Unknown index="445"/>
      <Unknown index="446"/>
      <Unknown index="447"/>
      <Unknown index="448"/>
      <Unknown index="449"/>
      <Unknown index="450"/>
      <Unknown index="451"/>
      <Unknown index="452"/>
      <Unknown index="453"/>
      <Unknown index="454"/>
      <Unknown index="455"/>
      <Unknown index="456"/>
      <Unknown index="457"/>
      <Unknown index="458"/>
      <Unknown index="459"/>
      <Unknown index="460"/>
      <Unknown index="461"/>
      <Unknown index="462"/>
      <Unknown index="463"/>
      <Unknown index="464"/>
      <Unknown index="465"/>
      <Unknown index="466"/>
      <Unknown index="467"/>
      <Unknown index="468"/>
      <Unknown index="469"/>
      <Unknown index="470"/>
      <Unknown index="471"/>
      <Unknown index="472"/>
      <Unknown index="473"/>
      <Unknown index="474"/>
      <Unknown index="475"/>
      <Unknown index="476"/>
      <Unknown index="477"/>
      <Unknown index="478"/>
      <Unknown index="479"/>
      <Unknown index="480"/>
      <Unknown index="481"/>
      <Unknown index="482"/>
      <Unknown index="483"/>
      <Unknown index="484"/>
      <Unknown index="485"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
