<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-dem soil DEM" guid="{50011660-1c1c-a551-233d-3600e64e511b}" description="Soil DEM (Hertz-Mindlin spheres) with kinematic tool bodies; tool loads averaged over the step" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="seed_s1.factory.count" valueReference="70" description="Factory `seed_s1`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.mass" valueReference="71" description="Factory `seed_s1`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.rate" valueReference="72" description="Factory `seed_s1`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.start_time" valueReference="73" description="Factory `seed_s1`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.seed" valueReference="74" description="Factory `seed_s1`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="101" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.coarse_graining" valueReference="75" description="Factory `seed_s1`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.size.value" valueReference="76" description="Factory `seed_s1`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.region.min.x" valueReference="77" description="Factory `seed_s1`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.2995"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.region.min.y" valueReference="78" description="Factory `seed_s1`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.102"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.region.min.z" valueReference="79" description="Factory `seed_s1`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.region.max.x" valueReference="80" description="Factory `seed_s1`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3205"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.region.max.y" valueReference="81" description="Factory `seed_s1`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.123"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.region.max.z" valueReference="82" description="Factory `seed_s1`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.velocity.x" valueReference="83" description="Factory `seed_s1`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.velocity.y" valueReference="84" description="Factory `seed_s1`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s1.factory.velocity.z" valueReference="85" description="Factory `seed_s1`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.count" valueReference="86" description="Factory `seed_s2`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.mass" valueReference="87" description="Factory `seed_s2`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.rate" valueReference="88" description="Factory `seed_s2`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.start_time" valueReference="89" description="Factory `seed_s2`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.seed" valueReference="90" description="Factory `seed_s2`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="102" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.coarse_graining" valueReference="91" description="Factory `seed_s2`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.size.value" valueReference="92" description="Factory `seed_s2`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.region.min.x" valueReference="93" description="Factory `seed_s2`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3395"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.region.min.y" valueReference="94" description="Factory `seed_s2`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.102"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.region.min.z" valueReference="95" description="Factory `seed_s2`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.region.max.x" valueReference="96" description="Factory `seed_s2`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3605"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.region.max.y" valueReference="97" description="Factory `seed_s2`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.123"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.region.max.z" valueReference="98" description="Factory `seed_s2`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.velocity.x" valueReference="99" description="Factory `seed_s2`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.velocity.y" valueReference="100" description="Factory `seed_s2`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s2.factory.velocity.z" valueReference="101" description="Factory `seed_s2`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.count" valueReference="102" description="Factory `seed_s3`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.mass" valueReference="103" description="Factory `seed_s3`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.rate" valueReference="104" description="Factory `seed_s3`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.start_time" valueReference="105" description="Factory `seed_s3`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.seed" valueReference="106" description="Factory `seed_s3`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="103" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.coarse_graining" valueReference="107" description="Factory `seed_s3`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.size.value" valueReference="108" description="Factory `seed_s3`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.region.min.x" valueReference="109" description="Factory `seed_s3`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3795"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.region.min.y" valueReference="110" description="Factory `seed_s3`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.102"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.region.min.z" valueReference="111" description="Factory `seed_s3`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.region.max.x" valueReference="112" description="Factory `seed_s3`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4005"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.region.max.y" valueReference="113" description="Factory `seed_s3`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.123"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.region.max.z" valueReference="114" description="Factory `seed_s3`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.velocity.x" valueReference="115" description="Factory `seed_s3`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.velocity.y" valueReference="116" description="Factory `seed_s3`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s3.factory.velocity.z" valueReference="117" description="Factory `seed_s3`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.count" valueReference="118" description="Factory `seed_s4`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.mass" valueReference="119" description="Factory `seed_s4`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.rate" valueReference="120" description="Factory `seed_s4`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.start_time" valueReference="121" description="Factory `seed_s4`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.seed" valueReference="122" description="Factory `seed_s4`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="104" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.coarse_graining" valueReference="123" description="Factory `seed_s4`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.size.value" valueReference="124" description="Factory `seed_s4`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.region.min.x" valueReference="125" description="Factory `seed_s4`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4195"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.region.min.y" valueReference="126" description="Factory `seed_s4`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.102"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.region.min.z" valueReference="127" description="Factory `seed_s4`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.region.max.x" valueReference="128" description="Factory `seed_s4`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4405"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.region.max.y" valueReference="129" description="Factory `seed_s4`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.123"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.region.max.z" valueReference="130" description="Factory `seed_s4`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.velocity.x" valueReference="131" description="Factory `seed_s4`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.velocity.y" valueReference="132" description="Factory `seed_s4`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s4.factory.velocity.z" valueReference="133" description="Factory `seed_s4`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.count" valueReference="134" description="Factory `seed_s5`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.mass" valueReference="135" description="Factory `seed_s5`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.rate" valueReference="136" description="Factory `seed_s5`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.start_time" valueReference="137" description="Factory `seed_s5`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.seed" valueReference="138" description="Factory `seed_s5`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="105" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.coarse_graining" valueReference="139" description="Factory `seed_s5`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.size.value" valueReference="140" description="Factory `seed_s5`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.region.min.x" valueReference="141" description="Factory `seed_s5`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4595"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.region.min.y" valueReference="142" description="Factory `seed_s5`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.102"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.region.min.z" valueReference="143" description="Factory `seed_s5`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.region.max.x" valueReference="144" description="Factory `seed_s5`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4805"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.region.max.y" valueReference="145" description="Factory `seed_s5`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.123"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.region.max.z" valueReference="146" description="Factory `seed_s5`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.velocity.x" valueReference="147" description="Factory `seed_s5`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.velocity.y" valueReference="148" description="Factory `seed_s5`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s5.factory.velocity.z" valueReference="149" description="Factory `seed_s5`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.count" valueReference="150" description="Factory `seed_s6`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.mass" valueReference="151" description="Factory `seed_s6`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.rate" valueReference="152" description="Factory `seed_s6`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.start_time" valueReference="153" description="Factory `seed_s6`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.seed" valueReference="154" description="Factory `seed_s6`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="106" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.coarse_graining" valueReference="155" description="Factory `seed_s6`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.size.value" valueReference="156" description="Factory `seed_s6`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.region.min.x" valueReference="157" description="Factory `seed_s6`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4995"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.region.min.y" valueReference="158" description="Factory `seed_s6`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.102"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.region.min.z" valueReference="159" description="Factory `seed_s6`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.region.max.x" valueReference="160" description="Factory `seed_s6`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5205"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.region.max.y" valueReference="161" description="Factory `seed_s6`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.123"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.region.max.z" valueReference="162" description="Factory `seed_s6`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.velocity.x" valueReference="163" description="Factory `seed_s6`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.velocity.y" valueReference="164" description="Factory `seed_s6`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s6.factory.velocity.z" valueReference="165" description="Factory `seed_s6`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.count" valueReference="166" description="Factory `seed_s7`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.mass" valueReference="167" description="Factory `seed_s7`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.rate" valueReference="168" description="Factory `seed_s7`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.start_time" valueReference="169" description="Factory `seed_s7`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.seed" valueReference="170" description="Factory `seed_s7`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="107" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.coarse_graining" valueReference="171" description="Factory `seed_s7`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.size.value" valueReference="172" description="Factory `seed_s7`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.region.min.x" valueReference="173" description="Factory `seed_s7`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5395"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.region.min.y" valueReference="174" description="Factory `seed_s7`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.102"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.region.min.z" valueReference="175" description="Factory `seed_s7`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.region.max.x" valueReference="176" description="Factory `seed_s7`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5605"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.region.max.y" valueReference="177" description="Factory `seed_s7`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.123"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.region.max.z" valueReference="178" description="Factory `seed_s7`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.velocity.x" valueReference="179" description="Factory `seed_s7`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.velocity.y" valueReference="180" description="Factory `seed_s7`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s7.factory.velocity.z" valueReference="181" description="Factory `seed_s7`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.count" valueReference="182" description="Factory `seed_s8`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.mass" valueReference="183" description="Factory `seed_s8`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.rate" valueReference="184" description="Factory `seed_s8`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.start_time" valueReference="185" description="Factory `seed_s8`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.seed" valueReference="186" description="Factory `seed_s8`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="108" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.coarse_graining" valueReference="187" description="Factory `seed_s8`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.size.value" valueReference="188" description="Factory `seed_s8`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.region.min.x" valueReference="189" description="Factory `seed_s8`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5795"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.region.min.y" valueReference="190" description="Factory `seed_s8`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.102"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.region.min.z" valueReference="191" description="Factory `seed_s8`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.region.max.x" valueReference="192" description="Factory `seed_s8`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.6005"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.region.max.y" valueReference="193" description="Factory `seed_s8`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.123"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.region.max.z" valueReference="194" description="Factory `seed_s8`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.velocity.x" valueReference="195" description="Factory `seed_s8`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.velocity.y" valueReference="196" description="Factory `seed_s8`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s8.factory.velocity.z" valueReference="197" description="Factory `seed_s8`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.count" valueReference="198" description="Factory `seed_s9`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.mass" valueReference="199" description="Factory `seed_s9`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.rate" valueReference="200" description="Factory `seed_s9`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.start_time" valueReference="201" description="Factory `seed_s9`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.seed" valueReference="202" description="Factory `seed_s9`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="109" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.coarse_graining" valueReference="203" description="Factory `seed_s9`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.size.value" valueReference="204" description="Factory `seed_s9`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.region.min.x" valueReference="205" description="Factory `seed_s9`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3195"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.region.min.y" valueReference="206" description="Factory `seed_s9`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.region.min.z" valueReference="207" description="Factory `seed_s9`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.region.max.x" valueReference="208" description="Factory `seed_s9`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3405"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.region.max.y" valueReference="209" description="Factory `seed_s9`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.region.max.z" valueReference="210" description="Factory `seed_s9`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.velocity.x" valueReference="211" description="Factory `seed_s9`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.velocity.y" valueReference="212" description="Factory `seed_s9`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s9.factory.velocity.z" valueReference="213" description="Factory `seed_s9`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.count" valueReference="214" description="Factory `seed_s10`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.mass" valueReference="215" description="Factory `seed_s10`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.rate" valueReference="216" description="Factory `seed_s10`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.start_time" valueReference="217" description="Factory `seed_s10`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.seed" valueReference="218" description="Factory `seed_s10`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="110" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.coarse_graining" valueReference="219" description="Factory `seed_s10`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.size.value" valueReference="220" description="Factory `seed_s10`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.region.min.x" valueReference="221" description="Factory `seed_s10`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3595"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.region.min.y" valueReference="222" description="Factory `seed_s10`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.region.min.z" valueReference="223" description="Factory `seed_s10`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.region.max.x" valueReference="224" description="Factory `seed_s10`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3805"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.region.max.y" valueReference="225" description="Factory `seed_s10`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.region.max.z" valueReference="226" description="Factory `seed_s10`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.velocity.x" valueReference="227" description="Factory `seed_s10`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.velocity.y" valueReference="228" description="Factory `seed_s10`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s10.factory.velocity.z" valueReference="229" description="Factory `seed_s10`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.count" valueReference="230" description="Factory `seed_s11`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.mass" valueReference="231" description="Factory `seed_s11`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.rate" valueReference="232" description="Factory `seed_s11`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.start_time" valueReference="233" description="Factory `seed_s11`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.seed" valueReference="234" description="Factory `seed_s11`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="111" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.coarse_graining" valueReference="235" description="Factory `seed_s11`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.size.value" valueReference="236" description="Factory `seed_s11`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.region.min.x" valueReference="237" description="Factory `seed_s11`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3995"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.region.min.y" valueReference="238" description="Factory `seed_s11`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.region.min.z" valueReference="239" description="Factory `seed_s11`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.region.max.x" valueReference="240" description="Factory `seed_s11`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4205"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.region.max.y" valueReference="241" description="Factory `seed_s11`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.region.max.z" valueReference="242" description="Factory `seed_s11`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.velocity.x" valueReference="243" description="Factory `seed_s11`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.velocity.y" valueReference="244" description="Factory `seed_s11`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s11.factory.velocity.z" valueReference="245" description="Factory `seed_s11`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.count" valueReference="246" description="Factory `seed_s12`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.mass" valueReference="247" description="Factory `seed_s12`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.rate" valueReference="248" description="Factory `seed_s12`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.start_time" valueReference="249" description="Factory `seed_s12`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.seed" valueReference="250" description="Factory `seed_s12`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="112" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.coarse_graining" valueReference="251" description="Factory `seed_s12`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.size.value" valueReference="252" description="Factory `seed_s12`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.region.min.x" valueReference="253" description="Factory `seed_s12`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4395"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.region.min.y" valueReference="254" description="Factory `seed_s12`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.region.min.z" valueReference="255" description="Factory `seed_s12`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.region.max.x" valueReference="256" description="Factory `seed_s12`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4605"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.region.max.y" valueReference="257" description="Factory `seed_s12`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.region.max.z" valueReference="258" description="Factory `seed_s12`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.velocity.x" valueReference="259" description="Factory `seed_s12`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.velocity.y" valueReference="260" description="Factory `seed_s12`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s12.factory.velocity.z" valueReference="261" description="Factory `seed_s12`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.count" valueReference="262" description="Factory `seed_s13`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.mass" valueReference="263" description="Factory `seed_s13`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.rate" valueReference="264" description="Factory `seed_s13`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.start_time" valueReference="265" description="Factory `seed_s13`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.seed" valueReference="266" description="Factory `seed_s13`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="113" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.coarse_graining" valueReference="267" description="Factory `seed_s13`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.size.value" valueReference="268" description="Factory `seed_s13`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.region.min.x" valueReference="269" description="Factory `seed_s13`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4795"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.region.min.y" valueReference="270" description="Factory `seed_s13`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.region.min.z" valueReference="271" description="Factory `seed_s13`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.region.max.x" valueReference="272" description="Factory `seed_s13`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5005"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.region.max.y" valueReference="273" description="Factory `seed_s13`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.region.max.z" valueReference="274" description="Factory `seed_s13`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.velocity.x" valueReference="275" description="Factory `seed_s13`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.velocity.y" valueReference="276" description="Factory `seed_s13`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s13.factory.velocity.z" valueReference="277" description="Factory `seed_s13`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.count" valueReference="278" description="Factory `seed_s14`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.mass" valueReference="279" description="Factory `seed_s14`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.rate" valueReference="280" description="Factory `seed_s14`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.start_time" valueReference="281" description="Factory `seed_s14`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.seed" valueReference="282" description="Factory `seed_s14`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="114" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.coarse_graining" valueReference="283" description="Factory `seed_s14`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.size.value" valueReference="284" description="Factory `seed_s14`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.region.min.x" valueReference="285" description="Factory `seed_s14`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5195"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.region.min.y" valueReference="286" description="Factory `seed_s14`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.region.min.z" valueReference="287" description="Factory `seed_s14`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.region.max.x" valueReference="288" description="Factory `seed_s14`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5405"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.region.max.y" valueReference="289" description="Factory `seed_s14`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.region.max.z" valueReference="290" description="Factory `seed_s14`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.velocity.x" valueReference="291" description="Factory `seed_s14`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.velocity.y" valueReference="292" description="Factory `seed_s14`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s14.factory.velocity.z" valueReference="293" description="Factory `seed_s14`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.count" valueReference="294" description="Factory `seed_s15`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.mass" valueReference="295" description="Factory `seed_s15`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.rate" valueReference="296" description="Factory `seed_s15`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.start_time" valueReference="297" description="Factory `seed_s15`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.seed" valueReference="298" description="Factory `seed_s15`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="115" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.coarse_graining" valueReference="299" description="Factory `seed_s15`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.size.value" valueReference="300" description="Factory `seed_s15`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.region.min.x" valueReference="301" description="Factory `seed_s15`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5595"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.region.min.y" valueReference="302" description="Factory `seed_s15`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.region.min.z" valueReference="303" description="Factory `seed_s15`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.region.max.x" valueReference="304" description="Factory `seed_s15`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5805"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.region.max.y" valueReference="305" description="Factory `seed_s15`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.region.max.z" valueReference="306" description="Factory `seed_s15`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.velocity.x" valueReference="307" description="Factory `seed_s15`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.velocity.y" valueReference="308" description="Factory `seed_s15`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s15.factory.velocity.z" valueReference="309" description="Factory `seed_s15`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.count" valueReference="310" description="Factory `seed_s16`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.mass" valueReference="311" description="Factory `seed_s16`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.rate" valueReference="312" description="Factory `seed_s16`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.start_time" valueReference="313" description="Factory `seed_s16`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.seed" valueReference="314" description="Factory `seed_s16`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="116" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.coarse_graining" valueReference="315" description="Factory `seed_s16`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.size.value" valueReference="316" description="Factory `seed_s16`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.region.min.x" valueReference="317" description="Factory `seed_s16`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5995"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.region.min.y" valueReference="318" description="Factory `seed_s16`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.09"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.region.min.z" valueReference="319" description="Factory `seed_s16`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.region.max.x" valueReference="320" description="Factory `seed_s16`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.6205"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.region.max.y" valueReference="321" description="Factory `seed_s16`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.111"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.region.max.z" valueReference="322" description="Factory `seed_s16`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.velocity.x" valueReference="323" description="Factory `seed_s16`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.velocity.y" valueReference="324" description="Factory `seed_s16`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s16.factory.velocity.z" valueReference="325" description="Factory `seed_s16`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.count" valueReference="326" description="Factory `seed_s17`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.mass" valueReference="327" description="Factory `seed_s17`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.rate" valueReference="328" description="Factory `seed_s17`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.start_time" valueReference="329" description="Factory `seed_s17`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.seed" valueReference="330" description="Factory `seed_s17`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="117" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.coarse_graining" valueReference="331" description="Factory `seed_s17`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.size.value" valueReference="332" description="Factory `seed_s17`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.region.min.x" valueReference="333" description="Factory `seed_s17`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3195"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.region.min.y" valueReference="334" description="Factory `seed_s17`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.114"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.region.min.z" valueReference="335" description="Factory `seed_s17`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.region.max.x" valueReference="336" description="Factory `seed_s17`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3405"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.region.max.y" valueReference="337" description="Factory `seed_s17`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.135"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.region.max.z" valueReference="338" description="Factory `seed_s17`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.velocity.x" valueReference="339" description="Factory `seed_s17`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.velocity.y" valueReference="340" description="Factory `seed_s17`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s17.factory.velocity.z" valueReference="341" description="Factory `seed_s17`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.count" valueReference="342" description="Factory `seed_s18`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.mass" valueReference="343" description="Factory `seed_s18`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.rate" valueReference="344" description="Factory `seed_s18`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.start_time" valueReference="345" description="Factory `seed_s18`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.seed" valueReference="346" description="Factory `seed_s18`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="118" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.coarse_graining" valueReference="347" description="Factory `seed_s18`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.size.value" valueReference="348" description="Factory `seed_s18`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.region.min.x" valueReference="349" description="Factory `seed_s18`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3595"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.region.min.y" valueReference="350" description="Factory `seed_s18`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.114"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.region.min.z" valueReference="351" description="Factory `seed_s18`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.region.max.x" valueReference="352" description="Factory `seed_s18`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3805"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.region.max.y" valueReference="353" description="Factory `seed_s18`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.135"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.region.max.z" valueReference="354" description="Factory `seed_s18`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.velocity.x" valueReference="355" description="Factory `seed_s18`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.velocity.y" valueReference="356" description="Factory `seed_s18`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s18.factory.velocity.z" valueReference="357" description="Factory `seed_s18`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.count" valueReference="358" description="Factory `seed_s19`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.mass" valueReference="359" description="Factory `seed_s19`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.rate" valueReference="360" description="Factory `seed_s19`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.start_time" valueReference="361" description="Factory `seed_s19`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.seed" valueReference="362" description="Factory `seed_s19`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="119" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.coarse_graining" valueReference="363" description="Factory `seed_s19`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.size.value" valueReference="364" description="Factory `seed_s19`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.region.min.x" valueReference="365" description="Factory `seed_s19`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.3995"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.region.min.y" valueReference="366" description="Factory `seed_s19`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.114"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.region.min.z" valueReference="367" description="Factory `seed_s19`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.region.max.x" valueReference="368" description="Factory `seed_s19`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4205"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.region.max.y" valueReference="369" description="Factory `seed_s19`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.135"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.region.max.z" valueReference="370" description="Factory `seed_s19`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.velocity.x" valueReference="371" description="Factory `seed_s19`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.velocity.y" valueReference="372" description="Factory `seed_s19`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s19.factory.velocity.z" valueReference="373" description="Factory `seed_s19`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.count" valueReference="374" description="Factory `seed_s20`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.mass" valueReference="375" description="Factory `seed_s20`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.rate" valueReference="376" description="Factory `seed_s20`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.start_time" valueReference="377" description="Factory `seed_s20`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.seed" valueReference="378" description="Factory `seed_s20`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="120" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.coarse_graining" valueReference="379" description="Factory `seed_s20`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.size.value" valueReference="380" description="Factory `seed_s20`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.region.min.x" valueReference="381" description="Factory `seed_s20`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4395"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.region.min.y" valueReference="382" description="Factory `seed_s20`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.114"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.region.min.z" valueReference="383" description="Factory `seed_s20`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.region.max.x" valueReference="384" description="Factory `seed_s20`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4605"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.region.max.y" valueReference="385" description="Factory `seed_s20`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.135"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.region.max.z" valueReference="386" description="Factory `seed_s20`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.velocity.x" valueReference="387" description="Factory `seed_s20`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.velocity.y" valueReference="388" description="Factory `seed_s20`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s20.factory.velocity.z" valueReference="389" description="Factory `seed_s20`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.count" valueReference="390" description="Factory `seed_s21`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.mass" valueReference="391" description="Factory `seed_s21`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.rate" valueReference="392" description="Factory `seed_s21`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.start_time" valueReference="393" description="Factory `seed_s21`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.seed" valueReference="394" description="Factory `seed_s21`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="121" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.coarse_graining" valueReference="395" description="Factory `seed_s21`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.size.value" valueReference="396" description="Factory `seed_s21`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.region.min.x" valueReference="397" description="Factory `seed_s21`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.4795"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.region.min.y" valueReference="398" description="Factory `seed_s21`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.114"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.region.min.z" valueReference="399" description="Factory `seed_s21`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.region.max.x" valueReference="400" description="Factory `seed_s21`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5005"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.region.max.y" valueReference="401" description="Factory `seed_s21`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.135"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.region.max.z" valueReference="402" description="Factory `seed_s21`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.velocity.x" valueReference="403" description="Factory `seed_s21`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.velocity.y" valueReference="404" description="Factory `seed_s21`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s21.factory.velocity.z" valueReference="405" description="Factory `seed_s21`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.count" valueReference="406" description="Factory `seed_s22`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.mass" valueReference="407" description="Factory `seed_s22`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.rate" valueReference="408" description="Factory `seed_s22`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.start_time" valueReference="409" description="Factory `seed_s22`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.seed" valueReference="410" description="Factory `seed_s22`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="122" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.coarse_graining" valueReference="411" description="Factory `seed_s22`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.size.value" valueReference="412" description="Factory `seed_s22`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.region.min.x" valueReference="413" description="Factory `seed_s22`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5195"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.region.min.y" valueReference="414" description="Factory `seed_s22`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.114"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.region.min.z" valueReference="415" description="Factory `seed_s22`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.region.max.x" valueReference="416" description="Factory `seed_s22`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5405"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.region.max.y" valueReference="417" description="Factory `seed_s22`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.135"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.region.max.z" valueReference="418" description="Factory `seed_s22`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.velocity.x" valueReference="419" description="Factory `seed_s22`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.velocity.y" valueReference="420" description="Factory `seed_s22`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s22.factory.velocity.z" valueReference="421" description="Factory `seed_s22`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.count" valueReference="422" description="Factory `seed_s23`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.mass" valueReference="423" description="Factory `seed_s23`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.rate" valueReference="424" description="Factory `seed_s23`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.start_time" valueReference="425" description="Factory `seed_s23`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.seed" valueReference="426" description="Factory `seed_s23`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="123" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.coarse_graining" valueReference="427" description="Factory `seed_s23`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.size.value" valueReference="428" description="Factory `seed_s23`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.region.min.x" valueReference="429" description="Factory `seed_s23`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5595"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.region.min.y" valueReference="430" description="Factory `seed_s23`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.114"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.region.min.z" valueReference="431" description="Factory `seed_s23`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.region.max.x" valueReference="432" description="Factory `seed_s23`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5805"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.region.max.y" valueReference="433" description="Factory `seed_s23`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.135"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.region.max.z" valueReference="434" description="Factory `seed_s23`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.velocity.x" valueReference="435" description="Factory `seed_s23`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.velocity.y" valueReference="436" description="Factory `seed_s23`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s23.factory.velocity.z" valueReference="437" description="Factory `seed_s23`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.count" valueReference="438" description="Factory `seed_s24`: total number (0 = use mass) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="1073741823"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.mass" valueReference="439" description="Factory `seed_s24`: total mass (0 = use count) [kg]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.rate" valueReference="440" description="Factory `seed_s24`: insertion rate, per second with count, kg/s with mass (0 = all at once) [1/s or kg/s]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.start_time" valueReference="441" description="Factory `seed_s24`: time of the first insertion [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.seed" valueReference="442" description="Factory `seed_s24`: random seed [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="124" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.coarse_graining" valueReference="443" description="Factory `seed_s24`: coarse-graining (size amplification) factor [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.size.value" valueReference="444" description="Factory `seed_s24`: particle radius (spheres) or shape scale [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.region.min.x" valueReference="445" description="Factory `seed_s24`: region lower corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5995"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.region.min.y" valueReference="446" description="Factory `seed_s24`: region lower corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.114"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.region.min.z" valueReference="447" description="Factory `seed_s24`: region lower corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.092"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.region.max.x" valueReference="448" description="Factory `seed_s24`: region upper corner x [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.6205"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.region.max.y" valueReference="449" description="Factory `seed_s24`: region upper corner y [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.135"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.region.max.z" valueReference="450" description="Factory `seed_s24`: region upper corner z [m]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.125"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.velocity.x" valueReference="451" description="Factory `seed_s24`: initial velocity x [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.velocity.y" valueReference="452" description="Factory `seed_s24`: initial velocity y [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="seed_s24.factory.velocity.z" valueReference="453" description="Factory `seed_s24`: initial velocity z [m/s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_every" valueReference="454" description="VTK snapshot every N communication steps (0 = off) [1]" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="measure.snapshot_interval" valueReference="455" description="VTK snapshot every T seconds of simulation time (0 = off) [s]" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.pos.x" valueReference="456" description="Tool groover: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="groover.pos.y" valueReference="457" description="Tool groover: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1125"/>
    </ScalarVariable>
    <ScalarVariable name="groover.pos.z" valueReference="458" description="Tool groover: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="groover.quat.w" valueReference="459" description="Tool groover: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="groover.quat.x" valueReference="460" description="Tool groover: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.quat.y" valueReference="461" description="Tool groover: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.quat.z" valueReference="462" description="Tool groover: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.vel.x" valueReference="463" description="Tool groover: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.vel.y" valueReference="464" description="Tool groover: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.vel.z" valueReference="465" description="Tool groover: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.omega.x" valueReference="466" description="Tool groover: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.omega.y" valueReference="467" description="Tool groover: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.omega.z" valueReference="468" description="Tool groover: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.pos.x" valueReference="469" description="Tool blade1: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.pos.y" valueReference="470" description="Tool blade1: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1725"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.pos.z" valueReference="471" description="Tool blade1: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.quat.w" valueReference="472" description="Tool blade1: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.quat.x" valueReference="473" description="Tool blade1: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.quat.y" valueReference="474" description="Tool blade1: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.quat.z" valueReference="475" description="Tool blade1: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.vel.x" valueReference="476" description="Tool blade1: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.vel.y" valueReference="477" description="Tool blade1: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.vel.z" valueReference="478" description="Tool blade1: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.omega.x" valueReference="479" description="Tool blade1: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.omega.y" valueReference="480" description="Tool blade1: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.omega.z" valueReference="481" description="Tool blade1: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.pos.x" valueReference="482" description="Tool blade2: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.pos.y" valueReference="483" description="Tool blade2: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.0525"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.pos.z" valueReference="484" description="Tool blade2: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.quat.w" valueReference="485" description="Tool blade2: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.quat.x" valueReference="486" description="Tool blade2: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.quat.y" valueReference="487" description="Tool blade2: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.quat.z" valueReference="488" description="Tool blade2: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.vel.x" valueReference="489" description="Tool blade2: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.vel.y" valueReference="490" description="Tool blade2: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.vel.z" valueReference="491" description="Tool blade2: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.omega.x" valueReference="492" description="Tool blade2: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.omega.y" valueReference="493" description="Tool blade2: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.omega.z" valueReference="494" description="Tool blade2: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.pos.x" valueReference="495" description="Tool blade3: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.pos.y" valueReference="496" description="Tool blade3: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1725"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.pos.z" valueReference="497" description="Tool blade3: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.quat.w" valueReference="498" description="Tool blade3: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.quat.x" valueReference="499" description="Tool blade3: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.quat.y" valueReference="500" description="Tool blade3: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.quat.z" valueReference="501" description="Tool blade3: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.vel.x" valueReference="502" description="Tool blade3: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.vel.y" valueReference="503" description="Tool blade3: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.vel.z" valueReference="504" description="Tool blade3: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.omega.x" valueReference="505" description="Tool blade3: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.omega.y" valueReference="506" description="Tool blade3: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.omega.z" valueReference="507" description="Tool blade3: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.pos.x" valueReference="508" description="Tool blade4: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.2"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.pos.y" valueReference="509" description="Tool blade4: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.0525"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.pos.z" valueReference="510" description="Tool blade4: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.quat.w" valueReference="511" description="Tool blade4: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.quat.x" valueReference="512" description="Tool blade4: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.quat.y" valueReference="513" description="Tool blade4: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.quat.z" valueReference="514" description="Tool blade4: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.vel.x" valueReference="515" description="Tool blade4: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.vel.y" valueReference="516" description="Tool blade4: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.vel.z" valueReference="517" description="Tool blade4: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.omega.x" valueReference="518" description="Tool blade4: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.omega.y" valueReference="519" description="Tool blade4: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.omega.z" valueReference="520" description="Tool blade4: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.pos.x" valueReference="521" description="Tool hood: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.4"/>
    </ScalarVariable>
    <ScalarVariable name="hood.pos.y" valueReference="522" description="Tool hood: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1125"/>
    </ScalarVariable>
    <ScalarVariable name="hood.pos.z" valueReference="523" description="Tool hood: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="hood.quat.w" valueReference="524" description="Tool hood: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="hood.quat.x" valueReference="525" description="Tool hood: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.quat.y" valueReference="526" description="Tool hood: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.quat.z" valueReference="527" description="Tool hood: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.vel.x" valueReference="528" description="Tool hood: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.vel.y" valueReference="529" description="Tool hood: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.vel.z" valueReference="530" description="Tool hood: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.omega.x" valueReference="531" description="Tool hood: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.omega.y" valueReference="532" description="Tool hood: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="hood.omega.z" valueReference="533" description="Tool hood: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.pos.x" valueReference="534" description="Tool rear: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="-0.587"/>
    </ScalarVariable>
    <ScalarVariable name="rear.pos.y" valueReference="535" description="Tool rear: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="0.1125"/>
    </ScalarVariable>
    <ScalarVariable name="rear.pos.z" valueReference="536" description="Tool rear: Reference-point position, world frame" causality="input" variability="continuous">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="rear.quat.w" valueReference="537" description="Tool rear: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="rear.quat.x" valueReference="538" description="Tool rear: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.quat.y" valueReference="539" description="Tool rear: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.quat.z" valueReference="540" description="Tool rear: Orientation, unit quaternion (w, x, y, z)" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.vel.x" valueReference="541" description="Tool rear: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.vel.y" valueReference="542" description="Tool rear: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.vel.z" valueReference="543" description="Tool rear: Linear velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.omega.x" valueReference="544" description="Tool rear: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.omega.y" valueReference="545" description="Tool rear: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="rear.omega.z" valueReference="546" description="Tool rear: Angular velocity, world frame, held over the step" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force.x" valueReference="547" description="Tool groover: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force.y" valueReference="548" description="Tool groover: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force.z" valueReference="549" description="Tool groover: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque.x" valueReference="550" description="Tool groover: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque.y" valueReference="551" description="Tool groover: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque.z" valueReference="552" description="Tool groover: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force_inst.x" valueReference="553" description="Tool groover: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force_inst.y" valueReference="554" description="Tool groover: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force_inst.z" valueReference="555" description="Tool groover: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque_inst.x" valueReference="556" description="Tool groover: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque_inst.y" valueReference="557" description="Tool groover: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque_inst.z" valueReference="558" description="Tool groover: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force.x" valueReference="559" description="Tool blade1: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force.y" valueReference="560" description="Tool blade1: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force.z" valueReference="561" description="Tool blade1: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque.x" valueReference="562" description="Tool blade1: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque.y" valueReference="563" description="Tool blade1: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque.z" valueReference="564" description="Tool blade1: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force_inst.x" valueReference="565" description="Tool blade1: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force_inst.y" valueReference="566" description="Tool blade1: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force_inst.z" valueReference="567" description="Tool blade1: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque_inst.x" valueReference="568" description="Tool blade1: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque_inst.y" valueReference="569" description="Tool blade1: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque_inst.z" valueReference="570" description="Tool blade1: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force.x" valueReference="571" description="Tool blade2: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force.y" valueReference="572" description="Tool blade2: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force.z" valueReference="573" description="Tool blade2: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque.x" valueReference="574" description="Tool blade2: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque.y" valueReference="575" description="Tool blade2: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque.z" valueReference="576" description="Tool blade2: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force_inst.x" valueReference="577" description="Tool blade2: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force_inst.y" valueReference="578" description="Tool blade2: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force_inst.z" valueReference="579" description="Tool blade2: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque_inst.x" valueReference="580" description="Tool blade2: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque_inst.y" valueReference="581" description="Tool blade2: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque_inst.z" valueReference="582" description="Tool blade2: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force.x" valueReference="583" description="Tool blade3: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force.y" valueReference="584" description="Tool blade3: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force.z" valueReference="585" description="Tool blade3: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque.x" valueReference="586" description="Tool blade3: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque.y" valueReference="587" description="Tool blade3: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque.z" valueReference="588" description="Tool blade3: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force_inst.x" valueReference="589" description="Tool blade3: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force_inst.y" valueReference="590" description="Tool blade3: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force_inst.z" valueReference="591" description="Tool blade3: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque_inst.x" valueReference="592" description="Tool blade3: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque_inst.y" valueReference="593" description="Tool blade3: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque_inst.z" valueReference="594" description="Tool blade3: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force.x" valueReference="595" description="Tool blade4: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force.y" valueReference="596" description="Tool blade4: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force.z" valueReference="597" description="Tool blade4: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque.x" valueReference="598" description="Tool blade4: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque.y" valueReference="599" description="Tool blade4: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque.z" valueReference="600" description="Tool blade4: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force_inst.x" valueReference="601" description="Tool blade4: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force_inst.y" valueReference="602" description="Tool blade4: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force_inst.z" valueReference="603" description="Tool blade4: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque_inst.x" valueReference="604" description="Tool blade4: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque_inst.y" valueReference="605" description="Tool blade4: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque_inst.z" valueReference="606" description="Tool blade4: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force.x" valueReference="607" description="Tool hood: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force.y" valueReference="608" description="Tool hood: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force.z" valueReference="609" description="Tool hood: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque.x" valueReference="610" description="Tool hood: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque.y" valueReference="611" description="Tool hood: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque.z" valueReference="612" description="Tool hood: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force_inst.x" valueReference="613" description="Tool hood: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force_inst.y" valueReference="614" description="Tool hood: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force_inst.z" valueReference="615" description="Tool hood: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque_inst.x" valueReference="616" description="Tool hood: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque_inst.y" valueReference="617" description="Tool hood: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque_inst.z" valueReference="618" description="Tool hood: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force.x" valueReference="619" description="Tool rear: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force.y" valueReference="620" description="Tool rear: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force.z" valueReference="621" description="Tool rear: Contact force on the tool, averaged over the step (impulse / h)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque.x" valueReference="622" description="Tool rear: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque.y" valueReference="623" description="Tool rear: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque.z" valueReference="624" description="Tool rear: Contact torque about the reference point, averaged over the step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force_inst.x" valueReference="625" description="Tool rear: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force_inst.y" valueReference="626" description="Tool rear: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force_inst.z" valueReference="627" description="Tool rear: Contact force on the tool at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque_inst.x" valueReference="628" description="Tool rear: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque_inst.y" valueReference="629" description="Tool rear: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque_inst.z" valueReference="630" description="Tool rear: Contact torque about the reference point at the last sub-step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.kinetic_energy" valueReference="631" description="Kinetic energy of the particles, translational + rotational" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="dem.particle_count" valueReference="632" description="Number of particles in the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed" valueReference="633" description="Largest particle speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="dem.removed_count" valueReference="634" description="Particles removed for leaving the domain" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bed.surface_z" valueReference="635" description="Bed surface height over the container (mean of column tops; the floor height without particles)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="dem.max_speed_peak" valueReference="636" description="Largest particle speed since the start of the run" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="bonds.intact" valueReference="637" description="Intact bonds (straw, listed pairs)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="bonds.broken" valueReference="638" description="Bonds broken so far" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zone.c1.mass" valueReference="639" description="Particle mass in zone c1" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zone.c1.count" valueReference="640" description="Particles in zone c1" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zone.c2.mass" valueReference="641" description="Particle mass in zone c2" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zone.c2.count" valueReference="642" description="Particles in zone c2" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zone.c3.mass" valueReference="643" description="Particle mass in zone c3" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zone.c3.count" valueReference="644" description="Particles in zone c3" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="zones.mass_mean" valueReference="645" description="Mean particle mass over the zones" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <ScalarVariable name="zones.mass_cv" valueReference="646" description="Coefficient of variation of the zone masses [%] (sample std)" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.x" valueReference="647" description="Tracked particle s1: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.y" valueReference="648" description="Tracked particle s1: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.z" valueReference="649" description="Tracked particle s1: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.dx" valueReference="650" description="Tracked particle s1: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.dy" valueReference="651" description="Tracked particle s1: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.dz" valueReference="652" description="Tracked particle s1: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.depth" valueReference="653" description="Tracked particle s1: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s1.depth_change" valueReference="654" description="Tracked particle s1: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.x" valueReference="655" description="Tracked particle s2: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.y" valueReference="656" description="Tracked particle s2: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.z" valueReference="657" description="Tracked particle s2: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.dx" valueReference="658" description="Tracked particle s2: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.dy" valueReference="659" description="Tracked particle s2: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.dz" valueReference="660" description="Tracked particle s2: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.depth" valueReference="661" description="Tracked particle s2: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s2.depth_change" valueReference="662" description="Tracked particle s2: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.x" valueReference="663" description="Tracked particle s3: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.y" valueReference="664" description="Tracked particle s3: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.z" valueReference="665" description="Tracked particle s3: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.dx" valueReference="666" description="Tracked particle s3: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.dy" valueReference="667" description="Tracked particle s3: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.dz" valueReference="668" description="Tracked particle s3: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.depth" valueReference="669" description="Tracked particle s3: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s3.depth_change" valueReference="670" description="Tracked particle s3: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.x" valueReference="671" description="Tracked particle s4: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.y" valueReference="672" description="Tracked particle s4: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.z" valueReference="673" description="Tracked particle s4: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.dx" valueReference="674" description="Tracked particle s4: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.dy" valueReference="675" description="Tracked particle s4: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.dz" valueReference="676" description="Tracked particle s4: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.depth" valueReference="677" description="Tracked particle s4: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s4.depth_change" valueReference="678" description="Tracked particle s4: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.x" valueReference="679" description="Tracked particle s5: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.y" valueReference="680" description="Tracked particle s5: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.z" valueReference="681" description="Tracked particle s5: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.dx" valueReference="682" description="Tracked particle s5: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.dy" valueReference="683" description="Tracked particle s5: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.dz" valueReference="684" description="Tracked particle s5: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.depth" valueReference="685" description="Tracked particle s5: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s5.depth_change" valueReference="686" description="Tracked particle s5: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.x" valueReference="687" description="Tracked particle s6: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.y" valueReference="688" description="Tracked particle s6: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.z" valueReference="689" description="Tracked particle s6: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.dx" valueReference="690" description="Tracked particle s6: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.dy" valueReference="691" description="Tracked particle s6: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.dz" valueReference="692" description="Tracked particle s6: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.depth" valueReference="693" description="Tracked particle s6: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s6.depth_change" valueReference="694" description="Tracked particle s6: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.x" valueReference="695" description="Tracked particle s7: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.y" valueReference="696" description="Tracked particle s7: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.z" valueReference="697" description="Tracked particle s7: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.dx" valueReference="698" description="Tracked particle s7: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.dy" valueReference="699" description="Tracked particle s7: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.dz" valueReference="700" description="Tracked particle s7: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.depth" valueReference="701" description="Tracked particle s7: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s7.depth_change" valueReference="702" description="Tracked particle s7: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.x" valueReference="703" description="Tracked particle s8: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.y" valueReference="704" description="Tracked particle s8: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.z" valueReference="705" description="Tracked particle s8: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.dx" valueReference="706" description="Tracked particle s8: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.dy" valueReference="707" description="Tracked particle s8: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.dz" valueReference="708" description="Tracked particle s8: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.depth" valueReference="709" description="Tracked particle s8: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s8.depth_change" valueReference="710" description="Tracked particle s8: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.x" valueReference="711" description="Tracked particle s9: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.y" valueReference="712" description="Tracked particle s9: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.z" valueReference="713" description="Tracked particle s9: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.dx" valueReference="714" description="Tracked particle s9: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.dy" valueReference="715" description="Tracked particle s9: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.dz" valueReference="716" description="Tracked particle s9: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.depth" valueReference="717" description="Tracked particle s9: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s9.depth_change" valueReference="718" description="Tracked particle s9: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.x" valueReference="719" description="Tracked particle s10: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.y" valueReference="720" description="Tracked particle s10: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.z" valueReference="721" description="Tracked particle s10: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.dx" valueReference="722" description="Tracked particle s10: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.dy" valueReference="723" description="Tracked particle s10: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.dz" valueReference="724" description="Tracked particle s10: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.depth" valueReference="725" description="Tracked particle s10: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s10.depth_change" valueReference="726" description="Tracked particle s10: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.x" valueReference="727" description="Tracked particle s11: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.y" valueReference="728" description="Tracked particle s11: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.z" valueReference="729" description="Tracked particle s11: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.dx" valueReference="730" description="Tracked particle s11: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.dy" valueReference="731" description="Tracked particle s11: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.dz" valueReference="732" description="Tracked particle s11: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.depth" valueReference="733" description="Tracked particle s11: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s11.depth_change" valueReference="734" description="Tracked particle s11: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.x" valueReference="735" description="Tracked particle s12: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.y" valueReference="736" description="Tracked particle s12: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.z" valueReference="737" description="Tracked particle s12: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.dx" valueReference="738" description="Tracked particle s12: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.dy" valueReference="739" description="Tracked particle s12: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.dz" valueReference="740" description="Tracked particle s12: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.depth" valueReference="741" description="Tracked particle s12: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s12.depth_change" valueReference="742" description="Tracked particle s12: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.x" valueReference="743" description="Tracked particle s13: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.y" valueReference="744" description="Tracked particle s13: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.z" valueReference="745" description="Tracked particle s13: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.dx" valueReference="746" description="Tracked particle s13: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.dy" valueReference="747" description="Tracked particle s13: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.dz" valueReference="748" description="Tracked particle s13: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.depth" valueReference="749" description="Tracked particle s13: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s13.depth_change" valueReference="750" description="Tracked particle s13: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.x" valueReference="751" description="Tracked particle s14: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.y" valueReference="752" description="Tracked particle s14: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.z" valueReference="753" description="Tracked particle s14: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.dx" valueReference="754" description="Tracked particle s14: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.dy" valueReference="755" description="Tracked particle s14: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.dz" valueReference="756" description="Tracked particle s14: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.depth" valueReference="757" description="Tracked particle s14: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s14.depth_change" valueReference="758" description="Tracked particle s14: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.x" valueReference="759" description="Tracked particle s15: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.y" valueReference="760" description="Tracked particle s15: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.z" valueReference="761" description="Tracked particle s15: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.dx" valueReference="762" description="Tracked particle s15: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.dy" valueReference="763" description="Tracked particle s15: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.dz" valueReference="764" description="Tracked particle s15: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.depth" valueReference="765" description="Tracked particle s15: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s15.depth_change" valueReference="766" description="Tracked particle s15: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.x" valueReference="767" description="Tracked particle s16: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.y" valueReference="768" description="Tracked particle s16: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.z" valueReference="769" description="Tracked particle s16: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.dx" valueReference="770" description="Tracked particle s16: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.dy" valueReference="771" description="Tracked particle s16: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.dz" valueReference="772" description="Tracked particle s16: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.depth" valueReference="773" description="Tracked particle s16: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s16.depth_change" valueReference="774" description="Tracked particle s16: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.x" valueReference="775" description="Tracked particle s17: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.y" valueReference="776" description="Tracked particle s17: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.z" valueReference="777" description="Tracked particle s17: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.dx" valueReference="778" description="Tracked particle s17: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.dy" valueReference="779" description="Tracked particle s17: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.dz" valueReference="780" description="Tracked particle s17: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.depth" valueReference="781" description="Tracked particle s17: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s17.depth_change" valueReference="782" description="Tracked particle s17: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.x" valueReference="783" description="Tracked particle s18: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.y" valueReference="784" description="Tracked particle s18: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.z" valueReference="785" description="Tracked particle s18: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.dx" valueReference="786" description="Tracked particle s18: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.dy" valueReference="787" description="Tracked particle s18: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.dz" valueReference="788" description="Tracked particle s18: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.depth" valueReference="789" description="Tracked particle s18: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s18.depth_change" valueReference="790" description="Tracked particle s18: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.x" valueReference="791" description="Tracked particle s19: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.y" valueReference="792" description="Tracked particle s19: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.z" valueReference="793" description="Tracked particle s19: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.dx" valueReference="794" description="Tracked particle s19: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.dy" valueReference="795" description="Tracked particle s19: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.dz" valueReference="796" description="Tracked particle s19: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.depth" valueReference="797" description="Tracked particle s19: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s19.depth_change" valueReference="798" description="Tracked particle s19: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.x" valueReference="799" description="Tracked particle s20: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.y" valueReference="800" description="Tracked particle s20: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.z" valueReference="801" description="Tracked particle s20: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.dx" valueReference="802" description="Tracked particle s20: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.dy" valueReference="803" description="Tracked particle s20: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.dz" valueReference="804" description="Tracked particle s20: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.depth" valueReference="805" description="Tracked particle s20: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s20.depth_change" valueReference="806" description="Tracked particle s20: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.x" valueReference="807" description="Tracked particle s21: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.y" valueReference="808" description="Tracked particle s21: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.z" valueReference="809" description="Tracked particle s21: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.dx" valueReference="810" description="Tracked particle s21: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.dy" valueReference="811" description="Tracked particle s21: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.dz" valueReference="812" description="Tracked particle s21: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.depth" valueReference="813" description="Tracked particle s21: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s21.depth_change" valueReference="814" description="Tracked particle s21: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.x" valueReference="815" description="Tracked particle s22: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.y" valueReference="816" description="Tracked particle s22: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.z" valueReference="817" description="Tracked particle s22: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.dx" valueReference="818" description="Tracked particle s22: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.dy" valueReference="819" description="Tracked particle s22: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.dz" valueReference="820" description="Tracked particle s22: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.depth" valueReference="821" description="Tracked particle s22: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s22.depth_change" valueReference="822" description="Tracked particle s22: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.x" valueReference="823" description="Tracked particle s23: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.y" valueReference="824" description="Tracked particle s23: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.z" valueReference="825" description="Tracked particle s23: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.dx" valueReference="826" description="Tracked particle s23: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.dy" valueReference="827" description="Tracked particle s23: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.dz" valueReference="828" description="Tracked particle s23: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.depth" valueReference="829" description="Tracked particle s23: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s23.depth_change" valueReference="830" description="Tracked particle s23: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.x" valueReference="831" description="Tracked particle s24: x position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.y" valueReference="832" description="Tracked particle s24: y position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.z" valueReference="833" description="Tracked particle s24: z position" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.dx" valueReference="834" description="Tracked particle s24: x displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.dy" valueReference="835" description="Tracked particle s24: y displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.dz" valueReference="836" description="Tracked particle s24: vertical displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.depth" valueReference="837" description="Tracked particle s24: depth below the local surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.s24.depth_change" valueReference="838" description="Tracked particle s24: depth now minus depth at the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.depth_mean" valueReference="839" description="Mean depth of the tracked particles below the surface" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.depth_std" valueReference="840" description="Sample standard deviation of the tracked depths" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tracked.qualified" valueReference="841" description="Share of tracked particles with depth in measure.depth_band [%]" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="groover.force_peak" valueReference="842" description="Tool groover: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.force_mean" valueReference="843" description="Tool groover: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque_peak" valueReference="844" description="Tool groover: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="groover.torque_mean" valueReference="845" description="Tool groover: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force_peak" valueReference="846" description="Tool blade1: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.force_mean" valueReference="847" description="Tool blade1: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque_peak" valueReference="848" description="Tool blade1: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade1.torque_mean" valueReference="849" description="Tool blade1: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force_peak" valueReference="850" description="Tool blade2: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.force_mean" valueReference="851" description="Tool blade2: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque_peak" valueReference="852" description="Tool blade2: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade2.torque_mean" valueReference="853" description="Tool blade2: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force_peak" valueReference="854" description="Tool blade3: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.force_mean" valueReference="855" description="Tool blade3: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque_peak" valueReference="856" description="Tool blade3: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade3.torque_mean" valueReference="857" description="Tool blade3: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force_peak" valueReference="858" description="Tool blade4: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.force_mean" valueReference="859" description="Tool blade4: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque_peak" valueReference="860" description="Tool blade4: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="blade4.torque_mean" valueReference="861" description="Tool blade4: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force_peak" valueReference="862" description="Tool hood: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.force_mean" valueReference="863" description="Tool hood: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque_peak" valueReference="864" description="Tool hood: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="hood.torque_mean" valueReference="865" description="Tool hood: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force_peak" valueReference="866" description="Tool rear: largest step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.force_mean" valueReference="867" description="Tool rear: mean step-averaged |F| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque_peak" valueReference="868" description="Tool rear: largest step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rear.torque_mean" valueReference="869" description="Tool rear: mean step-averaged |T| so far" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="547" dependencies=""/>
      <Unknown index="548" dependencies=""/>
      <Unknown index="549" dependencies=""/>
      <Unknown index="550" dependencies=""/>
      <Unknown index="551" dependencies=""/>
      <Unknown index="552" dependencies=""/>
      <Unknown index="553" dependencies=""/>
      <Unknown index="554" dependencies=""/>
      <Unknown index="555" dependencies=""/>
      <Unknown index="556" dependencies=""/>
      <Unknown index="557" dependencies=""/>
      <Unknown index="558" dependencies=""/>
      <Unknown index="559" dependencies=""/>
      <Unknown index="560" dependencies=""/>
      <Unknown index="561" dependencies=""/>
      <Unknown index="562" dependencies=""/>
      <Unknown index="563" dependencies=""/>
      <Unknown index="564" dependencies=""/>
      <Unknown index="565" dependencies=""/>
      <Unknown index="566" dependencies=""/>
      <Unknown index="567" dependencies=""/>
      <Unknown index="568" dependencies=""/>
      <Unknown index="569" dependencies=""/>
      <Unknown index="570" dependencies=""/>
      <Unknown index="571" dependencies=""/>
      <Unknown index="572" dependencies=""/>
      <Unknown index="573" dependencies=""/>
      <Unknown index="574" dependencies=""/>
      <Unknown index="575" dependencies=""/>
      <Unknown index="576" dependencies=""/>
      <Unknown index="577" dependencies=""/>
      <Unknown index="578" dependencies=""/>
      <Unknown index="579" dependencies=""/>
      <Unknown index="580" dependencies=""/>
      <Unknown index="581" dependencies=""/>
      <Unknown index="582" dependencies=""/>
      <Unknown index="583" dependencies=""/>
      <Unknown index="584" dependencies=""/>
      <Unknown index="585" dependencies=""/>
      <Unknown index="586" dependencies=""/>
      <Unknown index="587" dependencies=""/>
      <Unknown index="588" dependencies=""/>
      <Unknown index="589" dependencies=""/>
      <Unknown index="590" dependencies=""/>
      <Unknown index="591" dependencies=""/>
      <Unknown index="592" dependencies=""/>
      <Unknown index="593" dependencies=""/>
      <Unknown index="594" dependencies=""/>
      <Unknown index="595" dependencies=""/>
      <Unknown index="596" dependencies=""/>
      <Unknown index="597" dependencies=""/>
      <Unknown index="598" dependencies=""/>
      <Unknown index="599" dependencies=""/>
      <Unknown index="600" dependencies=""/>
      <Unknown index="601" dependencies=""/>
      <Unknown index="602" dependencies=""/>
      <Unknown index="603" dependencies=""/>
      <Unknown index="604" dependencies=""/>
      <Unknown index="605" dependencies=""/>
      <Unknown index="606" dependencies=""/>
      <Unknown index="607" dependencies=""/>
      <Unknown index="608" dependencies=""/>
      <Unknown index="609" dependencies=""/>
      <Unknown index="610" dependencies=""/>
      <Unknown index="611" dependencies=""/>
      <Unknown index="612" dependencies=""/>
      <Unknown index="613" dependencies=""/>
      <Unknown index="614" dependencies=""/>
      <Unknown index="615" dependencies=""/>
      <Unknown index="616" dependencies=""/>
      <Unknown index="617" dependencies=""/>
      <Unknown index="618" dependencies=""/>
      <Unknown index="619" dependencies=""/>
      <Unknown index="620" dependencies=""/>
      <Unknown index="621" dependencies=""/>
      <Unknown index="622" dependencies=""/>
      <Unknown index="623" dependencies=""/>
      <Unknown index="624" dependencies=""/>
      <Unknown index="625" dependencies=""/>
      <Unknown index="626" dependencies=""/>
      <Unknown index="627" dependencies=""/>
      <Unknown index="628" dependencies=""/>
      <Unknown index="629" dependencies=""/>
      <Unknown index="630" dependencies=""/>
      <Unknown index="631" dependencies=""/>
      <Unknown index="632" dependencies=""/>
      <Unknown index="633" dependencies=""/>
      <Unknown index="634" dependencies=""/>
      <Unknown index="635" dependencies=""/>
      <Unknown index="636" dependencies=""/>
      <Unknown index="637" dependencies=""/>
      <Unknown index="638" dependencies=""/>
      <Unknown index="639" dependencies=""/>
      <Unknown index="640" dependencies=""/>
      <Unknown index="641" dependencies=""/>
      <Unknown index="642" dependencies=""/>
      <Unknown index="643" dependencies=""/>
      <Unknown index="644" dependencies=""/>
      <Unknown index="645" dependencies=""/>
      <Unknown index="646" dependencies=""/>
      <Unknown index="647" dependencies=""/>
      <Unknown index="648" dependencies=""/>
      <Unknown index="649" dependencies=""/>
      <Unknown index="650" dependencies=""/>
      <Unknown index="651" dependencies=""/>
      <Unknown index="652" dependencies=""/>
      <Unknown index="653" dependencies=""/>
      <Unknown index="654" dependencies=""/>
      <Unknown index="655" dependencies=""/>
      <Unknown index="656" dependencies=""/>
      <Unknown index="657" dependencies=""/>
      <Unknown index="658" dependencies=""/>
      <Unknown index="659" dependencies=""/>
      <Unknown index="660" dependencies=""/>
      <Unknown index="661" dependencies=""/>
      <Unknown index="662" dependencies=""/>
      <Unknown index="663" dependencies=""/>
      <Unknown index="664" dependencies=""/>
      <Unknown index="665" dependencies=""/>
      <Unknown index="666" dependencies=""/>
      <Unknown index="667" dependencies=""/>
      <Unknown index="668" dependencies=""/>
      <Unknown index="669" dependencies=""/>
      <Unknown index="670" dependencies=""/>
      <Unknown index="671" dependencies=""/>
      <Unknown index="672" dependencies=""/>
      <Unknown index="673" dependencies=""/>
      <Unknown index="674" dependencies=""/>
      <Unknown index="675" dependencies=""/>
      <Unknown index="676" dependencies=""/>
      <Unknown index="677" dependencies=""/>
      <Unknown index="678" dependencies=""/>
      <Unknown index="679" dependencies=""/>
      <Unknown index="680" dependencies=""/>
      <Unknown index="681" dependencies=""/>
      <Unknown index="682" dependencies=""/>
      <Unknown index="683" dependencies=""/>
      <Unknown index="684" dependencies=""/>
      <Unknown index="685" dependencies=""/>
      <Unknown index="686" dependencies=""/>
      <Unknown index="687" dependencies=""/>
      <Unknown index="688" dependencies=""/>
      <Unknown index="689" dependencies=""/>
      <Unknown index="690" dependencies=""/>
      <Unknown index="691" dependencies=""/>
      <Unknown index="692" dependencies=""/>
      <Unknown index="693" dependencies=""/>
      <Unknown index="694" dependencies=""/>
      <Unknown index="695" dependencies=""/>
      <Unknown index="696" dependencies=""/>
      <Unknown index="697" dependencies=""/>
      <Unknown index="698" dependencies=""/>
      <Unknown index="699" dependencies=""/>
      <Unknown index="700" dependencies=""/>
      <Unknown index="701" dependencies=""/>
      <Unknown index="702" dependencies=""/>
      <Unknown index="703" dependencies=""/>
      <Unknown index="704" dependencies=""/>
      <Unknown index="705" dependencies=""/>
      <Unknown index="706" dependencies=""/>
      <Unknown index="707" dependencies=""/>
      <Unknown index="708" dependencies=""/>
      <Unknown index="709" dependencies=""/>
      <Unknown index="710" dependencies=""/>
      <Unknown index="711" dependencies=""/>
      <Unknown index="712" dependencies=""/>
      <Unknown index="713" dependencies=""/>
      <Unknown index="714" dependencies=""/>
      <Unknown index="715" dependencies=""/>
      <Unknown index="716" dependencies=""/>
      <Unknown index="717" dependencies=""/>
      <Unknown index="718" dependencies=""/>
      <Unknown index="719" dependencies=""/>
      <Unknown index="720" dependencies=""/>
      <Unknown index="721" dependencies=""/>
      <Unknown index="722" dependencies=""/>
      <Unknown index="723" dependencies=""/>
      <Unknown index="724" dependencies=""/>
      <Unknown index="725" dependencies=""/>
      <Unknown index="726" dependencies=""/>
      <Unknown index="727" dependencies=""/>
      <Unknown index="728" dependencies=""/>
      <Unknown index="729" dependencies=""/>
      <Unknown index="730" dependencies=""/>
      <Unknown index="731" dependencies=""/>
      <Unknown index="732" dependencies=""/>
      <Unknown index="733" dependencies=""/>
      <Unknown index="734" dependencies=""/>
      <Unknown index="735" dependencies=""/>
      <Unknown index="736" dependencies=""/>
      <Unknown index="737" dependencies=""/>
      <Unknown index="738" dependencies=""/>
      <Unknown index="739" dependencies=""/>
      <Unknown index="740" dependencies=""/>
      <Unknown index="741" dependencies=""/>
      <Unknown index="742" dependencies=""/>
      <Unknown index="743" dependencies=""/>
      <Unknown index="744" dependencies=""/>
      <Unknown index="745" dependencies=""/>
      <Unknown index="746" dependencies=""/>
      <Unknown index="747" dependencies=""/>
      <Unknown index="748" dependencies=""/>
      <Unknown index="749" dependencies=""/>
      <Unknown index="750" dependencies=""/>
      <Unknown index="751" dependencies=""/>
      <Unknown index="752" dependencies=""/>
      <Unknown index="753" dependencies=""/>
      <Unknown index="754" dependencies=""/>
      <Unknown index="755" dependencies=""/>
      <Unknown index="756" dependencies=""/>
      <Unknown index="757" dependencies=""/>
      <Unknown index="758" dependencies=""/>
      <Unknown index="759" dependencies=""/>
      <Unknown index="760" dependencies=""/>
      <Unknown index="761" dependencies=""/>
      <Unknown index="762" dependencies=""/>
      <Unknown index="763" dependencies=""/>
      <Unknown index="764" dependencies=""/>
      <Unknown index="765" dependencies=""/>
      <Unknown index="766" dependencies=""/>
      <Unknown index="767" dependencies=""/>
      <Unknown index="768" dependencies=""/>
      <Unknown index="769" dependencies=""/>
      <Unknown index="770" dependencies=""/>
      <Unknown index="771" dependencies=""/>
      <Unknown index="772" dependencies=""/>
      <Unknown index="773" dependencies=""/>
      <Unknown index="774" dependencies=""/>
      <Unknown index="775" dependencies=""/>
      <Unknown index="776" dependencies=""/>
      <Unknown index="777" dependencies=""/>
      <Unknown index="778" dependencies=""/>
      <Unknown index="779" dependencies=""/>
      <Unknown index="780" dependencies=""/>
      <Unknown index="781" dependencies=""/>
      <Unknown index="782" dependencies=""/>
      <Unknown index="783" dependencies=""/>
      <Unknown index="784" dependencies=""/>
      <Unknown index="785" dependencies=""/>
      <Unknown index="786" dependencies=""/>
      <Unknown index="787" dependencies=""/>
      <Unknown index="788" dependencies=""/>
      <Unknown index="789" dependencies=""/>
      <Unknown index="790" dependencies=""/>
      <Unknown index="791" dependencies=""/>
      <Unknown index="792" dependencies=""/>
      <Unknown index="793" dependencies=""/>
      <Unknown index="794" dependencies=""/>
      <Unknown index="795" dependencies=""/>
      <Unknown index="796" dependencies=""/>
      <Unknown index="797" dependencies=""/>
      <Unknown index="798" dependencies=""/>
      <Unknown index="799" dependencies=""/>
      <Unknown index="800" dependencies=""/>
      <Unknown index="801" dependencies=""/>
      <Unknown index="802" dependencies=""/>
      <Unknown index="803" dependencies=""/>
      <Unknown index="804" dependencies=""/>
      <Unknown index="805" dependencies=""/>
      <Unknown index="806" dependencies=""/>
      <Unknown index="807" dependencies=""/>
      <Unknown index="808" dependencies=""/>
      <Unknown index="809" dependencies=""/>
      <Unknown index="810" dependencies=""/>
      <Unknown index="811" dependencies=""/>
      <Unknown index="812" dependencies=""/>
      <Unknown index="813" dependencies=""/>
      <Unknown index="814" dependencies=""/>
      <Unknown index="815" dependencies=""/>
      <Unknown index="816" dependencies=""/>
      <Unknown index="817" dependencies=""/>
      <Unknown index="818" dependencies=""/>
      <Unknown index="819" dependencies=""/>
      <Unknown index="820" dependencies=""/>
      <Unknown index="821" dependencies=""/>
      <Unknown index="822" dependencies=""/>
      <Unknown index="823" dependencies=""/>
      <Unknown index="824" dependencies=""/>
      <Unknown index="825" dependencies=""/>
      <Unknown index="826" dependencies=""/>
      <Unknown index="827" dependencies=""/>
      <Unknown index="828" dependencies=""/>
      <Unknown index="829" dependencies=""/>
      <Unknown index="830" dependencies=""/>
      <Unknown index="831" dependencies=""/>
      <Unknown index="832" dependencies=""/>
      <Unknown index="833" dependencies=""/>
      <Unknown index="834" dependencies=""/>
      <Unknown index="835" dependencies=""/>
      <Unknown index="836" dependencies=""/>
      <Unknown index="837" dependencies=""/>
      <Unknown index="838" dependencies=""/>
      <Unknown index="839" dependencies=""/>
      <Unknown index="840" dependencies=""/>
      <Unknown index="841" dependencies=""/>
      <Unknown index="842" dependencies=""/>
      <Unknown index="843" dependencies=""/>
      <Unknown index="844" dependencies=""/>
      <Unknown index="845" dependencies=""/>
      <Unknown index="846" dependencies=""/>
      <Unknown index="847" dependencies=""/>
      <Unknown index="848" dependencies=""/>
      <Unknown index="849" dependencies=""/>
      <Unknown index="850" dependencies=""/>
      <Unknown index="851" dependencies=""/>
      <Unknown index="852" dependencies=""/>
      <Unknown index="853" dependencies=""/>
      <Unknown index="854" dependencies=""/>
      <Unknown index="855" dependencies=""/>
      <Unknown index="856" dependencies=""/>
      <Unknown index="857" dependencies=""/>
      <Unknown index="858" dependencies=""/>
      <Unknown index="859" dependencies=""/>
      <Unknown index="860" dependencies=""/>
      <Unknown index="861" dependencies=""/>
      <Unknown index="862" dependencies=""/>
      <Unknown index="863" dependencies=""/>
      <Unknown index="864" dependencies=""/>
      <Unknown index="865" dependencies=""/>
      <Unknown index="866" dependencies=""/>
      <Unknown index="867" dependencies=""/>
      <Unknown index="868" dependencies=""/>
      <Unknown index="869" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
