<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Load" instantiationToken="{9e2b7c44-1d6f-4a3e-b8c5-7f0a2d1e6b04}" description="Driven machine: rotor inertia with a constant, ramp, fan/pump or tabulated load torque" generationTool="gearfmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Load" needsCompletedIntegratorStep="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <CoSimulation modelIdentifier="Load" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="true" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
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
  <TypeDefinitions>
    <EnumerationType name="Law">
      <Item name="constant" value="1" description="constant tau0"/>
      <Item name="ramp" value="2" description="ramp to the plateau tau0 at t_ramp"/>
      <Item name="fan_pump" value="3" description="fan/pump -c_fan*w*|w|"/>
      <Item name="table" value="4" description="table over time from table.file"/>
    </EnumerationType>
    <EnumerationType name="Coupling">
      <Item name="torque" value="1" description="torque: the input &lt;flange&gt;.tau"/>
      <Item name="TLM" value="2" description="TLM: tau = &lt;flange&gt;.c + &lt;flange&gt;.c_rate*(t - t_step) - &lt;flange&gt;.Zc*w from the transmission-line inputs"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="contact changes, stiffness switches, state-machine transitions"/>
    <Category name="logStatusWarning" description="messages returned with fmi3Warning"/>
    <Category name="logStatusError" description="messages returned with fmi3Error or fmi3Fatal"/>
    <Category name="logAll" description="every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.1" stepSize="0.0001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="25" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="flange.tau" valueReference="0" description="torque the outside (drive shaft) applies to the load rotor" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="tau_ext" valueReference="1" description="extra torque on the rotor, added to the law" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="flange.phi" valueReference="2" description="rotor angle" causality="output" variability="continuous" intermediateUpdate="true" unit="rad"/>
    <Float64 name="flange.w" valueReference="3" description="rotor speed" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s"/>
    <Float64 name="flange.a" valueReference="4" description="rotor acceleration" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="tau_load" valueReference="5" description="torque of the load law plus tau_ext on the rotor" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Enumeration name="law" valueReference="6" description="load torque law" causality="parameter" variability="fixed" initial="exact" declaredType="Law" start="2"/>
    <Float64 name="tau0" valueReference="7" description="constant torque (law 1), plateau (law 2)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="-140000.0"/>
    <Float64 name="t_ramp" valueReference="8" description="time at which the ramp reaches tau0 (law 2)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10000000000.0" start="0.5"/>
    <Float64 name="c_fan" valueReference="9" description="fan/pump coefficient (law 3)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2/rad2" min="0.0" max="1000000000.0" start="1.0"/>
    <String name="table.file" valueReference="10" description="CSV file of rows &apos;time, torque&apos; over the simulation time (law 4): a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="J" valueReference="11" description="rotor inertia of the driven machine" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="500.0"/>
    <Float64 name="phi_start" valueReference="12" description="initial angle" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="w_start" valueReference="13" description="initial speed" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="rtol" valueReference="14" description="solver relative tolerance" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-14" max="0.1" start="1e-8"/>
    <Float64 name="maxStep" valueReference="15" description="largest internal solver step" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-12" max="1000.0" start="0.001"/>
    <Enumeration name="flange.coupling" valueReference="16" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque)" causality="parameter" variability="fixed" initial="exact" declaredType="Coupling" start="1"/>
    <Float64 name="flange.c" valueReference="17" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="flange.c_rate" valueReference="18" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous" unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    <Float64 name="flange.Zc" valueReference="19" description="TLM: characteristic impedance of the line" causality="input" variability="continuous" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="flange.tau_line" valueReference="20" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="state.phi" valueReference="21" description="rotor angle" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="state.w" valueReference="22" description="rotor speed" causality="local" variability="continuous" initial="calculated" unit="rad/s" nominal="100.0"/>
    <Float64 name="der(state.phi)" valueReference="23" description="time derivative of state.phi" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="21"/>
    <Float64 name="der(state.w)" valueReference="24" description="time derivative of state.w" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="22"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="2" dependencies="21" dependenciesKind="dependent"/>
    <Output valueReference="3" dependencies="22" dependenciesKind="dependent"/>
    <Output valueReference="4" dependencies="0 1 17 19 22" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <Output valueReference="5" dependencies="1 22" dependenciesKind="dependent dependent"/>
    <Output valueReference="20" dependencies="0 17 19" dependenciesKind="dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="23" dependencies="22"/>
    <ContinuousStateDerivative valueReference="24" dependencies="0 1 22"/>
    <InitialUnknown valueReference="2" dependencies="6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="3" dependencies="6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="4" dependencies="0 1 6 7 8 9 10 11 12 13 14 15 16 17 19"/>
    <InitialUnknown valueReference="5" dependencies="1 6 7 8 9 10 11 12 13 14 15 16"/>
    <InitialUnknown valueReference="20" dependencies="0 6 7 8 9 10 11 12 13 14 15 16 17 19"/>
    <InitialUnknown valueReference="21" dependencies="12 16"/>
    <InitialUnknown valueReference="22" dependencies="13 16"/>
    <InitialUnknown valueReference="23" dependencies="13 16"/>
    <InitialUnknown valueReference="24" dependencies="0 1 6 7 9 10 11 13 16"/>
  </ModelStructure>
</fmiModelDescription>
