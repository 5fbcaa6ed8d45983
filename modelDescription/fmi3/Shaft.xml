<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Shaft" instantiationToken="{7d4e1f60-2b3a-4c8d-9e5f-1a2b3c4d5e02}" description="Torsional shaft: massless spring-damper or distributed elastic shaft by the wave (d&apos;Alembert) method" generationTool="gearfmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Shaft" needsCompletedIntegratorStep="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <CoSimulation modelIdentifier="Shaft" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="true" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="ShaftModel">
      <Item name="massless" value="1" description="massless spring-damper"/>
      <Item name="wave" value="2" description="wave method"/>
    </EnumerationType>
    <EnumerationType name="Coupling">
      <Item name="torque" value="1" description="torque: outputs flange_a.tau, flange_b.tau"/>
      <Item name="TLM" value="2" description="TLM: outputs the waves, their slopes and the impedances flange_x.c, flange_x.c_rate, flange_x.Zc for TLM flanges"/>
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
    <Float64 name="time" valueReference="33" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="flange_a.phi" valueReference="0" description="angle of end a" causality="input" variability="continuous" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="flange_a.w" valueReference="1" description="speed of end a" causality="input" variability="continuous" unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="flange_b.phi" valueReference="2" description="angle of end b" causality="input" variability="continuous" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="flange_b.w" valueReference="3" description="speed of end b" causality="input" variability="continuous" unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="flange_a.tau" valueReference="4" description="torque the shaft applies at end a" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="flange_b.tau" valueReference="5" description="torque the shaft applies at end b" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="twist" valueReference="6" description="phi_b - phi_a" causality="output" variability="continuous" intermediateUpdate="true" unit="rad"/>
    <Float64 name="tau_mid" valueReference="7" description="internal torque at mid-length" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="energy.stored" valueReference="8" description="strain (+ kinetic, model 2) energy of the shaft" causality="output" variability="continuous" intermediateUpdate="true" unit="J"/>
    <Float64 name="energy.dissipated" valueReference="9" description="energy dissipated by the damping d" causality="output" variability="continuous" intermediateUpdate="true" unit="J"/>
    <Float64 name="energy.input" valueReference="10" description="work done on the shaft at its ends" causality="output" variability="continuous" intermediateUpdate="true" unit="J"/>
    <Enumeration name="shaftModel" valueReference="11" description="shaft model" causality="parameter" variability="fixed" initial="exact" declaredType="ShaftModel" start="1"/>
    <Float64 name="c" valueReference="12" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    <Float64 name="d" valueReference="13" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="G" valueReference="14" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    <Float64 name="rho" valueReference="15" description="density (model 2)" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    <Float64 name="length" valueReference="16" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0001" max="10000.0" start="1.0"/>
    <Float64 name="d_outer" valueReference="17" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-5" max="100.0" start="0.1"/>
    <Float64 name="d_inner" valueReference="18" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="0.0"/>
    <Int32 name="waveCells" valueReference="19" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact" min="0" max="100000" start="0"/>
    <Enumeration name="coupling" valueReference="20" description="coupling to the flanges at the ends" causality="parameter" variability="fixed" initial="exact" declaredType="Coupling" start="1"/>
    <Float64 name="tlmDelay" valueReference="21" description="TLM with shaftModel 1: delay T of the TLM spring (impedance c*T, parasitic inertia c*T^2), at least twice the first communication step; 0: exactly that" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10000000000.0" start="0.0"/>
    <Float64 name="flange_a.c" valueReference="22" description="TLM: wave arriving at end a at the start of the coming communication step (the flange applies c + c_rate*(t - t_step) - Zc*w)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="flange_a.c_rate" valueReference="23" description="TLM: slope over the coming communication step of the wave arriving at end a" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m/s"/>
    <Float64 name="flange_a.Zc" valueReference="24" description="TLM: impedance at end a (line impedance + d)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m.s/rad"/>
    <Float64 name="flange_b.c" valueReference="25" description="TLM: wave arriving at end b at the start of the coming communication step" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="flange_b.c_rate" valueReference="26" description="TLM: slope of the wave arriving at end b" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m/s"/>
    <Float64 name="flange_b.Zc" valueReference="27" description="TLM: impedance at end b" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m.s/rad"/>
    <Boolean name="tlmSlope" valueReference="28" description="TLM: exchange the waves with their slopes (connect flange_x.c_rate to the flanges&apos; c_rate: second order, higher without damper); false: held at their means over each step (c and Zc only: second order without damper, first with)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="state.E_input" valueReference="29" description="work done on the shaft by its ends (energy.input)" causality="local" variability="continuous" initial="calculated" unit="J" nominal="1000.0"/>
    <Float64 name="state.E_dissipated" valueReference="30" description="energy dissipated by the damper d (energy.dissipated)" causality="local" variability="continuous" initial="calculated" unit="J" nominal="1000.0"/>
    <Float64 name="der(state.E_input)" valueReference="31" description="time derivative of state.E_input" causality="local" variability="continuous" initial="calculated" unit="W" derivative="29"/>
    <Float64 name="der(state.E_dissipated)" valueReference="32" description="time derivative of state.E_dissipated" causality="local" variability="continuous" initial="calculated" unit="W" derivative="30"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies="0 1 2 3" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="5" dependencies="0 1 2 3" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="6" dependencies="0 2" dependenciesKind="dependent dependent"/>
    <Output valueReference="7" dependencies="0 1 2 3" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="8" dependencies="0 2" dependenciesKind="dependent dependent"/>
    <Output valueReference="9" dependencies="30" dependenciesKind="dependent"/>
    <Output valueReference="10" dependencies="29" dependenciesKind="dependent"/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <ContinuousStateDerivative valueReference="31" dependencies="0 1 2 3"/>
    <ContinuousStateDerivative valueReference="32" dependencies="1 3"/>
    <InitialUnknown valueReference="4" dependencies="0 1 2 3 11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="5" dependencies="0 1 2 3 11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="6" dependencies="0 2 11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="7" dependencies="0 1 2 3 11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="8" dependencies="0 1 2 3 11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="9" dependencies="11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="10" dependencies="11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="22" dependencies="0 1 2 3 11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="23" dependencies="1 3 11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="24" dependencies="11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="25" dependencies="0 1 2 3 11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="26" dependencies="1 3 11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="27" dependencies="11 12 13 14 15 16 17 18 19 20 21 28"/>
    <InitialUnknown valueReference="29" dependencies=""/>
    <InitialUnknown valueReference="30" dependencies=""/>
    <InitialUnknown valueReference="31" dependencies="0 1 2 3 11 12 13 20"/>
    <InitialUnknown valueReference="32" dependencies="1 3 11 13 20"/>
  </ModelStructure>
</fmiModelDescription>
