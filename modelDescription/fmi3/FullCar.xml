<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="FullCar" instantiationToken="{4f9ca797-284d-8781-82cd-6c3521370089}" description="7-DOF full car: body heave, pitch and roll, four wheels, anti-roll bars, with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="FullCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="FullCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" hasEventMode="false"/>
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
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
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
    <Float64 name="time" valueReference="186" description="simulation time, the independent variable" causality="independent" variability="continuous"/>
    <Float64 name="Ms" valueReference="0" description="sprung mass M_s (the whole body)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1200.0"/>
    <Float64 name="Ixx" valueReference="1" description="roll inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="450.0"/>
    <Float64 name="Iyy" valueReference="2" description="pitch inertia of the body about its centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1800.0"/>
    <Float64 name="a" valueReference="3" description="distance from the centre of gravity forward to the front axle" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.2"/>
    <Float64 name="b" valueReference="4" description="distance from the centre of gravity back to the rear axle" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.4"/>
    <Float64 name="tw_f" valueReference="5" description="front track width (left wheel at y = +tw_f/2)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.5"/>
    <Float64 name="tw_r" valueReference="6" description="rear track width (left wheel at y = +tw_r/2)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.5"/>
    <Float64 name="Mu_f" valueReference="7" description="front unsprung mass M_u of one wheel" causality="parameter" variability="fixed" initial="exact" unit="kg" start="35.0"/>
    <Float64 name="Ks_f" valueReference="8" description="front suspension stiffness K_s of one corner" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="18000.0"/>
    <Float64 name="Bs_f" valueReference="9" description="front suspension damping B_s of one corner" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="1500.0"/>
    <Float64 name="Kt_f" valueReference="10" description="front tire stiffness K_t of one wheel" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="160000.0"/>
    <Float64 name="Bt_f" valueReference="11" description="front tire damping B_t of one wheel" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="0.0"/>
    <Float64 name="Karb_f" valueReference="12" description="front anti-roll bar: torque Karb (roll - (zu_l - zu_r)/tw) between body and axle" causality="parameter" variability="tunable" initial="exact" unit="N.m/rad" start="15000.0"/>
    <Float64 name="Mu_r" valueReference="13" description="rear unsprung mass M_u of one wheel" causality="parameter" variability="fixed" initial="exact" unit="kg" start="35.0"/>
    <Float64 name="Ks_r" valueReference="14" description="rear suspension stiffness K_s of one corner" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="20000.0"/>
    <Float64 name="Bs_r" valueReference="15" description="rear suspension damping B_s of one corner" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="1400.0"/>
    <Float64 name="Kt_r" valueReference="16" description="rear tire stiffness K_t of one wheel" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="160000.0"/>
    <Float64 name="Bt_r" valueReference="17" description="rear tire damping B_t of one wheel" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="0.0"/>
    <Float64 name="Karb_r" valueReference="18" description="rear anti-roll bar: torque Karb (roll - (zu_l - zu_r)/tw) between body and axle" causality="parameter" variability="tunable" initial="exact" unit="N.m/rad" start="5000.0"/>
    <Float64 name="x_seat" valueReference="19" description="seat position ahead of the centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.25"/>
    <Float64 name="y_seat" valueReference="20" description="seat position left of the centre of gravity" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.37"/>
    <Float64 name="zr_fl" valueReference="21" description="road displacement under the front left tire" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="zr_fr" valueReference="22" description="road displacement under the front right tire" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="zr_rl" valueReference="23" description="road displacement under the rear left tire" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="zr_rr" valueReference="24" description="road displacement under the rear right tire" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="Fa_fl" valueReference="25" description="front left actuator force; + pushes the body up and the wheel down" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="Fa_fr" valueReference="26" description="front right actuator force; + pushes the body up and the wheel down" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="Fa_rl" valueReference="27" description="rear left actuator force; + pushes the body up and the wheel down" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="Fa_rr" valueReference="28" description="rear right actuator force; + pushes the body up and the wheel down" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="zs" valueReference="29" description="body heave at the centre of gravity" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="pitch" valueReference="30" description="body pitch angle, positive nose down" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="roll" valueReference="31" description="body roll angle, positive right side down" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="vs" valueReference="32" description="body heave velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="pitch_rate" valueReference="33" description="body pitch rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="roll_rate" valueReference="34" description="body roll rate" causality="output" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="acc_s" valueReference="35" description="body heave acceleration at the centre of gravity" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="pitch_acc" valueReference="36" description="body pitch acceleration" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="roll_acc" valueReference="37" description="body roll acceleration" causality="output" variability="continuous" initial="calculated" unit="rad/s2"/>
    <Float64 name="zu_fl" valueReference="38" description="front left unsprung-mass displacement" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vu_fl" valueReference="39" description="front left unsprung-mass velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_u_fl" valueReference="40" description="front left unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="susp_defl_fl" valueReference="41" description="front left suspension deflection: the body at the mount minus zu_fl" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_defl_fl" valueReference="42" description="front left tire deflection zu_fl - zr_fl" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_force_fl" valueReference="43" description="front left suspension force on the body" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_force_fl" valueReference="44" description="front left dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="zu_fr" valueReference="45" description="front right unsprung-mass displacement" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vu_fr" valueReference="46" description="front right unsprung-mass velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_u_fr" valueReference="47" description="front right unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="susp_defl_fr" valueReference="48" description="front right suspension deflection: the body at the mount minus zu_fr" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_defl_fr" valueReference="49" description="front right tire deflection zu_fr - zr_fr" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_force_fr" valueReference="50" description="front right suspension force on the body" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_force_fr" valueReference="51" description="front right dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="zu_rl" valueReference="52" description="rear left unsprung-mass displacement" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vu_rl" valueReference="53" description="rear left unsprung-mass velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_u_rl" valueReference="54" description="rear left unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="susp_defl_rl" valueReference="55" description="rear left suspension deflection: the body at the mount minus zu_rl" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_defl_rl" valueReference="56" description="rear left tire deflection zu_rl - zr_rl" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_force_rl" valueReference="57" description="rear left suspension force on the body" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_force_rl" valueReference="58" description="rear left dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="zu_rr" valueReference="59" description="rear right unsprung-mass displacement" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vu_rr" valueReference="60" description="rear right unsprung-mass velocity" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_u_rr" valueReference="61" description="rear right unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="susp_defl_rr" valueReference="62" description="rear right suspension deflection: the body at the mount minus zu_rr" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_defl_rr" valueReference="63" description="rear right tire deflection zu_rr - zr_rr" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_force_rr" valueReference="64" description="rear right suspension force on the body" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_force_rr" valueReference="65" description="rear right dynamic tire force" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="acc_seat" valueReference="66" description="vertical acceleration at the seat (x_seat, y_seat)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="heave_freq_hz" valueReference="67" description="undamped natural frequency of the heave mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="heave_damping_ratio" valueReference="68" description="damping ratio of the heave mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="pitch_freq_hz" valueReference="69" description="undamped natural frequency of the pitch mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="pitch_damping_ratio" valueReference="70" description="damping ratio of the pitch mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="roll_freq_hz" valueReference="71" description="undamped natural frequency of the roll mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="roll_damping_ratio" valueReference="72" description="damping ratio of the roll mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="wheel_hop_f_freq_hz" valueReference="73" description="undamped natural frequency of the front wheel hop (both front wheels together) mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="wheel_hop_f_damping_ratio" valueReference="74" description="damping ratio of the front wheel hop (both front wheels together) mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="axle_roll_f_freq_hz" valueReference="75" description="undamped natural frequency of the front axle roll (front wheels against each other) mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="axle_roll_f_damping_ratio" valueReference="76" description="damping ratio of the front axle roll (front wheels against each other) mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="wheel_hop_r_freq_hz" valueReference="77" description="undamped natural frequency of the rear wheel hop (both rear wheels together) mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="wheel_hop_r_damping_ratio" valueReference="78" description="damping ratio of the rear wheel hop (both rear wheels together) mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="axle_roll_r_freq_hz" valueReference="79" description="undamped natural frequency of the rear axle roll (rear wheels against each other) mode" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="axle_roll_r_damping_ratio" valueReference="80" description="damping ratio of the rear axle roll (rear wheels against each other) mode" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Boolean name="start_in_equilibrium" valueReference="81" description="start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of the initial state" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="x_zs" valueReference="82" description="state: the body heave zs" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vs" valueReference="83" description="state: the body heave velocity vs" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_pitch" valueReference="84" description="state: the body pitch angle" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="x_pitch_rate" valueReference="85" description="state: the pitch rate" causality="local" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="x_roll" valueReference="86" description="state: the body roll angle" causality="local" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="x_roll_rate" valueReference="87" description="state: the roll rate" causality="local" variability="continuous" initial="calculated" unit="rad/s"/>
    <Float64 name="x_zu_fl" valueReference="88" description="state: front left wheel displacement zu_fl" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vu_fl" valueReference="89" description="state: vu_fl less the share beta u of the inputs its dampers feed through (vu_fl itself when they are zero)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_zu_fr" valueReference="90" description="state: front right wheel displacement zu_fr" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vu_fr" valueReference="91" description="state: vu_fr less the share beta u of the inputs its dampers feed through (vu_fr itself when they are zero)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_zu_rl" valueReference="92" description="state: rear left wheel displacement zu_rl" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vu_rl" valueReference="93" description="state: vu_rl less the share beta u of the inputs its dampers feed through (vu_rl itself when they are zero)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_zu_rr" valueReference="94" description="state: rear right wheel displacement zu_rr" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vu_rr" valueReference="95" description="state: vu_rr less the share beta u of the inputs its dampers feed through (vu_rr itself when they are zero)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(x_zs)" valueReference="96" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="82"/>
    <Float64 name="der(x_vs)" valueReference="97" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="83"/>
    <Float64 name="der(x_pitch)" valueReference="98" description="time derivative of x_pitch" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="84"/>
    <Float64 name="der(x_pitch_rate)" valueReference="99" description="time derivative of x_pitch_rate" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="85"/>
    <Float64 name="der(x_roll)" valueReference="100" description="time derivative of x_roll" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="86"/>
    <Float64 name="der(x_roll_rate)" valueReference="101" description="time derivative of x_roll_rate" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="87"/>
    <Float64 name="der(x_zu_fl)" valueReference="102" description="time derivative of x_zu_fl" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="88"/>
    <Float64 name="der(x_vu_fl)" valueReference="103" description="time derivative of x_vu_fl" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="89"/>
    <Float64 name="der(x_zu_fr)" valueReference="104" description="time derivative of x_zu_fr" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="90"/>
    <Float64 name="der(x_vu_fr)" valueReference="105" description="time derivative of x_vu_fr" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="91"/>
    <Float64 name="der(x_zu_rl)" valueReference="106" description="time derivative of x_zu_rl" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="92"/>
    <Float64 name="der(x_vu_rl)" valueReference="107" description="time derivative of x_vu_rl" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="93"/>
    <Float64 name="der(x_zu_rr)" valueReference="108" description="time derivative of x_zu_rr" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="94"/>
    <Float64 name="der(x_vu_rr)" valueReference="109" description="time derivative of x_vu_rr" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="95"/>
    <Boolean name="tire_lift_off" valueReference="110" description="the tires can push but not pull: a wheel leaves the road when its tire's total force, its static load plus its dynamic force, would pull, and lands when it comes back down" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="gravity" valueReference="111" description="gravitational acceleration g: the static tire loads come from the gravity equilibrium of body and wheels" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.81"/>
    <Boolean name="two_rate_damper" valueReference="112" description="each damper has rate Bs in compression and Bs_rebound in rebound (extension)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="Bs_rebound_f" valueReference="113" description="front damping in rebound of one corner, with two_rate_damper" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="3000.0"/>
    <Float64 name="Bs_rebound_r" valueReference="114" description="rear damping in rebound of one corner, with two_rate_damper" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="2800.0"/>
    <Boolean name="end_stops" valueReference="115" description="elastic bump and rebound stops beyond the clearances" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="bump_clearance_f" valueReference="116" description="front compression (the wheel minus the body at the corner) from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="rebound_clearance_f" valueReference="117" description="front extension from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="K_stop_f" valueReference="118" description="stiffness of each front stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="200000.0"/>
    <Float64 name="B_stop_f" valueReference="119" description="damping of each front stop while it is engaged, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="500.0"/>
    <Float64 name="bump_clearance_r" valueReference="120" description="rear compression (the wheel minus the body at the corner) from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="rebound_clearance_r" valueReference="121" description="rear extension from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="K_stop_r" valueReference="122" description="stiffness of each rear stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="200000.0"/>
    <Float64 name="B_stop_r" valueReference="123" description="damping of each rear stop while it is engaged, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="500.0"/>
    <Float64 name="F_strut_f" valueReference="124" description="dry (Coulomb) friction in each front strut; 0 for none" causality="parameter" variability="fixed" initial="exact" unit="N" start="0.0"/>
    <Float64 name="F_strut_r" valueReference="125" description="dry (Coulomb) friction in each rear strut; 0 for none" causality="parameter" variability="fixed" initial="exact" unit="N" start="0.0"/>
    <Float64 name="contact_fl" valueReference="126" description="1 while the front left tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tire_force_total_fl" valueReference="127" description="total front left tire force, its static load plus tire_force_fl; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="contact_fr" valueReference="128" description="1 while the front right tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tire_force_total_fr" valueReference="129" description="total front right tire force, its static load plus tire_force_fr; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="contact_rl" valueReference="130" description="1 while the rear left tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tire_force_total_rl" valueReference="131" description="total rear left tire force, its static load plus tire_force_rl; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="contact_rr" valueReference="132" description="1 while the rear right tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tire_force_total_rr" valueReference="133" description="total rear right tire force, its static load plus tire_force_rr; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="acc_seat_wk" valueReference="134" description="ride comfort at the seat: acc_seat weighted by ISO 2631-1 Wk (the standard's analog filter, its 8 states x_wk1 to x_wk8 stepped exactly with the plant and starting at rest)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="x_wk1" valueReference="135" description="state 1 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk2" valueReference="136" description="state 2 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk3" valueReference="137" description="state 3 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk4" valueReference="138" description="state 4 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk5" valueReference="139" description="state 5 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk6" valueReference="140" description="state 6 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk7" valueReference="141" description="state 7 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk8" valueReference="142" description="state 8 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="der(x_wk1)" valueReference="143" description="time derivative of x_wk1" causality="local" variability="continuous" initial="calculated" derivative="135"/>
    <Float64 name="der(x_wk2)" valueReference="144" description="time derivative of x_wk2" causality="local" variability="continuous" initial="calculated" derivative="136"/>
    <Float64 name="der(x_wk3)" valueReference="145" description="time derivative of x_wk3" causality="local" variability="continuous" initial="calculated" derivative="137"/>
    <Float64 name="der(x_wk4)" valueReference="146" description="time derivative of x_wk4" causality="local" variability="continuous" initial="calculated" derivative="138"/>
    <Float64 name="der(x_wk5)" valueReference="147" description="time derivative of x_wk5" causality="local" variability="continuous" initial="calculated" derivative="139"/>
    <Float64 name="der(x_wk6)" valueReference="148" description="time derivative of x_wk6" causality="local" variability="continuous" initial="calculated" derivative="140"/>
    <Float64 name="der(x_wk7)" valueReference="149" description="time derivative of x_wk7" causality="local" variability="continuous" initial="calculated" derivative="141"/>
    <Float64 name="der(x_wk8)" valueReference="150" description="time derivative of x_wk8" causality="local" variability="continuous" initial="calculated" derivative="142"/>
    <Float64 name="rms_acc_seat_wk" valueReference="151" description="RMS of acc_seat_wk since the start of the run (ride comfort): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="max_acc_seat_wk" valueReference="152" description="largest |acc_seat_wk| since the start of the run (ride comfort), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="rms_tire_force_fl" valueReference="153" description="RMS of tire_force_fl since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rms_susp_defl_fl" valueReference="154" description="RMS of susp_defl_fl since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_susp_defl_fl" valueReference="155" description="largest |susp_defl_fl| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rms_tire_force_fr" valueReference="156" description="RMS of tire_force_fr since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rms_susp_defl_fr" valueReference="157" description="RMS of susp_defl_fr since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_susp_defl_fr" valueReference="158" description="largest |susp_defl_fr| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rms_tire_force_rl" valueReference="159" description="RMS of tire_force_rl since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rms_susp_defl_rl" valueReference="160" description="RMS of susp_defl_rl since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_susp_defl_rl" valueReference="161" description="largest |susp_defl_rl| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="rms_tire_force_rr" valueReference="162" description="RMS of tire_force_rr since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rms_susp_defl_rr" valueReference="163" description="RMS of susp_defl_rr since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_susp_defl_rr" valueReference="164" description="largest |susp_defl_rr| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="semi_active" valueReference="165" description="semi-active dampers: each one's coefficient is its command input Bs_cmd_fl, Bs_cmd_fr, Bs_cmd_rl, Bs_cmd_rr clamped to Bs_min..Bs_max and held over each step, instead of its parameter (two_rate_damper off)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="Bs_min" valueReference="166" description="least coefficient of a semi-active damper (&gt;= 0: it can only dissipate)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="300.0"/>
    <Float64 name="Bs_max" valueReference="167" description="largest coefficient of a semi-active damper" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="4000.0"/>
    <Float64 name="Bs_cmd_fl" valueReference="168" description="Front left damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous" unit="N.s/m" start="1500.0"/>
    <Float64 name="Bs_applied_fl" valueReference="169" description="Front left damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd_fl" causality="output" variability="continuous" initial="calculated" unit="N.s/m"/>
    <Float64 name="Bs_cmd_fr" valueReference="170" description="Front right damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous" unit="N.s/m" start="1500.0"/>
    <Float64 name="Bs_applied_fr" valueReference="171" description="Front right damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd_fr" causality="output" variability="continuous" initial="calculated" unit="N.s/m"/>
    <Float64 name="Bs_cmd_rl" valueReference="172" description="Rear left damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous" unit="N.s/m" start="1400.0"/>
    <Float64 name="Bs_applied_rl" valueReference="173" description="Rear left damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd_rl" causality="output" variability="continuous" initial="calculated" unit="N.s/m"/>
    <Float64 name="Bs_cmd_rr" valueReference="174" description="Rear right damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous" unit="N.s/m" start="1400.0"/>
    <Float64 name="Bs_applied_rr" valueReference="175" description="Rear right damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd_rr" causality="output" variability="continuous" initial="calculated" unit="N.s/m"/>
    <Float64 name="vs_fl" valueReference="176" description="body vertical velocity at the front left suspension mount (a corner controller's vs)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_s_fl" valueReference="177" description="body vertical acceleration at the front left suspension mount (a corner controller's acc_s)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vs_fr" valueReference="178" description="body vertical velocity at the front right suspension mount (a corner controller's vs)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_s_fr" valueReference="179" description="body vertical acceleration at the front right suspension mount (a corner controller's acc_s)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vs_rl" valueReference="180" description="body vertical velocity at the rear left suspension mount (a corner controller's vs)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_s_rl" valueReference="181" description="body vertical acceleration at the rear left suspension mount (a corner controller's acc_s)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="vs_rr" valueReference="182" description="body vertical velocity at the rear right suspension mount (a corner controller's vs)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_s_rr" valueReference="183" description="body vertical acceleration at the rear right suspension mount (a corner controller's acc_s)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Boolean name="statistics" valueReference="184" description="keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="comfort_filter" valueReference="185" description="step the ISO 2631-1 Wk comfort weighting and its 8 states; off, they and the comfort figure stay 0 and a step skips them" causality="parameter" variability="fixed" initial="exact" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="29" dependencies="82"/>
    <Output valueReference="30" dependencies="84"/>
    <Output valueReference="31" dependencies="86"/>
    <Output valueReference="32" dependencies="83"/>
    <Output valueReference="33" dependencies="85"/>
    <Output valueReference="34" dependencies="87"/>
    <Output valueReference="35" dependencies="21 22 23 24 25 26 27 28 82 83 84 85 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <Output valueReference="36" dependencies="21 22 23 24 25 26 27 28 82 83 84 85 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <Output valueReference="37" dependencies="21 22 23 24 25 26 27 28 86 87 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <Output valueReference="38" dependencies="88"/>
    <Output valueReference="39" dependencies="21 89"/>
    <Output valueReference="40" dependencies="21 25 82 83 84 85 86 87 88 89 90 168"/>
    <Output valueReference="41" dependencies="82 84 86 88"/>
    <Output valueReference="42" dependencies="21 88"/>
    <Output valueReference="43" dependencies="21 82 83 84 85 86 87 88 89 168"/>
    <Output valueReference="44" dependencies="21 88 89"/>
    <Output valueReference="45" dependencies="90"/>
    <Output valueReference="46" dependencies="22 91"/>
    <Output valueReference="47" dependencies="22 26 82 83 84 85 86 87 88 90 91 170"/>
    <Output valueReference="48" dependencies="82 84 86 90"/>
    <Output valueReference="49" dependencies="22 90"/>
    <Output valueReference="50" dependencies="22 82 83 84 85 86 87 90 91 170"/>
    <Output valueReference="51" dependencies="22 90 91"/>
    <Output valueReference="52" dependencies="92"/>
    <Output valueReference="53" dependencies="23 93"/>
    <Output valueReference="54" dependencies="23 27 82 83 84 85 86 87 92 93 94 172"/>
    <Output valueReference="55" dependencies="82 84 86 92"/>
    <Output valueReference="56" dependencies="23 92"/>
    <Output valueReference="57" dependencies="23 82 83 84 85 86 87 92 93 172"/>
    <Output valueReference="58" dependencies="23 92 93"/>
    <Output valueReference="59" dependencies="94"/>
    <Output valueReference="60" dependencies="24 95"/>
    <Output valueReference="61" dependencies="24 28 82 83 84 85 86 87 92 94 95 174"/>
    <Output valueReference="62" dependencies="82 84 86 94"/>
    <Output valueReference="63" dependencies="24 94"/>
    <Output valueReference="64" dependencies="24 82 83 84 85 86 87 94 95 174"/>
    <Output valueReference="65" dependencies="24 94 95"/>
    <Output valueReference="66" dependencies="21 22 23 24 25 26 27 28 82 83 84 85 86 87 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <Output valueReference="126" dependencies=""/>
    <Output valueReference="127" dependencies="21 88 89"/>
    <Output valueReference="128" dependencies=""/>
    <Output valueReference="129" dependencies="22 90 91"/>
    <Output valueReference="130" dependencies=""/>
    <Output valueReference="131" dependencies="23 92 93"/>
    <Output valueReference="132" dependencies=""/>
    <Output valueReference="133" dependencies="24 94 95"/>
    <Output valueReference="134" dependencies="139 140 141 142"/>
    <Output valueReference="151" dependencies=""/>
    <Output valueReference="152" dependencies=""/>
    <Output valueReference="153" dependencies=""/>
    <Output valueReference="154" dependencies=""/>
    <Output valueReference="155" dependencies=""/>
    <Output valueReference="156" dependencies=""/>
    <Output valueReference="157" dependencies=""/>
    <Output valueReference="158" dependencies=""/>
    <Output valueReference="159" dependencies=""/>
    <Output valueReference="160" dependencies=""/>
    <Output valueReference="161" dependencies=""/>
    <Output valueReference="162" dependencies=""/>
    <Output valueReference="163" dependencies=""/>
    <Output valueReference="164" dependencies=""/>
    <Output valueReference="169" dependencies="168"/>
    <Output valueReference="171" dependencies="170"/>
    <Output valueReference="173" dependencies="172"/>
    <Output valueReference="175" dependencies="174"/>
    <Output valueReference="176" dependencies="83 85 87"/>
    <Output valueReference="177" dependencies="21 22 23 24 25 26 27 28 82 83 84 85 86 87 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <Output valueReference="178" dependencies="83 85 87"/>
    <Output valueReference="179" dependencies="21 22 23 24 25 26 27 28 82 83 84 85 86 87 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <Output valueReference="180" dependencies="83 85 87"/>
    <Output valueReference="181" dependencies="21 22 23 24 25 26 27 28 82 83 84 85 86 87 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <Output valueReference="182" dependencies="83 85 87"/>
    <Output valueReference="183" dependencies="21 22 23 24 25 26 27 28 82 83 84 85 86 87 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <ContinuousStateDerivative valueReference="96" dependencies="83"/>
    <ContinuousStateDerivative valueReference="97" dependencies="21 22 23 24 25 26 27 28 82 83 84 85 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <ContinuousStateDerivative valueReference="98" dependencies="85"/>
    <ContinuousStateDerivative valueReference="99" dependencies="21 22 23 24 25 26 27 28 82 83 84 85 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <ContinuousStateDerivative valueReference="100" dependencies="87"/>
    <ContinuousStateDerivative valueReference="101" dependencies="21 22 23 24 25 26 27 28 86 87 88 89 90 91 92 93 94 95 168 170 172 174"/>
    <ContinuousStateDerivative valueReference="102" dependencies="21 89"/>
    <ContinuousStateDerivative valueReference="103" dependencies="21 25 82 83 84 85 86 87 88 89 90 168"/>
    <ContinuousStateDerivative valueReference="104" dependencies="22 91"/>
    <ContinuousStateDerivative valueReference="105" dependencies="22 26 82 83 84 85 86 87 88 90 91 170"/>
    <ContinuousStateDerivative valueReference="106" dependencies="23 93"/>
    <ContinuousStateDerivative valueReference="107" dependencies="23 27 82 83 84 85 86 87 92 93 94 172"/>
    <ContinuousStateDerivative valueReference="108" dependencies="24 95"/>
    <ContinuousStateDerivative valueReference="109" dependencies="24 28 82 83 84 85 86 87 92 94 95 174"/>
    <ContinuousStateDerivative valueReference="143" dependencies="83 85 87 136"/>
    <ContinuousStateDerivative valueReference="144" dependencies="83 85 87 135 136"/>
    <ContinuousStateDerivative valueReference="145" dependencies="83 85 87 138"/>
    <ContinuousStateDerivative valueReference="146" dependencies="83 85 87 135 136 137 138"/>
    <ContinuousStateDerivative valueReference="147" dependencies="140"/>
    <ContinuousStateDerivative valueReference="148" dependencies="137 139 140"/>
    <ContinuousStateDerivative valueReference="149" dependencies="142"/>
    <ContinuousStateDerivative valueReference="150" dependencies="139 140 141 142"/>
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
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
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
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="173"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
  </ModelStructure>
</fmiModelDescription>
