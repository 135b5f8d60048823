<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="QuarterCar" instantiationToken="{908a1580-55eb-8280-a91e-14b040504b75}" description="2-DOF quarter-car suspension (sprung mass Ms, unsprung mass Mu, spring Ks, damper Bs, tire Kt) with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="QuarterCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="QuarterCar" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64 name="time" valueReference="78" description="simulation time, the independent variable" causality="independent" variability="continuous"/>
    <Float64 name="Ms" valueReference="0" description="sprung mass M_s (body corner)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="250.0"/>
    <Float64 name="Mu" valueReference="1" description="unsprung mass M_u (wheel, tire, axle share)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="35.0"/>
    <Float64 name="Ks" valueReference="2" description="suspension spring stiffness K_s" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="16000.0"/>
    <Float64 name="Bs" valueReference="3" description="suspension damping coefficient B_s" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="1500.0"/>
    <Float64 name="Kt" valueReference="4" description="tire vertical stiffness K_t" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="160000.0"/>
    <Float64 name="Bt" valueReference="5" description="tire damping coefficient B_t (0 in the seeds)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="0.0"/>
    <Float64 name="zs0" valueReference="6" description="initial sprung-mass displacement Z_s(t0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="vs0" valueReference="7" description="initial sprung-mass velocity Z_s'(t0)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="zu0" valueReference="8" description="initial unsprung-mass displacement Z_u(t0)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.0"/>
    <Float64 name="vu0" valueReference="9" description="initial unsprung-mass velocity Z_u'(t0)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="0.0"/>
    <Float64 name="zr" valueReference="10" description="road displacement Z_r under the tire" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="Fa" valueReference="11" description="actuator force F_a between the masses; + pushes the body up and the wheel down" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="zs" valueReference="12" description="sprung-mass displacement Z_s" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zu" valueReference="13" description="unsprung-mass displacement Z_u" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vs" valueReference="14" description="sprung-mass velocity Z_s'" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="vu" valueReference="15" description="unsprung-mass velocity Z_u'" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_s" valueReference="16" description="sprung-mass acceleration Z_s'' (ride comfort, paper 1)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="acc_u" valueReference="17" description="unsprung-mass acceleration Z_u''" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="susp_defl" valueReference="18" description="suspension deflection Z_s - Z_u (rattle space)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_defl" valueReference="19" description="tire deflection Z_u - Z_r (road holding)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_force" valueReference="20" description="suspension force on the body K_s (Z_u - Z_s) + B_s (Z_u' - Z_s')" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_force" valueReference="21" description="dynamic tire force K_t (Z_r - Z_u) + B_t (Z_r' - Z_u')" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="body_freq_hz" valueReference="22" description="undamped natural frequency of the body-bounce mode, sqrt(l1 l2)/(2 pi)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="wheel_freq_hz" valueReference="23" description="undamped natural frequency of the wheel-hop mode, sqrt(l1 l2)/(2 pi)" causality="calculatedParameter" variability="fixed" initial="calculated" unit="Hz"/>
    <Float64 name="body_damping_ratio" valueReference="24" description="damping ratio of the body-bounce mode (above 1 when overdamped)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Float64 name="wheel_damping_ratio" valueReference="25" description="damping ratio of the wheel-hop mode (above 1 when overdamped)" causality="calculatedParameter" variability="fixed" initial="calculated"/>
    <Boolean name="start_in_equilibrium" valueReference="26" description="start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of the initial state" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="x_zs" valueReference="27" description="state: sprung-mass displacement zs" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vs" valueReference="28" description="state: the sprung-mass velocity vs" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="x_zu" valueReference="29" description="state: unsprung-mass displacement zu" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vu" valueReference="30" description="state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(x_zs)" valueReference="31" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="27"/>
    <Float64 name="der(x_vs)" valueReference="32" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="28"/>
    <Float64 name="der(x_zu)" valueReference="33" description="time derivative of x_zu" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="29"/>
    <Float64 name="der(x_vu)" valueReference="34" description="time derivative of x_vu" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="30"/>
    <Boolean name="tire_lift_off" valueReference="35" description="the tire can push but not pull: the wheel leaves the road when the tire's total force, the static load (Ms + Mu) g plus tire_force, would pull, and lands when it comes back down" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="gravity" valueReference="36" description="gravitational acceleration g: the static loads (Ms + Mu) g on the tire and Ms g on the spring" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.81"/>
    <Boolean name="two_rate_damper" valueReference="37" description="the damper has rate Bs in compression and Bs_rebound in rebound (extension)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="Bs_rebound" valueReference="38" description="damping coefficient in rebound, with two_rate_damper" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="3000.0"/>
    <Boolean name="end_stops" valueReference="39" description="elastic bump and rebound stops beyond the clearances" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="bump_clearance" valueReference="40" description="compression Z_u - Z_s from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="rebound_clearance" valueReference="41" description="extension Z_s - Z_u from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="K_stop" valueReference="42" description="stiffness of each stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="200000.0"/>
    <Float64 name="B_stop" valueReference="43" description="damping of each stop while it is engaged, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="500.0"/>
    <Float64 name="F_strut" valueReference="44" description="dry (Coulomb) friction in the strut between body and wheel (seals, bushings); 0 for none" causality="parameter" variability="fixed" initial="exact" unit="N" start="0.0"/>
    <Float64 name="F_body" valueReference="45" description="dry friction of the body against the fixed frame (paper 2's rig bearings); 0 for none" causality="parameter" variability="fixed" initial="exact" unit="N" start="0.0"/>
    <Float64 name="F_wheel" valueReference="46" description="dry friction of the wheel against the fixed frame; 0 for none" causality="parameter" variability="fixed" initial="exact" unit="N" start="0.0"/>
    <Float64 name="contact" valueReference="47" description="1 while the tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tire_force_total" valueReference="48" description="total tire force on the road, the static load (Ms + Mu) g plus tire_force; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="acc_s_wk" valueReference="49" description="ride comfort at the body: acc_s weighted by ISO 2631-1 Wk (the standard's analog filter, its 8 states x_wk1 to x_wk8 stepped exactly with the plant and starting at rest)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="x_wk1" valueReference="50" description="state 1 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk2" valueReference="51" description="state 2 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk3" valueReference="52" description="state 3 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk4" valueReference="53" description="state 4 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk5" valueReference="54" description="state 5 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk6" valueReference="55" description="state 6 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk7" valueReference="56" description="state 7 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="x_wk8" valueReference="57" description="state 8 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="der(x_wk1)" valueReference="58" description="time derivative of x_wk1" causality="local" variability="continuous" initial="calculated" derivative="50"/>
    <Float64 name="der(x_wk2)" valueReference="59" description="time derivative of x_wk2" causality="local" variability="continuous" initial="calculated" derivative="51"/>
    <Float64 name="der(x_wk3)" valueReference="60" description="time derivative of x_wk3" causality="local" variability="continuous" initial="calculated" derivative="52"/>
    <Float64 name="der(x_wk4)" valueReference="61" description="time derivative of x_wk4" causality="local" variability="continuous" initial="calculated" derivative="53"/>
    <Float64 name="der(x_wk5)" valueReference="62" description="time derivative of x_wk5" causality="local" variability="continuous" initial="calculated" derivative="54"/>
    <Float64 name="der(x_wk6)" valueReference="63" description="time derivative of x_wk6" causality="local" variability="continuous" initial="calculated" derivative="55"/>
    <Float64 name="der(x_wk7)" valueReference="64" description="time derivative of x_wk7" causality="local" variability="continuous" initial="calculated" derivative="56"/>
    <Float64 name="der(x_wk8)" valueReference="65" description="time derivative of x_wk8" causality="local" variability="continuous" initial="calculated" derivative="57"/>
    <Float64 name="rms_acc_s_wk" valueReference="66" description="RMS of acc_s_wk since the start of the run (ride comfort): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="max_acc_s_wk" valueReference="67" description="largest |acc_s_wk| since the start of the run (ride comfort), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="rms_tire_force" valueReference="68" description="RMS of tire_force since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rms_susp_defl" valueReference="69" description="RMS of susp_defl since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_susp_defl" valueReference="70" description="largest |susp_defl| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="semi_active" valueReference="71" description="semi-active damper: its coefficient is the input Bs_cmd clamped to Bs_min..Bs_max and held over each step, instead of Bs (two_rate_damper off)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="Bs_min" valueReference="72" description="least coefficient of the semi-active damper (&gt;= 0: it can only dissipate)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="300.0"/>
    <Float64 name="Bs_max" valueReference="73" description="largest coefficient of the semi-active damper" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="4000.0"/>
    <Float64 name="Bs_cmd" valueReference="74" description="The damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous" unit="N.s/m" start="1500.0"/>
    <Float64 name="Bs_applied" valueReference="75" description="The damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd" causality="output" variability="continuous" initial="calculated" unit="N.s/m"/>
    <Boolean name="statistics" valueReference="76" description="keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Boolean name="comfort_filter" valueReference="77" description="step the ISO 2631-1 Wk comfort weighting and its 8 states; off, they and the comfort figure stay 0 and a step skips them" causality="parameter" variability="fixed" initial="exact" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="12" dependencies="27"/>
    <Output valueReference="13" dependencies="29"/>
    <Output valueReference="14" dependencies="28"/>
    <Output valueReference="15" dependencies="10 30"/>
    <Output valueReference="16" dependencies="10 11 27 28 29 30 74"/>
    <Output valueReference="17" dependencies="10 11 27 28 29 30 74"/>
    <Output valueReference="18" dependencies="27 29"/>
    <Output valueReference="19" dependencies="10 29"/>
    <Output valueReference="20" dependencies="10 27 28 29 30 74"/>
    <Output valueReference="21" dependencies="10 29 30"/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies="10 29 30"/>
    <Output valueReference="49" dependencies="54 55 56 57"/>
    <Output valueReference="66" dependencies=""/>
    <Output valueReference="67" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="69" dependencies=""/>
    <Output valueReference="70" dependencies=""/>
    <Output valueReference="75" dependencies="74"/>
    <ContinuousStateDerivative valueReference="31" dependencies="28"/>
    <ContinuousStateDerivative valueReference="32" dependencies="10 11 27 28 29 30 74"/>
    <ContinuousStateDerivative valueReference="33" dependencies="10 30"/>
    <ContinuousStateDerivative valueReference="34" dependencies="10 11 27 28 29 30 74"/>
    <ContinuousStateDerivative valueReference="58" dependencies="28 51"/>
    <ContinuousStateDerivative valueReference="59" dependencies="28 50 51"/>
    <ContinuousStateDerivative valueReference="60" dependencies="28 53"/>
    <ContinuousStateDerivative valueReference="61" dependencies="28 50 51 52 53"/>
    <ContinuousStateDerivative valueReference="62" dependencies="55"/>
    <ContinuousStateDerivative valueReference="63" dependencies="52 54 55"/>
    <ContinuousStateDerivative valueReference="64" dependencies="57"/>
    <ContinuousStateDerivative valueReference="65" dependencies="54 55 56 57"/>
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
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="29"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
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
    <InitialUnknown valueReference="75"/>
  </ModelStructure>
</fmiModelDescription>
