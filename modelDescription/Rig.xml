<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Rig" guid="{556bfd6a-eaa6-8d2f-b649-70ec3a1c5994}" description="paper 2's rig as built: three plates on bearings, plate 1 pushed up by a pneumatic cylinder through its lag, gravity, a gas spring and dry friction, with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Rig" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="messages of calls that return fmi2Warning"/>
    <Category name="logStatusError" description="messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="a trace of every FMI call (debug logging)"/>
    <Category name="logAll" description="every category at once"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="4.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="Ms" valueReference="0" description="plate 3, the body M_s (paper 2: 4.29, 4.59 or 4.79 kg)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="4.29"/>
    </ScalarVariable>
    <ScalarVariable name="Mu" valueReference="1" description="plate 2, the wheel and tire M_us (paper 2: 1.48 kg)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="1.48"/>
    </ScalarVariable>
    <ScalarVariable name="M_plate" valueReference="2" description="plate 1, the road, with the piston and rod (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="kg" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ks" valueReference="3" description="coil spring K_s between plates 2 and 3 (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_gas" valueReference="4" description="rate of the gas spring beside K_s (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs" valueReference="5" description="damping B_s of the gas spring (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kt" valueReference="6" description="the stiffer spring K_t between plates 1 and 2, the tire (assumed; paper 2: stiffer than K_s)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="4000.0"/>
    </ScalarVariable>
    <ScalarVariable name="bore" valueReference="7" description="piston diameter of the cylinder (assumed: 20 mm, 126 N at 0.4 MPa)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="rod" valueReference="8" description="piston rod diameter: the return stroke pushes on the annulus between it and the bore (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="supply_pressure" valueReference="9" description="pressure behind the open valve (paper 2: 0.4 MPa)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" start="400000.0"/>
    </ScalarVariable>
    <ScalarVariable name="pneumatic_lag" valueReference="10" description="time constant of the cylinder's pressure after the valve switches (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="B_up" valueReference="11" description="damping of the piston rising, by the flow-control valve on the rod side's exhaust (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_down" valueReference="12" description="damping of the piston returning, by the flow-control valve on the piston side's exhaust (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_plate" valueReference="13" description="dry friction of plate 1's bearings against the frame (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_wheel" valueReference="14" description="dry friction of plate 2's bearings against the frame (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="F_body" valueReference="15" description="dry friction of plate 3's bearings against the frame (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="16" description="gravitational acceleration g on every plate" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="K_seat" valueReference="17" description="stiffness of the cylinder's end cushion that plate 1 rests on (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_seat" valueReference="18" description="damping of that cushion (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2000.0"/>
    </ScalarVariable>
    <ScalarVariable name="stroke" valueReference="19" description="cylinder stroke: plate 1 stops this far above its seat, on a cushion like the seat's (assumed)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="valve" valueReference="20" description="the 5/2 valve: 1 feeds the piston's side and vents the rod's (plate 1 goes up), 0 the other way round" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_plate" valueReference="21" description="IR sensor of plate 1 (the road): its displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_wheel" valueReference="22" description="IR sensor of plate 2 (Mu): its displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_body" valueReference="23" description="IR sensor of plate 3 (Ms): its displacement from the start" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_body" valueReference="24" description="velocity of plate 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_body" valueReference="25" description="acceleration of plate 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl" valueReference="26" description="suspension deflection z_body - z_wheel" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire_defl" valueReference="27" description="tire deflection z_wheel - z_plate" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pressure" valueReference="28" description="pressure on the piston's side of the cylinder (it lifts plate 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="pressure_rod" valueReference="29" description="pressure on the rod's side (it pulls plate 1 down; supply_pressure at rest, the valve closed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="cylinder_force" valueReference="30" description="the cylinder's force on plate 1: pressure times the piston's area less pressure_rod times the annulus" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="seated" valueReference="31" description="1 while plate 1 rests on the retracted cylinder, 0 while the stack is lifted" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_zs" valueReference="32" description="state: plate 3's displacement" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vs" valueReference="33" description="state: plate 3's velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_zu" valueReference="34" description="state: plate 2's displacement" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vu" valueReference="35" description="state: plate 2's velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_zp" valueReference="36" description="state: plate 1's displacement" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vp" valueReference="37" description="state: plate 1's velocity" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_p" valueReference="38" description="state: the pressure on the piston's side" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="x_p_rod" valueReference="39" description="state: the pressure on the rod's side less supply_pressure" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zs)" valueReference="40" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="33"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vs)" valueReference="41" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="34"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zu)" valueReference="42" description="time derivative of x_zu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vu)" valueReference="43" description="time derivative of x_vu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zp)" valueReference="44" description="time derivative of x_zp" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vp)" valueReference="45" description="time derivative of x_vp" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="38"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_p)" valueReference="46" description="time derivative of x_p" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="39"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_p_rod)" valueReference="47" description="time derivative of x_p_rod" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" derivative="40"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies="37"/>
      <Unknown index="23" dependencies="35"/>
      <Unknown index="24" dependencies="33"/>
      <Unknown index="25" dependencies="34"/>
      <Unknown index="26" dependencies="33 34 35 36"/>
      <Unknown index="27" dependencies="33 35"/>
      <Unknown index="28" dependencies="35 37"/>
      <Unknown index="29" dependencies="39"/>
      <Unknown index="30" dependencies="40"/>
      <Unknown index="31" dependencies="39 40"/>
      <Unknown index="32" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="41" dependencies="34"/>
      <Unknown index="42" dependencies="33 34 35 36"/>
      <Unknown index="43" dependencies="36"/>
      <Unknown index="44" dependencies="33 34 35 36 37"/>
      <Unknown index="45" dependencies="38"/>
      <Unknown index="46" dependencies="35 37 38 39 40"/>
      <Unknown index="47" dependencies="21 39"/>
      <Unknown index="48" dependencies="21 40"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
