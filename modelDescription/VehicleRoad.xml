<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="VehicleRoad" guid="{1b5db8ac-ccce-837e-b893-c79e293417da}" description="road for four wheels: the rear wheels see the front track wheelbase/speed later; left and right identical, independent ISO 8608 tracks, or one-sided" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="VehicleRoad" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="VehicleRoad" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="profile" valueReference="0" description="road profile: 1 pulse train (paper 2), 2 bump, 3 sine, 4 sine sweep, 5 ISO 8608 random road" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="pulse_amplitude" valueReference="1" description="pulse train: height of the square command" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="pulse_period" valueReference="2" description="pulse train: period of one cycle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="pulse_width" valueReference="3" description="pulse train: pulse width in percent of the period (0..100)" causality="parameter" variability="fixed" initial="exact">
      <Real start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="pulse_start" valueReference="4" description="pulse train: time of the first rising edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="pulse_time_constant" valueReference="5" description="pulse train: first-order lag of the actuator (paper 2's pneumatic cylinder); 0 = square wave" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="bump_height" valueReference="6" description="bump: height of the (1 - cos) bump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="bump_length" valueReference="7" description="bump: length along the road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="bump_start" valueReference="8" description="bump: time the front tires reach the bump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="9" description="vehicle speed: sets the rear wheels' delay wheelbase/speed, the bump's and the ISO 8608 road's time scale" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="sine_amplitude" valueReference="10" description="sine: amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="sine_frequency" valueReference="11" description="sine: frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_amplitude" valueReference="12" description="sine sweep: amplitude" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_f_start" valueReference="13" description="sine sweep: start frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_f_end" valueReference="14" description="sine sweep: end frequency (held after the sweep)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="sweep_duration" valueReference="15" description="sine sweep: duration of the linear sweep" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="iso_class" valueReference="16" description="ISO 8608 road class: 1..8 = A..H" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3"/>
    </ScalarVariable>
    <ScalarVariable name="iso_seed" valueReference="17" description="ISO 8608 road: seed of the random phases" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wheelbase" valueReference="18" description="distance from the front to the rear axle (a + b of FullCar)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="2.6"/>
    </ScalarVariable>
    <ScalarVariable name="right_track" valueReference="19" description="right wheels' track: 1 the same as the left, 2 an independent ISO 8608 track (profile 5, seed iso_seed_right), 3 flat (a one-sided road)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="iso_seed_right" valueReference="20" description="ISO 8608 road: seed of the right track's random phases when right_track = 2" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="zr_fl" valueReference="21" description="road displacement under the front left tire" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="zr_fr" valueReference="22" description="road displacement under the front right tire" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="zr_rl" valueReference="23" description="road displacement under the rear left tire: zr_fl wheelbase/speed earlier" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="zr_rr" valueReference="24" description="road displacement under the rear right tire: zr_fr wheelbase/speed earlier" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="zr_dot_fl" valueReference="25" description="road velocity under the front left tire (exact derivative of zr_fl)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="zr_dot_fr" valueReference="26" description="road velocity under the front right tire (exact derivative of zr_fr)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="zr_dot_rl" valueReference="27" description="road velocity under the rear left tire (exact derivative of zr_rl)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="zr_dot_rr" valueReference="28" description="road velocity under the rear right tire (exact derivative of zr_rr)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
