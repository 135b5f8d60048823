<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Road" guid="{449e4c1a-4c03-886d-94fb-7c547330b81a}" description="road profile source: paper 2's pulse train, bump, sine, sine sweep, ISO 8608 random road" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Road" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Road" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  <DefaultExperiment startTime="0.0" stopTime="4.0" stepSize="0.001"/>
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
    <ScalarVariable name="bump_start" valueReference="8" description="bump: time the tire reaches the bump" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="9" description="vehicle speed (bump and ISO 8608 road)" causality="parameter" variability="fixed" initial="exact">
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
    <ScalarVariable name="zr" valueReference="18" description="road displacement Z_r under the tire" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="zr_dot" valueReference="19" description="road velocity Z_r' (exact derivative of the profile)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="19"/>
      <Unknown index="20"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
