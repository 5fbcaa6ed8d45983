<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Load" guid="{9e2b7c44-1d6f-4a3e-b8c5-7f0a2d1e6b04}" description="Driven machine: rotor inertia with a constant, ramp, fan/pump or tabulated load torque" generationTool="gearfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Load" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Load" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m.s2/rad2"><BaseUnit kg="1" m="2" rad="-2"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="contact changes, stiffness switches, state-machine transitions"/>
    <Category name="logStatusWarning" description="messages returned with fmi2Warning"/>
    <Category name="logStatusError" description="messages returned with fmi2Error or fmi2Fatal"/>
    <Category name="logAll" description="every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.1" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="flange.tau" valueReference="0" description="torque the outside (drive shaft) applies to the load rotor" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="tau_ext" valueReference="1" description="extra torque on the rotor, added to the law" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="flange.phi" valueReference="2" description="rotor angle" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="flange.w" valueReference="3" description="rotor speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="flange.a" valueReference="4" description="rotor acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="tau_load" valueReference="5" description="torque of the load law plus tau_ext on the rotor" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="law" valueReference="6" description="load torque law: 1 constant tau0, 2 ramp to the plateau tau0 at t_ramp, 3 fan/pump -c_fan*w*|w|, 4 table over time from table.file" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="tau0" valueReference="7" description="constant torque (law 1), plateau (law 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="-140000.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="t_ramp" valueReference="8" description="time at which the ramp reaches tau0 (law 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10000000000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="c_fan" valueReference="9" description="fan/pump coefficient (law 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" max="1000000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="table.file" valueReference="10" description="CSV file of rows &apos;time, torque&apos; over the simulation time (law 4): a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="J" valueReference="11" description="rotor inertia of the driven machine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="500.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="phi_start" valueReference="12" description="initial angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="w_start" valueReference="13" description="initial speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="rtol" valueReference="14" description="solver relative tolerance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-14" max="0.1" start="1e-8"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="maxStep" valueReference="15" description="largest internal solver step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-12" max="1000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="flange.coupling" valueReference="16" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque): 1 torque: the input &lt;flange&gt;.tau, 2 TLM: tau = &lt;flange&gt;.c + &lt;flange&gt;.c_rate*(t - t_step) - &lt;flange&gt;.Zc*w from the transmission-line inputs" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="flange.c" valueReference="17" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="flange.c_rate" valueReference="18" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous">
      <Real unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="flange.Zc" valueReference="19" description="TLM: characteristic impedance of the line" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="flange.tau_line" valueReference="20" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="state.phi" valueReference="21" description="rotor angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="state.w" valueReference="22" description="rotor speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="100.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="der(state.phi)" valueReference="23" description="time derivative of state.phi" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="22"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="der(state.w)" valueReference="24" description="time derivative of state.w" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="23"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="4" dependencies="23" dependenciesKind="dependent"/>
      <Unknown index="5" dependencies="1 2 18 20 23" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="2 23" dependenciesKind="dependent dependent"/>
      <Unknown index="21" dependencies="1 18 20" dependenciesKind="dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="24" dependencies="23"/>
      <Unknown index="25" dependencies="1 2 23"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3" dependencies="7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="4" dependencies="7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="5" dependencies="1 2 7 8 9 10 11 12 13 14 15 16 17 18 20"/>
      <Unknown index="6" dependencies="2 7 8 9 10 11 12 13 14 15 16 17"/>
      <Unknown index="21" dependencies="1 7 8 9 10 11 12 13 14 15 16 17 18 20"/>
      <Unknown index="22" dependencies="13 17"/>
      <Unknown index="23" dependencies="14 17"/>
      <Unknown index="24" dependencies="14 17"/>
      <Unknown index="25" dependencies="1 2 7 8 10 11 12 14 17"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
