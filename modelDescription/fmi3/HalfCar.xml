<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="HalfCar" instantiationToken="{4a41f453-239c-8cd9-a10d-9630accd53cf}" description="4-DOF half car (pitch plane): body heave and pitch, front and rear wheel, with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="HalfCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="HalfCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" hasEventMode="false"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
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
    <Float64 name="time" valueReference="123" description="simulation time, the independent variable" causality="independent" variability="continuous"/>
    <Float64 name="Ms" valueReference="0" description="sprung mass M_s (the whole body)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1200.0"/>
    <Float64 name="Iyy" valueReference="1" description="pitch inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1800.0"/>
    <Float64 name="a" valueReference="2" description="distance from the centre of gravity forward to the front axle" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.2"/>
    <Float64 name="b" valueReference="3" description="distance from the centre of gravity back to the rear axle" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.4"/>
    <Float64 name="Mu_f" valueReference="4" description="front unsprung mass M_u (both front wheels)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="70.0"/>
    <Float64 name="Ks_f" valueReference="5" description="front suspension stiffness K_s (both sides)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="36000.0"/>
    <Float64 name="Bs_f" valueReference="6" description="front suspension damping B_s (both sides)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="3000.0"/>
    <Float64 name="Kt_f" valueReference="7" description="front tire stiffness K_t (both tires)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="320000.0"/>
    <Float64 name="Bt_f" valueReference="8" description="front tire damping B_t (both tires)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="0.0"/>
    <Float64 name="Mu_r" valueReference="9" description="rear unsprung mass M_u (both rear wheels)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="70.0"/>
    <Float64 name="Ks_r" valueReference="10" description="rear suspension stiffness K_s (both sides)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="40000.0"/>
    <Float64 name="Bs_r" valueReference="11" description="rear suspension damping B_s (both sides)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="2800.0"/>
    <Float64 name="Kt_r" valueReference="12" description="rear tire stiffness K_t (both tires)" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="320000.0"/>
    <Float64 name="Bt_r" valueReference="13" description="rear tire damping B_t (both tires)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="0.0"/>
    <Float64 name="x_seat" valueReference="14" description="seat position ahead of the centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.25"/>
    <Float64 name="zr_f" valueReference="15" description="road displacement under the front tire" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="zr_r" valueReference="16" description="road displacement under the rear tire" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="Fa_f" valueReference="17" description="front actuator force; + pushes the body up and the front wheel down" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="Fa_r" valueReference="18" description="rear actuator force; + pushes the body up and the rear wheel down" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="zs" valueReference="19" description="body heave at the centre of gravity" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pitch" valueReference="20" description="body pitch angle, positive nose down" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="vs" valueReference="21" description="body heave velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="pitch_rate" valueReference="22" description="body pitch rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="acc_s" valueReference="23" description="body heave acceleration at the centre of gravity" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="pitch_acc" valueReference="24" description="body pitch acceleration" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="zu_f" valueReference="25" description="front unsprung-mass displacement" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vu_f" valueReference="26" description="front unsprung-mass velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_u_f" valueReference="27" description="front unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="susp_defl_f" valueReference="28" description="front suspension deflection: the body at the mount minus zu_f" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_defl_f" valueReference="29" description="front tire deflection zu_f - zr_f" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_force_f" valueReference="30" description="front suspension force on the body" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_force_f" valueReference="31" description="front dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="zu_r" valueReference="32" description="rear unsprung-mass displacement" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vu_r" valueReference="33" description="rear unsprung-mass velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_u_r" valueReference="34" description="rear unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="susp_defl_r" valueReference="35" description="rear suspension deflection: the body at the mount minus zu_r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_defl_r" valueReference="36" description="rear tire deflection zu_r - zr_r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_force_r" valueReference="37" description="rear suspension force on the body" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_force_r" valueReference="38" description="rear dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="acc_seat" valueReference="39" description="vertical acceleration at the seat, x_seat ahead of the centre of gravity" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="heave_freq_hz" valueReference="40" description="undamped natural frequency of the heave mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="heave_damping_ratio" valueReference="41" description="damping ratio of the heave mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="pitch_freq_hz" valueReference="42" description="undamped natural frequency of the pitch mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="pitch_damping_ratio" valueReference="43" description="damping ratio of the pitch mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="wheel_hop_f_freq_hz" valueReference="44" description="undamped natural frequency of front wheel hop" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="wheel_hop_f_damping_ratio" valueReference="45" description="damping ratio of front wheel hop" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="wheel_hop_r_freq_hz" valueReference="46" description="undamped natural frequency of rear wheel hop" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="wheel_hop_r_damping_ratio" valueReference="47" description="damping ratio of rear wheel hop" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Boolean name="start_in_equilibrium" valueReference="48" description="start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of the initial state" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="x_zs" valueReference="49" description="state: the body heave zs" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vs" valueReference="50" description="state: the body heave velocity vs" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_pitch" valueReference="51" description="state: the body pitch angle" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="x_pitch_rate" valueReference="52" description="state: the pitch rate" causality="local" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="x_zu_f" valueReference="53" description="state: front wheel displacement zu_f" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vu_f" valueReference="54" description="state: vu_f less the share beta u of the inputs its dampers feed through (vu_f itself when they are zero)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_zu_r" valueReference="55" description="state: rear wheel displacement zu_r" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vu_r" valueReference="56" description="state: vu_r less the share beta u of the inputs its dampers feed through (vu_r itself when they are zero)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(x_zs)" valueReference="57" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="49"/>
    <Float64 name="der(x_vs)" valueReference="58" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="50"/>
    <Float64 name="der(x_pitch)" valueReference="59" description="time derivative of x_pitch" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="51"/>
    <Float64 name="der(x_pitch_rate)" valueReference="60" description="time derivative of x_pitch_rate" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="52"/>
    <Float64 name="der(x_zu_f)" valueReference="61" description="time derivative of x_zu_f" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="53"/>
    <Float64 name="der(x_vu_f)" valueReference="62" description="time derivative of x_vu_f" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="54"/>
    <Float64 name="der(x_zu_r)" valueReference="63" description="time derivative of x_zu_r" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="55"/>
    <Float64 name="der(x_vu_r)" valueReference="64" description="time derivative of x_vu_r" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="56"/>
    <Boolean name="tire_lift_off" valueReference="65" description="the tires can push but not pull: a wheel leaves the road when its tire's total force, its static load plus its dynamic force, would pull, and lands when it comes back down" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="gravity" valueReference="66" description="gravitational acceleration g: the static tire loads come from the gravity equilibrium of body and wheels" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.81"/>
    <Boolean name="two_rate_damper" valueReference="67" description="each damper has rate Bs in compression and Bs_rebound in rebound (extension)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="Bs_rebound_f" valueReference="68" description="front damping in rebound (both sides), with two_rate_damper" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="6000.0"/>
    <Float64 name="Bs_rebound_r" valueReference="69" description="rear damping in rebound (both sides), with two_rate_damper" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="5600.0"/>
    <Boolean name="end_stops" valueReference="70" description="elastic bump and rebound stops beyond the clearances" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="bump_clearance_f" valueReference="71" description="front compression (zu_f minus the body at the front axle) from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="rebound_clearance_f" valueReference="72" description="front extension from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="K_stop_f" valueReference="73" description="stiffness of each front stop (both sides), with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="400000.0"/>
    <Float64 name="B_stop_f" valueReference="74" description="damping of each front stop while it is engaged (both sides), with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1000.0"/>
    <Float64 name="bump_clearance_r" valueReference="75" description="rear compression (zu_r minus the body at the rear axle) from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="rebound_clearance_r" valueReference="76" description="rear extension from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="K_stop_r" valueReference="77" description="stiffness of each rear stop (both sides), with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="400000.0"/>
    <Float64 name="B_stop_r" valueReference="78" description="damping of each rear stop while it is engaged (both sides), with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="1000.0"/>
    <Float64 name="F_strut_f" valueReference="79" description="dry (Coulomb) friction in the front struts (both sides); 0 for none" causality="parameter" variability="fixed" initial="exact" unit="N" start="0.0"/>
    <Float64 name="F_strut_r" valueReference="80" description="dry (Coulomb) friction in the rear struts (both sides); 0 for none" causality="parameter" variability="fixed" initial="exact" unit="N" start="0.0"/>
    <Float64 name="contact_f" valueReference="81" description="1 while the front tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tire_force_total_f" valueReference="82" description="total front tire force, its static load plus tire_force_f; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="contact_r" valueReference="83" description="1 while the rear tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tire_force_total_r" valueReference="84" description="total rear tire force, its static load plus tire_force_r; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="acc_seat_wk" valueReference="85" description="ride comfort at the seat: acc_seat weighted by ISO 2631-1 Wk (the standard's analog filter, its 8 states x_wk1 to x_wk8 stepped exactly with the plant and starting at rest)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="x_wk1" valueReference="86" description="state 1 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk2" valueReference="87" description="state 2 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk3" valueReference="88" description="state 3 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk4" valueReference="89" description="state 4 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk5" valueReference="90" description="state 5 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk6" valueReference="91" description="state 6 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk7" valueReference="92" description="state 7 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk8" valueReference="93" description="state 8 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="der(x_wk1)" valueReference="94" description="time derivative of x_wk1" causality="local" variability="continuous" initial="calculated" derivative="86"/>
    <Float64 name="der(x_wk2)" valueReference="95" description="time derivative of x_wk2" causality="local" variability="continuous" initial="calculated" derivative="87"/>
    <Float64 name="der(x_wk3)" valueReference="96" description="time derivative of x_wk3" causality="local" variability="continuous" initial="calculated" derivative="88"/>
    <Float64 name="der(x_wk4)" valueReference="97" description="time derivative of x_wk4" causality="local" variability="continuous" initial="calculated" derivative="89"/>
    <Float64 name="der(x_wk5)" valueReference="98" description="time derivative of x_wk5" causality="local" variability="continuous" initial="calculated" derivative="90"/>
    <Float64 name="der(x_wk6)" valueReference="99" description="time derivative of x_wk6" causality="local" variability="continuous" initial="calculated" derivative="91"/>
    <Float64 name="der(x_wk7)" valueReference="100" description="time derivative of x_wk7" causality="local" variability="continuous" initial="calculated" derivative="92"/>
    <Float64 name="der(x_wk8)" valueReference="101" description="time derivative of x_wk8" causality="local" variability="continuous" initial="calculated" derivative="93"/>
    <Float64 name="rms_acc_seat_wk" valueReference="102" description="RMS of acc_seat_wk since the start of the run (ride comfort): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="max_acc_seat_wk" valueReference="103" description="largest |acc_seat_wk| since the start of the run (ride comfort), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="rms_tire_force_f" valueReference="104" description="RMS of tire_force_f since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rms_susp_defl_f" valueReference="105" description="RMS of susp_defl_f since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_susp_defl_f" valueReference="106" description="largest |susp_defl_f| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rms_tire_force_r" valueReference="107" description="RMS of tire_force_r since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rms_susp_defl_r" valueReference="108" description="RMS of susp_defl_r since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_susp_defl_r" valueReference="109" description="largest |susp_defl_r| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="semi_active" valueReference="110" description="semi-active dampers: each one's coefficient is its command input Bs_cmd_f, Bs_cmd_r clamped to Bs_min..Bs_max and held over each step, instead of its parameter (two_rate_damper off)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="Bs_min" valueReference="111" description="least coefficient of a semi-active damper (both sides of an axle, &gt;= 0: it can only dissipate)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="600.0"/>
    <Float64 name="Bs_max" valueReference="112" description="largest coefficient of a semi-active damper (both sides of an axle)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="8000.0"/>
    <Float64 name="Bs_cmd_f" valueReference="113" description="Front damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous" unit="N.s/m" start="3000.0"/>
    <Float64 name="Bs_applied_f" valueReference="114" description="Front damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd_f" causality="output" variability="continuous" initial="calculated" unit="N.s/m"/>
    <Float64 name="Bs_cmd_r" valueReference="115" description="Rear damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous" unit="N.s/m" start="2800.0"/>
    <Float64 name="Bs_applied_r" valueReference="116" description="Rear damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd_r" causality="output" variability="continuous" initial="calculated" unit="N.s/m"/>
    <Float64 name="vs_f" valueReference="117" description="body vertical velocity at the front suspension mount (a corner controller's vs)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_s_f" valueReference="118" description="body vertical acceleration at the front suspension mount (a corner controller's acc_s)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vs_r" valueReference="119" description="body vertical velocity at the rear suspension mount (a corner controller's vs)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_s_r" valueReference="120" description="body vertical acceleration at the rear suspension mount (a corner controller's acc_s)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Boolean name="statistics" valueReference="121" description="keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="comfort_filter" valueReference="122" description="step the ISO 2631-1 Wk comfort weighting and its 8 states; off, they and the comfort figure stay 0 and a step skips them" causality="parameter" variability="fixed" initial="exact" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="19" dependencies="49"/>
    <Output valueReference="20" dependencies="51"/>
    <Output valueReference="21" dependencies="50"/>
    <Output valueReference="22" dependencies="52"/>
    <Output valueReference="23" dependencies="15 16 17 18 49 50 51 52 53 54 55 56 113 115"/>
    <Output valueReference="24" dependencies="15 16 17 18 49 50 51 52 53 54 55 56 113 115"/>
    <Output valueReference="25" dependencies="53"/>
    <Output valueReference="26" dependencies="15 54"/>
    <Output valueReference="27" dependencies="15 17 49 50 51 52 53 54 113"/>
    <Output valueReference="28" dependencies="49 51 53"/>
    <Output valueReference="29" dependencies="15 53"/>
    <Output valueReference="30" dependencies="15 49 50 51 52 53 54 113"/>
    <Output valueReference="31" dependencies="15 53 54"/>
    <Output valueReference="32" dependencies="55"/>
    <Output valueReference="33" dependencies="16 56"/>
    <Output valueReference="34" dependencies="16 18 49 50 51 52 55 56 115"/>
    <Output valueReference="35" dependencies="49 51 55"/>
    <Output valueReference="36" dependencies="16 55"/>
    <Output valueReference="37" dependencies="16 49 50 51 52 55 56 115"/>
    <Output valueReference="38" dependencies="16 55 56"/>
    <Output valueReference="39" dependencies="15 16 17 18 49 50 51 52 53 54 55 56 113 115"/>
    <Output valueReference="81" dependencies=""/>
    <Output valueReference="82" dependencies="15 53 54"/>
    <Output valueReference="83" dependencies=""/>
    <Output valueReference="84" dependencies="16 55 56"/>
    <Output valueReference="85" dependencies="90 91 92 93"/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="107" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="109" dependencies=""/>
    <Output valueReference="114" dependencies="113"/>
    <Output valueReference="116" dependencies="115"/>
    <Output valueReference="117" dependencies="50 52"/>
    <Output valueReference="118" dependencies="15 16 17 18 49 50 51 52 53 54 55 56 113 115"/>
    <Output valueReference="119" dependencies="50 52"/>
    <Output valueReference="120" dependencies="15 16 17 18 49 50 51 52 53 54 55 56 113 115"/>
    <ContinuousStateDerivative valueReference="57" dependencies="50"/>
    <ContinuousStateDerivative valueReference="58" dependencies="15 16 17 18 49 50 51 52 53 54 55 56 113 115"/>
    <ContinuousStateDerivative valueReference="59" dependencies="52"/>
    <ContinuousStateDerivative valueReference="60" dependencies="15 16 17 18 49 50 51 52 53 54 55 56 113 115"/>
    <ContinuousStateDerivative valueReference="61" dependencies="15 54"/>
    <ContinuousStateDerivative valueReference="62" dependencies="15 17 49 50 51 52 53 54 113"/>
    <ContinuousStateDerivative valueReference="63" dependencies="16 56"/>
    <ContinuousStateDerivative valueReference="64" dependencies="16 18 49 50 51 52 55 56 115"/>
    <ContinuousStateDerivative valueReference="94" dependencies="50 52 87"/>
    <ContinuousStateDerivative valueReference="95" dependencies="50 52 86 87"/>
    <ContinuousStateDerivative valueReference="96" dependencies="50 52 89"/>
    <ContinuousStateDerivative valueReference="97" dependencies="50 52 86 87 88 89"/>
    <ContinuousStateDerivative valueReference="98" dependencies="91"/>
    <ContinuousStateDerivative valueReference="99" dependencies="88 90 91"/>
    <ContinuousStateDerivative valueReference="100" dependencies="93"/>
    <ContinuousStateDerivative valueReference="101" dependencies="90 91 92 93"/>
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
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="84"/>
    <InitialUnknown valueReference="85"/>
    <InitialUnknown valueReference="86"/>
    <InitialUnknown valueReference="87"/>
    <InitialUnknown valueReference="88"/>
    <InitialUnknown valueReference="89"/>
    <InitialUnknown valueReference="90"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="97"/>
    <InitialUnknown valueReference="98"/>
    <InitialUnknown valueReference="99"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
  </ModelStructure>
</fmiModelDescription>
