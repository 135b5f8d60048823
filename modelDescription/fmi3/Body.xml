<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Body" instantiationToken="{08c8467b-31bf-8a61-8d10-629adb9e4de5}" description="The FullCar's rigid body alone: heave, pitch and roll under four mount forces, with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="Body" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="Body" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="messages of calls that return fmi2Warning"/>
    <Category name="logStatusError" description="messages of calls that return fmi2Error"/>
    <Category name="logStatusFatal" description="messages of calls that return fmi2Fatal"/>
    <Category name="logCalls" description="a trace of every FMI call (debug logging)"/>
    <Category name="logAll" description="every category at once"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="5.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="64" description="simulation time, the independent variable" causality="independent" variability="continuous"/>
    <Float64 name="Ms" valueReference="0" description="sprung mass M_s (the whole body)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1200.0"/>
    <Float64 name="Ixx" valueReference="1" description="roll inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="450.0"/>
    <Float64 name="Iyy" valueReference="2" description="pitch inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1800.0"/>
    <Float64 name="a" valueReference="3" description="distance from the centre of gravity forward to the front axle" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.2"/>
    <Float64 name="b" valueReference="4" description="distance from the centre of gravity back to the rear axle" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.4"/>
    <Float64 name="tw_f" valueReference="5" description="front track width (left mount at y = +tw_f/2)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.5"/>
    <Float64 name="tw_r" valueReference="6" description="rear track width (left mount at y = +tw_r/2)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.5"/>
    <Float64 name="x_seat" valueReference="7" description="seat position ahead of the centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.25"/>
    <Float64 name="y_seat" valueReference="8" description="seat position left of the centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.37"/>
    <Float64 name="F_fl" valueReference="9" description="force of the front left suspension on the body at its mount, + up" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="F_fr" valueReference="10" description="force of the front right suspension on the body at its mount, + up" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="F_rl" valueReference="11" description="force of the rear left suspension on the body at its mount, + up" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="F_rr" valueReference="12" description="force of the rear right suspension on the body at its mount, + up" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="z_mount_fl" valueReference="13" description="displacement of the body at the front left mount" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_mount_fl" valueReference="14" description="velocity of the body at the front left mount" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="z_mount_fr" valueReference="15" description="displacement of the body at the front right mount" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_mount_fr" valueReference="16" description="velocity of the body at the front right mount" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="z_mount_rl" valueReference="17" description="displacement of the body at the rear left mount" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_mount_rl" valueReference="18" description="velocity of the body at the rear left mount" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="z_mount_rr" valueReference="19" description="displacement of the body at the rear right mount" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_mount_rr" valueReference="20" description="velocity of the body at the rear right mount" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="zs" valueReference="21" description="body heave at the centre of gravity" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pitch" valueReference="22" description="body pitch angle, positive nose down" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="roll" valueReference="23" description="body roll angle, positive right side down" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="vs" valueReference="24" description="body heave velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="pitch_rate" valueReference="25" description="body pitch rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="roll_rate" valueReference="26" description="body roll rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="acc_s" valueReference="27" description="body heave acceleration at the centre of gravity" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="pitch_acc" valueReference="28" description="body pitch acceleration" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="roll_acc" valueReference="29" description="body roll acceleration" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="acc_seat" valueReference="30" description="vertical acceleration at the seat (x_seat, y_seat)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="x_zs" valueReference="31" description="state: the body heave zs" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vs" valueReference="32" description="state: the body heave velocity vs" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_pitch" valueReference="33" description="state: the body pitch angle" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="x_pitch_rate" valueReference="34" description="state: the pitch rate" causality="local" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="x_roll" valueReference="35" description="state: the body roll angle" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="x_roll_rate" valueReference="36" description="state: the roll rate" causality="local" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="der(x_zs)" valueReference="37" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="31"/>
    <Float64 name="der(x_vs)" valueReference="38" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="32"/>
    <Float64 name="der(x_pitch)" valueReference="39" description="time derivative of x_pitch" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="33"/>
    <Float64 name="der(x_pitch_rate)" valueReference="40" description="time derivative of x_pitch_rate" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="34"/>
    <Float64 name="der(x_roll)" valueReference="41" description="time derivative of x_roll" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="35"/>
    <Float64 name="der(x_roll_rate)" valueReference="42" description="time derivative of x_roll_rate" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="36"/>
    <Float64 name="acc_seat_wk" valueReference="43" description="ride comfort at the seat: acc_seat weighted by ISO 2631-1 Wk (the standard's analog filter, its 8 states x_wk1 to x_wk8 stepped exactly with the plant and starting at rest)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="x_wk1" valueReference="44" description="state 1 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk2" valueReference="45" description="state 2 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk3" valueReference="46" description="state 3 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk4" valueReference="47" description="state 4 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk5" valueReference="48" description="state 5 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk6" valueReference="49" description="state 6 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk7" valueReference="50" description="state 7 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk8" valueReference="51" description="state 8 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="der(x_wk1)" valueReference="52" description="time derivative of x_wk1" causality="local" variability="continuous" initial="calculated" derivative="44"/>
    <Float64 name="der(x_wk2)" valueReference="53" description="time derivative of x_wk2" causality="local" variability="continuous" initial="calculated" derivative="45"/>
    <Float64 name="der(x_wk3)" valueReference="54" description="time derivative of x_wk3" causality="local" variability="continuous" initial="calculated" derivative="46"/>
    <Float64 name="der(x_wk4)" valueReference="55" description="time derivative of x_wk4" causality="local" variability="continuous" initial="calculated" derivative="47"/>
    <Float64 name="der(x_wk5)" valueReference="56" description="time derivative of x_wk5" causality="local" variability="continuous" initial="calculated" derivative="48"/>
    <Float64 name="der(x_wk6)" valueReference="57" description="time derivative of x_wk6" causality="local" variability="continuous" initial="calculated" derivative="49"/>
    <Float64 name="der(x_wk7)" valueReference="58" description="time derivative of x_wk7" causality="local" variability="continuous" initial="calculated" derivative="50"/>
    <Float64 name="der(x_wk8)" valueReference="59" description="time derivative of x_wk8" causality="local" variability="continuous" initial="calculated" derivative="51"/>
    <Float64 name="rms_acc_seat_wk" valueReference="60" description="RMS of acc_seat_wk since the start of the run (ride comfort): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="max_acc_seat_wk" valueReference="61" description="largest |acc_seat_wk| since the start of the run (ride comfort), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Boolean name="statistics" valueReference="62" description="keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="comfort_filter" valueReference="63" description="step the ISO 2631-1 Wk comfort weighting and its 8 states; off, they and the comfort figure stay 0 and a step skips them" causality="parameter" variability="fixed" initial="exact" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="13" dependencies="31 33 35"/>
    <Output valueReference="14" dependencies="32 34 36"/>
    <Output valueReference="15" dependencies="31 33 35"/>
    <Output valueReference="16" dependencies="32 34 36"/>
    <Output valueReference="17" dependencies="31 33 35"/>
    <Output valueReference="18" dependencies="32 34 36"/>
    <Output valueReference="19" dependencies="31 33 35"/>
    <Output valueReference="20" dependencies="32 34 36"/>
    <Output valueReference="21" dependencies="31"/>
    <Output valueReference="22" dependencies="33"/>
    <Output valueReference="23" dependencies="35"/>
    <Output valueReference="24" dependencies="32"/>
    <Output valueReference="25" dependencies="34"/>
    <Output valueReference="26" dependencies="36"/>
    <Output valueReference="27" dependencies="9 10 11 12"/>
    <Output valueReference="28" dependencies="9 10 11 12"/>
    <Output valueReference="29" dependencies="9 10 11 12"/>
    <Output valueReference="30" dependencies="9 10 11 12"/>
    <Output valueReference="43" dependencies="48 49 50 51"/>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="61" dependencies=""/>
    <ContinuousStateDerivative valueReference="37" dependencies="32"/>
    <ContinuousStateDerivative valueReference="38" dependencies="9 10 11 12"/>
    <ContinuousStateDerivative valueReference="39" dependencies="34"/>
    <ContinuousStateDerivative valueReference="40" dependencies="9 10 11 12"/>
    <ContinuousStateDerivative valueReference="41" dependencies="36"/>
    <ContinuousStateDerivative valueReference="42" dependencies="9 10 11 12"/>
    <ContinuousStateDerivative valueReference="52" dependencies="32 34 36 45"/>
    <ContinuousStateDerivative valueReference="53" dependencies="32 34 36 44 45"/>
    <ContinuousStateDerivative valueReference="54" dependencies="32 34 36 47"/>
    <ContinuousStateDerivative valueReference="55" dependencies="32 34 36 44 45 46 47"/>
    <ContinuousStateDerivative valueReference="56" dependencies="49"/>
    <ContinuousStateDerivative valueReference="57" dependencies="46 48 49"/>
    <ContinuousStateDerivative valueReference="58" dependencies="51"/>
    <ContinuousStateDerivative valueReference="59" dependencies="48 49 50 51"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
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
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="49"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
  </ModelStructure>
</fmiModelDescription>
