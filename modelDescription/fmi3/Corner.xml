<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Corner" instantiationToken="{fdada8b0-7c3d-807e-b751-d1f4aa6c6aec}" description="One suspension corner (Mu on tire Kt, Bt; spring Ks, damper Bs and actuator Fa to a mount moved from outside), to cut a vehicle at its suspension mount" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="Corner" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="true"/>
  <CoSimulation modelIdentifier="Corner" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64 name="time" valueReference="43" description="simulation time, the independent variable" causality="independent" variability="continuous"/>
    <Float64 name="Mu" valueReference="0" description="unsprung mass M_u (wheel, tire, axle share)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="35.0"/>
    <Float64 name="Ks" valueReference="1" description="suspension spring stiffness K_s" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="16000.0"/>
    <Float64 name="Bs" valueReference="2" description="suspension damping coefficient B_s" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="1500.0"/>
    <Float64 name="Kt" valueReference="3" description="tire vertical stiffness K_t" causality="parameter" variability="tunable" initial="exact" unit="N/m" start="160000.0"/>
    <Float64 name="Bt" valueReference="4" description="tire damping coefficient B_t" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="0.0"/>
    <Float64 name="z_mount" valueReference="5" description="displacement of the body at the suspension mount" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="v_mount" valueReference="6" description="velocity of the body at the suspension mount" causality="input" variability="continuous" unit="m/s" start="0.0"/>
    <Float64 name="zr" valueReference="7" description="road displacement Z_r under the tire" causality="input" variability="continuous" unit="m" start="0.0"/>
    <Float64 name="Fa" valueReference="8" description="actuator force F_a; + pushes the body up and the wheel down" causality="input" variability="continuous" unit="N" start="0.0"/>
    <Float64 name="F_mount" valueReference="9" description="force of the suspension on the body, + up: K_s (Z_u - z_mount) + B_s (Z_u' - v_mount) + F_a" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="zu" valueReference="10" description="unsprung-mass displacement Z_u" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="vu" valueReference="11" description="unsprung-mass velocity Z_u'" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="acc_u" valueReference="12" description="unsprung-mass acceleration Z_u''" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="susp_defl" valueReference="13" description="suspension deflection z_mount - Z_u" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="tire_defl" valueReference="14" description="tire deflection Z_u - Z_r" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="susp_force" valueReference="15" description="suspension force on the body without F_a: K_s (Z_u - z_mount) + B_s (Z_u' - v_mount)" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="tire_force" valueReference="16" description="dynamic tire force K_t (Z_r - Z_u) + B_t (Z_r' - Z_u')" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Boolean name="start_in_equilibrium" valueReference="17" description="start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of at zero" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="x_zu" valueReference="18" description="state: unsprung-mass displacement zu" causality="local" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="x_vu" valueReference="19" description="state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)" causality="local" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="der(x_zu)" valueReference="20" description="time derivative of x_zu" causality="local" variability="continuous" initial="calculated" unit="m/s" derivative="18"/>
    <Float64 name="der(x_vu)" valueReference="21" description="time derivative of x_vu" causality="local" variability="continuous" initial="calculated" unit="m/s2" derivative="19"/>
    <Boolean name="tire_lift_off" valueReference="22" description="the tire can push but not pull: the wheel leaves the road when the tire's total force, the static load body_load + Mu g plus tire_force, would pull, and lands when it comes back down" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="gravity" valueReference="23" description="gravitational acceleration g, for the wheel's own weight Mu g on the tire" causality="parameter" variability="fixed" initial="exact" unit="m/s2" start="9.81"/>
    <Float64 name="body_load" valueReference="24" description="the static force the mount carries: the corner's share of the body's weight (Ms g for a quarter car's body); the tire's static load is body_load + Mu g" causality="parameter" variability="fixed" initial="exact" unit="N" start="2452.5"/>
    <Boolean name="two_rate_damper" valueReference="25" description="the damper has rate Bs in compression and Bs_rebound in rebound (extension)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="Bs_rebound" valueReference="26" description="damping coefficient in rebound, with two_rate_damper" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="3000.0"/>
    <Boolean name="end_stops" valueReference="27" description="elastic bump and rebound stops beyond the clearances" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="bump_clearance" valueReference="28" description="compression Z_u - z_mount from static equilibrium to the bump stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="rebound_clearance" valueReference="29" description="extension z_mount - Z_u from static equilibrium to the rebound stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="K_stop" valueReference="30" description="stiffness of each stop, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="200000.0"/>
    <Float64 name="B_stop" valueReference="31" description="damping of each stop while it is engaged, with end_stops" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="500.0"/>
    <Float64 name="contact" valueReference="32" description="1 while the tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="tire_force_total" valueReference="33" description="total tire force on the road, the static load body_load + Mu g plus tire_force; with tire_lift_off never below zero" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rms_tire_force" valueReference="34" description="RMS of tire_force since the start of the run (road holding): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="rms_susp_defl" valueReference="35" description="RMS of susp_defl since the start of the run (suspension travel): the integral of its square is exact over every step, so it does not depend on the step size; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="max_susp_defl" valueReference="36" description="largest |susp_defl| since the start of the run (rattle space), located exactly within each step; 0 before the first step" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Boolean name="semi_active" valueReference="37" description="semi-active damper: its coefficient is the input Bs_cmd clamped to Bs_min..Bs_max and held over each step, instead of Bs (two_rate_damper off)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="Bs_min" valueReference="38" description="least coefficient of the semi-active damper (&gt;= 0: it can only dissipate)" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="300.0"/>
    <Float64 name="Bs_max" valueReference="39" description="largest coefficient of the semi-active damper" causality="parameter" variability="tunable" initial="exact" unit="N.s/m" start="4000.0"/>
    <Float64 name="Bs_cmd" valueReference="40" description="The damping command, with semi_active: below Bs_min gives Bs_min, above Bs_max gives Bs_max" causality="input" variability="continuous" unit="N.s/m" start="1500.0"/>
    <Float64 name="Bs_applied" valueReference="41" description="The damping coefficient in force: the parameter, or with semi_active the clamped Bs_cmd" causality="output" variability="continuous" initial="calculated" unit="N.s/m"/>
    <Boolean name="statistics" valueReference="42" description="keep the running statistics rms_* and max_* (each step adds its exact share); off, they stay 0 and a step skips their work" causality="parameter" variability="fixed" initial="exact" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="9" dependencies="5 6 7 8 18 19 40"/>
    <Output valueReference="10" dependencies="18"/>
    <Output valueReference="11" dependencies="7 19"/>
    <Output valueReference="12" dependencies="5 6 7 8 18 19 40"/>
    <Output valueReference="13" dependencies="5 18"/>
    <Output valueReference="14" dependencies="7 18"/>
    <Output valueReference="15" dependencies="5 6 7 18 19 40"/>
    <Output valueReference="16" dependencies="7 18 19"/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies="7 18 19"/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="41" dependencies="40"/>
    <ContinuousStateDerivative valueReference="20" dependencies="7 19"/>
    <ContinuousStateDerivative valueReference="21" dependencies="5 6 7 8 18 19 40"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="41"/>
  </ModelStructure>
</fmiModelDescription>
