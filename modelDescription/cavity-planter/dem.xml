<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-dem soil DEM" guid="{02ddf19a-d105-0bc9-0aca-e1dbd8b3700f}" description="Soil DEM (Hertz-Mindlin spheres) with kinematic tool bodies; tool loads averaged over the step" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="fmu_dem" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
      <Real unit="kg/m3" start="1600" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.youngs_modulus" valueReference="2" description="Soil particle Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="29900000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.poisson" valueReference="3" description="Soil particle Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="soil.moisture" valueReference="4" description="Soil moisture content; interpolates the [soil_moisture] table [%]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="1" max="18"/>
    </ScalarVariable>
    <ScalarVariable name="tool.density" valueReference="5" description="Tool density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7850" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.youngs_modulus" valueReference="6" description="Tool Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="205400000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.poisson" valueReference="7" description="Tool Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="wall.density" valueReference="8" description="Container wall density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7850" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wall.youngs_modulus" valueReference="9" description="Container wall Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="205400000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wall.poisson" valueReference="10" description="Container wall Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.restitution" valueReference="11" description="Soil-tool coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.friction" valueReference="12" description="Soil-tool static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.rolling_friction" valueReference="13" description="Soil-tool rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.restitution" valueReference="14" description="Soil-wall coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.friction" valueReference="15" description="Soil-wall static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.rolling_friction" valueReference="16" description="Soil-wall rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.material.density" valueReference="17" description="Tool `wheel_l` density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="940" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.material.youngs_modulus" valueReference="18" description="Tool `wheel_l` Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="8526000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.material.poisson" valueReference="19" description="Tool `wheel_l` Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.47" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.interaction.restitution" valueReference="20" description="Soil-`wheel_l` coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.interaction.friction" valueReference="21" description="Soil-`wheel_l` static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.57" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.interaction.rolling_friction" valueReference="22" description="Soil-`wheel_l` rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.31" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.material.density" valueReference="23" description="Tool `wheel_r` density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="940" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.material.youngs_modulus" valueReference="24" description="Tool `wheel_r` Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="8526000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.material.poisson" valueReference="25" description="Tool `wheel_r` Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.47" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.interaction.restitution" valueReference="26" description="Soil-`wheel_r` coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.6" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.interaction.friction" valueReference="27" description="Soil-`wheel_r` static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.57" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.interaction.rolling_friction" valueReference="28" description="Soil-`wheel_r` rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.31" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.radius" valueReference="29" description="Nominal particle radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0125" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.spread" valueReference="30" description="Relative size spread (uniform half width or normal std dev; 0 = monodisperse) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.05" min="0" max="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="bed.count" valueReference="31" description="Number of particles (0 = use bed.fill_height) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="2147483647.5"/>
    </ScalarVariable>
    <ScalarVariable name="bed.fill_height" valueReference="32" description="Target settled bed height above the floor (0 = use bed.count) [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.12" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.seed" valueReference="33" description="Random seed of the bed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="2003" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_time" valueReference="34" description="Settling time limit [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_speed" valueReference="35" description="Settled when the largest particle speed is below this [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.02" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.lattice_gap" valueReference="36" description="Initial lattice gap relative to the largest diameter [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt" valueReference="37" description="Time step (0 = use dt_fraction_of_rayleigh) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.00005" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt_fraction_of_rayleigh" valueReference="38" description="Time step as a fraction of the Rayleigh time (0 = use dt) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.max_speed" valueReference="39" description="Blow-up bound on particle speed [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="20" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.gravity" valueReference="40" description="Gravitational acceleration (along -z) [m/s2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.skin" valueReference="41" description="Neighbour-list skin [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.003125" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="container.removal_margin" valueReference="42" description="Particles farther outside the container are removed [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.shape.diameter" valueReference="43" description="Tool `former_l` generated shape: diameter [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.04" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.shape.tip_length" valueReference="44" description="Tool `former_l` generated shape: tip_length [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.06" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.shape.body_length" valueReference="45" description="Tool `former_l` generated shape: body_length [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.shape.segments" valueReference="46" description="Tool `former_l` generated shape: segments [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="32" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.shape.diameter" valueReference="47" description="Tool `former_r` generated shape: diameter [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.04" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.shape.tip_length" valueReference="48" description="Tool `former_r` generated shape: tip_length [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.06" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.shape.body_length" valueReference="49" description="Tool `former_r` generated shape: body_length [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.shape.segments" valueReference="50" description="Tool `former_r` generated shape: segments [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="32" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_every" valueReference="51" description="VTK snapshot every N communication steps (0 = off) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_interval" valueReference="52" description="VTK snapshot every T seconds of simulation time (0 = off) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.x" valueReference="53" description="Tool wheel_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.22"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.y" valueReference="54" description="Tool wheel_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.39"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.pos.z" valueReference="55" description="Tool wheel_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.w" valueReference="56" description="Tool wheel_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.x" valueReference="57" description="Tool wheel_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.y" valueReference="58" description="Tool wheel_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.quat.z" valueReference="59" description="Tool wheel_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.x" valueReference="60" description="Tool wheel_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.y" valueReference="61" description="Tool wheel_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.vel.z" valueReference="62" description="Tool wheel_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.x" valueReference="63" description="Tool wheel_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.y" valueReference="64" description="Tool wheel_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.omega.z" valueReference="65" description="Tool wheel_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.x" valueReference="66" description="Tool wheel_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.22"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.y" valueReference="67" description="Tool wheel_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.pos.z" valueReference="68" description="Tool wheel_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.w" valueReference="69" description="Tool wheel_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.x" valueReference="70" description="Tool wheel_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.y" valueReference="71" description="Tool wheel_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.quat.z" valueReference="72" description="Tool wheel_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.x" valueReference="73" description="Tool wheel_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.y" valueReference="74" description="Tool wheel_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.vel.z" valueReference="75" description="Tool wheel_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.x" valueReference="76" description="Tool wheel_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.y" valueReference="77" description="Tool wheel_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.omega.z" valueReference="78" description="Tool wheel_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.pos.x" valueReference="79" description="Tool former_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.23"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.pos.y" valueReference="80" description="Tool former_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.pos.z" valueReference="81" description="Tool former_l: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.quat.w" valueReference="82" description="Tool former_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.quat.x" valueReference="83" description="Tool former_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.quat.y" valueReference="84" description="Tool former_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.quat.z" valueReference="85" description="Tool former_l: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.vel.x" valueReference="86" description="Tool former_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.vel.y" valueReference="87" description="Tool former_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.vel.z" valueReference="88" description="Tool former_l: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.omega.x" valueReference="89" description="Tool former_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.omega.y" valueReference="90" description="Tool former_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.omega.z" valueReference="91" description="Tool former_l: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.pos.x" valueReference="92" description="Tool former_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.37"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.pos.y" valueReference="93" description="Tool former_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.pos.z" valueReference="94" description="Tool former_r: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.quat.w" valueReference="95" description="Tool former_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.quat.x" valueReference="96" description="Tool former_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.quat.y" valueReference="97" description="Tool former_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.quat.z" valueReference="98" description="Tool former_r: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.vel.x" valueReference="99" description="Tool former_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.vel.y" valueReference="100" description="Tool former_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.vel.z" valueReference="101" description="Tool former_r: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.omega.x" valueReference="102" description="Tool former_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.omega.y" valueReference="103" description="Tool former_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.omega.z" valueReference="104" description="Tool former_r: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.x" valueReference="105" description="Tool wheel_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.y" valueReference="106" description="Tool wheel_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force.z" valueReference="107" description="Tool wheel_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.x" valueReference="108" description="Tool wheel_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.y" valueReference="109" description="Tool wheel_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque.z" valueReference="110" description="Tool wheel_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force_inst.x" valueReference="111" description="Tool wheel_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force_inst.y" valueReference="112" description="Tool wheel_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force_inst.z" valueReference="113" description="Tool wheel_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque_inst.x" valueReference="114" description="Tool wheel_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque_inst.y" valueReference="115" description="Tool wheel_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque_inst.z" valueReference="116" description="Tool wheel_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.x" valueReference="117" description="Tool wheel_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.y" valueReference="118" description="Tool wheel_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force.z" valueReference="119" description="Tool wheel_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.x" valueReference="120" description="Tool wheel_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.y" valueReference="121" description="Tool wheel_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque.z" valueReference="122" description="Tool wheel_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force_inst.x" valueReference="123" description="Tool wheel_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force_inst.y" valueReference="124" description="Tool wheel_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force_inst.z" valueReference="125" description="Tool wheel_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque_inst.x" valueReference="126" description="Tool wheel_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque_inst.y" valueReference="127" description="Tool wheel_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque_inst.z" valueReference="128" description="Tool wheel_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force.x" valueReference="129" description="Tool former_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force.y" valueReference="130" description="Tool former_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force.z" valueReference="131" description="Tool former_l: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque.x" valueReference="132" description="Tool former_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque.y" valueReference="133" description="Tool former_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque.z" valueReference="134" description="Tool former_l: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force_inst.x" valueReference="135" description="Tool former_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force_inst.y" valueReference="136" description="Tool former_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force_inst.z" valueReference="137" description="Tool former_l: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque_inst.x" valueReference="138" description="Tool former_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque_inst.y" valueReference="139" description="Tool former_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque_inst.z" valueReference="140" description="Tool former_l: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force.x" valueReference="141" description="Tool former_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force.y" valueReference="142" description="Tool former_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force.z" valueReference="143" description="Tool former_r: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque.x" valueReference="144" description="Tool former_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque.y" valueReference="145" description="Tool former_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque.z" valueReference="146" description="Tool former_r: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force_inst.x" valueReference="147" description="Tool former_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force_inst.y" valueReference="148" description="Tool former_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force_inst.z" valueReference="149" description="Tool former_r: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque_inst.x" valueReference="150" description="Tool former_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque_inst.y" valueReference="151" description="Tool former_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque_inst.z" valueReference="152" description="Tool former_r: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.kinetic_energy" valueReference="153" description="Kinetic energy of the particles, translational + rotational" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="dem.particle_count" valueReference="154" description="Number of particles in the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed" valueReference="155" description="Largest particle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dem.removed_count" valueReference="156" description="Particles removed for leaving the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bed.surface_z" valueReference="157" description="Bed surface height over the container (mean of column tops; the floor height without particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed_peak" valueReference="158" description="Largest particle speed since the start of the run" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="bonds.intact" valueReference="159" description="Intact bonds (straw, listed pairs)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bonds.broken" valueReference="160" description="Bonds broken so far" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force_peak" valueReference="161" description="Tool wheel_l: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.force_mean" valueReference="162" description="Tool wheel_l: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque_peak" valueReference="163" description="Tool wheel_l: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_l.torque_mean" valueReference="164" description="Tool wheel_l: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force_peak" valueReference="165" description="Tool wheel_r: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.force_mean" valueReference="166" description="Tool wheel_r: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque_peak" valueReference="167" description="Tool wheel_r: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_r.torque_mean" valueReference="168" description="Tool wheel_r: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force_peak" valueReference="169" description="Tool former_l: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.force_mean" valueReference="170" description="Tool former_l: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque_peak" valueReference="171" description="Tool former_l: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_l.torque_mean" valueReference="172" description="Tool former_l: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force_peak" valueReference="173" description="Tool former_r: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.force_mean" valueReference="174" description="Tool former_r: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque_peak" valueReference="175" description="Tool former_r: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="former_r.torque_mean" valueReference="176" description="Tool former_r: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
    </Outputs>
    <InitialUnknowns>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
