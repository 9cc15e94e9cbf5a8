<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-mbd multibody dynamics" guid="{e2646ba9-f0c2-e1dc-3c7c-b8995a7b961e}" description="Rigid multibody dynamics (joints, drivers, spring-dampers; generalized-alpha index-3) with coupled bodies taking external loads" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
      <Real unit="s" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.rho_inf" valueReference="5" description="spectral radius at infinity of generalized-alpha (1 = no numerical damping)" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.8" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="carriage.mass" valueReference="6" description="mass of body carriage" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="20" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.mass" valueReference="7" description="mass of body wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="11.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.mass" valueReference="8" description="mass of body roller" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="travel.speed" valueReference="9" description="driven speed of joint travel after its ramp" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="spin.speed" valueReference="10" description="driven speed of joint spin after its ramp" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" start="6.666666666666667"/>
    </ScalarVariable>
    <ScalarVariable name="press.stiffness" valueReference="11" description="stiffness of spring-damper press" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="4000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="press.damping" valueReference="12" description="damping of spring-damper press" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="50" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="press.free_length" valueReference="13" description="free length of spring-damper press" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="press.preload" valueReference="14" description="preload of spring-damper press (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drag.stiffness" valueReference="15" description="stiffness of spring-damper drag" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drag.damping" valueReference="16" description="damping of spring-damper drag" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="60" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drag.free_length" valueReference="17" description="free length of spring-damper drag" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="100.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drag.preload" valueReference="18" description="preload of spring-damper drag (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.force.x" valueReference="19" description="constant force residue, world x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.force.y" valueReference="20" description="constant force residue, world y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.force.z" valueReference="21" description="constant force residue, world z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.torque.x" valueReference="22" description="constant torque residue, world x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.torque.y" valueReference="23" description="constant torque residue, world y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.torque.z" valueReference="24" description="constant torque residue, world z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.stiffness" valueReference="25" description="vertical contact stiffness of road soil" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="150000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.damping" valueReference="26" description="vertical contact damping of road soil" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="800" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.free_height" valueReference="27" description="height of the wheel marker above road soil at zero contact force" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.1521"/>
    </ScalarVariable>
    <ScalarVariable name="soil.offset" valueReference="28" description="travel distance on road soil at the start" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.scale" valueReference="29" description="multiplier of the profile heights of road soil (1: as given, 0: flat)" causality="parameter" variability="tunable" initial="exact">
      <Real start="1"/>
    </ScalarVariable>
    <ScalarVariable name="soil.grain" valueReference="30" description="diameter of the particles of road soil's surface (0: a continuum)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.wheel_radius" valueReference="31" description="radius of the wheel rolling over the particles of road soil" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.1521" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.class" valueReference="32" description="ISO 8608 class of road soil: 1 = A (G_d(n0) = 16e-6 m3) ... 8 = H, x4 per class" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="1" max="8"/>
    </ScalarVariable>
    <ScalarVariable name="soil.seed" valueReference="33" description="seed of the random phases of road soil (whole number)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" min="0" max="9007199254740992"/>
    </ScalarVariable>
    <ScalarVariable name="press.length" valueReference="34" description="length of spring-damper press" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="press.force" valueReference="35" description="force of spring-damper press (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="drag.length" valueReference="36" description="length of spring-damper drag" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drag.force" valueReference="37" description="force of spring-damper drag (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="travel.q" valueReference="38" description="coordinate of prismatic joint travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="travel.effort" valueReference="39" description="force or torque the driver of travel applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hinge.q" valueReference="40" description="coordinate of revolute joint hinge" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="spin.q" valueReference="41" description="coordinate of revolute joint spin" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="spin.effort" valueReference="42" description="force or torque the driver of spin applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="soil.height" valueReference="43" description="height of road soil under the wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="soil.force" valueReference="44" description="vertical contact force of road soil on the wheel (up positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="soil.distance" valueReference="45" description="travel distance on road soil" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.energy" valueReference="46" description="mechanical energy: kinetic + gravitational + spring" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.drift" valueReference="47" description="largest constraint violation |Φ| (m or rad)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
