<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Rig" instantiationToken="{556bfd6a-eaa6-8d2f-b649-70ec3a1c5994}" description="paper 2's rig as built: three plates on bearings, plate 1 pushed up by a pneumatic cylinder through its lag, gravity, a gas spring and dry friction, with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="Rig" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64 name="time" valueReference="48" description="simulation time, the independent variable" causality="independent" variability="continuous"/>
    <Float64 name="Ms" valueReference="0" description="plate 3, the body M_s (paper 2: 4.29, 4.59 or 4.79 kg)" causality="parameter" variability="tunable" initial="exact" unit="kg" start="4.29"/>
    <Float64 name="Mu" valueReference="1" description="plate 2, the wheel and tire M_us (paper 2: 1.48 kg)" causality="parameter" variability="tunable" initial="exact" unit="kg" start="1.48"/>
    <Float64 name="M_plate" valueReference="2" description="plate 1, the road, with the piston and rod (assumed)" causality="parameter" variability="tunable" initial="exact" unit="kg" start="1.0"/>
    <Float64 name="Ks" valueReference="3" description="coil spring K_s between plates 2 and 3 (assumed)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="600.0"/>
    <Float64 name="K_gas" valueReference="4" description="rate of the gas spring beside K_s (assumed)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="200.0"/>
    <Float64 name="Bs" valueReference="5" description="damping B_s of the gas spring (assumed)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="12.0"/>
    <Float64 name="Kt" valueReference="6" description="the stiffer spring K_t between plates 1 and 2, the tire (assumed; paper 2: stiffer than K_s)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="4000.0"/>
    <Float64 name="bore" valueReference="7" description="piston diameter of the cylinder (assumed: 20 mm, 126 N at 0.4 MPa)" causality="parameter" variability="tunable" initial="exact" unit="m" start="0.02"/>
    <Float64 name="rod" valueReference="8" description="piston rod diameter: the return stroke pushes on the annulus between it and the bore (assumed)" causality="parameter" variability="tunable" initial="exact" unit="m" start="0.008"/>
    <Float64 name="supply_pressure" valueReference="9" description="pressure behind the open valve (paper 2: 0.4 MPa)" causality="parameter" variability="tunable" initial="exact" unit="Pa" start="400000.0"/>
    <Float64 name="pneumatic_lag" valueReference="10" description="time constant of the cylinder's pressure after the valve switches (assumed)" causality="parameter" variability="tunable" initial="exact" unit="s" start="0.1"/>
    <Float64 name="B_up" valueReference="11" description="damping of the piston rising, by the flow-control valve on the rod side's exhaust (assumed)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="3000.0"/>
    <Float64 name="B_down" valueReference="12" description="damping of the piston returning, by the flow-control valve on the piston side's exhaust (assumed)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="3000.0"/>
    <Float64 name="F_plate" valueReference="13" description="dry friction of plate 1's bearings against the frame (assumed)" causality="parameter" variability="tunable" initial="exact" unit="N" start="1.0"/>
    <Float64 name="F_wheel" valueReference="14" description="dry friction of plate 2's bearings against the frame (assumed)" causality="parameter" variability="tunable" initial="exact" unit="N" start="0.5"/>
    <Float64 name="F_body" valueReference="15" description="dry friction of plate 3's bearings against the frame (assumed)" causality="parameter" variability="tunable" initial="exact" unit="N" start="0.5"/>
    <Float64 name="gravity" valueReference="16" description="gravitational acceleration g on every plate" causality="parameter" variability="tunable" initial="exact" unit="m/s2" start="9.81"/>
    <Float64 name="K_seat" valueReference="17" description="stiffness of the cylinder's end cushion that plate 1 rests on (assumed)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="1000000.0"/>
    <Float64 name="B_seat" valueReference="18" description="damping of that cushion (assumed)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="2000.0"/>
    <Float64 name="stroke" valueReference="19" description="cylinder stroke: plate 1 stops this far above its seat, on a cushion like the seat's (assumed)" causality="parameter" variability="tunable" initial="exact" unit="m" start="0.05"/>
    <Float64 name="valve" valueReference="20" description="the 5/2 valve: 1 feeds the piston's side and vents the rod's (plate 1 goes up), 0 the other way round" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="z_plate" valueReference="21" description="IR sensor of plate 1 (the road): its displacement from the start" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_wheel" valueReference="22" description="IR sensor of plate 2 (Mu): its displacement from the start" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="z_body" valueReference="23" description="IR sensor of plate 3 (Ms): its displacement from the start" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_body" valueReference="24" description="velocity of plate 3" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_body" valueReference="25" description="acceleration of plate 3" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="susp_defl" valueReference="26" description="suspension deflection z_body - z_wheel" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_defl" valueReference="27" description="tire deflection z_wheel - z_plate" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pressure" valueReference="28" description="pressure on the piston's side of the cylinder (it lifts plate 1)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="pressure_rod" valueReference="29" description="pressure on the rod's side (it pulls plate 1 down; supply_pressure at rest, the valve closed)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="cylinder_force" valueReference="30" description="the cylinder's force on plate 1: pressure times the piston's area less pressure_rod times the annulus" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="seated" valueReference="31" description="1 while plate 1 rests on the retracted cylinder, 0 while the stack is lifted" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="x_zs" valueReference="32" description="state: plate 3's displacement" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vs" valueReference="33" description="state: plate 3's velocity" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_zu" valueReference="34" description="state: plate 2's displacement" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vu" valueReference="35" description="state: plate 2's velocity" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_zp" valueReference="36" description="state: plate 1's displacement" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vp" valueReference="37" description="state: plate 1's velocity" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_p" valueReference="38" description="state: the pressure on the piston's side" causality="local" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="x_p_rod" valueReference="39" description="state: the pressure on the rod's side less supply_pressure" causality="local" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="der(x_zs)" valueReference="40" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="32"/>
    <Float64 name="der(x_vs)" valueReference="41" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="33"/>
    <Float64 name="der(x_zu)" valueReference="42" description="time derivative of x_zu" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="34"/>
    <Float64 name="der(x_vu)" valueReference="43" description="time derivative of x_vu" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="35"/>
    <Float64 name="der(x_zp)" valueReference="44" description="time derivative of x_zp" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="36"/>
    <Float64 name="der(x_vp)" valueReference="45" description="time derivative of x_vp" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="37"/>
    <Float64 name="der(x_p)" valueReference="46" description="time derivative of x_p" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="38"/>
    <Float64 name="der(x_p_rod)" valueReference="47" description="time derivative of x_p_rod" causality="local" variability="continuous" initial="calculated" unit="Pa/s" derivative="39"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="21" dependencies="36"/>
    <Output valueReference="22" dependencies="34"/>
    <Output valueReference="23" dependencies="32"/>
    <Output valueReference="24" dependencies="33"/>
    <Output valueReference="25" dependencies="32 33 34 35"/>
    <Output valueReference="26" dependencies="32 34"/>
    <Output valueReference="27" dependencies="34 36"/>
    <Output valueReference="28" dependencies="38"/>
    <Output valueReference="29" dependencies="39"/>
    <Output valueReference="30" dependencies="38 39"/>
    <Output valueReference="31" dependencies=""/>
    <ContinuousStateDerivative valueReference="40" dependencies="33"/>
    <ContinuousStateDerivative valueReference="41" dependencies="32 33 34 35"/>
    <ContinuousStateDerivative valueReference="42" dependencies="35"/>
    <ContinuousStateDerivative valueReference="43" dependencies="32 33 34 35 36"/>
    <ContinuousStateDerivative valueReference="44" dependencies="37"/>
    <ContinuousStateDerivative valueReference="45" dependencies="34 36 37 38 39"/>
    <ContinuousStateDerivative valueReference="46" dependencies="20 38"/>
    <ContinuousStateDerivative valueReference="47" dependencies="20 39"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
  </ModelStructure>
</fmiModelDescription>
