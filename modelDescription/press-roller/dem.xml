<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-dem soil DEM" guid="{743980e5-5012-f0e1-1add-0a06a56ab6fd}" description="Soil DEM (Hertz-Mindlin spheres) with kinematic tool bodies; tool loads averaged over the step" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="soil_tool.restitution" valueReference="13" description="Soil-tool coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.friction" valueReference="14" description="Soil-tool static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_tool.rolling_friction" valueReference="15" description="Soil-tool rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.restitution" valueReference="16" description="Soil-wall coefficient of restitution [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.friction" valueReference="17" description="Soil-wall static friction coefficient [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil_wall.rolling_friction" valueReference="18" description="Soil-wall rolling friction coefficient (CDT) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.radius" valueReference="19" description="Nominal particle radius [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.005" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.spread" valueReference="20" description="Relative size spread (uniform half width or normal std dev; 0 = monodisperse) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" min="0" max="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="bed.count" valueReference="21" description="Number of particles (0 = use bed.fill_height) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="2147483647.5"/>
    </ScalarVariable>
    <ScalarVariable name="bed.fill_height" valueReference="22" description="Target settled bed height above the floor (0 = use bed.count) [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.seed" valueReference="23" description="Random seed of the bed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="2021" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_time" valueReference="24" description="Settling time limit [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.8" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.settle_speed" valueReference="25" description="Settled when the largest particle speed is below this [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.02" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="bed.lattice_gap" valueReference="26" description="Initial lattice gap relative to the largest diameter [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt" valueReference="27" description="Time step (0 = use dt_fraction_of_rayleigh) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.000025" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.dt_fraction_of_rayleigh" valueReference="28" description="Time step as a fraction of the Rayleigh time (0 = use dt) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.max_speed" valueReference="29" description="Blow-up bound on particle speed [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="20" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.gravity" valueReference="30" description="Gravitational acceleration (along -z) [m/s2]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="simulation.skin" valueReference="31" description="Neighbour-list skin [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.00125" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="container.removal_margin" valueReference="32" description="Particles farther outside the container are removed [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_every" valueReference="33" description="VTK snapshot every N communication steps (0 = off) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_interval" valueReference="34" description="VTK snapshot every T seconds of simulation time (0 = off) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.x" valueReference="35" description="Tool roller: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.y" valueReference="36" description="Tool roller: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.z" valueReference="37" description="Tool roller: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.w" valueReference="38" description="Tool roller: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.x" valueReference="39" description="Tool roller: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.y" valueReference="40" description="Tool roller: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.z" valueReference="41" description="Tool roller: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.x" valueReference="42" description="Tool roller: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.y" valueReference="43" description="Tool roller: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.z" valueReference="44" description="Tool roller: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.x" valueReference="45" description="Tool roller: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.y" valueReference="46" description="Tool roller: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.z" valueReference="47" description="Tool roller: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.x" valueReference="48" description="Tool roller: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.y" valueReference="49" description="Tool roller: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.z" valueReference="50" description="Tool roller: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.x" valueReference="51" description="Tool roller: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.y" valueReference="52" description="Tool roller: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.z" valueReference="53" description="Tool roller: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force_inst.x" valueReference="54" description="Tool roller: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force_inst.y" valueReference="55" description="Tool roller: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force_inst.z" valueReference="56" description="Tool roller: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque_inst.x" valueReference="57" description="Tool roller: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque_inst.y" valueReference="58" description="Tool roller: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque_inst.z" valueReference="59" description="Tool roller: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.kinetic_energy" valueReference="60" description="Kinetic energy of the particles, translational + rotational" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="dem.particle_count" valueReference="61" description="Number of particles in the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed" valueReference="62" description="Largest particle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dem.removed_count" valueReference="63" description="Particles removed for leaving the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bed.surface_z" valueReference="64" description="Bed surface height over the container (mean of column tops; the floor height without particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed_peak" valueReference="65" description="Largest particle speed since the start of the run" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="bonds.intact" valueReference="66" description="Intact bonds (straw, listed pairs)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bonds.broken" valueReference="67" description="Bonds broken so far" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roller.force_peak" valueReference="68" description="Tool roller: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force_mean" valueReference="69" description="Tool roller: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque_peak" valueReference="70" description="Tool roller: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque_mean" valueReference="71" description="Tool roller: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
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
      <Unknown index="71" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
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
      <Unknown index="71"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
