<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Body" guid="{08c8467b-31bf-8a61-8d10-629adb9e4de5}" description="The FullCar's rigid body alone: heave, pitch and roll under four mount forces, with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Body" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Body" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="Ms" valueReference="0" description="sprung mass M_s (the whole body)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1200.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ixx" valueReference="1" description="roll inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="450.0"/>
    </ScalarVariable>
    <ScalarVariable name="Iyy" valueReference="2" description="pitch inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="1800.0"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="3" description="distance from the centre of gravity forward to the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="4" description="distance from the centre of gravity back to the rear axle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="tw_f" valueReference="5" description="front track width (left mount at y = +tw_f/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="tw_r" valueReference="6" description="rear track width (left mount at y = +tw_r/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="x_seat" valueReference="7" description="seat position ahead of the centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="y_seat" valueReference="8" description="seat position left of the centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.37"/>
    </ScalarVariable>
    <ScalarVariable name="F_fl" valueReference="9" description="force of the front left suspension on the body at its mount, + up" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_fr" valueReference="10" description="force of the front right suspension on the body at its mount, + up" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_rl" valueReference="11" description="force of the rear left suspension on the body at its mount, + up" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_rr" valueReference="12" description="force of the rear right suspension on the body at its mount, + up" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_mount_fl" valueReference="13" description="displacement of the body at the front left mount" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_mount_fl" valueReference="14" description="velocity of the body at the front left mount" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="z_mount_fr" valueReference="15" description="displacement of the body at the front right mount" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_mount_fr" valueReference="16" description="velocity of the body at the front right mount" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="z_mount_rl" valueReference="17" description="displacement of the body at the rear left mount" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_mount_rl" valueReference="18" description="velocity of the body at the rear left mount" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="z_mount_rr" valueReference="19" description="displacement of the body at the rear right mount" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_mount_rr" valueReference="20" description="velocity of the body at the rear right mount" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="zs" valueReference="21" description="body heave at the centre of gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pitch" valueReference="22" description="body pitch angle, positive nose down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="roll" valueReference="23" description="body roll angle, positive right side down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="vs" valueReference="24" description="body heave velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate" valueReference="25" description="body pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="roll_rate" valueReference="26" description="body roll rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s" valueReference="27" description="body heave acceleration at the centre of gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_acc" valueReference="28" description="body pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="roll_acc" valueReference="29" description="body roll acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acc_seat" valueReference="30" description="vertical acceleration at the seat (x_seat, y_seat)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_zs" valueReference="31" description="state: the body heave zs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vs" valueReference="32" description="state: the body heave velocity vs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_pitch" valueReference="33" description="state: the body pitch angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_pitch_rate" valueReference="34" description="state: the pitch rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_roll" valueReference="35" description="state: the body roll angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_roll_rate" valueReference="36" description="state: the roll rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zs)" valueReference="37" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="32"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vs)" valueReference="38" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="33"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_pitch)" valueReference="39" description="time derivative of x_pitch" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="34"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_pitch_rate)" valueReference="40" description="time derivative of x_pitch_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_roll)" valueReference="41" description="time derivative of x_roll" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_roll_rate)" valueReference="42" description="time derivative of x_roll_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="acc_seat_wk" valueReference="43" description="ride comfort at the seat: acc_seat weighted by ISO 2631-1 Wk (the standard's analog filter, its 8 states x_wk1 to x_wk8 stepped exactly with the plant and starting at rest)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_wk1" valueReference="44" description="state 1 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk2" valueReference="45" description="state 2 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk3" valueReference="46" description="state 3 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk4" valueReference="47" description="state 4 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk5" valueReference="48" description="state 5 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk6" valueReference="49" description="state 6 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk7" valueReference="50" description="state 7 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk8" valueReference="51" description="state 8 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk1)" valueReference="52" description="time derivative of x_wk1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="45"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk2)" valueReference="53" description="time derivative of x_wk2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="46"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk3)" valueReference="54" description="time derivative of x_wk3" causality="local" variability="continuous" initial="calculated">
      <Real derivative="47"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk4)" valueReference="55" description="time derivative of x_wk4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="48"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk5)" valueReference="56" description="time derivative of x_wk5" causality="local" variability="continuous" initial="calculated">
      <Real derivative="49"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk6)" valueReference="57" description="time derivative of x_wk6" causality="local" variability="continuous" initial="calculated">
      <Real derivative="50"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk7)" valueReference="58" description="time derivative of x_wk7" causality="local" variability="continuous" initial="calculated">
      <Real derivative="51"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk8)" valueReference="59" description="time derivative of x_wk8" causality="local" variability="continuous" initial="calculated">
      <Real derivative="52"/>
    </ScalarVariable>
    <ScalarVariable name="rms_acc_seat_wk" valueReference="60" description="RMS of acc_seat_wk since the start of the run (ride comfort): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_acc_seat_wk" valueReference="61" description="largest |acc_seat_wk| since the start of the run (ride comfort), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="statistics" valueReference="62" description="keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="comfort_filter" valueReference="63" description="step the ISO 2631-1 Wk comfort weighting and its 8 states; off, they and the comfort figure stay 0 and a step skips them" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="14" dependencies="32 34 36"/>
      <Unknown index="15" dependencies="33 35 37"/>
      <Unknown index="16" dependencies="32 34 36"/>
      <Unknown index="17" dependencies="33 35 37"/>
      <Unknown index="18" dependencies="32 34 36"/>
      <Unknown index="19" dependencies="33 35 37"/>
      <Unknown index="20" dependencies="32 34 36"/>
      <Unknown index="21" dependencies="33 35 37"/>
      <Unknown index="22" dependencies="32"/>
      <Unknown index="23" dependencies="34"/>
      <Unknown index="24" dependencies="36"/>
      <Unknown index="25" dependencies="33"/>
      <Unknown index="26" dependencies="35"/>
      <Unknown index="27" dependencies="37"/>
      <Unknown index="28" dependencies="10 11 12 13"/>
      <Unknown index="29" dependencies="10 11 12 13"/>
      <Unknown index="30" dependencies="10 11 12 13"/>
      <Unknown index="31" dependencies="10 11 12 13"/>
      <Unknown index="44" dependencies="49 50 51 52"/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="38" dependencies="33"/>
      <Unknown index="39" dependencies="10 11 12 13"/>
      <Unknown index="40" dependencies="35"/>
      <Unknown index="41" dependencies="10 11 12 13"/>
      <Unknown index="42" dependencies="37"/>
      <Unknown index="43" dependencies="10 11 12 13"/>
      <Unknown index="53" dependencies="33 35 37 46"/>
      <Unknown index="54" dependencies="33 35 37 45 46"/>
      <Unknown index="55" dependencies="33 35 37 48"/>
      <Unknown index="56" dependencies="33 35 37 45 46 47 48"/>
      <Unknown index="57" dependencies="50"/>
      <Unknown index="58" dependencies="47 49 50"/>
      <Unknown index="59" dependencies="52"/>
      <Unknown index="60" dependencies="49 50 51 52"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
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
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
