<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="InductionMotor" instantiationToken="{3c9a5e21-8f4b-4d7c-a2e6-5b1d0f9c8a03}" description="Squirrel-cage induction motor on a stiff grid: fifth-order dq model with rotor inertia" generationTool="gearfmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="InductionMotor" needsCompletedIntegratorStep="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <CoSimulation modelIdentifier="InductionMotor" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="true" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="Ohm"><BaseUnit kg="1" m="2" s="-3" A="-2"/></Unit>
    <Unit name="H"><BaseUnit kg="1" m="2" s="-2" A="-2"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="A"><BaseUnit A="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="Wb"><BaseUnit kg="1" m="2" s="-2" A="-1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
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
    <Float64 name="time" valueReference="39" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="flange.tau" valueReference="0" description="torque the outside (load) applies to the rotor" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="voltageScale" valueReference="1" description="supply voltage / V_rated (soft starter), &gt;= 0" causality="input" variability="continuous" unit="1" min="0.0" max="100.0" start="1.0"/>
    <Float64 name="frequencyScale" valueReference="2" description="supply frequency / f_rated (VFD), &gt; 0" causality="input" variability="continuous" unit="1" min="1e-6" max="100.0" start="1.0"/>
    <Float64 name="flange.phi" valueReference="3" description="rotor angle" causality="output" variability="continuous" intermediateUpdate="true" unit="rad"/>
    <Float64 name="flange.w" valueReference="4" description="rotor speed" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s"/>
    <Float64 name="flange.a" valueReference="5" description="rotor acceleration" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="tau_el" valueReference="6" description="air-gap (electromagnetic) torque" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="i_s" valueReference="7" description="stator current amplitude (peak phase current)" causality="output" variability="continuous" intermediateUpdate="true" unit="A"/>
    <Float64 name="slip" valueReference="8" description="(w_sync - w)/w_sync" causality="output" variability="continuous" intermediateUpdate="true" unit="1"/>
    <Float64 name="Rs" valueReference="9" description="stator resistance" causality="parameter" variability="fixed" initial="exact" unit="Ohm" min="1e-9" max="1000000.0" start="0.262"/>
    <Float64 name="Rr" valueReference="10" description="rotor resistance referred to the stator" causality="parameter" variability="fixed" initial="exact" unit="Ohm" min="1e-9" max="1000000.0" start="0.187"/>
    <Float64 name="Ls_sigma" valueReference="11" description="stator leakage inductance" causality="parameter" variability="fixed" initial="exact" unit="H" min="1e-9" max="1000.0" start="0.0031990143561470966"/>
    <Float64 name="Lr_sigma" valueReference="12" description="rotor leakage inductance referred to the stator" causality="parameter" variability="fixed" initial="exact" unit="H" min="1e-9" max="1000.0" start="0.0031990143561470966"/>
    <Float64 name="Lm" valueReference="13" description="magnetizing inductance" causality="parameter" variability="fixed" initial="exact" unit="H" min="1e-9" max="1000.0" start="0.14329250043040312"/>
    <Int32 name="polePairs" valueReference="14" description="pole pairs" causality="parameter" variability="fixed" initial="exact" min="1" max="64" start="2"/>
    <Float64 name="V_rated" valueReference="15" description="rated line-to-line voltage (RMS)" causality="parameter" variability="fixed" initial="exact" unit="V" min="0.001" max="10000000.0" start="2300.0"/>
    <Float64 name="f_rated" valueReference="16" description="rated supply frequency" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.001" max="100000.0" start="60.0"/>
    <Float64 name="J" valueReference="17" description="rotor inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="11.06"/>
    <Float64 name="phi_start" valueReference="18" description="initial rotor angle" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="w_start" valueReference="19" description="initial rotor speed (fluxes start at 0: switching on)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="rtol" valueReference="20" description="solver relative tolerance" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-14" max="0.1" start="1e-8"/>
    <Float64 name="maxStep" valueReference="21" description="largest internal solver step" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-12" max="1000.0" start="0.001"/>
    <Enumeration name="flange.coupling" valueReference="22" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque)" causality="parameter" variability="fixed" initial="exact" declaredType="Coupling" start="1"/>
    <Float64 name="flange.c" valueReference="23" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="flange.c_rate" valueReference="24" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous" unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    <Float64 name="flange.Zc" valueReference="25" description="TLM: characteristic impedance of the line" causality="input" variability="continuous" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="flange.tau_line" valueReference="26" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="state.psi_qs" valueReference="27" description="stator flux linkage, q axis (synchronous frame)" causality="local" variability="continuous" initial="calculated" unit="Wb" nominal="10.0"/>
    <Float64 name="state.psi_ds" valueReference="28" description="stator flux linkage, d axis" causality="local" variability="continuous" initial="calculated" unit="Wb" nominal="10.0"/>
    <Float64 name="state.psi_qr" valueReference="29" description="rotor flux linkage, q axis" causality="local" variability="continuous" initial="calculated" unit="Wb" nominal="10.0"/>
    <Float64 name="state.psi_dr" valueReference="30" description="rotor flux linkage, d axis" causality="local" variability="continuous" initial="calculated" unit="Wb" nominal="10.0"/>
    <Float64 name="state.w" valueReference="31" description="rotor speed" causality="local" variability="continuous" initial="calculated" unit="rad/s" nominal="100.0"/>
    <Float64 name="state.phi" valueReference="32" description="rotor angle" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="der(state.psi_qs)" valueReference="33" description="time derivative of state.psi_qs" causality="local" variability="continuous" initial="calculated" unit="V" derivative="27"/>
    <Float64 name="der(state.psi_ds)" valueReference="34" description="time derivative of state.psi_ds" causality="local" variability="continuous" initial="calculated" unit="V" derivative="28"/>
    <Float64 name="der(state.psi_qr)" valueReference="35" description="time derivative of state.psi_qr" causality="local" variability="continuous" initial="calculated" unit="V" derivative="29"/>
    <Float64 name="der(state.psi_dr)" valueReference="36" description="time derivative of state.psi_dr" causality="local" variability="continuous" initial="calculated" unit="V" derivative="30"/>
    <Float64 name="der(state.w)" valueReference="37" description="time derivative of state.w" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="31"/>
    <Float64 name="der(state.phi)" valueReference="38" description="time derivative of state.phi" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="32"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies="32" dependenciesKind="dependent"/>
    <Output valueReference="4" dependencies="31" dependenciesKind="dependent"/>
    <Output valueReference="5" dependencies="0 23 25 27 28 29 30" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="6" dependencies="27 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="7" dependencies="27 28 29 30" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="8" dependencies="2 31" dependenciesKind="dependent dependent"/>
    <Output valueReference="26" dependencies="0 23 25" dependenciesKind="dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="33" dependencies="1 2 27 28 29"/>
    <ContinuousStateDerivative valueReference="34" dependencies="2 27 28 30"/>
    <ContinuousStateDerivative valueReference="35" dependencies="2 27 29 30 31"/>
    <ContinuousStateDerivative valueReference="36" dependencies="2 28 29 30 31"/>
    <ContinuousStateDerivative valueReference="37" dependencies="0 27 28 29 30"/>
    <ContinuousStateDerivative valueReference="38" dependencies="31"/>
    <InitialUnknown valueReference="3" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="4" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="5" dependencies="0 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25"/>
    <InitialUnknown valueReference="6" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="7" dependencies="9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="8" dependencies="2 9 10 11 12 13 14 15 16 17 18 19 20 21 22"/>
    <InitialUnknown valueReference="26" dependencies="0 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 25"/>
    <InitialUnknown valueReference="27" dependencies=""/>
    <InitialUnknown valueReference="28" dependencies=""/>
    <InitialUnknown valueReference="29" dependencies=""/>
    <InitialUnknown valueReference="30" dependencies=""/>
    <InitialUnknown valueReference="31" dependencies="19 22"/>
    <InitialUnknown valueReference="32" dependencies="18 22"/>
    <InitialUnknown valueReference="33" dependencies="1 15 22"/>
    <InitialUnknown valueReference="34" dependencies=""/>
    <InitialUnknown valueReference="35" dependencies=""/>
    <InitialUnknown valueReference="36" dependencies=""/>
    <InitialUnknown valueReference="37" dependencies="0 17 22"/>
    <InitialUnknown valueReference="38" dependencies="19 22"/>
  </ModelStructure>
</fmiModelDescription>
