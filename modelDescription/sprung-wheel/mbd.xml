<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-mbd multibody dynamics" guid="{8d029cdf-b49e-934a-6ec4-91dddb147392}" description="Rigid multibody dynamics (joints, drivers, spring-dampers; generalized-alpha index-3) with coupled bodies taking external loads" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
      <Real unit="kg" start="12" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="road.mass" valueReference="8" description="mass of body road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="travel.speed" valueReference="9" description="driven speed of joint travel after its ramp" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="road_lift.scale" valueReference="10" description="multiplier of the prescribed velocity of joint road_lift" causality="parameter" variability="tunable" initial="exact">
      <Real start="1"/>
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
    <ScalarVariable name="soil.stiffness" valueReference="15" description="stiffness of spring-damper soil" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="150000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.damping" valueReference="16" description="damping of spring-damper soil" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="800" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.free_length" valueReference="17" description="free length of spring-damper soil" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="10.0021" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="soil.preload" valueReference="18" description="preload of spring-damper soil (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="drag.stiffness" valueReference="19" description="stiffness of spring-damper drag" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drag.damping" valueReference="20" description="damping of spring-damper drag" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="60" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drag.free_length" valueReference="21" description="free length of spring-damper drag" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="100.35" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="drag.preload" valueReference="22" description="preload of spring-damper drag (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.force.x" valueReference="23" description="constant force residue, world x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.force.y" valueReference="24" description="constant force residue, world y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.force.z" valueReference="25" description="constant force residue, world z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.torque.x" valueReference="26" description="constant torque residue, world x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.torque.y" valueReference="27" description="constant torque residue, world y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="residue.torque.z" valueReference="28" description="constant torque residue, world z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="press.length" valueReference="29" description="length of spring-damper press" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="press.force" valueReference="30" description="force of spring-damper press (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="soil.length" valueReference="31" description="length of spring-damper soil" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="soil.force" valueReference="32" description="force of spring-damper soil (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="drag.length" valueReference="33" description="length of spring-damper drag" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="drag.force" valueReference="34" description="force of spring-damper drag (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="travel.q" valueReference="35" description="coordinate of prismatic joint travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="travel.effort" valueReference="36" description="force or torque the driver of travel applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="hinge.q" valueReference="37" description="coordinate of revolute joint hinge" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="road_lift.q" valueReference="38" description="coordinate of prismatic joint road_lift" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="road_lift.effort" valueReference="39" description="force or torque the driver of road_lift applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.energy" valueReference="40" description="mechanical energy: kinetic + gravitational + spring" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.drift" valueReference="41" description="largest constraint violation |Φ| (m or rad)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
