<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="VehicleRoad" instantiationToken="{1b5db8ac-ccce-837e-b893-c79e293417da}" description="road for four wheels: the rear wheels see the front track wheelbase/speed later; left and right identical, independent ISO 8608 tracks, or one-sided" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat">
  <ModelExchange modelIdentifier="VehicleRoad" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="VehicleRoad" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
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
  <DefaultExperiment startTime="0.0" stopTime="3.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="29" description="simulation time, the independent variable" causality="independent" variability="continuous"/>
    <Int32 name="profile" valueReference="0" description="road profile: 1 pulse train (paper 2), 2 bump, 3 sine, 4 sine sweep, 5 ISO 8608 random road" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="pulse_amplitude" valueReference="1" description="pulse train: height of the square command" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.01"/>
    <Float64 name="pulse_period" valueReference="2" description="pulse train: period of one cycle" causality="parameter" variability="fixed" initial="exact" unit="s" start="1.0"/>
    <Float64 name="pulse_width" valueReference="3" description="pulse train: pulse width in percent of the period (0..100)" causality="parameter" variability="fixed" initial="exact" start="50.0"/>
    <Float64 name="pulse_start" valueReference="4" description="pulse train: time of the first rising edge" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0"/>
    <Float64 name="pulse_time_constant" valueReference="5" description="pulse train: first-order lag of the actuator (paper 2's pneumatic cylinder); 0 = square wave" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.05"/>
    <Float64 name="bump_height" valueReference="6" description="bump: height of the (1 - cos) bump" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="bump_length" valueReference="7" description="bump: length along the road" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.5"/>
    <Float64 name="bump_start" valueReference="8" description="bump: time the front tires reach the bump" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.5"/>
    <Float64 name="speed" valueReference="9" description="vehicle speed: sets the rear wheels' delay wheelbase/speed, the bump's and the ISO 8608 road's time scale" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="10.0"/>
    <Float64 name="sine_amplitude" valueReference="10" description="sine: amplitude" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.02"/>
    <Float64 name="sine_frequency" valueReference="11" description="sine: frequency" causality="parameter" variability="fixed" initial="exact" unit="Hz" start="1.0"/>
    <Float64 name="sweep_amplitude" valueReference="12" description="sine sweep: amplitude" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.01"/>
    <Float64 name="sweep_f_start" valueReference="13" description="sine sweep: start frequency" causality="parameter" variability="fixed" initial="exact" unit="Hz" start="0.5"/>
    <Float64 name="sweep_f_end" valueReference="14" description="sine sweep: end frequency (held after the sweep)" causality="parameter" variability="fixed" initial="exact" unit="Hz" start="20.0"/>
    <Float64 name="sweep_duration" valueReference="15" description="sine sweep: duration of the linear sweep" causality="parameter" variability="fixed" initial="exact" unit="s" start="10.0"/>
    <Int32 name="iso_class" valueReference="16" description="ISO 8608 road class: 1..8 = A..H" causality="parameter" variability="fixed" initial="exact" start="3"/>
    <Int32 name="iso_seed" valueReference="17" description="ISO 8608 road: seed of the random phases" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Float64 name="wheelbase" valueReference="18" description="distance from the front to the rear axle (a + b of FullCar)" causality="parameter" variability="fixed" initial="exact" unit="m" start="2.6"/>
    <Int32 name="right_track" valueReference="19" description="right wheels' track: 1 the same as the left, 2 an independent ISO 8608 track (profile 5, seed iso_seed_right), 3 flat (a one-sided road)" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Int32 name="iso_seed_right" valueReference="20" description="ISO 8608 road: seed of the right track's random phases when right_track = 2" causality="parameter" variability="fixed" initial="exact" start="2"/>
    <Float64 name="zr_fl" valueReference="21" description="road displacement under the front left tire" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zr_fr" valueReference="22" description="road displacement under the front right tire" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zr_rl" valueReference="23" description="road displacement under the rear left tire: zr_fl wheelbase/speed earlier" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zr_rr" valueReference="24" description="road displacement under the rear right tire: zr_fr wheelbase/speed earlier" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="zr_dot_fl" valueReference="25" description="road velocity under the front left tire (exact derivative of zr_fl)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="zr_dot_fr" valueReference="26" description="road velocity under the front right tire (exact derivative of zr_fr)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="zr_dot_rl" valueReference="27" description="road velocity under the rear left tire (exact derivative of zr_rl)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="zr_dot_rr" valueReference="28" description="road velocity under the rear right tire (exact derivative of zr_rr)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
  </ModelStructure>
</fmiModelDescription>
