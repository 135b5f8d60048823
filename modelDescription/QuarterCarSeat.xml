<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuarterCarSeat" guid="{10bffcd6-99ed-810d-93bf-2e5b2a1ce336}" description="3-DOF quarter car with a seat (seat mass M_seat on cushion K_seat, B_seat; body Ms; wheel Mu on spring Ks, damper Bs, tire Kt) with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="QuarterCarSeat" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="QuarterCarSeat" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="Hz">
      <BaseUnit s="-1"/>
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
    <ScalarVariable name="M_seat" valueReference="0" description="seat mass M_seat: the seat with its occupant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="75.0"/>
    </ScalarVariable>
    <ScalarVariable name="K_seat" valueReference="1" description="seat cushion stiffness K_seat" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="45000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_seat" valueReference="2" description="seat cushion damping B_seat" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="800.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ms" valueReference="3" description="sprung mass M_s (body corner)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="250.0"/>
    </ScalarVariable>
    <ScalarVariable name="Mu" valueReference="4" description="unsprung mass M_u (wheel, tire, axle share)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="35.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ks" valueReference="5" description="suspension spring stiffness K_s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="16000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs" valueReference="6" description="suspension damping coefficient B_s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kt" valueReference="7" description="tire vertical stiffness K_t" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="160000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bt" valueReference="8" description="tire damping coefficient B_t" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zr" valueReference="9" description="road displacement Z_r under the tire" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fa" valueReference="10" description="actuator force F_a between body and wheel; + pushes the body up and the wheel down" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_seat" valueReference="11" description="seat displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_seat" valueReference="12" description="seat velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_seat" valueReference="13" description="seat acceleration, what the occupant feels" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="seat_defl" valueReference="14" description="cushion deflection z_seat - Z_s" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="zs" valueReference="15" description="sprung-mass displacement Z_s" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vs" valueReference="16" description="sprung-mass velocity Z_s'" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s" valueReference="17" description="sprung-mass acceleration Z_s''" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="zu" valueReference="18" description="the unsprung-mass displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vu" valueReference="19" description="the unsprung-mass velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_u" valueReference="20" description="the unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl" valueReference="21" description="the suspension deflection: the body at the mount minus zu" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire_defl" valueReference="22" description="the tire deflection zu - zr" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_force" valueReference="23" description="the suspension force on the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_force" valueReference="24" description="the dynamic tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="seat_freq_hz" valueReference="25" description="undamped natural frequency of the seat mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="seat_damping_ratio" valueReference="26" description="damping ratio of the seat mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="body_freq_hz" valueReference="27" description="undamped natural frequency of the body-bounce mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="body_damping_ratio" valueReference="28" description="damping ratio of the body-bounce mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_freq_hz" valueReference="29" description="undamped natural frequency of the wheel-hop mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_damping_ratio" valueReference="30" description="damping ratio of the wheel-hop mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="start_in_equilibrium" valueReference="31" description="start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of at zero" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="x_zs" valueReference="32" description="state: sprung-mass displacement zs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vs" valueReference="33" description="state: the sprung-mass velocity vs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_zu" valueReference="34" description="state: unsprung-mass displacement zu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vu" valueReference="35" description="state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_z_seat" valueReference="36" description="state: seat displacement z_seat" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_v_seat" valueReference="37" description="state: seat velocity v_seat" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zs)" valueReference="38" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="33"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vs)" valueReference="39" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="34"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zu)" valueReference="40" description="time derivative of x_zu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="35"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vu)" valueReference="41" description="time derivative of x_vu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="36"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_z_seat)" valueReference="42" description="time derivative of x_z_seat" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="37"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_v_seat)" valueReference="43" description="time derivative of x_v_seat" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="38"/>
    </ScalarVariable>
    <ScalarVariable name="tire_lift_off" valueReference="44" description="the tire can push but not pull: the wheel leaves the road when the tire's total force, the static load (M_seat + Ms + Mu) g plus tire_force, would pull, and lands when it comes back down" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="45" description="gravitational acceleration g: the static load (M_seat + Ms + Mu) g on the tire" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="two_rate_damper" valueReference="46" description="the damper has rate Bs in compression and Bs_rebound in rebound (extension)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_rebound" valueReference="47" description="damping coefficient in rebound, with two_rate_damper" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="end_stops" valueReference="48" description="elastic bump and rebound stops beyond the clearances" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="bump_clearance" valueReference="49" description="compression Z_u - Z_s from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="rebound_clearance" valueReference="50" description="extension Z_s - Z_u from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="K_stop" valueReference="51" description="stiffness of each stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_stop" valueReference="52" description="damping of each stop while it is engaged, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_strut" valueReference="53" description="dry (Coulomb) friction in the strut between body and wheel; 0 for none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="contact" valueReference="54" description="1 while the tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="tire_force_total" valueReference="55" description="total tire force on the road, the static load (M_seat + Ms + Mu) g plus tire_force; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="acc_seat_wk" valueReference="56" description="ride comfort at the seat: acc_seat weighted by ISO 2631-1 Wk (the standard's analog filter, its 8 states x_wk1 to x_wk8 stepped exactly with the plant and starting at rest)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_wk1" valueReference="57" description="state 1 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk2" valueReference="58" description="state 2 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk3" valueReference="59" description="state 3 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk4" valueReference="60" description="state 4 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk5" valueReference="61" description="state 5 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk6" valueReference="62" description="state 6 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk7" valueReference="63" description="state 7 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk8" valueReference="64" description="state 8 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk1)" valueReference="65" description="time derivative of x_wk1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="58"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk2)" valueReference="66" description="time derivative of x_wk2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="59"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk3)" valueReference="67" description="time derivative of x_wk3" causality="local" variability="continuous" initial="calculated">
      <Real derivative="60"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk4)" valueReference="68" description="time derivative of x_wk4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="61"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk5)" valueReference="69" description="time derivative of x_wk5" causality="local" variability="continuous" initial="calculated">
      <Real derivative="62"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk6)" valueReference="70" description="time derivative of x_wk6" causality="local" variability="continuous" initial="calculated">
      <Real derivative="63"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk7)" valueReference="71" description="time derivative of x_wk7" causality="local" variability="continuous" initial="calculated">
      <Real derivative="64"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk8)" valueReference="72" description="time derivative of x_wk8" causality="local" variability="continuous" initial="calculated">
      <Real derivative="65"/>
    </ScalarVariable>
    <ScalarVariable name="rms_acc_seat_wk" valueReference="73" description="RMS of acc_seat_wk since the start of the run (ride comfort): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_acc_seat_wk" valueReference="74" description="largest |acc_seat_wk| since the start of the run (ride comfort), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rms_tire_force" valueReference="75" description="RMS of tire_force since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms_susp_defl" valueReference="76" description="RMS of susp_defl since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_susp_defl" valueReference="77" description="largest |susp_defl| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="semi_active" valueReference="78" description="semi-active damper: its coefficient is the input Bs_cmd clamped to Bs_min..Bs_max and held over each step, instead of Bs (two_rate_damper off)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_min" valueReference="79" description="least coefficient of the semi-active damper (&gt;= 0: it can only dissipate)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_max" valueReference="80" description="largest coefficient of the semi-active damper" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="4000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_cmd" valueReference="81" description="The damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous">
      <Real unit="N.s/m" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_applied" valueReference="82" description="The damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="statistics" valueReference="83" description="keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="comfort_filter" valueReference="84" description="step the ISO 2631-1 Wk comfort weighting and its 8 states; off, they and the comfort figure stay 0 and a step skips them" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="12" dependencies="37"/>
      <Unknown index="13" dependencies="38"/>
      <Unknown index="14" dependencies="33 34 37 38"/>
      <Unknown index="15" dependencies="33 37"/>
      <Unknown index="16" dependencies="33"/>
      <Unknown index="17" dependencies="34"/>
      <Unknown index="18" dependencies="10 11 33 34 35 36 37 38 82"/>
      <Unknown index="19" dependencies="35"/>
      <Unknown index="20" dependencies="10 36"/>
      <Unknown index="21" dependencies="10 11 33 34 35 36 82"/>
      <Unknown index="22" dependencies="33 35"/>
      <Unknown index="23" dependencies="10 35"/>
      <Unknown index="24" dependencies="10 33 34 35 36 82"/>
      <Unknown index="25" dependencies="10 35 36"/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies="10 35 36"/>
      <Unknown index="57" dependencies="62 63 64 65"/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="83" dependencies="82"/>
    </Outputs>
    <Derivatives>
      <Unknown index="39" dependencies="34"/>
      <Unknown index="40" dependencies="10 11 33 34 35 36 37 38 82"/>
      <Unknown index="41" dependencies="10 36"/>
      <Unknown index="42" dependencies="10 11 33 34 35 36 82"/>
      <Unknown index="43" dependencies="38"/>
      <Unknown index="44" dependencies="33 34 37 38"/>
      <Unknown index="66" dependencies="38 59"/>
      <Unknown index="67" dependencies="38 58 59"/>
      <Unknown index="68" dependencies="38 61"/>
      <Unknown index="69" dependencies="38 58 59 60 61"/>
      <Unknown index="70" dependencies="63"/>
      <Unknown index="71" dependencies="60 62 63"/>
      <Unknown index="72" dependencies="65"/>
      <Unknown index="73" dependencies="62 63 64 65"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="12"/>
      <Unknown index="13"/>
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
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="83"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
