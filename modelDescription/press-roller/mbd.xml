<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="fmu-mbd multibody dynamics" guid="{345cc524-9061-566b-be5d-83f7440b1dc8}" description="Rigid multibody dynamics (joints, drivers, spring-dampers; generalized-alpha index-3) with coupled bodies taking external loads" generationTool="seedsim fmu-core 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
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
    <ScalarVariable name="carriage.mass" valueReference="6" description="mass of body carriage" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="20" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="slide.mass" valueReference="7" description="mass of body slide" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.mass" valueReference="8" description="mass of body roller" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="8" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="travel.speed" valueReference="9" description="driven speed of joint travel after its ramp" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="press_spring.stiffness" valueReference="10" description="stiffness of spring-damper press_spring" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="16700" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="press_spring.damping" valueReference="11" description="damping of spring-damper press_spring" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="400" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="press_spring.free_length" valueReference="12" description="free length of spring-damper press_spring" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.292" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="press_spring.preload" valueReference="13" description="preload of spring-damper press_spring (positive = tension)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.x" valueReference="14" description="external force on roller at its centre of mass, world x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.y" valueReference="15" description="external force on roller at its centre of mass, world y" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.force.z" valueReference="16" description="external force on roller at its centre of mass, world z" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.x" valueReference="17" description="external torque on roller, world x" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.y" valueReference="18" description="external torque on roller, world y" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.torque.z" valueReference="19" description="external torque on roller, world z" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.x" valueReference="20" description="position of the centre of mass of roller, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.y" valueReference="21" description="position of the centre of mass of roller, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.pos.z" valueReference="22" description="position of the centre of mass of roller, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.w" valueReference="23" description="orientation quaternion of roller (body to world), w" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.x" valueReference="24" description="orientation quaternion of roller (body to world), x" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.y" valueReference="25" description="orientation quaternion of roller (body to world), y" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roller.quat.z" valueReference="26" description="orientation quaternion of roller (body to world), z" causality="output" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.x" valueReference="27" description="velocity of the centre of mass of roller, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.y" valueReference="28" description="velocity of the centre of mass of roller, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.vel.z" valueReference="29" description="velocity of the centre of mass of roller, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.x" valueReference="30" description="angular velocity of roller, world x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.y" valueReference="31" description="angular velocity of roller, world y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="roller.omega.z" valueReference="32" description="angular velocity of roller, world z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="press_spring.length" valueReference="33" description="length of spring-damper press_spring" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="press_spring.force" valueReference="34" description="force of spring-damper press_spring (tension positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="travel.q" valueReference="35" description="coordinate of prismatic joint travel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="travel.effort" valueReference="36" description="force or torque the driver of travel applies along its axis" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="lift.q" valueReference="37" description="coordinate of prismatic joint lift" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="axle.q" valueReference="38" description="coordinate of revolute joint axle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.energy" valueReference="39" description="mechanical energy: kinetic + gravitational + spring" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="mbd.drift" valueReference="40" description="largest constraint violation |Φ| (m or rad)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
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
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
