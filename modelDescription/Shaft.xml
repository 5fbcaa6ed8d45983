<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Shaft" guid="{7d4e1f60-2b3a-4c8d-9e5f-1a2b3c4d5e02}" description="Torsional shaft: massless spring-damper or distributed elastic shaft by the wave (d&apos;Alembert) method" generationTool="gearfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="Shaft" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Shaft" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <LogCategories>
    <Category name="logEvents" description="contact changes, stiffness switches, state-machine transitions"/>
    <Category name="logStatusWarning" description="messages returned with fmi2Warning"/>
    <Category name="logStatusError" description="messages returned with fmi2Error or fmi2Fatal"/>
    <Category name="logAll" description="every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.1" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="flange_a.phi" valueReference="0" description="angle of end a" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="flange_a.w" valueReference="1" description="speed of end a" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="flange_b.phi" valueReference="2" description="angle of end b" causality="input" variability="continuous">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="flange_b.w" valueReference="3" description="speed of end b" causality="input" variability="continuous">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="flange_a.tau" valueReference="4" description="torque the shaft applies at end a" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="flange_b.tau" valueReference="5" description="torque the shaft applies at end b" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="twist" valueReference="6" description="phi_b - phi_a" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="tau_mid" valueReference="7" description="internal torque at mid-length" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="energy.stored" valueReference="8" description="strain (+ kinetic, model 2) energy of the shaft" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="energy.dissipated" valueReference="9" description="energy dissipated by the damping d" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="energy.input" valueReference="10" description="work done on the shaft at its ends" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="shaftModel" valueReference="11" description="shaft model: 1 massless spring-damper, 2 wave method" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="c" valueReference="12" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="d" valueReference="13" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="G" valueReference="14" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="rho" valueReference="15" description="density (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="length" valueReference="16" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="d_outer" valueReference="17" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="d_inner" valueReference="18" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="waveCells" valueReference="19" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="coupling" valueReference="20" description="coupling to the flanges at the ends: 1 torque: outputs flange_a.tau, flange_b.tau, 2 TLM: outputs the waves, their slopes and the impedances flange_x.c, flange_x.c_rate, flange_x.Zc for TLM flanges" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="tlmDelay" valueReference="21" description="TLM with shaftModel 1: delay T of the TLM spring (impedance c*T, parasitic inertia c*T^2), at least twice the first communication step; 0: exactly that" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="flange_a.c" valueReference="22" description="TLM: wave arriving at end a at the start of the coming communication step (the flange applies c + c_rate*(t - t_step) - Zc*w)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="flange_a.c_rate" valueReference="23" description="TLM: slope over the coming communication step of the wave arriving at end a" causality="output" variability="continuous">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="flange_a.Zc" valueReference="24" description="TLM: impedance at end a (line impedance + d)" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="flange_b.c" valueReference="25" description="TLM: wave arriving at end b at the start of the coming communication step" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="flange_b.c_rate" valueReference="26" description="TLM: slope of the wave arriving at end b" causality="output" variability="continuous">
      <Real unit="N.m/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="flange_b.Zc" valueReference="27" description="TLM: impedance at end b" causality="output" variability="continuous">
      <Real unit="N.m.s/rad"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="tlmSlope" valueReference="28" description="TLM: exchange the waves with their slopes (connect flange_x.c_rate to the flanges&apos; c_rate: second order, higher without damper); false: held at their means over each step (c and Zc only: second order without damper, first with)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="state.E_input" valueReference="29" description="work done on the shaft by its ends (energy.input)" causality="local" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1000.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="state.E_dissipated" valueReference="30" description="energy dissipated by the damper d (energy.dissipated)" causality="local" variability="continuous" initial="calculated">
      <Real unit="J" nominal="1000.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="der(state.E_input)" valueReference="31" description="time derivative of state.E_input" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="30"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="der(state.E_dissipated)" valueReference="32" description="time derivative of state.E_dissipated" causality="local" variability="continuous" initial="calculated">
      <Real unit="W" derivative="31"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="8" dependencies="1 2 3 4" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1 3" dependenciesKind="dependent dependent"/>
      <Unknown index="10" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="11" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="32" dependencies="1 2 3 4"/>
      <Unknown index="33" dependencies="2 4"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="5" dependencies="1 2 3 4 12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="6" dependencies="1 2 3 4 12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="7" dependencies="1 3 12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="8" dependencies="1 2 3 4 12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="9" dependencies="1 2 3 4 12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="10" dependencies="12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="11" dependencies="12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="23" dependencies="1 2 3 4 12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="24" dependencies="2 4 12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="25" dependencies="12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="26" dependencies="1 2 3 4 12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="27" dependencies="2 4 12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="28" dependencies="12 13 14 15 16 17 18 19 20 21 22 29"/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies="1 2 3 4 12 13 14 21"/>
      <Unknown index="33" dependencies="2 4 12 14 21"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
