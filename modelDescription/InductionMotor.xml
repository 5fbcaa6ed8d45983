<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="InductionMotor" guid="{3c9a5e21-8f4b-4d7c-a2e6-5b1d0f9c8a03}" description="Squirrel-cage induction motor on a stiff grid: fifth-order dq model with rotor inertia" generationTool="gearfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="InductionMotor" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="InductionMotor" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <LogCategories>
    <Category name="logEvents" description="contact changes, stiffness switches, state-machine transitions"/>
    <Category name="logStatusWarning" description="messages returned with fmi2Warning"/>
    <Category name="logStatusError" description="messages returned with fmi2Error or fmi2Fatal"/>
    <Category name="logAll" description="every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.1" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="flange.tau" valueReference="0" description="torque the outside (load) applies to the rotor" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="voltageScale" valueReference="1" description="supply voltage / V_rated (soft starter), &gt;= 0" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="frequencyScale" valueReference="2" description="supply frequency / f_rated (VFD), &gt; 0" causality="input" variability="continuous">
      <Real unit="1" min="1e-6" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="flange.phi" valueReference="3" description="rotor angle" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="flange.w" valueReference="4" description="rotor speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="flange.a" valueReference="5" description="rotor acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="tau_el" valueReference="6" description="air-gap (electromagnetic) torque" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="i_s" valueReference="7" description="stator current amplitude (peak phase current)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="slip" valueReference="8" description="(w_sync - w)/w_sync" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="Rs" valueReference="9" description="stator resistance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" min="1e-9" max="1000000.0" start="0.262"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="Rr" valueReference="10" description="rotor resistance referred to the stator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" min="1e-9" max="1000000.0" start="0.187"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="Ls_sigma" valueReference="11" description="stator leakage inductance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="H" min="1e-9" max="1000.0" start="0.0031990143561470966"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="Lr_sigma" valueReference="12" description="rotor leakage inductance referred to the stator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="H" min="1e-9" max="1000.0" start="0.0031990143561470966"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="Lm" valueReference="13" description="magnetizing inductance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="H" min="1e-9" max="1000.0" start="0.14329250043040312"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="polePairs" valueReference="14" description="pole pairs" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="2"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="V_rated" valueReference="15" description="rated line-to-line voltage (RMS)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0.001" max="10000000.0" start="2300.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="f_rated" valueReference="16" description="rated supply frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.001" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="J" valueReference="17" description="rotor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="11.06"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="phi_start" valueReference="18" description="initial rotor angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="w_start" valueReference="19" description="initial rotor speed (fluxes start at 0: switching on)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="rtol" valueReference="20" description="solver relative tolerance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-14" max="0.1" start="1e-8"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="maxStep" valueReference="21" description="largest internal solver step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-12" max="1000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="flange.coupling" valueReference="22" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque): 1 torque: the input &lt;flange&gt;.tau, 2 TLM: tau = &lt;flange&gt;.c + &lt;flange&gt;.c_rate*(t - t_step) - &lt;flange&gt;.Zc*w from the transmission-line inputs" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="flange.c" valueReference="23" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="flange.c_rate" valueReference="24" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous">
      <Real unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="flange.Zc" valueReference="25" description="TLM: characteristic impedance of the line" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="flange.tau_line" valueReference="26" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="state.psi_qs" valueReference="27" description="stator flux linkage, q axis (synchronous frame)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Wb" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="state.psi_ds" valueReference="28" description="stator flux linkage, d axis" causality="local" variability="continuous" initial="calculated">
      <Real unit="Wb" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="state.psi_qr" valueReference="29" description="rotor flux linkage, q axis" causality="local" variability="continuous" initial="calculated">
      <Real unit="Wb" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="state.psi_dr" valueReference="30" description="rotor flux linkage, d axis" causality="local" variability="continuous" initial="calculated">
      <Real unit="Wb" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="state.w" valueReference="31" description="rotor speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="100.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="state.phi" valueReference="32" description="rotor angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="der(state.psi_qs)" valueReference="33" description="time derivative of state.psi_qs" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" derivative="28"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="der(state.psi_ds)" valueReference="34" description="time derivative of state.psi_ds" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" derivative="29"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="der(state.psi_qr)" valueReference="35" description="time derivative of state.psi_qr" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" derivative="30"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="der(state.psi_dr)" valueReference="36" description="time derivative of state.psi_dr" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" derivative="31"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="der(state.w)" valueReference="37" description="time derivative of state.w" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="32"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="der(state.phi)" valueReference="38" description="time derivative of state.phi" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="33"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="5" dependencies="32" dependenciesKind="dependent"/>
      <Unknown index="6" dependencies="1 24 26 28 29 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="28 29 30 31" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="28 29 30 31" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="3 32" dependenciesKind="dependent dependent"/>
      <Unknown index="27" dependencies="1 24 26" dependenciesKind="dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="34" dependencies="2 3 28 29 30"/>
      <Unknown index="35" dependencies="3 28 29 31"/>
      <Unknown index="36" dependencies="3 28 30 31 32"/>
      <Unknown index="37" dependencies="3 29 30 31 32"/>
      <Unknown index="38" dependencies="1 28 29 30 31"/>
      <Unknown index="39" dependencies="32"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="4" dependencies="10 11 12 13 14 15 16 17 18 19 20 21 22 23"/>
      <Unknown index="5" dependencies="10 11 12 13 14 15 16 17 18 19 20 21 22 23"/>
      <Unknown index="6" dependencies="1 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 26"/>
      <Unknown index="7" dependencies="10 11 12 13 14 15 16 17 18 19 20 21 22 23"/>
      <Unknown index="8" dependencies="10 11 12 13 14 15 16 17 18 19 20 21 22 23"/>
      <Unknown index="9" dependencies="3 10 11 12 13 14 15 16 17 18 19 20 21 22 23"/>
      <Unknown index="27" dependencies="1 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 26"/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies="20 23"/>
      <Unknown index="33" dependencies="19 23"/>
      <Unknown index="34" dependencies="2 16 23"/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies="1 18 23"/>
      <Unknown index="39" dependencies="20 23"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
