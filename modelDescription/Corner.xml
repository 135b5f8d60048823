<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Corner" guid="{8c132690-3c70-5885-b4ac-e51d2aac0418}" description="One suspension corner (Mu on tire Kt, Bt; spring Ks, damper Bs and actuator Fa to a mount moved from outside), to cut a vehicle at its suspension mount" generationTool="suspension-fmu 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Corner" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Corner" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="Mu" valueReference="0" description="unsprung mass M_u (wheel, tire, axle share)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="35.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ks" valueReference="1" description="suspension spring stiffness K_s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="16000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bs" valueReference="2" description="suspension damping coefficient B_s" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="Kt" valueReference="3" description="tire vertical stiffness K_t" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N/m" start="160000.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bt" valueReference="4" description="tire damping coefficient B_t" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_mount" valueReference="5" description="displacement of the body at the suspension mount" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v_mount" valueReference="6" description="velocity of the body at the suspension mount" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zr" valueReference="7" description="road displacement Z_r under the tire" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Fa" valueReference="8" description="actuator force F_a; + pushes the body up and the wheel down" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_mount" valueReference="9" description="force of the suspension on the body, + up: K_s (Z_u - z_mount) + B_s (Z_u' - v_mount) + F_a" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="zu" valueReference="10" description="unsprung-mass displacement Z_u" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vu" valueReference="11" description="unsprung-mass velocity Z_u'" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="acc_u" valueReference="12" description="unsprung-mass acceleration Z_u''" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="susp_defl" valueReference="13" description="suspension deflection z_mount - Z_u" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire_defl" valueReference="14" description="tire deflection Z_u - Z_r" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp_force" valueReference="15" description="suspension force on the body without F_a: K_s (Z_u - z_mount) + B_s (Z_u' - v_mount)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="tire_force" valueReference="16" description="dynamic tire force K_t (Z_r - Z_u) + B_t (Z_r' - Z_u')" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="start_in_equilibrium" valueReference="17" description="start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of at zero" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="x_zu" valueReference="18" description="state: unsprung-mass displacement zu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_vu" valueReference="19" description="state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_zu)" valueReference="20" description="time derivative of x_zu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="19"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_vu)" valueReference="21" description="time derivative of x_vu" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="20"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies="6 7 8 9 19 20"/>
      <Unknown index="11" dependencies="19"/>
      <Unknown index="12" dependencies="8 20"/>
      <Unknown index="13" dependencies="6 7 8 9 19 20"/>
      <Unknown index="14" dependencies="6 19"/>
      <Unknown index="15" dependencies="8 19"/>
      <Unknown index="16" dependencies="6 7 8 19 20"/>
      <Unknown index="17" dependencies="8 19 20"/>
    </Outputs>
    <Derivatives>
      <Unknown index="21" dependencies="8 20"/>
      <Unknown index="22" dependencies="6 7 8 9 19 20"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
