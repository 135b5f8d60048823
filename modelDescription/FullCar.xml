<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="FullCar" guid="{4f9ca797-284d-8781-82cd-6c3521370089}" description="7-DOF full car: body heave, pitch and roll, four wheels, anti-roll bars, with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="FullCar" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="FullCar" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="tw_f" valueReference="5" description="front track width (left wheel at y = +tw_f/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="tw_r" valueReference="6" description="rear track width (left wheel at y = +tw_r/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="Mu_f" valueReference="7" description="front unsprung mass M_u of one wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="35.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ks_f" valueReference="8" description="front suspension stiffness K_s of one corner" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="18000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_f" valueReference="9" description="front suspension damping B_s of one corner" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kt_f" valueReference="10" description="front tire stiffness K_t of one wheel" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="160000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bt_f" valueReference="11" description="front tire damping B_t of one wheel" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Karb_f" valueReference="12" description="front anti-roll bar: torque Karb (roll - (zu_l - zu_r)/tw) between body and axle" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="15000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Mu_r" valueReference="13" description="rear unsprung mass M_u of one wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="35.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ks_r" valueReference="14" description="rear suspension stiffness K_s of one corner" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="20000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_r" valueReference="15" description="rear suspension damping B_s of one corner" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1400.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kt_r" valueReference="16" description="rear tire stiffness K_t of one wheel" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="160000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bt_r" valueReference="17" description="rear tire damping B_t of one wheel" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Karb_r" valueReference="18" description="rear anti-roll bar: torque Karb (roll - (zu_l - zu_r)/tw) between body and axle" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m/rad" start="5000.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_seat" valueReference="19" description="seat position ahead of the centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="y_seat" valueReference="20" description="seat position left of the centre of gravity" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.37"/>
    </ScalarVariable>
    <ScalarVariable name="zr_fl" valueReference="21" description="road displacement under the front left tire" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zr_fr" valueReference="22" description="road displacement under the front right tire" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zr_rl" valueReference="23" description="road displacement under the rear left tire" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zr_rr" valueReference="24" description="road displacement under the rear right tire" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fa_fl" valueReference="25" description="front left actuator force; + pushes the body up and the wheel down" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fa_fr" valueReference="26" description="front right actuator force; + pushes the body up and the wheel down" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fa_rl" valueReference="27" description="rear left actuator force; + pushes the body up and the wheel down" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fa_rr" valueReference="28" description="rear right actuator force; + pushes the body up and the wheel down" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zs" valueReference="29" description="body heave at the centre of gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="pitch" valueReference="30" description="body pitch angle, positive nose down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="roll" valueReference="31" description="body roll angle, positive right side down" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="vs" valueReference="32" description="body heave velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_rate" valueReference="33" description="body pitch rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="roll_rate" valueReference="34" description="body roll rate" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s" valueReference="35" description="body heave acceleration at the centre of gravity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_acc" valueReference="36" description="body pitch acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="roll_acc" valueReference="37" description="body roll acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="zu_fl" valueReference="38" description="front left unsprung-mass displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vu_fl" valueReference="39" description="front left unsprung-mass velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_u_fl" valueReference="40" description="front left unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_fl" valueReference="41" description="front left suspension deflection: the body at the mount minus zu_fl" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire_defl_fl" valueReference="42" description="front left tire deflection zu_fl - zr_fl" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_force_fl" valueReference="43" description="front left suspension force on the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_force_fl" valueReference="44" description="front left dynamic tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="zu_fr" valueReference="45" description="front right unsprung-mass displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vu_fr" valueReference="46" description="front right unsprung-mass velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_u_fr" valueReference="47" description="front right unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_fr" valueReference="48" description="front right suspension deflection: the body at the mount minus zu_fr" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire_defl_fr" valueReference="49" description="front right tire deflection zu_fr - zr_fr" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_force_fr" valueReference="50" description="front right suspension force on the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_force_fr" valueReference="51" description="front right dynamic tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="zu_rl" valueReference="52" description="rear left unsprung-mass displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vu_rl" valueReference="53" description="rear left unsprung-mass velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_u_rl" valueReference="54" description="rear left unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_rl" valueReference="55" description="rear left suspension deflection: the body at the mount minus zu_rl" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire_defl_rl" valueReference="56" description="rear left tire deflection zu_rl - zr_rl" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_force_rl" valueReference="57" description="rear left suspension force on the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_force_rl" valueReference="58" description="rear left dynamic tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="zu_rr" valueReference="59" description="rear right unsprung-mass displacement" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vu_rr" valueReference="60" description="rear right unsprung-mass velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_u_rr" valueReference="61" description="rear right unsprung-mass acceleration" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl_rr" valueReference="62" description="rear right suspension deflection: the body at the mount minus zu_rr" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire_defl_rr" valueReference="63" description="rear right tire deflection zu_rr - zr_rr" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_force_rr" valueReference="64" description="rear right suspension force on the body" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_force_rr" valueReference="65" description="rear right dynamic tire force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="acc_seat" valueReference="66" description="vertical acceleration at the seat (x_seat, y_seat)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="heave_freq_hz" valueReference="67" description="undamped natural frequency of the heave mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="heave_damping_ratio" valueReference="68" description="damping ratio of the heave mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="pitch_freq_hz" valueReference="69" description="undamped natural frequency of the pitch mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_damping_ratio" valueReference="70" description="damping ratio of the pitch mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="roll_freq_hz" valueReference="71" description="undamped natural frequency of the roll mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="roll_damping_ratio" valueReference="72" description="damping ratio of the roll mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_hop_f_freq_hz" valueReference="73" description="undamped natural frequency of the front wheel hop (both front wheels together) mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_hop_f_damping_ratio" valueReference="74" description="damping ratio of the front wheel hop (both front wheels together) mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="axle_roll_f_freq_hz" valueReference="75" description="undamped natural frequency of the front axle roll (front wheels against each other) mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="axle_roll_f_damping_ratio" valueReference="76" description="damping ratio of the front axle roll (front wheels against each other) mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_hop_r_freq_hz" valueReference="77" description="undamped natural frequency of the rear wheel hop (both rear wheels together) mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_hop_r_damping_ratio" valueReference="78" description="damping ratio of the rear wheel hop (both rear wheels together) mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="axle_roll_r_freq_hz" valueReference="79" description="undamped natural frequency of the rear axle roll (rear wheels against each other) mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="axle_roll_r_damping_ratio" valueReference="80" description="damping ratio of the rear axle roll (rear wheels against each other) mode" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="start_in_equilibrium" valueReference="81" description="start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of the initial state" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="x_zs" valueReference="82" description="state: the body heave zs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vs" valueReference="83" description="state: the body heave velocity vs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_pitch" valueReference="84" description="state: the body pitch angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_pitch_rate" valueReference="85" description="state: the pitch rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_roll" valueReference="86" description="state: the body roll angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="x_roll_rate" valueReference="87" description="state: the roll rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_zu_fl" valueReference="88" description="state: front left wheel displacement zu_fl" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vu_fl" valueReference="89" description="state: vu_fl less the share beta u of the inputs its dampers feed through (vu_fl itself when they are zero)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_zu_fr" valueReference="90" description="state: front right wheel displacement zu_fr" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vu_fr" valueReference="91" description="state: vu_fr less the share beta u of the inputs its dampers feed through (vu_fr itself when they are zero)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_zu_rl" valueReference="92" description="state: rear left wheel displacement zu_rl" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vu_rl" valueReference="93" description="state: vu_rl less the share beta u of the inputs its dampers feed through (vu_rl itself when they are zero)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_zu_rr" valueReference="94" description="state: rear right wheel displacement zu_rr" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vu_rr" valueReference="95" description="state: vu_rr less the share beta u of the inputs its dampers feed through (vu_rr itself when they are zero)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zs)" valueReference="96" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="83"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vs)" valueReference="97" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="84"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_pitch)" valueReference="98" description="time derivative of x_pitch" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="85"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_pitch_rate)" valueReference="99" description="time derivative of x_pitch_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="86"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_roll)" valueReference="100" description="time derivative of x_roll" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="87"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_roll_rate)" valueReference="101" description="time derivative of x_roll_rate" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="88"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zu_fl)" valueReference="102" description="time derivative of x_zu_fl" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="89"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vu_fl)" valueReference="103" description="time derivative of x_vu_fl" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="90"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zu_fr)" valueReference="104" description="time derivative of x_zu_fr" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="91"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vu_fr)" valueReference="105" description="time derivative of x_vu_fr" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="92"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zu_rl)" valueReference="106" description="time derivative of x_zu_rl" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="93"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vu_rl)" valueReference="107" description="time derivative of x_vu_rl" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="94"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zu_rr)" valueReference="108" description="time derivative of x_zu_rr" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="95"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vu_rr)" valueReference="109" description="time derivative of x_vu_rr" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="96"/>
    </ScalarVariable>
    <ScalarVariable name="tire_lift_off" valueReference="110" description="the tires can push but not pull: a wheel leaves the road when its tire's total force, its static load plus its dynamic force, would pull, and lands when it comes back down" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="111" description="gravitational acceleration g: the static tire loads come from the gravity equilibrium of body and wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="two_rate_damper" valueReference="112" description="each damper has rate Bs in compression and Bs_rebound in rebound (extension)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_rebound_f" valueReference="113" description="front damping in rebound of one corner, with two_rate_damper" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_rebound_r" valueReference="114" description="rear damping in rebound of one corner, with two_rate_damper" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="2800.0"/>
    </ScalarVariable>
    <ScalarVariable name="end_stops" valueReference="115" description="elastic bump and rebound stops beyond the clearances" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="bump_clearance_f" valueReference="116" description="front compression (the wheel minus the body at the corner) from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="rebound_clearance_f" valueReference="117" description="front extension from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="K_stop_f" valueReference="118" description="stiffness of each front stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_stop_f" valueReference="119" description="damping of each front stop while it is engaged, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="bump_clearance_r" valueReference="120" description="rear compression (the wheel minus the body at the corner) from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="rebound_clearance_r" valueReference="121" description="rear extension from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="K_stop_r" valueReference="122" description="stiffness of each rear stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_stop_r" valueReference="123" description="damping of each rear stop while it is engaged, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_strut_f" valueReference="124" description="dry (Coulomb) friction in each front strut; 0 for none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_strut_r" valueReference="125" description="dry (Coulomb) friction in each rear strut; 0 for none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="contact_fl" valueReference="126" description="1 while the front left tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="tire_force_total_fl" valueReference="127" description="total front left tire force, its static load plus tire_force_fl; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_fr" valueReference="128" description="1 while the front right tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="tire_force_total_fr" valueReference="129" description="total front right tire force, its static load plus tire_force_fr; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_rl" valueReference="130" description="1 while the rear left tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="tire_force_total_rl" valueReference="131" description="total rear left tire force, its static load plus tire_force_rl; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="contact_rr" valueReference="132" description="1 while the rear right tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="tire_force_total_rr" valueReference="133" description="total rear right tire force, its static load plus tire_force_rr; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="acc_seat_wk" valueReference="134" description="ride comfort at the seat: acc_seat weighted by ISO 2631-1 Wk (the standard's analog filter, its 8 states x_wk1 to x_wk8 stepped exactly with the plant and starting at rest)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_wk1" valueReference="135" description="state 1 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk2" valueReference="136" description="state 2 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk3" valueReference="137" description="state 3 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk4" valueReference="138" description="state 4 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk5" valueReference="139" description="state 5 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk6" valueReference="140" description="state 6 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk7" valueReference="141" description="state 7 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk8" valueReference="142" description="state 8 of the Wk weighting of acc_seat, driven by the position of the seat" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk1)" valueReference="143" description="time derivative of x_wk1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="136"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk2)" valueReference="144" description="time derivative of x_wk2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="137"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk3)" valueReference="145" description="time derivative of x_wk3" causality="local" variability="continuous" initial="calculated">
      <Real derivative="138"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk4)" valueReference="146" description="time derivative of x_wk4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="139"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk5)" valueReference="147" description="time derivative of x_wk5" causality="local" variability="continuous" initial="calculated">
      <Real derivative="140"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk6)" valueReference="148" description="time derivative of x_wk6" causality="local" variability="continuous" initial="calculated">
      <Real derivative="141"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk7)" valueReference="149" description="time derivative of x_wk7" causality="local" variability="continuous" initial="calculated">
      <Real derivative="142"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk8)" valueReference="150" description="time derivative of x_wk8" causality="local" variability="continuous" initial="calculated">
      <Real derivative="143"/>
    </ScalarVariable>
    <ScalarVariable name="rms_acc_seat_wk" valueReference="151" description="RMS of acc_seat_wk since the start of the run (ride comfort): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_acc_seat_wk" valueReference="152" description="largest |acc_seat_wk| since the start of the run (ride comfort), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rms_tire_force_fl" valueReference="153" description="RMS of tire_force_fl since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms_susp_defl_fl" valueReference="154" description="RMS of susp_defl_fl since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_susp_defl_fl" valueReference="155" description="largest |susp_defl_fl| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rms_tire_force_fr" valueReference="156" description="RMS of tire_force_fr since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms_susp_defl_fr" valueReference="157" description="RMS of susp_defl_fr since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_susp_defl_fr" valueReference="158" description="largest |susp_defl_fr| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rms_tire_force_rl" valueReference="159" description="RMS of tire_force_rl since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms_susp_defl_rl" valueReference="160" description="RMS of susp_defl_rl since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_susp_defl_rl" valueReference="161" description="largest |susp_defl_rl| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rms_tire_force_rr" valueReference="162" description="RMS of tire_force_rr since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms_susp_defl_rr" valueReference="163" description="RMS of susp_defl_rr since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_susp_defl_rr" valueReference="164" description="largest |susp_defl_rr| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="semi_active" valueReference="165" description="semi-active dampers: each one's coefficient is its command input Bs_cmd_fl, Bs_cmd_fr, Bs_cmd_rl, Bs_cmd_rr clamped to Bs_min..Bs_max and held over each step, instead of its parameter (two_rate_damper off)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_min" valueReference="166" description="least coefficient of a semi-active damper (&gt;= 0: it can only dissipate)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_max" valueReference="167" description="largest coefficient of a semi-active damper" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="4000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_cmd_fl" valueReference="168" description="Front left damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous">
      <Real unit="N.s/m" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_applied_fl" valueReference="169" description="Front left damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd_fl" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_cmd_fr" valueReference="170" description="Front right damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous">
      <Real unit="N.s/m" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_applied_fr" valueReference="171" description="Front right damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd_fr" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_cmd_rl" valueReference="172" description="Rear left damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous">
      <Real unit="N.s/m" start="1400.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_applied_rl" valueReference="173" description="Rear left damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd_rl" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_cmd_rr" valueReference="174" description="Rear right damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous">
      <Real unit="N.s/m" start="1400.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_applied_rr" valueReference="175" description="Rear right damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd_rr" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="vs_fl" valueReference="176" description="body vertical velocity at the front left suspension mount (a corner controller's vs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s_fl" valueReference="177" description="body vertical acceleration at the front left suspension mount (a corner controller's acc_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vs_fr" valueReference="178" description="body vertical velocity at the front right suspension mount (a corner controller's vs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s_fr" valueReference="179" description="body vertical acceleration at the front right suspension mount (a corner controller's acc_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vs_rl" valueReference="180" description="body vertical velocity at the rear left suspension mount (a corner controller's vs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s_rl" valueReference="181" description="body vertical acceleration at the rear left suspension mount (a corner controller's acc_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="vs_rr" valueReference="182" description="body vertical velocity at the rear right suspension mount (a corner controller's vs)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s_rr" valueReference="183" description="body vertical acceleration at the rear right suspension mount (a corner controller's acc_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="statistics" valueReference="184" description="keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="comfort_filter" valueReference="185" description="step the ISO 2631-1 Wk comfort weighting and its 8 states; off, they and the comfort figure stay 0 and a step skips them" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="30" dependencies="83"/>
      <Unknown index="31" dependencies="85"/>
      <Unknown index="32" dependencies="87"/>
      <Unknown index="33" dependencies="84"/>
      <Unknown index="34" dependencies="86"/>
      <Unknown index="35" dependencies="88"/>
      <Unknown index="36" dependencies="22 23 24 25 26 27 28 29 83 84 85 86 89 90 91 92 93 94 95 96 169 171 173 175"/>
      <Unknown index="37" dependencies="22 23 24 25 26 27 28 29 83 84 85 86 89 90 91 92 93 94 95 96 169 171 173 175"/>
      <Unknown index="38" dependencies="22 23 24 25 26 27 28 29 87 88 89 90 91 92 93 94 95 96 169 171 173 175"/>
      <Unknown index="39" dependencies="89"/>
      <Unknown index="40" dependencies="22 90"/>
      <Unknown index="41" dependencies="22 26 83 84 85 86 87 88 89 90 91 169"/>
      <Unknown index="42" dependencies="83 85 87 89"/>
      <Unknown index="43" dependencies="22 89"/>
      <Unknown index="44" dependencies="22 83 84 85 86 87 88 89 90 169"/>
      <Unknown index="45" dependencies="22 89 90"/>
      <Unknown index="46" dependencies="91"/>
      <Unknown index="47" dependencies="23 92"/>
      <Unknown index="48" dependencies="23 27 83 84 85 86 87 88 89 91 92 171"/>
      <Unknown index="49" dependencies="83 85 87 91"/>
      <Unknown index="50" dependencies="23 91"/>
      <Unknown index="51" dependencies="23 83 84 85 86 87 88 91 92 171"/>
      <Unknown index="52" dependencies="23 91 92"/>
      <Unknown index="53" dependencies="93"/>
      <Unknown index="54" dependencies="24 94"/>
      <Unknown index="55" dependencies="24 28 83 84 85 86 87 88 93 94 95 173"/>
      <Unknown index="56" dependencies="83 85 87 93"/>
      <Unknown index="57" dependencies="24 93"/>
      <Unknown index="58" dependencies="24 83 84 85 86 87 88 93 94 173"/>
      <Unknown index="59" dependencies="24 93 94"/>
      <Unknown index="60" dependencies="95"/>
      <Unknown index="61" dependencies="25 96"/>
      <Unknown index="62" dependencies="25 29 83 84 85 86 87 88 93 95 96 175"/>
      <Unknown index="63" dependencies="83 85 87 95"/>
      <Unknown index="64" dependencies="25 95"/>
      <Unknown index="65" dependencies="25 83 84 85 86 87 88 95 96 175"/>
      <Unknown index="66" dependencies="25 95 96"/>
      <Unknown index="67" dependencies="22 23 24 25 26 27 28 29 83 84 85 86 87 88 89 90 91 92 93 94 95 96 169 171 173 175"/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies="22 89 90"/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies="23 91 92"/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies="24 93 94"/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies="25 95 96"/>
      <Unknown index="135" dependencies="140 141 142 143"/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="170" dependencies="169"/>
      <Unknown index="172" dependencies="171"/>
      <Unknown index="174" dependencies="173"/>
      <Unknown index="176" dependencies="175"/>
      <Unknown index="177" dependencies="84 86 88"/>
      <Unknown index="178" dependencies="22 23 24 25 26 27 28 29 83 84 85 86 87 88 89 90 91 92 93 94 95 96 169 171 173 175"/>
      <Unknown index="179" dependencies="84 86 88"/>
      <Unknown index="180" dependencies="22 23 24 25 26 27 28 29 83 84 85 86 87 88 89 90 91 92 93 94 95 96 169 171 173 175"/>
      <Unknown index="181" dependencies="84 86 88"/>
      <Unknown index="182" dependencies="22 23 24 25 26 27 28 29 83 84 85 86 87 88 89 90 91 92 93 94 95 96 169 171 173 175"/>
      <Unknown index="183" dependencies="84 86 88"/>
      <Unknown index="184" dependencies="22 23 24 25 26 27 28 29 83 84 85 86 87 88 89 90 91 92 93 94 95 96 169 171 173 175"/>
    </Outputs>
    <Derivatives>
      <Unknown index="97" dependencies="84"/>
      <Unknown index="98" dependencies="22 23 24 25 26 27 28 29 83 84 85 86 89 90 91 92 93 94 95 96 169 171 173 175"/>
      <Unknown index="99" dependencies="86"/>
      <Unknown index="100" dependencies="22 23 24 25 26 27 28 29 83 84 85 86 89 90 91 92 93 94 95 96 169 171 173 175"/>
      <Unknown index="101" dependencies="88"/>
      <Unknown index="102" dependencies="22 23 24 25 26 27 28 29 87 88 89 90 91 92 93 94 95 96 169 171 173 175"/>
      <Unknown index="103" dependencies="22 90"/>
      <Unknown index="104" dependencies="22 26 83 84 85 86 87 88 89 90 91 169"/>
      <Unknown index="105" dependencies="23 92"/>
      <Unknown index="106" dependencies="23 27 83 84 85 86 87 88 89 91 92 171"/>
      <Unknown index="107" dependencies="24 94"/>
      <Unknown index="108" dependencies="24 28 83 84 85 86 87 88 93 94 95 173"/>
      <Unknown index="109" dependencies="25 96"/>
      <Unknown index="110" dependencies="25 29 83 84 85 86 87 88 93 95 96 175"/>
      <Unknown index="144" dependencies="84 86 88 137"/>
      <Unknown index="145" dependencies="84 86 88 136 137"/>
      <Unknown index="146" dependencies="84 86 88 139"/>
      <Unknown index="147" dependencies="84 86 88 136 137 138 139"/>
      <Unknown index="148" dependencies="141"/>
      <Unknown index="149" dependencies="138 140 141"/>
      <Unknown index="150" dependencies="143"/>
      <Unknown index="151" dependencies="140 141 142 143"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="170"/>
      <Unknown index="172"/>
      <Unknown index="174"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
