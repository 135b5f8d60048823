<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Controller" guid="{2cc0cf64-b5e1-8d70-b1f9-3ec367d1c79a}" description="sampled semi-active and active suspension controller for one corner: skyhook, groundhook, hybrid, ADD, LQR state feedback" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Controller" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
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
    <Unit name="s">
      <BaseUnit s="1"/>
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
    <ScalarVariable name="law" valueReference="0" description="control law: 0 passive (c_passive), 1 skyhook on/off, 2 skyhook continuous (clipped), 3 groundhook on/off, 4 hybrid skyhook-groundhook, 5 acceleration-driven damping (ADD), 6 ideal skyhook force Fa = -c_sky vs (active), 7 linear state feedback Fa = -K x (active; gains from suspension analyze --lqr)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="sample_time" valueReference="1" description="sample time T: the inputs are read at the first communication point at or after t0 + k T, and the outputs from them are held from the end of that step to the next sample" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="c_passive" valueReference="2" description="damping command of the passive law, and the command the active laws give (for a semi-active plant)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="c_min" valueReference="3" description="least damping command of the semi-active laws: set it to the damper's Bs_min" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="c_max" valueReference="4" description="largest damping command of the semi-active laws: set it to the damper's Bs_max" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="4000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c_sky" valueReference="5" description="skyhook damping c_sky: the continuous skyhook follows the force c_sky vs, the ideal skyhook is Fa = -c_sky vs" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="G_hybrid" valueReference="6" description="hybrid law: the gain G of the force G (alpha s_sky + (1 - alpha) s_gnd)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2500.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="7" description="hybrid law: the weighting, 1 skyhook only, 0 groundhook only" causality="parameter" variability="tunable" initial="exact">
      <Real start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="K_susp_defl" valueReference="8" description="state feedback gain on susp_defl in Fa = -(K_susp_defl susp_defl + K_vs vs + K_tire_defl tire_defl + K_vu vu); the defaults are suspension analyze --lqr for the default QuarterCar and weights" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="8995.389955961757"/>
    </ScalarVariable>
    <ScalarVariable name="K_vs" valueReference="9" description="state feedback gain on vs" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2135.5747073697294"/>
    </ScalarVariable>
    <ScalarVariable name="K_tire_defl" valueReference="10" description="state feedback gain on tire_defl" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="-9259.947297086777"/>
    </ScalarVariable>
    <ScalarVariable name="K_vu" valueReference="11" description="state feedback gain on vu" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="382.9861943717709"/>
    </ScalarVariable>
    <ScalarVariable name="vs" valueReference="12" description="body velocity at the damper's mount (QuarterCar vs, HalfCar vs_f or vs_r, FullCar vs_fl ...)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vu" valueReference="13" description="wheel velocity at the corner (vu, vu_f, vu_fl ...)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="acc_s" valueReference="14" description="body acceleration at the damper's mount (acc_s, acc_s_f, acc_s_fl ...), for ADD" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl" valueReference="15" description="suspension deflection, body minus wheel, for state feedback" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire_defl" valueReference="16" description="tire deflection, wheel minus road, for state feedback" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs_cmd" valueReference="17" description="damping command for the plant's Bs_cmd (c_passive before the first sample and for the active laws)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="Fa" valueReference="18" description="actuator force for the plant's Fa, + pushes the body up (0 before the first sample and for the semi-active laws)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18"/>
      <Unknown index="19"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
