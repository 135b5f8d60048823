<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="QuarterCarSeat" instantiationToken="{10bffcd6-99ed-810d-93bf-2e5b2a1ce336}" description="3-DOF quarter car with a seat (seat mass M_seat on cushion K_seat, B_seat; body Ms; wheel Mu on spring Ks, damper Bs, tire Kt) with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="QuarterCarSeat" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="QuarterCarSeat" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64 name="time" valueReference="85" description="simulation time, the independent variable" causality="independent" variability="continuous"/>
    <Float64 name="M_seat" valueReference="0" description="seat mass M_seat: the seat with its occupant" causality="parameter" variability="fixed" initial="exact" unit="kg" start="75.0"/>
    <Float64 name="K_seat" valueReference="1" description="seat cushion stiffness K_seat" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="45000.0"/>
    <Float64 name="B_seat" valueReference="2" description="seat cushion damping B_seat" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="800.0"/>
    <Float64 name="Ms" valueReference="3" description="sprung mass M_s (body corner)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="250.0"/>
    <Float64 name="Mu" valueReference="4" description="unsprung mass M_u (wheel, tire, axle share)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="35.0"/>
    <Float64 name="Ks" valueReference="5" description="suspension spring stiffness K_s" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="16000.0"/>
    <Float64 name="Bs" valueReference="6" description="suspension damping coefficient B_s" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="1500.0"/>
    <Float64 name="Kt" valueReference="7" description="tire vertical stiffness K_t" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="160000.0"/>
    <Float64 name="Bt" valueReference="8" description="tire damping coefficient B_t" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="0.0"/>
    <Float64 name="zr" valueReference="9" description="road displacement Z_r under the tire" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="Fa" valueReference="10" description="actuator force F_a between body and wheel; + pushes the body up and the wheel down" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="z_seat" valueReference="11" description="seat displacement" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="v_seat" valueReference="12" description="seat velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_seat" valueReference="13" description="seat acceleration, what the occupant feels" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="seat_defl" valueReference="14" description="cushion deflection z_seat - Z_s" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zs" valueReference="15" description="sprung-mass displacement Z_s" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vs" valueReference="16" description="sprung-mass velocity Z_s'" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_s" valueReference="17" description="sprung-mass acceleration Z_s''" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="zu" valueReference="18" description="the unsprung-mass displacement" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vu" valueReference="19" description="the unsprung-mass velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_u" valueReference="20" description="the unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="susp_defl" valueReference="21" description="the suspension deflection: the body at the mount minus zu" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_defl" valueReference="22" description="the tire deflection zu - zr" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_force" valueReference="23" description="the suspension force on the body" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_force" valueReference="24" description="the dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="seat_freq_hz" valueReference="25" description="undamped natural frequency of the seat mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="seat_damping_ratio" valueReference="26" description="damping ratio of the seat mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="body_freq_hz" valueReference="27" description="undamped natural frequency of the body-bounce mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="body_damping_ratio" valueReference="28" description="damping ratio of the body-bounce mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="wheel_freq_hz" valueReference="29" description="undamped natural frequency of the wheel-hop mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="wheel_damping_ratio" valueReference="30" description="damping ratio of the wheel-hop mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Boolean name="start_in_equilibrium" valueReference="31" description="start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of at zero" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="x_zs" valueReference="32" description="state: sprung-mass displacement zs" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vs" valueReference="33" description="state: the sprung-mass velocity vs" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_zu" valueReference="34" description="state: unsprung-mass displacement zu" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vu" valueReference="35" description="state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_z_seat" valueReference="36" description="state: seat displacement z_seat" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_v_seat" valueReference="37" description="state: seat velocity v_seat" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(x_zs)" valueReference="38" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="32"/>
    <Float64 name="der(x_vs)" valueReference="39" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="33"/>
    <Float64 name="der(x_zu)" valueReference="40" description="time derivative of x_zu" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="34"/>
    <Float64 name="der(x_vu)" valueReference="41" description="time derivative of x_vu" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="35"/>
    <Float64 name="der(x_z_seat)" valueReference="42" description="time derivative of x_z_seat" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="36"/>
    <Float64 name="der(x_v_seat)" valueReference="43" description="time derivative of x_v_seat" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="37"/>
    <Boolean name="tire_lift_off" valueReference="44" description="the tire can push but not pull: the wheel leaves the road when the tire's total force, the static load (M_seat + Ms + Mu) g plus tire_force, would pull, and lands when it comes back down" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="gravity" valueReference="45" description="gravitational acceleration g: the static load (M_seat + Ms + Mu) g on the tire" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.81"/>
    <Boolean name="two_rate_damper" valueReference="46" description="the damper has rate Bs in compression and Bs_rebound in rebound (extension)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="Bs_rebound" valueReference="47" description="damping coefficient in rebound, with two_rate_damper" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="3000.0"/>
    <Boolean name="end_stops" valueReference="48" description="elastic bump and rebound stops beyond the clearances" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="bump_clearance" valueReference="49" description="compression Z_u - Z_s from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="rebound_clearance" valueReference="50" description="extension Z_s - Z_u from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="K_stop" valueReference="51" description="stiffness of each stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="200000.0"/>
    <Float64 name="B_stop" valueReference="52" description="damping of each stop while it is engaged, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="500.0"/>
    <Float64 name="F_strut" valueReference="53" description="dry (Coulomb) friction in the strut between body and wheel; 0 for none" causality="parameter" variability="fixed" initial="exact" unit="N" start="0.0"/>
    <Float64 name="contact" valueReference="54" description="1 while the tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tire_force_total" valueReference="55" description="total tire force on the road, the static load (M_seat + Ms + Mu) g plus tire_force; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="acc_seat_wk" valueReference="56" description="ride comfort at the seat: acc_seat weighted by ISO 2631-1 Wk (the standard's analog filter, its 8 states x_wk1 to x_wk8 stepped exactly with the plant and starting at rest)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="x_wk1" valueReference="57" description="state 1 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk2" valueReference="58" description="state 2 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk3" valueReference="59" description="state 3 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk4" valueReference="60" description="state 4 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk5" valueReference="61" description="state 5 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk6" valueReference="62" description="state 6 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk7" valueReference="63" description="state 7 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk8" valueReference="64" description="state 8 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="der(x_wk1)" valueReference="65" description="time derivative of x_wk1" causality="local" variability="continuous" initial="calculated" derivative="57"/>
    <Float64 name="der(x_wk2)" valueReference="66" description="time derivative of x_wk2" causality="local" variability="continuous" initial="calculated" derivative="58"/>
    <Float64 name="der(x_wk3)" valueReference="67" description="time derivative of x_wk3" causality="local" variability="continuous" initial="calculated" derivative="59"/>
    <Float64 name="der(x_wk4)" valueReference="68" description="time derivative of x_wk4" causality="local" variability="continuous" initial="calculated" derivative="60"/>
    <Float64 name="der(x_wk5)" valueReference="69" description="time derivative of x_wk5" causality="local" variability="continuous" initial="calculated" derivative="61"/>
    <Float64 name="der(x_wk6)" valueReference="70" description="time derivative of x_wk6" causality="local" variability="continuous" initial="calculated" derivative="62"/>
    <Float64 name="der(x_wk7)" valueReference="71" description="time derivative of x_wk7" causality="local" variability="continuous" initial="calculated" derivative="63"/>
    <Float64 name="der(x_wk8)" valueReference="72" description="time derivative of x_wk8" causality="local" variability="continuous" initial="calculated" derivative="64"/>
    <Float64 name="rms_acc_seat_wk" valueReference="73" description="RMS of acc_seat_wk since the start of the run (ride comfort): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="max_acc_seat_wk" valueReference="74" description="largest |acc_seat_wk| since the start of the run (ride comfort), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="rms_tire_force" valueReference="75" description="RMS of tire_force since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rms_susp_defl" valueReference="76" description="RMS of susp_defl since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_susp_defl" valueReference="77" description="largest |susp_defl| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="semi_active" valueReference="78" description="semi-active damper: its coefficient is the input Bs_cmd clamped to Bs_min..Bs_max and held over each step, instead of Bs (two_rate_damper off)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="Bs_min" valueReference="79" description="least coefficient of the semi-active damper (&gt;= 0: it can only dissipate)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="300.0"/>
    <Float64 name="Bs_max" valueReference="80" description="largest coefficient of the semi-active damper" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="4000.0"/>
    <Float64 name="Bs_cmd" valueReference="81" description="The damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous" unit="N.s/m" start="1500.0"/>
    <Float64 name="Bs_applied" valueReference="82" description="The damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd" causality="output" variability="continuous" initial="calculated" unit="N.s/m"/>
    <Boolean name="statistics" valueReference="83" description="keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="comfort_filter" valueReference="84" description="step the ISO 2631-1 Wk comfort weighting and its 8 states; off, they and the comfort figure stay 0 and a step skips them" causality="parameter" variability="fixed" initial="exact" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="11" dependencies="36"/>
    <Output valueReference="12" dependencies="37"/>
    <Output valueReference="13" dependencies="32 33 36 37"/>
    <Output valueReference="14" dependencies="32 36"/>
    <Output valueReference="15" dependencies="32"/>
    <Output valueReference="16" dependencies="33"/>
    <Output valueReference="17" dependencies="9 10 32 33 34 35 36 37 81"/>
    <Output valueReference="18" dependencies="34"/>
    <Output valueReference="19" dependencies="9 35"/>
    <Output valueReference="20" dependencies="9 10 32 33 34 35 81"/>
    <Output valueReference="21" dependencies="32 34"/>
    <Output valueReference="22" dependencies="9 34"/>
    <Output valueReference="23" dependencies="9 32 33 34 35 81"/>
    <Output valueReference="24" dependencies="9 34 35"/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies="9 34 35"/>
    <Output valueReference="56" dependencies="61 62 63 64"/>
    <Output valueReference="73" dependencies=""/>
    <Output valueReference="74" dependencies=""/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="77" dependencies=""/>
    <Output valueReference="82" dependencies="81"/>
    <ContinuousStateDerivative valueReference="38" dependencies="33"/>
    <ContinuousStateDerivative valueReference="39" dependencies="9 10 32 33 34 35 36 37 81"/>
    <ContinuousStateDerivative valueReference="40" dependencies="9 35"/>
    <ContinuousStateDerivative valueReference="41" dependencies="9 10 32 33 34 35 81"/>
    <ContinuousStateDerivative valueReference="42" dependencies="37"/>
    <ContinuousStateDerivative valueReference="43" dependencies="32 33 36 37"/>
    <ContinuousStateDerivative valueReference="65" dependencies="37 58"/>
    <ContinuousStateDerivative valueReference="66" dependencies="37 57 58"/>
    <ContinuousStateDerivative valueReference="67" dependencies="37 60"/>
    <ContinuousStateDerivative valueReference="68" dependencies="37 57 58 59 60"/>
    <ContinuousStateDerivative valueReference="69" dependencies="62"/>
    <ContinuousStateDerivative valueReference="70" dependencies="59 61 62"/>
    <ContinuousStateDerivative valueReference="71" dependencies="64"/>
    <ContinuousStateDerivative valueReference="72" dependencies="61 62 63 64"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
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
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="65"/>
    <InitialUnknown valueReference="66"/>
    <InitialUnknown valueReference="67"/>
    <InitialUnknown valueReference="68"/>
    <InitialUnknown valueReference="69"/>
    <InitialUnknown valueReference="70"/>
    <InitialUnknown valueReference="71"/>
    <InitialUnknown valueReference="72"/>
    <InitialUnknown valueReference="73"/>
    <InitialUnknown valueReference="74"/>
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="82"/>
  </ModelStructure>
</fmiModelDescription>
