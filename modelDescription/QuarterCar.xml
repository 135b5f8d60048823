<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuarterCar" guid="{908a1580-55eb-8280-a91e-14b040504b75}" description="2-DOF quarter-car suspension (sprung mass Ms, unsprung mass Mu, spring Ks, damper Bs, tire Kt) with exact steps" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="QuarterCar" needsExecutionTool="false" completedIntegratorStepNotNeeded="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="QuarterCar" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="Ms" valueReference="0" description="sprung mass M_s (body corner)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="250.0"/>
    </ScalarVariable>
    <ScalarVariable name="Mu" valueReference="1" description="unsprung mass M_u (wheel, tire, axle share)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="35.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ks" valueReference="2" description="suspension spring stiffness K_s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="16000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs" valueReference="3" description="suspension damping coefficient B_s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kt" valueReference="4" description="tire vertical stiffness K_t" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="160000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bt" valueReference="5" description="tire damping coefficient B_t (0 in the seeds)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zs0" valueReference="6" description="initial sprung-mass displacement Z_s(t0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vs0" valueReference="7" description="initial sprung-mass velocity Z_s'(t0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zu0" valueReference="8" description="initial unsprung-mass displacement Z_u(t0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vu0" valueReference="9" description="initial unsprung-mass velocity Z_u'(t0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zr" valueReference="10" description="road displacement Z_r under the tire" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fa" valueReference="11" description="actuator force F_a between the masses; + pushes the body up and the wheel down" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zs" valueReference="12" description="sprung-mass displacement Z_s" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="zu" valueReference="13" description="unsprung-mass displacement Z_u" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vs" valueReference="14" description="sprung-mass velocity Z_s'" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vu" valueReference="15" description="unsprung-mass velocity Z_u'" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s" valueReference="16" description="sprung-mass acceleration Z_s'' (ride comfort, paper 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="acc_u" valueReference="17" description="unsprung-mass acceleration Z_u''" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl" valueReference="18" description="suspension deflection Z_s - Z_u (rattle space)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire_defl" valueReference="19" description="tire deflection Z_u - Z_r (road holding)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_force" valueReference="20" description="suspension force on the body K_s (Z_u - Z_s) + B_s (Z_u' - Z_s')" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_force" valueReference="21" description="dynamic tire force K_t (Z_r - Z_u) + B_t (Z_r' - Z_u')" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="body_freq_hz" valueReference="22" description="undamped natural frequency of the body-bounce mode, sqrt(l1 l2)/(2 pi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="wheel_freq_hz" valueReference="23" description="undamped natural frequency of the wheel-hop mode, sqrt(l1 l2)/(2 pi)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="body_damping_ratio" valueReference="24" description="damping ratio of the body-bounce mode (above 1 when overdamped)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="wheel_damping_ratio" valueReference="25" description="damping ratio of the wheel-hop mode (above 1 when overdamped)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="start_in_equilibrium" valueReference="26" description="start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of the initial state" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="x_zs" valueReference="27" description="state: sprung-mass displacement zs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vs" valueReference="28" description="state: the sprung-mass velocity vs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="x_zu" valueReference="29" description="state: unsprung-mass displacement zu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vu" valueReference="30" description="state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zs)" valueReference="31" description="time derivative of x_zs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="28"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vs)" valueReference="32" description="time derivative of x_vs" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="29"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zu)" valueReference="33" description="time derivative of x_zu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="30"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vu)" valueReference="34" description="time derivative of x_vu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="31"/>
    </ScalarVariable>
    <ScalarVariable name="tire_lift_off" valueReference="35" description="the tire can push but not pull: the wheel leaves the road when the tire's total force, the static load (Ms + Mu) g plus tire_force, would pull, and lands when it comes back down" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="36" description="gravitational acceleration g: the static loads (Ms + Mu) g on the tire and Ms g on the spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="two_rate_damper" valueReference="37" description="the damper has rate Bs in compression and Bs_rebound in rebound (extension)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_rebound" valueReference="38" description="damping coefficient in rebound, with two_rate_damper" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="3000.0"/>
    </ScalarVariable>
    <ScalarVariable name="end_stops" valueReference="39" description="elastic bump and rebound stops beyond the clearances" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="bump_clearance" valueReference="40" description="compression Z_u - Z_s from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="rebound_clearance" valueReference="41" description="extension Z_s - Z_u from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="K_stop" valueReference="42" description="stiffness of each stop, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" start="200000.0"/>
    </ScalarVariable>
    <ScalarVariable name="B_stop" valueReference="43" description="damping of each stop while it is engaged, with end_stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_strut" valueReference="44" description="dry (Coulomb) friction in the strut between body and wheel (seals, bushings); 0 for none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_body" valueReference="45" description="dry friction of the body against the fixed frame (paper 2's rig bearings); 0 for none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_wheel" valueReference="46" description="dry friction of the wheel against the fixed frame; 0 for none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="contact" valueReference="47" description="1 while the tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="tire_force_total" valueReference="48" description="total tire force on the road, the static load (Ms + Mu) g plus tire_force; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s_wk" valueReference="49" description="ride comfort at the body: acc_s weighted by ISO 2631-1 Wk (the standard's analog filter, its 8 states x_wk1 to x_wk8 stepped exactly with the plant and starting at rest)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="x_wk1" valueReference="50" description="state 1 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk2" valueReference="51" description="state 2 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk3" valueReference="52" description="state 3 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk4" valueReference="53" description="state 4 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk5" valueReference="54" description="state 5 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk6" valueReference="55" description="state 6 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk7" valueReference="56" description="state 7 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="x_wk8" valueReference="57" description="state 8 of the Wk weighting of acc_s, driven by the position of the body" causality="local" variability="continuous" initial="calculated">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk1)" valueReference="58" description="time derivative of x_wk1" causality="local" variability="continuous" initial="calculated">
      <Real derivative="51"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk2)" valueReference="59" description="time derivative of x_wk2" causality="local" variability="continuous" initial="calculated">
      <Real derivative="52"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk3)" valueReference="60" description="time derivative of x_wk3" causality="local" variability="continuous" initial="calculated">
      <Real derivative="53"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk4)" valueReference="61" description="time derivative of x_wk4" causality="local" variability="continuous" initial="calculated">
      <Real derivative="54"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk5)" valueReference="62" description="time derivative of x_wk5" causality="local" variability="continuous" initial="calculated">
      <Real derivative="55"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk6)" valueReference="63" description="time derivative of x_wk6" causality="local" variability="continuous" initial="calculated">
      <Real derivative="56"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk7)" valueReference="64" description="time derivative of x_wk7" causality="local" variability="continuous" initial="calculated">
      <Real derivative="57"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_wk8)" valueReference="65" description="time derivative of x_wk8" causality="local" variability="continuous" initial="calculated">
      <Real derivative="58"/>
    </ScalarVariable>
    <ScalarVariable name="rms_acc_s_wk" valueReference="66" description="RMS of acc_s_wk since the start of the run (ride comfort): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="max_acc_s_wk" valueReference="67" description="largest |acc_s_wk| since the start of the run (ride comfort), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="rms_tire_force" valueReference="68" description="RMS of tire_force since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rms_susp_defl" valueReference="69" description="RMS of susp_defl since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="max_susp_defl" valueReference="70" description="largest |susp_defl| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="semi_active" valueReference="71" description="semi-active damper: its coefficient is the input Bs_cmd clamped to Bs_min..Bs_max and held over each step, instead of Bs (two_rate_damper off)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_min" valueReference="72" description="least coefficient of the semi-active damper (&gt;= 0: it can only dissipate)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_max" valueReference="73" description="largest coefficient of the semi-active damper" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="4000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_cmd" valueReference="74" description="The damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous">
      <Real unit="N.s/m" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_applied" valueReference="75" description="The damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="statistics" valueReference="76" description="keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="comfort_filter" valueReference="77" description="step the ISO 2631-1 Wk comfort weighting and its 8 states; off, they and the comfort figure stay 0 and a step skips them" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="13" dependencies="28"/>
      <Unknown index="14" dependencies="30"/>
      <Unknown index="15" dependencies="29"/>
      <Unknown index="16" dependencies="11 31"/>
      <Unknown index="17" dependencies="11 12 28 29 30 31 75"/>
      <Unknown index="18" dependencies="11 12 28 29 30 31 75"/>
      <Unknown index="19" dependencies="28 30"/>
      <Unknown index="20" dependencies="11 30"/>
      <Unknown index="21" dependencies="11 28 29 30 31 75"/>
      <Unknown index="22" dependencies="11 30 31"/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies="11 30 31"/>
      <Unknown index="50" dependencies="55 56 57 58"/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="76" dependencies="75"/>
    </Outputs>
    <Derivatives>
      <Unknown index="32" dependencies="29"/>
      <Unknown index="33" dependencies="11 12 28 29 30 31 75"/>
      <Unknown index="34" dependencies="11 31"/>
      <Unknown index="35" dependencies="11 12 28 29 30 31 75"/>
      <Unknown index="59" dependencies="29 52"/>
      <Unknown index="60" dependencies="29 51 52"/>
      <Unknown index="61" dependencies="29 54"/>
      <Unknown index="62" dependencies="29 51 52 53 54"/>
      <Unknown index="63" dependencies="56"/>
      <Unknown index="64" dependencies="53 55 56"/>
      <Unknown index="65" dependencies="58"/>
      <Unknown index="66" dependencies="55 56 57 58"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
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
      <Unknown index="76"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
