<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-dem soil DEM" guid="{2c3126c2-a128-a6ee-d94c-67ed50a3140e}" description="Soil DEM (Hertz-Mindlin spheres) with kinematic tool bodies; tool loads averaged over the step" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="soil.moisture" valueReference="1" description="Soil moisture content; interpolates the [soil_moisture] table [%]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="50"/>
    </ScalarVariable>
    <ScalarVariable name="tool.density" valueReference="2" description="Tool density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7850" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.youngs_modulus" valueReference="3" description="Tool Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="206000000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="tool.poisson" valueReference="4" description="Tool Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="wall.density" valueReference="5" description="Container wall density [kg/m3]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="7850" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wall.youngs_modulus" valueReference="6" description="Container wall Young's modulus [Pa]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" start="206000000000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wall.poisson" valueReference="7" description="Container wall Poisson's ratio [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.restitution" valueReference="8" description="Soil-wall coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.friction" valueReference="9" description="Soil-wall static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.rolling_friction" valueReference="10" description="Soil-wall rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.radius" valueReference="11" description="Nominal particle radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.spread" valueReference="12" description="Relative size spread (uniform half width or normal std dev; 0 = monodisperse) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0" max="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="bed.count" valueReference="13" description="Number of particles (0 = use bed.fill_height) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="2147483647.5"/>
    </ScalarVariable>
    <ScalarVariable name="bed.fill_height" valueReference="14" description="Target settled bed height above the floor (0 = use bed.count) [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.12" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.seed" valueReference="15" description="Random seed of the bed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="2024" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_time" valueReference="16" description="Settling time limit [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_speed" valueReference="17" description="Settled when the largest particle speed is below this [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.02" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.lattice_gap" valueReference="18" description="Initial lattice gap relative to the largest diameter [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt" valueReference="19" description="Time step (0 = use dt_fraction_of_rayleigh) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.00005" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt_fraction_of_rayleigh" valueReference="20" description="Time step as a fraction of the Rayleigh time (0 = use dt) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.max_speed" valueReference="21" description="Blow-up bound on particle speed [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="20" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.gravity" valueReference="22" description="Gravitational acceleration (along -z) [m/s2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.skin" valueReference="23" description="Neighbour-list skin [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0025" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="container.removal_margin" valueReference="24" description="Particles farther outside the container are removed [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.shape.diameter" valueReference="25" description="Tool `wheel` generated shape: diameter [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.shape.paddles" valueReference="26" description="Tool `wheel` generated shape: paddles [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="8" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.shape.hub_diameter" valueReference="27" description="Tool `wheel` generated shape: hub_diameter [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.shape.hub_width" valueReference="28" description="Tool `wheel` generated shape: hub_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.shape.paddle_width" valueReference="29" description="Tool `wheel` generated shape: paddle_width [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.08" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.shape.paddle_thickness" valueReference="30" description="Tool `wheel` generated shape: paddle_thickness [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.008" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.shape.segments" valueReference="31" description="Tool `wheel` generated shape: segments [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="64" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_every" valueReference="32" description="VTK snapshot every N communication steps (0 = off) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_interval" valueReference="33" description="VTK snapshot every T seconds of simulation time (0 = off) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.pos.x" valueReference="34" description="Tool wheel: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.19"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.pos.y" valueReference="35" description="Tool wheel: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.pos.z" valueReference="36" description="Tool wheel: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.9"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.quat.w" valueReference="37" description="Tool wheel: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0.984807753012208"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.quat.x" valueReference="38" description="Tool wheel: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.quat.y" valueReference="39" description="Tool wheel: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.quat.z" valueReference="40" description="Tool wheel: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0.17364817766693033"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.vel.x" valueReference="41" description="Tool wheel: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.vel.y" valueReference="42" description="Tool wheel: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.vel.z" valueReference="43" description="Tool wheel: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.omega.x" valueReference="44" description="Tool wheel: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.omega.y" valueReference="45" description="Tool wheel: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.omega.z" valueReference="46" description="Tool wheel: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.force.x" valueReference="47" description="Tool wheel: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.force.y" valueReference="48" description="Tool wheel: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.force.z" valueReference="49" description="Tool wheel: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.torque.x" valueReference="50" description="Tool wheel: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.torque.y" valueReference="51" description="Tool wheel: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.torque.z" valueReference="52" description="Tool wheel: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.force_inst.x" valueReference="53" description="Tool wheel: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.force_inst.y" valueReference="54" description="Tool wheel: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.force_inst.z" valueReference="55" description="Tool wheel: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.torque_inst.x" valueReference="56" description="Tool wheel: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.torque_inst.y" valueReference="57" description="Tool wheel: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.torque_inst.z" valueReference="58" description="Tool wheel: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.kinetic_energy" valueReference="59" description="Kinetic energy of the particles, translational + rotational" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="dem.particle_count" valueReference="60" description="Number of particles in the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed" valueReference="61" description="Largest particle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dem.removed_count" valueReference="62" description="Particles removed for leaving the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bed.surface_z" valueReference="63" description="Bed surface height over the container (mean of column tops; the floor height without particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed_peak" valueReference="64" description="Largest particle speed since the start of the run" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="bonds.intact" valueReference="65" description="Intact bonds (straw, listed pairs)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bonds.broken" valueReference="66" description="Bonds broken so far" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel.force_peak" valueReference="67" description="Tool wheel: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.force_mean" valueReference="68" description="Tool wheel: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.torque_peak" valueReference="69" description="Tool wheel: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.torque_mean" valueReference="70" description="Tool wheel: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="47"/>
      <Unknown index="48"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
