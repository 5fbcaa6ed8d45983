<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Drivetrain" guid="{7d4e2b19-6a3c-4f8e-9b1d-2c5a8e0f3b05}" description="Monolithic drive train: dq induction motor, n gear stages with the GearStage mesh, rigid, massless or wave-method shafts, driven machine" generationTool="gearfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="48">
  <ModelExchange modelIdentifier="Drivetrain" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="Drivetrain" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/></Unit>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="1"><BaseUnit/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m.s2/rad2"><BaseUnit kg="1" m="2" rad="-2"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="Ohm"><BaseUnit kg="1" m="2" s="-3" A="-2"/></Unit>
    <Unit name="H"><BaseUnit kg="1" m="2" s="-2" A="-2"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="A"><BaseUnit A="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N.s2/m2"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="N.s3/m3"><BaseUnit kg="1" m="-2" s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="m2/s3"><BaseUnit m="2" s="-3"/></Unit>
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
    <ScalarVariable name="motor.tau" valueReference="0" description="torque the outside applies to the motor rotor (added to the air-gap torque; read with motor.coupling = 1)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="load.tau" valueReference="1" description="torque the outside applies to the driven machine (added to the load law; read with load.coupling = 1)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="motor.voltageScale" valueReference="2" description="supply voltage / V_rated (soft starter), &gt;= 0" causality="input" variability="continuous">
      <Real unit="1" min="0.0" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="motor.frequencyScale" valueReference="3" description="supply frequency / f_rated (VFD), &gt; 0" causality="input" variability="continuous">
      <Real unit="1" min="1e-6" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="motor.phi" valueReference="4" description="motor rotor angle" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="motor.w" valueReference="5" description="motor rotor speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="motor.a" valueReference="6" description="motor rotor acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="motor.tau_el" valueReference="7" description="air-gap (electromagnetic) torque (0 with motorModel = 2)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="motor.i_s" valueReference="8" description="stator current amplitude (0 with motorModel = 2)" causality="output" variability="continuous">
      <Real unit="A"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="motor.slip" valueReference="9" description="(w_sync - w)/w_sync (0 with motorModel = 2)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="load.phi" valueReference="10" description="driven machine angle" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="load.w" valueReference="11" description="driven machine speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="load.a" valueReference="12" description="driven machine acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="load.tau_law" valueReference="13" description="torque of the load law on the driven machine" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="solver.steps" valueReference="14" description="accepted internal solver steps" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="solver.rhsEvaluations" valueReference="15" description="right-hand-side evaluations" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="stage[1].force" valueReference="16" description="mesh force on the line of action" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="stage[1].delta" valueReference="17" description="mesh deflection rb_a*phi_a - rb_b*phi_b" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="stage[1].contact" valueReference="18" description="1 drive flank, 0 gap, -1 back flank" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="stage[1].tau" valueReference="19" description="dynamic torque the mesh applies to the wheel, rb_b*F" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="stage[2].force" valueReference="20" description="mesh force on the line of action" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="stage[2].delta" valueReference="21" description="mesh deflection rb_a*phi_a - rb_b*phi_b" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="stage[2].contact" valueReference="22" description="1 drive flank, 0 gap, -1 back flank" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="stage[2].tau" valueReference="23" description="dynamic torque the mesh applies to the wheel, rb_b*F" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="stage[3].force" valueReference="24" description="mesh force on the line of action" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="stage[3].delta" valueReference="25" description="mesh deflection rb_a*phi_a - rb_b*phi_b" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="stage[3].contact" valueReference="26" description="1 drive flank, 0 gap, -1 back flank" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="stage[3].tau" valueReference="27" description="dynamic torque the mesh applies to the wheel, rb_b*F" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="stage[4].force" valueReference="28" description="mesh force on the line of action" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="stage[4].delta" valueReference="29" description="mesh deflection rb_a*phi_a - rb_b*phi_b" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="stage[4].contact" valueReference="30" description="1 drive flank, 0 gap, -1 back flank" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="stage[4].tau" valueReference="31" description="dynamic torque the mesh applies to the wheel, rb_b*F" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="stage[5].force" valueReference="32" description="mesh force on the line of action" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="stage[5].delta" valueReference="33" description="mesh deflection rb_a*phi_a - rb_b*phi_b" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="stage[5].contact" valueReference="34" description="1 drive flank, 0 gap, -1 back flank" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="stage[5].tau" valueReference="35" description="dynamic torque the mesh applies to the wheel, rb_b*F" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="stage[6].force" valueReference="36" description="mesh force on the line of action" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="stage[6].delta" valueReference="37" description="mesh deflection rb_a*phi_a - rb_b*phi_b" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="stage[6].contact" valueReference="38" description="1 drive flank, 0 gap, -1 back flank" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="stage[6].tau" valueReference="39" description="dynamic torque the mesh applies to the wheel, rb_b*F" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="stage[7].force" valueReference="40" description="mesh force on the line of action" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="stage[7].delta" valueReference="41" description="mesh deflection rb_a*phi_a - rb_b*phi_b" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="stage[7].contact" valueReference="42" description="1 drive flank, 0 gap, -1 back flank" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="stage[7].tau" valueReference="43" description="dynamic torque the mesh applies to the wheel, rb_b*F" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="stage[8].force" valueReference="44" description="mesh force on the line of action" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="stage[8].delta" valueReference="45" description="mesh deflection rb_a*phi_a - rb_b*phi_b" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="stage[8].contact" valueReference="46" description="1 drive flank, 0 gap, -1 back flank" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="stage[8].tau" valueReference="47" description="dynamic torque the mesh applies to the wheel, rb_b*F" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="shaft[1].tau_a" valueReference="48" description="torque the shaft applies to the body at its end a (motor side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="shaft[1].tau_b" valueReference="49" description="torque the shaft applies to the body at its end b (load side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="shaft[2].tau_a" valueReference="50" description="torque the shaft applies to the body at its end a (motor side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="shaft[2].tau_b" valueReference="51" description="torque the shaft applies to the body at its end b (load side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="shaft[3].tau_a" valueReference="52" description="torque the shaft applies to the body at its end a (motor side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="shaft[3].tau_b" valueReference="53" description="torque the shaft applies to the body at its end b (load side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="shaft[4].tau_a" valueReference="54" description="torque the shaft applies to the body at its end a (motor side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="shaft[4].tau_b" valueReference="55" description="torque the shaft applies to the body at its end b (load side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="shaft[5].tau_a" valueReference="56" description="torque the shaft applies to the body at its end a (motor side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="shaft[5].tau_b" valueReference="57" description="torque the shaft applies to the body at its end b (load side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="shaft[6].tau_a" valueReference="58" description="torque the shaft applies to the body at its end a (motor side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="shaft[6].tau_b" valueReference="59" description="torque the shaft applies to the body at its end b (load side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="shaft[7].tau_a" valueReference="60" description="torque the shaft applies to the body at its end a (motor side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="shaft[7].tau_b" valueReference="61" description="torque the shaft applies to the body at its end b (load side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="shaft[8].tau_a" valueReference="62" description="torque the shaft applies to the body at its end a (motor side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="shaft[8].tau_b" valueReference="63" description="torque the shaft applies to the body at its end b (load side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="shaft[9].tau_a" valueReference="64" description="torque the shaft applies to the body at its end a (motor side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="shaft[9].tau_b" valueReference="65" description="torque the shaft applies to the body at its end b (load side)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="natural_frequency[1]" valueReference="66" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 1" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="natural_frequency[2]" valueReference="67" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 2" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="natural_frequency[3]" valueReference="68" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 3" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="natural_frequency[4]" valueReference="69" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 4" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="natural_frequency[5]" valueReference="70" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 5" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="natural_frequency[6]" valueReference="71" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 6" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="natural_frequency[7]" valueReference="72" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 7" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="natural_frequency[8]" valueReference="73" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 8" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="natural_frequency[9]" valueReference="74" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 9" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="natural_frequency[10]" valueReference="75" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 10" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="natural_frequency[11]" valueReference="76" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 11" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="natural_frequency[12]" valueReference="77" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 12" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="natural_frequency[13]" valueReference="78" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 13" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="natural_frequency[14]" valueReference="79" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 14" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="natural_frequency[15]" valueReference="80" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 15" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="natural_frequency[16]" valueReference="81" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 16" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="n" valueReference="82" description="number of gear stages, 1..8" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="4"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="motorModel" valueReference="83" description="motor model: 1 built-in dq induction machine (motor.* parameters), 2 none: the rotor (inertia motor.J) is driven by the input motor.tau only" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="w_start" valueReference="84" description="initial motor speed: all bodies turn with it at their ratios, shafts untwisted, every mesh at zero deflection (the middle of its backlash when its transmission error is 0 at the start), all bodies at angle 0, motor fluxes 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="rtol" valueReference="85" description="solver relative tolerance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-14" max="0.1" start="1e-6"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="maxStep" valueReference="86" description="largest internal solver step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-12" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="motor.Rs" valueReference="87" description="stator resistance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" min="1e-9" max="1000000.0" start="0.262"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="motor.Rr" valueReference="88" description="rotor resistance referred to the stator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" min="1e-9" max="1000000.0" start="0.187"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="motor.Ls_sigma" valueReference="89" description="stator leakage inductance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="H" min="1e-9" max="1000.0" start="0.0031990143561470966"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="motor.Lr_sigma" valueReference="90" description="rotor leakage inductance referred to the stator" causality="parameter" variability="fixed" initial="exact">
      <Real unit="H" min="1e-9" max="1000.0" start="0.0031990143561470966"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="motor.Lm" valueReference="91" description="magnetizing inductance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="H" min="1e-9" max="1000.0" start="0.14329250043040312"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="motor.polePairs" valueReference="92" description="pole pairs" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="64" start="2"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="motor.V_rated" valueReference="93" description="rated line-to-line voltage (RMS)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="V" min="0.001" max="10000000.0" start="2300.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="motor.f_rated" valueReference="94" description="rated supply frequency" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="0.001" max="100000.0" start="60.0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="motor.J" valueReference="95" description="rotor inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="11.06"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="load.law" valueReference="96" description="load torque law: 0 none: the input load.tau only, 1 constant tau0, 2 ramp to the plateau tau0 at t_ramp, 3 fan/pump -c_fan*w*|w|, 4 table over time from load.table.file" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="4" start="2"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="load.tau0" valueReference="97" description="constant torque (law 1), plateau (law 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="-140000.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="load.t_ramp" valueReference="98" description="time at which the ramp reaches tau0 (law 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0" max="10000000000.0" start="0.5"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="load.c_fan" valueReference="99" description="fan/pump coefficient (law 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s2/rad2" min="0.0" max="1000000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="load.table.file" valueReference="100" description="CSV file of rows &apos;time, torque&apos; over the simulation time (law 4): a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="load.J" valueReference="101" description="rotor inertia of the driven machine" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="20000.0"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="stage[1].J_a" valueReference="102" description="pinion inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.009367565692915924"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="stage[1].J_b" valueReference="103" description="wheel inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="1.876108424534512"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="stage[1].rb_a" valueReference="104" description="pinion base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.04933386259126019"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="stage[1].rb_b" valueReference="105" description="wheel base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.18558929260521692"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="stage[1].z_a" valueReference="106" description="pinion teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="21"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="stage[1].z_b" valueReference="107" description="wheel teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="79"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="stage[1].backlash" valueReference="108" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="stage[1].mesh.d" valueReference="109" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="8479.24350319012"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="stage[1].mesh.d_gap" valueReference="110" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="stage[1].mesh.noPulling" valueReference="111" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="stage[1].excitation" valueReference="112" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="stage[1].w_ref" valueReference="113" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="stage[1].mesh.phase0" valueReference="114" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="stage[1].mesh.stiffnessModel" valueReference="115" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="stage[1].mesh.k_mean" valueReference="116" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="2000000000.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="stage[1].mesh.contactRatio" valueReference="117" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="stage[1].mesh.k_min" valueReference="118" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="stage[1].mesh.k_max" valueReference="119" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="stage[1].mesh.rampFraction" valueReference="120" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="stage[1].mesh.k_cos[1]" valueReference="121" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="200000000.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="stage[1].mesh.k_cos[2]" valueReference="122" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="stage[1].mesh.k_cos[3]" valueReference="123" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="stage[1].mesh.k_cos[4]" valueReference="124" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="stage[1].mesh.k_cos[5]" valueReference="125" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="stage[1].mesh.k_cos[6]" valueReference="126" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="stage[1].mesh.k_cos[7]" valueReference="127" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="stage[1].mesh.k_cos[8]" valueReference="128" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="stage[1].mesh.k_sin[1]" valueReference="129" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="stage[1].mesh.k_sin[2]" valueReference="130" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="stage[1].mesh.k_sin[3]" valueReference="131" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="stage[1].mesh.k_sin[4]" valueReference="132" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="stage[1].mesh.k_sin[5]" valueReference="133" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="stage[1].mesh.k_sin[6]" valueReference="134" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="stage[1].mesh.k_sin[7]" valueReference="135" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="stage[1].mesh.k_sin[8]" valueReference="136" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="stage[1].te.amplitude[1]" valueReference="137" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="stage[1].te.amplitude[2]" valueReference="138" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="stage[1].te.amplitude[3]" valueReference="139" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="stage[1].te.amplitude[4]" valueReference="140" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="stage[1].te.amplitude[5]" valueReference="141" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="stage[1].te.amplitude[6]" valueReference="142" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="stage[1].te.amplitude[7]" valueReference="143" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="stage[1].te.amplitude[8]" valueReference="144" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="stage[1].te.order[1]" valueReference="145" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="stage[1].te.order[2]" valueReference="146" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="stage[1].te.order[3]" valueReference="147" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="stage[1].te.order[4]" valueReference="148" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="stage[1].te.order[5]" valueReference="149" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="stage[1].te.order[6]" valueReference="150" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="stage[1].te.order[7]" valueReference="151" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="stage[1].te.order[8]" valueReference="152" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="stage[1].te.phase[1]" valueReference="153" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="stage[1].te.phase[2]" valueReference="154" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="stage[1].te.phase[3]" valueReference="155" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="stage[1].te.phase[4]" valueReference="156" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="stage[1].te.phase[5]" valueReference="157" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="stage[1].te.phase[6]" valueReference="158" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="stage[1].te.phase[7]" valueReference="159" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="stage[1].te.phase[8]" valueReference="160" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="stage[1].mesh.stiffnessFromGeometry" valueReference="161" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="stage[1].geometry.module" valueReference="162" description="normal module m_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="stage[1].geometry.pressureAngle" valueReference="163" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="stage[1].geometry.helixAngle" valueReference="164" description="helix angle beta (single-pair stiffness c&apos;, virtual tooth numbers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="stage[1].geometry.faceWidth" valueReference="165" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="stage[1].geometry.x_a" valueReference="166" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="stage[1].geometry.x_b" valueReference="167" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="stage[1].geometry.addendum" valueReference="168" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="stage[1].geometry.dedendum" valueReference="169" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="stage[1].mesh.stiffnessTable" valueReference="170" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="stage[1].te.table" valueReference="171" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="stage[1].mesh.dampingModel" valueReference="172" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="stage[1].mesh.k1" valueReference="173" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="stage[1].mesh.k2" valueReference="174" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="stage[1].mesh.k3" valueReference="175" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="stage[1].mesh.k1m" valueReference="176" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="stage[1].mesh.k2m" valueReference="177" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="stage[1].mesh.k3m" valueReference="178" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="stage[1].mesh.c2" valueReference="179" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="stage[1].mesh.restitution" valueReference="180" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="stage[1].mesh.v_min" valueReference="181" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="stage[1].mesh.E" valueReference="182" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="stage[1].mesh.nu" valueReference="183" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="stage[1].mesh.toothWidth" valueReference="184" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="stage[1].backlash.amplitude[1]" valueReference="185" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="stage[1].backlash.amplitude[2]" valueReference="186" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="stage[1].backlash.amplitude[3]" valueReference="187" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="stage[1].backlash.amplitude[4]" valueReference="188" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="stage[1].backlash.order[1]" valueReference="189" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="stage[1].backlash.order[2]" valueReference="190" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="stage[1].backlash.order[3]" valueReference="191" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="stage[1].backlash.order[4]" valueReference="192" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="stage[1].backlash.phase[1]" valueReference="193" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="stage[1].backlash.phase[2]" valueReference="194" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="stage[1].backlash.phase[3]" valueReference="195" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="stage[1].backlash.phase[4]" valueReference="196" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="stage[1].backlash.b1" valueReference="197" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="stage[1].backlash.b2" valueReference="198" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="stage[1].backlash.intensity" valueReference="199" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="stage[1].backlash.seed" valueReference="200" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="stage[1].backlash.noiseStep" valueReference="201" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="stage[1].backlash.wearRate" valueReference="202" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="stage[2].J_a" valueReference="203" description="pinion inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.10352571962836533"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="stage[2].J_b" valueReference="204" description="wheel inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="20.97345141161364"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="stage[2].rb_a" valueReference="205" description="pinion base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.08269295062915993"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="stage[2].rb_b" valueReference="206" description="wheel base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.3119779501009216"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="stage[2].z_a" valueReference="207" description="pinion teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="22"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="stage[2].z_b" valueReference="208" description="wheel teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="83"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="stage[2].backlash" valueReference="209" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="stage[2].mesh.d" valueReference="210" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="19901.720904208298"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="stage[2].mesh.d_gap" valueReference="211" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="stage[2].mesh.noPulling" valueReference="212" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="stage[2].excitation" valueReference="213" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="stage[2].w_ref" valueReference="214" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="stage[2].mesh.phase0" valueReference="215" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="stage[2].mesh.stiffnessModel" valueReference="216" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="stage[2].mesh.k_mean" valueReference="217" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="2800000000.0000005"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="stage[2].mesh.contactRatio" valueReference="218" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="stage[2].mesh.k_min" valueReference="219" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="stage[2].mesh.k_max" valueReference="220" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="stage[2].mesh.rampFraction" valueReference="221" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="stage[2].mesh.k_cos[1]" valueReference="222" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="280000000.00000006"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="stage[2].mesh.k_cos[2]" valueReference="223" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="stage[2].mesh.k_cos[3]" valueReference="224" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="stage[2].mesh.k_cos[4]" valueReference="225" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="stage[2].mesh.k_cos[5]" valueReference="226" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="stage[2].mesh.k_cos[6]" valueReference="227" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="stage[2].mesh.k_cos[7]" valueReference="228" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="stage[2].mesh.k_cos[8]" valueReference="229" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="stage[2].mesh.k_sin[1]" valueReference="230" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="stage[2].mesh.k_sin[2]" valueReference="231" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="stage[2].mesh.k_sin[3]" valueReference="232" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="stage[2].mesh.k_sin[4]" valueReference="233" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="stage[2].mesh.k_sin[5]" valueReference="234" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="stage[2].mesh.k_sin[6]" valueReference="235" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="stage[2].mesh.k_sin[7]" valueReference="236" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="stage[2].mesh.k_sin[8]" valueReference="237" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="stage[2].te.amplitude[1]" valueReference="238" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="stage[2].te.amplitude[2]" valueReference="239" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="stage[2].te.amplitude[3]" valueReference="240" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="stage[2].te.amplitude[4]" valueReference="241" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="stage[2].te.amplitude[5]" valueReference="242" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="stage[2].te.amplitude[6]" valueReference="243" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="stage[2].te.amplitude[7]" valueReference="244" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="stage[2].te.amplitude[8]" valueReference="245" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="stage[2].te.order[1]" valueReference="246" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="stage[2].te.order[2]" valueReference="247" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="stage[2].te.order[3]" valueReference="248" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="stage[2].te.order[4]" valueReference="249" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="stage[2].te.order[5]" valueReference="250" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="stage[2].te.order[6]" valueReference="251" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="stage[2].te.order[7]" valueReference="252" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="stage[2].te.order[8]" valueReference="253" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="stage[2].te.phase[1]" valueReference="254" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="stage[2].te.phase[2]" valueReference="255" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="stage[2].te.phase[3]" valueReference="256" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="stage[2].te.phase[4]" valueReference="257" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="stage[2].te.phase[5]" valueReference="258" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="stage[2].te.phase[6]" valueReference="259" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="stage[2].te.phase[7]" valueReference="260" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="stage[2].te.phase[8]" valueReference="261" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="stage[2].mesh.stiffnessFromGeometry" valueReference="262" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="stage[2].geometry.module" valueReference="263" description="normal module m_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.008"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="stage[2].geometry.pressureAngle" valueReference="264" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="stage[2].geometry.helixAngle" valueReference="265" description="helix angle beta (single-pair stiffness c&apos;, virtual tooth numbers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="stage[2].geometry.faceWidth" valueReference="266" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.14"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="stage[2].geometry.x_a" valueReference="267" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="stage[2].geometry.x_b" valueReference="268" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="stage[2].geometry.addendum" valueReference="269" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="stage[2].geometry.dedendum" valueReference="270" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="stage[2].mesh.stiffnessTable" valueReference="271" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="stage[2].te.table" valueReference="272" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="stage[2].mesh.dampingModel" valueReference="273" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="stage[2].mesh.k1" valueReference="274" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="stage[2].mesh.k2" valueReference="275" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="stage[2].mesh.k3" valueReference="276" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="stage[2].mesh.k1m" valueReference="277" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="stage[2].mesh.k2m" valueReference="278" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="stage[2].mesh.k3m" valueReference="279" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="stage[2].mesh.c2" valueReference="280" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="stage[2].mesh.restitution" valueReference="281" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="stage[2].mesh.v_min" valueReference="282" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="stage[2].mesh.E" valueReference="283" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="stage[2].mesh.nu" valueReference="284" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="stage[2].mesh.toothWidth" valueReference="285" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="stage[2].backlash.amplitude[1]" valueReference="286" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="stage[2].backlash.amplitude[2]" valueReference="287" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="stage[2].backlash.amplitude[3]" valueReference="288" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="stage[2].backlash.amplitude[4]" valueReference="289" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="stage[2].backlash.order[1]" valueReference="290" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="stage[2].backlash.order[2]" valueReference="291" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="stage[2].backlash.order[3]" valueReference="292" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="stage[2].backlash.order[4]" valueReference="293" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="stage[2].backlash.phase[1]" valueReference="294" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="stage[2].backlash.phase[2]" valueReference="295" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="stage[2].backlash.phase[3]" valueReference="296" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="stage[2].backlash.phase[4]" valueReference="297" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="stage[2].backlash.b1" valueReference="298" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="stage[2].backlash.b2" valueReference="299" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="stage[2].backlash.intensity" valueReference="300" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="stage[2].backlash.seed" valueReference="301" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="stage[2].backlash.noiseStep" valueReference="302" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="stage[2].backlash.wearRate" valueReference="303" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="stage[3].J_a" valueReference="304" description="pinion inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.8944084117940847"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="stage[3].J_b" valueReference="305" description="wheel inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="183.1055640455569"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="stage[3].rb_a" valueReference="306" description="pinion base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.12967758166845536"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="stage[3].rb_b" valueReference="307" description="wheel base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.4905195480502442"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="stage[3].z_a" valueReference="308" description="pinion teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="23"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="stage[3].z_b" valueReference="309" description="wheel teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="87"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="stage[3].backlash" valueReference="310" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="stage[3].mesh.d" valueReference="311" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="44592.66179588775"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="stage[3].mesh.d_gap" valueReference="312" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="stage[3].mesh.noPulling" valueReference="313" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="stage[3].excitation" valueReference="314" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="stage[3].w_ref" valueReference="315" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="stage[3].mesh.phase0" valueReference="316" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="stage[3].mesh.stiffnessModel" valueReference="317" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="stage[3].mesh.k_mean" valueReference="318" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="4000000000.0"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="stage[3].mesh.contactRatio" valueReference="319" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="stage[3].mesh.k_min" valueReference="320" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="stage[3].mesh.k_max" valueReference="321" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="stage[3].mesh.rampFraction" valueReference="322" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="stage[3].mesh.k_cos[1]" valueReference="323" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="400000000.0"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="stage[3].mesh.k_cos[2]" valueReference="324" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="stage[3].mesh.k_cos[3]" valueReference="325" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="stage[3].mesh.k_cos[4]" valueReference="326" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="stage[3].mesh.k_cos[5]" valueReference="327" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="stage[3].mesh.k_cos[6]" valueReference="328" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="stage[3].mesh.k_cos[7]" valueReference="329" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="stage[3].mesh.k_cos[8]" valueReference="330" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="stage[3].mesh.k_sin[1]" valueReference="331" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="stage[3].mesh.k_sin[2]" valueReference="332" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="stage[3].mesh.k_sin[3]" valueReference="333" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="stage[3].mesh.k_sin[4]" valueReference="334" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="stage[3].mesh.k_sin[5]" valueReference="335" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="stage[3].mesh.k_sin[6]" valueReference="336" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="stage[3].mesh.k_sin[7]" valueReference="337" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="stage[3].mesh.k_sin[8]" valueReference="338" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="stage[3].te.amplitude[1]" valueReference="339" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="stage[3].te.amplitude[2]" valueReference="340" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="stage[3].te.amplitude[3]" valueReference="341" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="stage[3].te.amplitude[4]" valueReference="342" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="stage[3].te.amplitude[5]" valueReference="343" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="stage[3].te.amplitude[6]" valueReference="344" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="stage[3].te.amplitude[7]" valueReference="345" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="stage[3].te.amplitude[8]" valueReference="346" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="stage[3].te.order[1]" valueReference="347" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="stage[3].te.order[2]" valueReference="348" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="stage[3].te.order[3]" valueReference="349" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="stage[3].te.order[4]" valueReference="350" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="stage[3].te.order[5]" valueReference="351" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="stage[3].te.order[6]" valueReference="352" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="stage[3].te.order[7]" valueReference="353" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="stage[3].te.order[8]" valueReference="354" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="stage[3].te.phase[1]" valueReference="355" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="stage[3].te.phase[2]" valueReference="356" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="stage[3].te.phase[3]" valueReference="357" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="stage[3].te.phase[4]" valueReference="358" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="stage[3].te.phase[5]" valueReference="359" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="stage[3].te.phase[6]" valueReference="360" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="stage[3].te.phase[7]" valueReference="361" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="stage[3].te.phase[8]" valueReference="362" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="stage[3].mesh.stiffnessFromGeometry" valueReference="363" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="stage[3].geometry.module" valueReference="364" description="normal module m_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.012"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="stage[3].geometry.pressureAngle" valueReference="365" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="stage[3].geometry.helixAngle" valueReference="366" description="helix angle beta (single-pair stiffness c&apos;, virtual tooth numbers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="stage[3].geometry.faceWidth" valueReference="367" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="stage[3].geometry.x_a" valueReference="368" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="stage[3].geometry.x_b" valueReference="369" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="stage[3].geometry.addendum" valueReference="370" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="stage[3].geometry.dedendum" valueReference="371" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="stage[3].mesh.stiffnessTable" valueReference="372" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="stage[3].te.table" valueReference="373" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="stage[3].mesh.dampingModel" valueReference="374" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="stage[3].mesh.k1" valueReference="375" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="stage[3].mesh.k2" valueReference="376" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="stage[3].mesh.k3" valueReference="377" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="stage[3].mesh.k1m" valueReference="378" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="stage[3].mesh.k2m" valueReference="379" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="stage[3].mesh.k3m" valueReference="380" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="stage[3].mesh.c2" valueReference="381" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="stage[3].mesh.restitution" valueReference="382" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="stage[3].mesh.v_min" valueReference="383" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="stage[3].mesh.E" valueReference="384" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="stage[3].mesh.nu" valueReference="385" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="stage[3].mesh.toothWidth" valueReference="386" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="stage[3].backlash.amplitude[1]" valueReference="387" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="stage[3].backlash.amplitude[2]" valueReference="388" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="stage[3].backlash.amplitude[3]" valueReference="389" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="stage[3].backlash.amplitude[4]" valueReference="390" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="stage[3].backlash.order[1]" valueReference="391" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="stage[3].backlash.order[2]" valueReference="392" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="stage[3].backlash.order[3]" valueReference="393" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="stage[3].backlash.order[4]" valueReference="394" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="stage[3].backlash.phase[1]" valueReference="395" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="stage[3].backlash.phase[2]" valueReference="396" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="stage[3].backlash.phase[3]" valueReference="397" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="stage[3].backlash.phase[4]" valueReference="398" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="stage[3].backlash.b1" valueReference="399" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="stage[3].backlash.b2" valueReference="400" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="stage[3].backlash.intensity" valueReference="401" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="stage[3].backlash.seed" valueReference="402" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="stage[3].backlash.noiseStep" valueReference="403" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="stage[3].backlash.wearRate" valueReference="404" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="stage[4].J_a" valueReference="405" description="pinion inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="8.052408397897013"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="stage[4].J_b" valueReference="406" description="wheel inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="1592.3952154044389"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="stage[4].rb_a" valueReference="407" description="pinion base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.2029736060897562"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="stage[4].rb_b" valueReference="408" description="wheel base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.7611510228365858"/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="stage[4].z_a" valueReference="409" description="pinion teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="24"/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="stage[4].z_b" valueReference="410" description="wheel teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="90"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="stage[4].backlash" valueReference="411" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="stage[4].mesh.d" valueReference="412" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="104636.13557897207"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="stage[4].mesh.d_gap" valueReference="413" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="stage[4].mesh.noPulling" valueReference="414" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="stage[4].excitation" valueReference="415" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="stage[4].w_ref" valueReference="416" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="stage[4].mesh.phase0" valueReference="417" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="stage[4].mesh.stiffnessModel" valueReference="418" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="stage[4].mesh.k_mean" valueReference="419" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="6000000000.0"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="stage[4].mesh.contactRatio" valueReference="420" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="stage[4].mesh.k_min" valueReference="421" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="stage[4].mesh.k_max" valueReference="422" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="stage[4].mesh.rampFraction" valueReference="423" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="stage[4].mesh.k_cos[1]" valueReference="424" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="stage[4].mesh.k_cos[2]" valueReference="425" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="stage[4].mesh.k_cos[3]" valueReference="426" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="stage[4].mesh.k_cos[4]" valueReference="427" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="stage[4].mesh.k_cos[5]" valueReference="428" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="stage[4].mesh.k_cos[6]" valueReference="429" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="stage[4].mesh.k_cos[7]" valueReference="430" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="stage[4].mesh.k_cos[8]" valueReference="431" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="stage[4].mesh.k_sin[1]" valueReference="432" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="stage[4].mesh.k_sin[2]" valueReference="433" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="stage[4].mesh.k_sin[3]" valueReference="434" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="stage[4].mesh.k_sin[4]" valueReference="435" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="stage[4].mesh.k_sin[5]" valueReference="436" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="stage[4].mesh.k_sin[6]" valueReference="437" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="stage[4].mesh.k_sin[7]" valueReference="438" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="stage[4].mesh.k_sin[8]" valueReference="439" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="stage[4].te.amplitude[1]" valueReference="440" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="stage[4].te.amplitude[2]" valueReference="441" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="stage[4].te.amplitude[3]" valueReference="442" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="stage[4].te.amplitude[4]" valueReference="443" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="stage[4].te.amplitude[5]" valueReference="444" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="stage[4].te.amplitude[6]" valueReference="445" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="stage[4].te.amplitude[7]" valueReference="446" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="stage[4].te.amplitude[8]" valueReference="447" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="stage[4].te.order[1]" valueReference="448" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="stage[4].te.order[2]" valueReference="449" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="stage[4].te.order[3]" valueReference="450" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="stage[4].te.order[4]" valueReference="451" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="stage[4].te.order[5]" valueReference="452" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="stage[4].te.order[6]" valueReference="453" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="stage[4].te.order[7]" valueReference="454" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="stage[4].te.order[8]" valueReference="455" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="stage[4].te.phase[1]" valueReference="456" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="stage[4].te.phase[2]" valueReference="457" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="stage[4].te.phase[3]" valueReference="458" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="stage[4].te.phase[4]" valueReference="459" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="stage[4].te.phase[5]" valueReference="460" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="stage[4].te.phase[6]" valueReference="461" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="stage[4].te.phase[7]" valueReference="462" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="stage[4].te.phase[8]" valueReference="463" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="stage[4].mesh.stiffnessFromGeometry" valueReference="464" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="stage[4].geometry.module" valueReference="465" description="normal module m_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.018"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="stage[4].geometry.pressureAngle" valueReference="466" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="stage[4].geometry.helixAngle" valueReference="467" description="helix angle beta (single-pair stiffness c&apos;, virtual tooth numbers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="stage[4].geometry.faceWidth" valueReference="468" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="stage[4].geometry.x_a" valueReference="469" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="stage[4].geometry.x_b" valueReference="470" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="stage[4].geometry.addendum" valueReference="471" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="stage[4].geometry.dedendum" valueReference="472" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="stage[4].mesh.stiffnessTable" valueReference="473" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="stage[4].te.table" valueReference="474" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="stage[4].mesh.dampingModel" valueReference="475" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="stage[4].mesh.k1" valueReference="476" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="stage[4].mesh.k2" valueReference="477" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="stage[4].mesh.k3" valueReference="478" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="stage[4].mesh.k1m" valueReference="479" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="stage[4].mesh.k2m" valueReference="480" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="stage[4].mesh.k3m" valueReference="481" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="stage[4].mesh.c2" valueReference="482" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="stage[4].mesh.restitution" valueReference="483" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="stage[4].mesh.v_min" valueReference="484" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="stage[4].mesh.E" valueReference="485" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="stage[4].mesh.nu" valueReference="486" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="stage[4].mesh.toothWidth" valueReference="487" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="stage[4].backlash.amplitude[1]" valueReference="488" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="stage[4].backlash.amplitude[2]" valueReference="489" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="stage[4].backlash.amplitude[3]" valueReference="490" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="stage[4].backlash.amplitude[4]" valueReference="491" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="stage[4].backlash.order[1]" valueReference="492" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="stage[4].backlash.order[2]" valueReference="493" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="stage[4].backlash.order[3]" valueReference="494" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="stage[4].backlash.order[4]" valueReference="495" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="stage[4].backlash.phase[1]" valueReference="496" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="stage[4].backlash.phase[2]" valueReference="497" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="stage[4].backlash.phase[3]" valueReference="498" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="stage[4].backlash.phase[4]" valueReference="499" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="stage[4].backlash.b1" valueReference="500" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="stage[4].backlash.b2" valueReference="501" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="stage[4].backlash.intensity" valueReference="502" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="stage[4].backlash.seed" valueReference="503" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="stage[4].backlash.noiseStep" valueReference="504" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="stage[4].backlash.wearRate" valueReference="505" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="stage[5].J_a" valueReference="506" description="pinion inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.0011"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="stage[5].J_b" valueReference="507" description="wheel inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="1.12"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="stage[5].rb_a" valueReference="508" description="pinion base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0328892417275068"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="stage[5].rb_b" valueReference="509" description="wheel base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.1996846819170055"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="stage[5].z_a" valueReference="510" description="pinion teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="14"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="stage[5].z_b" valueReference="511" description="wheel teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="85"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="stage[5].backlash" valueReference="512" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0002"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="stage[5].mesh.d" valueReference="513" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="stage[5].mesh.d_gap" valueReference="514" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="stage[5].mesh.noPulling" valueReference="515" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="stage[5].excitation" valueReference="516" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="stage[5].w_ref" valueReference="517" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="stage[5].mesh.phase0" valueReference="518" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="stage[5].mesh.stiffnessModel" valueReference="519" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="stage[5].mesh.k_mean" valueReference="520" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="stage[5].mesh.contactRatio" valueReference="521" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="stage[5].mesh.k_min" valueReference="522" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="stage[5].mesh.k_max" valueReference="523" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="stage[5].mesh.rampFraction" valueReference="524" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="stage[5].mesh.k_cos[1]" valueReference="525" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="stage[5].mesh.k_cos[2]" valueReference="526" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="stage[5].mesh.k_cos[3]" valueReference="527" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="stage[5].mesh.k_cos[4]" valueReference="528" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="stage[5].mesh.k_cos[5]" valueReference="529" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="stage[5].mesh.k_cos[6]" valueReference="530" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="stage[5].mesh.k_cos[7]" valueReference="531" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="stage[5].mesh.k_cos[8]" valueReference="532" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 534 -->
    <ScalarVariable name="stage[5].mesh.k_sin[1]" valueReference="533" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 535 -->
    <ScalarVariable name="stage[5].mesh.k_sin[2]" valueReference="534" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 536 -->
    <ScalarVariable name="stage[5].mesh.k_sin[3]" valueReference="535" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 537 -->
    <ScalarVariable name="stage[5].mesh.k_sin[4]" valueReference="536" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 538 -->
    <ScalarVariable name="stage[5].mesh.k_sin[5]" valueReference="537" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 539 -->
    <ScalarVariable name="stage[5].mesh.k_sin[6]" valueReference="538" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 540 -->
    <ScalarVariable name="stage[5].mesh.k_sin[7]" valueReference="539" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 541 -->
    <ScalarVariable name="stage[5].mesh.k_sin[8]" valueReference="540" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 542 -->
    <ScalarVariable name="stage[5].te.amplitude[1]" valueReference="541" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="1e-5"/>
    </ScalarVariable>
    <!-- index 543 -->
    <ScalarVariable name="stage[5].te.amplitude[2]" valueReference="542" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 544 -->
    <ScalarVariable name="stage[5].te.amplitude[3]" valueReference="543" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 545 -->
    <ScalarVariable name="stage[5].te.amplitude[4]" valueReference="544" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 546 -->
    <ScalarVariable name="stage[5].te.amplitude[5]" valueReference="545" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 547 -->
    <ScalarVariable name="stage[5].te.amplitude[6]" valueReference="546" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 548 -->
    <ScalarVariable name="stage[5].te.amplitude[7]" valueReference="547" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 549 -->
    <ScalarVariable name="stage[5].te.amplitude[8]" valueReference="548" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 550 -->
    <ScalarVariable name="stage[5].te.order[1]" valueReference="549" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 551 -->
    <ScalarVariable name="stage[5].te.order[2]" valueReference="550" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 552 -->
    <ScalarVariable name="stage[5].te.order[3]" valueReference="551" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 553 -->
    <ScalarVariable name="stage[5].te.order[4]" valueReference="552" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 554 -->
    <ScalarVariable name="stage[5].te.order[5]" valueReference="553" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 555 -->
    <ScalarVariable name="stage[5].te.order[6]" valueReference="554" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 556 -->
    <ScalarVariable name="stage[5].te.order[7]" valueReference="555" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 557 -->
    <ScalarVariable name="stage[5].te.order[8]" valueReference="556" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 558 -->
    <ScalarVariable name="stage[5].te.phase[1]" valueReference="557" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 559 -->
    <ScalarVariable name="stage[5].te.phase[2]" valueReference="558" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 560 -->
    <ScalarVariable name="stage[5].te.phase[3]" valueReference="559" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 561 -->
    <ScalarVariable name="stage[5].te.phase[4]" valueReference="560" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 562 -->
    <ScalarVariable name="stage[5].te.phase[5]" valueReference="561" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 563 -->
    <ScalarVariable name="stage[5].te.phase[6]" valueReference="562" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 564 -->
    <ScalarVariable name="stage[5].te.phase[7]" valueReference="563" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 565 -->
    <ScalarVariable name="stage[5].te.phase[8]" valueReference="564" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 566 -->
    <ScalarVariable name="stage[5].mesh.stiffnessFromGeometry" valueReference="565" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 567 -->
    <ScalarVariable name="stage[5].geometry.module" valueReference="566" description="normal module m_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 568 -->
    <ScalarVariable name="stage[5].geometry.pressureAngle" valueReference="567" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 569 -->
    <ScalarVariable name="stage[5].geometry.helixAngle" valueReference="568" description="helix angle beta (single-pair stiffness c&apos;, virtual tooth numbers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 570 -->
    <ScalarVariable name="stage[5].geometry.faceWidth" valueReference="569" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0265"/>
    </ScalarVariable>
    <!-- index 571 -->
    <ScalarVariable name="stage[5].geometry.x_a" valueReference="570" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 572 -->
    <ScalarVariable name="stage[5].geometry.x_b" valueReference="571" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 573 -->
    <ScalarVariable name="stage[5].geometry.addendum" valueReference="572" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 574 -->
    <ScalarVariable name="stage[5].geometry.dedendum" valueReference="573" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 575 -->
    <ScalarVariable name="stage[5].mesh.stiffnessTable" valueReference="574" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 576 -->
    <ScalarVariable name="stage[5].te.table" valueReference="575" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 577 -->
    <ScalarVariable name="stage[5].mesh.dampingModel" valueReference="576" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 578 -->
    <ScalarVariable name="stage[5].mesh.k1" valueReference="577" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 579 -->
    <ScalarVariable name="stage[5].mesh.k2" valueReference="578" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 580 -->
    <ScalarVariable name="stage[5].mesh.k3" valueReference="579" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 581 -->
    <ScalarVariable name="stage[5].mesh.k1m" valueReference="580" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 582 -->
    <ScalarVariable name="stage[5].mesh.k2m" valueReference="581" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 583 -->
    <ScalarVariable name="stage[5].mesh.k3m" valueReference="582" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 584 -->
    <ScalarVariable name="stage[5].mesh.c2" valueReference="583" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 585 -->
    <ScalarVariable name="stage[5].mesh.restitution" valueReference="584" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 586 -->
    <ScalarVariable name="stage[5].mesh.v_min" valueReference="585" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 587 -->
    <ScalarVariable name="stage[5].mesh.E" valueReference="586" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 588 -->
    <ScalarVariable name="stage[5].mesh.nu" valueReference="587" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 589 -->
    <ScalarVariable name="stage[5].mesh.toothWidth" valueReference="588" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 590 -->
    <ScalarVariable name="stage[5].backlash.amplitude[1]" valueReference="589" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 591 -->
    <ScalarVariable name="stage[5].backlash.amplitude[2]" valueReference="590" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 592 -->
    <ScalarVariable name="stage[5].backlash.amplitude[3]" valueReference="591" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 593 -->
    <ScalarVariable name="stage[5].backlash.amplitude[4]" valueReference="592" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 594 -->
    <ScalarVariable name="stage[5].backlash.order[1]" valueReference="593" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 595 -->
    <ScalarVariable name="stage[5].backlash.order[2]" valueReference="594" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 596 -->
    <ScalarVariable name="stage[5].backlash.order[3]" valueReference="595" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 597 -->
    <ScalarVariable name="stage[5].backlash.order[4]" valueReference="596" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 598 -->
    <ScalarVariable name="stage[5].backlash.phase[1]" valueReference="597" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 599 -->
    <ScalarVariable name="stage[5].backlash.phase[2]" valueReference="598" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 600 -->
    <ScalarVariable name="stage[5].backlash.phase[3]" valueReference="599" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 601 -->
    <ScalarVariable name="stage[5].backlash.phase[4]" valueReference="600" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 602 -->
    <ScalarVariable name="stage[5].backlash.b1" valueReference="601" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 603 -->
    <ScalarVariable name="stage[5].backlash.b2" valueReference="602" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 604 -->
    <ScalarVariable name="stage[5].backlash.intensity" valueReference="603" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 605 -->
    <ScalarVariable name="stage[5].backlash.seed" valueReference="604" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 606 -->
    <ScalarVariable name="stage[5].backlash.noiseStep" valueReference="605" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 607 -->
    <ScalarVariable name="stage[5].backlash.wearRate" valueReference="606" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 608 -->
    <ScalarVariable name="stage[6].J_a" valueReference="607" description="pinion inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.0011"/>
    </ScalarVariable>
    <!-- index 609 -->
    <ScalarVariable name="stage[6].J_b" valueReference="608" description="wheel inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="1.12"/>
    </ScalarVariable>
    <!-- index 610 -->
    <ScalarVariable name="stage[6].rb_a" valueReference="609" description="pinion base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0328892417275068"/>
    </ScalarVariable>
    <!-- index 611 -->
    <ScalarVariable name="stage[6].rb_b" valueReference="610" description="wheel base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.1996846819170055"/>
    </ScalarVariable>
    <!-- index 612 -->
    <ScalarVariable name="stage[6].z_a" valueReference="611" description="pinion teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="14"/>
    </ScalarVariable>
    <!-- index 613 -->
    <ScalarVariable name="stage[6].z_b" valueReference="612" description="wheel teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="85"/>
    </ScalarVariable>
    <!-- index 614 -->
    <ScalarVariable name="stage[6].backlash" valueReference="613" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0002"/>
    </ScalarVariable>
    <!-- index 615 -->
    <ScalarVariable name="stage[6].mesh.d" valueReference="614" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    </ScalarVariable>
    <!-- index 616 -->
    <ScalarVariable name="stage[6].mesh.d_gap" valueReference="615" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 617 -->
    <ScalarVariable name="stage[6].mesh.noPulling" valueReference="616" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 618 -->
    <ScalarVariable name="stage[6].excitation" valueReference="617" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 619 -->
    <ScalarVariable name="stage[6].w_ref" valueReference="618" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 620 -->
    <ScalarVariable name="stage[6].mesh.phase0" valueReference="619" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 621 -->
    <ScalarVariable name="stage[6].mesh.stiffnessModel" valueReference="620" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 622 -->
    <ScalarVariable name="stage[6].mesh.k_mean" valueReference="621" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    </ScalarVariable>
    <!-- index 623 -->
    <ScalarVariable name="stage[6].mesh.contactRatio" valueReference="622" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 624 -->
    <ScalarVariable name="stage[6].mesh.k_min" valueReference="623" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 625 -->
    <ScalarVariable name="stage[6].mesh.k_max" valueReference="624" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 626 -->
    <ScalarVariable name="stage[6].mesh.rampFraction" valueReference="625" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 627 -->
    <ScalarVariable name="stage[6].mesh.k_cos[1]" valueReference="626" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0"/>
    </ScalarVariable>
    <!-- index 628 -->
    <ScalarVariable name="stage[6].mesh.k_cos[2]" valueReference="627" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 629 -->
    <ScalarVariable name="stage[6].mesh.k_cos[3]" valueReference="628" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 630 -->
    <ScalarVariable name="stage[6].mesh.k_cos[4]" valueReference="629" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 631 -->
    <ScalarVariable name="stage[6].mesh.k_cos[5]" valueReference="630" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 632 -->
    <ScalarVariable name="stage[6].mesh.k_cos[6]" valueReference="631" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 633 -->
    <ScalarVariable name="stage[6].mesh.k_cos[7]" valueReference="632" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 634 -->
    <ScalarVariable name="stage[6].mesh.k_cos[8]" valueReference="633" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 635 -->
    <ScalarVariable name="stage[6].mesh.k_sin[1]" valueReference="634" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 636 -->
    <ScalarVariable name="stage[6].mesh.k_sin[2]" valueReference="635" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 637 -->
    <ScalarVariable name="stage[6].mesh.k_sin[3]" valueReference="636" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 638 -->
    <ScalarVariable name="stage[6].mesh.k_sin[4]" valueReference="637" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 639 -->
    <ScalarVariable name="stage[6].mesh.k_sin[5]" valueReference="638" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 640 -->
    <ScalarVariable name="stage[6].mesh.k_sin[6]" valueReference="639" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 641 -->
    <ScalarVariable name="stage[6].mesh.k_sin[7]" valueReference="640" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 642 -->
    <ScalarVariable name="stage[6].mesh.k_sin[8]" valueReference="641" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 643 -->
    <ScalarVariable name="stage[6].te.amplitude[1]" valueReference="642" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="1e-5"/>
    </ScalarVariable>
    <!-- index 644 -->
    <ScalarVariable name="stage[6].te.amplitude[2]" valueReference="643" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 645 -->
    <ScalarVariable name="stage[6].te.amplitude[3]" valueReference="644" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 646 -->
    <ScalarVariable name="stage[6].te.amplitude[4]" valueReference="645" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 647 -->
    <ScalarVariable name="stage[6].te.amplitude[5]" valueReference="646" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 648 -->
    <ScalarVariable name="stage[6].te.amplitude[6]" valueReference="647" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 649 -->
    <ScalarVariable name="stage[6].te.amplitude[7]" valueReference="648" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 650 -->
    <ScalarVariable name="stage[6].te.amplitude[8]" valueReference="649" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 651 -->
    <ScalarVariable name="stage[6].te.order[1]" valueReference="650" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 652 -->
    <ScalarVariable name="stage[6].te.order[2]" valueReference="651" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 653 -->
    <ScalarVariable name="stage[6].te.order[3]" valueReference="652" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 654 -->
    <ScalarVariable name="stage[6].te.order[4]" valueReference="653" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 655 -->
    <ScalarVariable name="stage[6].te.order[5]" valueReference="654" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 656 -->
    <ScalarVariable name="stage[6].te.order[6]" valueReference="655" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 657 -->
    <ScalarVariable name="stage[6].te.order[7]" valueReference="656" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 658 -->
    <ScalarVariable name="stage[6].te.order[8]" valueReference="657" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 659 -->
    <ScalarVariable name="stage[6].te.phase[1]" valueReference="658" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 660 -->
    <ScalarVariable name="stage[6].te.phase[2]" valueReference="659" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 661 -->
    <ScalarVariable name="stage[6].te.phase[3]" valueReference="660" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 662 -->
    <ScalarVariable name="stage[6].te.phase[4]" valueReference="661" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 663 -->
    <ScalarVariable name="stage[6].te.phase[5]" valueReference="662" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 664 -->
    <ScalarVariable name="stage[6].te.phase[6]" valueReference="663" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 665 -->
    <ScalarVariable name="stage[6].te.phase[7]" valueReference="664" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 666 -->
    <ScalarVariable name="stage[6].te.phase[8]" valueReference="665" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 667 -->
    <ScalarVariable name="stage[6].mesh.stiffnessFromGeometry" valueReference="666" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 668 -->
    <ScalarVariable name="stage[6].geometry.module" valueReference="667" description="normal module m_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 669 -->
    <ScalarVariable name="stage[6].geometry.pressureAngle" valueReference="668" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 670 -->
    <ScalarVariable name="stage[6].geometry.helixAngle" valueReference="669" description="helix angle beta (single-pair stiffness c&apos;, virtual tooth numbers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 671 -->
    <ScalarVariable name="stage[6].geometry.faceWidth" valueReference="670" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0265"/>
    </ScalarVariable>
    <!-- index 672 -->
    <ScalarVariable name="stage[6].geometry.x_a" valueReference="671" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 673 -->
    <ScalarVariable name="stage[6].geometry.x_b" valueReference="672" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 674 -->
    <ScalarVariable name="stage[6].geometry.addendum" valueReference="673" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 675 -->
    <ScalarVariable name="stage[6].geometry.dedendum" valueReference="674" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 676 -->
    <ScalarVariable name="stage[6].mesh.stiffnessTable" valueReference="675" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 677 -->
    <ScalarVariable name="stage[6].te.table" valueReference="676" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 678 -->
    <ScalarVariable name="stage[6].mesh.dampingModel" valueReference="677" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 679 -->
    <ScalarVariable name="stage[6].mesh.k1" valueReference="678" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 680 -->
    <ScalarVariable name="stage[6].mesh.k2" valueReference="679" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 681 -->
    <ScalarVariable name="stage[6].mesh.k3" valueReference="680" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 682 -->
    <ScalarVariable name="stage[6].mesh.k1m" valueReference="681" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 683 -->
    <ScalarVariable name="stage[6].mesh.k2m" valueReference="682" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 684 -->
    <ScalarVariable name="stage[6].mesh.k3m" valueReference="683" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 685 -->
    <ScalarVariable name="stage[6].mesh.c2" valueReference="684" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 686 -->
    <ScalarVariable name="stage[6].mesh.restitution" valueReference="685" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 687 -->
    <ScalarVariable name="stage[6].mesh.v_min" valueReference="686" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 688 -->
    <ScalarVariable name="stage[6].mesh.E" valueReference="687" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 689 -->
    <ScalarVariable name="stage[6].mesh.nu" valueReference="688" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 690 -->
    <ScalarVariable name="stage[6].mesh.toothWidth" valueReference="689" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 691 -->
    <ScalarVariable name="stage[6].backlash.amplitude[1]" valueReference="690" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 692 -->
    <ScalarVariable name="stage[6].backlash.amplitude[2]" valueReference="691" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 693 -->
    <ScalarVariable name="stage[6].backlash.amplitude[3]" valueReference="692" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 694 -->
    <ScalarVariable name="stage[6].backlash.amplitude[4]" valueReference="693" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 695 -->
    <ScalarVariable name="stage[6].backlash.order[1]" valueReference="694" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 696 -->
    <ScalarVariable name="stage[6].backlash.order[2]" valueReference="695" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 697 -->
    <ScalarVariable name="stage[6].backlash.order[3]" valueReference="696" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 698 -->
    <ScalarVariable name="stage[6].backlash.order[4]" valueReference="697" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 699 -->
    <ScalarVariable name="stage[6].backlash.phase[1]" valueReference="698" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 700 -->
    <ScalarVariable name="stage[6].backlash.phase[2]" valueReference="699" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 701 -->
    <ScalarVariable name="stage[6].backlash.phase[3]" valueReference="700" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 702 -->
    <ScalarVariable name="stage[6].backlash.phase[4]" valueReference="701" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 703 -->
    <ScalarVariable name="stage[6].backlash.b1" valueReference="702" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 704 -->
    <ScalarVariable name="stage[6].backlash.b2" valueReference="703" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 705 -->
    <ScalarVariable name="stage[6].backlash.intensity" valueReference="704" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 706 -->
    <ScalarVariable name="stage[6].backlash.seed" valueReference="705" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 707 -->
    <ScalarVariable name="stage[6].backlash.noiseStep" valueReference="706" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 708 -->
    <ScalarVariable name="stage[6].backlash.wearRate" valueReference="707" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 709 -->
    <ScalarVariable name="stage[7].J_a" valueReference="708" description="pinion inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.0011"/>
    </ScalarVariable>
    <!-- index 710 -->
    <ScalarVariable name="stage[7].J_b" valueReference="709" description="wheel inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="1.12"/>
    </ScalarVariable>
    <!-- index 711 -->
    <ScalarVariable name="stage[7].rb_a" valueReference="710" description="pinion base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0328892417275068"/>
    </ScalarVariable>
    <!-- index 712 -->
    <ScalarVariable name="stage[7].rb_b" valueReference="711" description="wheel base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.1996846819170055"/>
    </ScalarVariable>
    <!-- index 713 -->
    <ScalarVariable name="stage[7].z_a" valueReference="712" description="pinion teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="14"/>
    </ScalarVariable>
    <!-- index 714 -->
    <ScalarVariable name="stage[7].z_b" valueReference="713" description="wheel teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="85"/>
    </ScalarVariable>
    <!-- index 715 -->
    <ScalarVariable name="stage[7].backlash" valueReference="714" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0002"/>
    </ScalarVariable>
    <!-- index 716 -->
    <ScalarVariable name="stage[7].mesh.d" valueReference="715" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    </ScalarVariable>
    <!-- index 717 -->
    <ScalarVariable name="stage[7].mesh.d_gap" valueReference="716" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 718 -->
    <ScalarVariable name="stage[7].mesh.noPulling" valueReference="717" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 719 -->
    <ScalarVariable name="stage[7].excitation" valueReference="718" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 720 -->
    <ScalarVariable name="stage[7].w_ref" valueReference="719" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 721 -->
    <ScalarVariable name="stage[7].mesh.phase0" valueReference="720" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 722 -->
    <ScalarVariable name="stage[7].mesh.stiffnessModel" valueReference="721" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 723 -->
    <ScalarVariable name="stage[7].mesh.k_mean" valueReference="722" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    </ScalarVariable>
    <!-- index 724 -->
    <ScalarVariable name="stage[7].mesh.contactRatio" valueReference="723" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 725 -->
    <ScalarVariable name="stage[7].mesh.k_min" valueReference="724" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 726 -->
    <ScalarVariable name="stage[7].mesh.k_max" valueReference="725" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 727 -->
    <ScalarVariable name="stage[7].mesh.rampFraction" valueReference="726" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 728 -->
    <ScalarVariable name="stage[7].mesh.k_cos[1]" valueReference="727" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0"/>
    </ScalarVariable>
    <!-- index 729 -->
    <ScalarVariable name="stage[7].mesh.k_cos[2]" valueReference="728" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 730 -->
    <ScalarVariable name="stage[7].mesh.k_cos[3]" valueReference="729" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 731 -->
    <ScalarVariable name="stage[7].mesh.k_cos[4]" valueReference="730" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 732 -->
    <ScalarVariable name="stage[7].mesh.k_cos[5]" valueReference="731" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 733 -->
    <ScalarVariable name="stage[7].mesh.k_cos[6]" valueReference="732" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 734 -->
    <ScalarVariable name="stage[7].mesh.k_cos[7]" valueReference="733" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 735 -->
    <ScalarVariable name="stage[7].mesh.k_cos[8]" valueReference="734" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 736 -->
    <ScalarVariable name="stage[7].mesh.k_sin[1]" valueReference="735" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 737 -->
    <ScalarVariable name="stage[7].mesh.k_sin[2]" valueReference="736" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 738 -->
    <ScalarVariable name="stage[7].mesh.k_sin[3]" valueReference="737" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 739 -->
    <ScalarVariable name="stage[7].mesh.k_sin[4]" valueReference="738" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 740 -->
    <ScalarVariable name="stage[7].mesh.k_sin[5]" valueReference="739" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 741 -->
    <ScalarVariable name="stage[7].mesh.k_sin[6]" valueReference="740" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 742 -->
    <ScalarVariable name="stage[7].mesh.k_sin[7]" valueReference="741" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 743 -->
    <ScalarVariable name="stage[7].mesh.k_sin[8]" valueReference="742" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 744 -->
    <ScalarVariable name="stage[7].te.amplitude[1]" valueReference="743" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="1e-5"/>
    </ScalarVariable>
    <!-- index 745 -->
    <ScalarVariable name="stage[7].te.amplitude[2]" valueReference="744" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 746 -->
    <ScalarVariable name="stage[7].te.amplitude[3]" valueReference="745" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 747 -->
    <ScalarVariable name="stage[7].te.amplitude[4]" valueReference="746" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 748 -->
    <ScalarVariable name="stage[7].te.amplitude[5]" valueReference="747" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 749 -->
    <ScalarVariable name="stage[7].te.amplitude[6]" valueReference="748" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 750 -->
    <ScalarVariable name="stage[7].te.amplitude[7]" valueReference="749" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 751 -->
    <ScalarVariable name="stage[7].te.amplitude[8]" valueReference="750" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 752 -->
    <ScalarVariable name="stage[7].te.order[1]" valueReference="751" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 753 -->
    <ScalarVariable name="stage[7].te.order[2]" valueReference="752" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 754 -->
    <ScalarVariable name="stage[7].te.order[3]" valueReference="753" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 755 -->
    <ScalarVariable name="stage[7].te.order[4]" valueReference="754" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 756 -->
    <ScalarVariable name="stage[7].te.order[5]" valueReference="755" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 757 -->
    <ScalarVariable name="stage[7].te.order[6]" valueReference="756" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 758 -->
    <ScalarVariable name="stage[7].te.order[7]" valueReference="757" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 759 -->
    <ScalarVariable name="stage[7].te.order[8]" valueReference="758" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 760 -->
    <ScalarVariable name="stage[7].te.phase[1]" valueReference="759" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 761 -->
    <ScalarVariable name="stage[7].te.phase[2]" valueReference="760" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 762 -->
    <ScalarVariable name="stage[7].te.phase[3]" valueReference="761" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 763 -->
    <ScalarVariable name="stage[7].te.phase[4]" valueReference="762" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 764 -->
    <ScalarVariable name="stage[7].te.phase[5]" valueReference="763" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 765 -->
    <ScalarVariable name="stage[7].te.phase[6]" valueReference="764" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 766 -->
    <ScalarVariable name="stage[7].te.phase[7]" valueReference="765" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 767 -->
    <ScalarVariable name="stage[7].te.phase[8]" valueReference="766" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 768 -->
    <ScalarVariable name="stage[7].mesh.stiffnessFromGeometry" valueReference="767" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 769 -->
    <ScalarVariable name="stage[7].geometry.module" valueReference="768" description="normal module m_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 770 -->
    <ScalarVariable name="stage[7].geometry.pressureAngle" valueReference="769" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 771 -->
    <ScalarVariable name="stage[7].geometry.helixAngle" valueReference="770" description="helix angle beta (single-pair stiffness c&apos;, virtual tooth numbers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 772 -->
    <ScalarVariable name="stage[7].geometry.faceWidth" valueReference="771" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0265"/>
    </ScalarVariable>
    <!-- index 773 -->
    <ScalarVariable name="stage[7].geometry.x_a" valueReference="772" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 774 -->
    <ScalarVariable name="stage[7].geometry.x_b" valueReference="773" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 775 -->
    <ScalarVariable name="stage[7].geometry.addendum" valueReference="774" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 776 -->
    <ScalarVariable name="stage[7].geometry.dedendum" valueReference="775" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 777 -->
    <ScalarVariable name="stage[7].mesh.stiffnessTable" valueReference="776" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 778 -->
    <ScalarVariable name="stage[7].te.table" valueReference="777" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 779 -->
    <ScalarVariable name="stage[7].mesh.dampingModel" valueReference="778" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 780 -->
    <ScalarVariable name="stage[7].mesh.k1" valueReference="779" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 781 -->
    <ScalarVariable name="stage[7].mesh.k2" valueReference="780" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 782 -->
    <ScalarVariable name="stage[7].mesh.k3" valueReference="781" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 783 -->
    <ScalarVariable name="stage[7].mesh.k1m" valueReference="782" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 784 -->
    <ScalarVariable name="stage[7].mesh.k2m" valueReference="783" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 785 -->
    <ScalarVariable name="stage[7].mesh.k3m" valueReference="784" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 786 -->
    <ScalarVariable name="stage[7].mesh.c2" valueReference="785" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 787 -->
    <ScalarVariable name="stage[7].mesh.restitution" valueReference="786" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 788 -->
    <ScalarVariable name="stage[7].mesh.v_min" valueReference="787" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 789 -->
    <ScalarVariable name="stage[7].mesh.E" valueReference="788" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 790 -->
    <ScalarVariable name="stage[7].mesh.nu" valueReference="789" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 791 -->
    <ScalarVariable name="stage[7].mesh.toothWidth" valueReference="790" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 792 -->
    <ScalarVariable name="stage[7].backlash.amplitude[1]" valueReference="791" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 793 -->
    <ScalarVariable name="stage[7].backlash.amplitude[2]" valueReference="792" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 794 -->
    <ScalarVariable name="stage[7].backlash.amplitude[3]" valueReference="793" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 795 -->
    <ScalarVariable name="stage[7].backlash.amplitude[4]" valueReference="794" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 796 -->
    <ScalarVariable name="stage[7].backlash.order[1]" valueReference="795" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 797 -->
    <ScalarVariable name="stage[7].backlash.order[2]" valueReference="796" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 798 -->
    <ScalarVariable name="stage[7].backlash.order[3]" valueReference="797" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 799 -->
    <ScalarVariable name="stage[7].backlash.order[4]" valueReference="798" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 800 -->
    <ScalarVariable name="stage[7].backlash.phase[1]" valueReference="799" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 801 -->
    <ScalarVariable name="stage[7].backlash.phase[2]" valueReference="800" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 802 -->
    <ScalarVariable name="stage[7].backlash.phase[3]" valueReference="801" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 803 -->
    <ScalarVariable name="stage[7].backlash.phase[4]" valueReference="802" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 804 -->
    <ScalarVariable name="stage[7].backlash.b1" valueReference="803" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 805 -->
    <ScalarVariable name="stage[7].backlash.b2" valueReference="804" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 806 -->
    <ScalarVariable name="stage[7].backlash.intensity" valueReference="805" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 807 -->
    <ScalarVariable name="stage[7].backlash.seed" valueReference="806" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 808 -->
    <ScalarVariable name="stage[7].backlash.noiseStep" valueReference="807" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 809 -->
    <ScalarVariable name="stage[7].backlash.wearRate" valueReference="808" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 810 -->
    <ScalarVariable name="stage[8].J_a" valueReference="809" description="pinion inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.0011"/>
    </ScalarVariable>
    <!-- index 811 -->
    <ScalarVariable name="stage[8].J_b" valueReference="810" description="wheel inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="1.12"/>
    </ScalarVariable>
    <!-- index 812 -->
    <ScalarVariable name="stage[8].rb_a" valueReference="811" description="pinion base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0328892417275068"/>
    </ScalarVariable>
    <!-- index 813 -->
    <ScalarVariable name="stage[8].rb_b" valueReference="812" description="wheel base radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.1996846819170055"/>
    </ScalarVariable>
    <!-- index 814 -->
    <ScalarVariable name="stage[8].z_a" valueReference="813" description="pinion teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="14"/>
    </ScalarVariable>
    <!-- index 815 -->
    <ScalarVariable name="stage[8].z_b" valueReference="814" description="wheel teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="85"/>
    </ScalarVariable>
    <!-- index 816 -->
    <ScalarVariable name="stage[8].backlash" valueReference="815" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0002"/>
    </ScalarVariable>
    <!-- index 817 -->
    <ScalarVariable name="stage[8].mesh.d" valueReference="816" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    </ScalarVariable>
    <!-- index 818 -->
    <ScalarVariable name="stage[8].mesh.d_gap" valueReference="817" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 819 -->
    <ScalarVariable name="stage[8].mesh.noPulling" valueReference="818" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 820 -->
    <ScalarVariable name="stage[8].excitation" valueReference="819" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 821 -->
    <ScalarVariable name="stage[8].w_ref" valueReference="820" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 822 -->
    <ScalarVariable name="stage[8].mesh.phase0" valueReference="821" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 823 -->
    <ScalarVariable name="stage[8].mesh.stiffnessModel" valueReference="822" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 824 -->
    <ScalarVariable name="stage[8].mesh.k_mean" valueReference="823" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    </ScalarVariable>
    <!-- index 825 -->
    <ScalarVariable name="stage[8].mesh.contactRatio" valueReference="824" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 826 -->
    <ScalarVariable name="stage[8].mesh.k_min" valueReference="825" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 827 -->
    <ScalarVariable name="stage[8].mesh.k_max" valueReference="826" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 828 -->
    <ScalarVariable name="stage[8].mesh.rampFraction" valueReference="827" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 829 -->
    <ScalarVariable name="stage[8].mesh.k_cos[1]" valueReference="828" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0"/>
    </ScalarVariable>
    <!-- index 830 -->
    <ScalarVariable name="stage[8].mesh.k_cos[2]" valueReference="829" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 831 -->
    <ScalarVariable name="stage[8].mesh.k_cos[3]" valueReference="830" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 832 -->
    <ScalarVariable name="stage[8].mesh.k_cos[4]" valueReference="831" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 833 -->
    <ScalarVariable name="stage[8].mesh.k_cos[5]" valueReference="832" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 834 -->
    <ScalarVariable name="stage[8].mesh.k_cos[6]" valueReference="833" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 835 -->
    <ScalarVariable name="stage[8].mesh.k_cos[7]" valueReference="834" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 836 -->
    <ScalarVariable name="stage[8].mesh.k_cos[8]" valueReference="835" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 837 -->
    <ScalarVariable name="stage[8].mesh.k_sin[1]" valueReference="836" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 838 -->
    <ScalarVariable name="stage[8].mesh.k_sin[2]" valueReference="837" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 839 -->
    <ScalarVariable name="stage[8].mesh.k_sin[3]" valueReference="838" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 840 -->
    <ScalarVariable name="stage[8].mesh.k_sin[4]" valueReference="839" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 841 -->
    <ScalarVariable name="stage[8].mesh.k_sin[5]" valueReference="840" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 842 -->
    <ScalarVariable name="stage[8].mesh.k_sin[6]" valueReference="841" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 843 -->
    <ScalarVariable name="stage[8].mesh.k_sin[7]" valueReference="842" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 844 -->
    <ScalarVariable name="stage[8].mesh.k_sin[8]" valueReference="843" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 845 -->
    <ScalarVariable name="stage[8].te.amplitude[1]" valueReference="844" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="1e-5"/>
    </ScalarVariable>
    <!-- index 846 -->
    <ScalarVariable name="stage[8].te.amplitude[2]" valueReference="845" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 847 -->
    <ScalarVariable name="stage[8].te.amplitude[3]" valueReference="846" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 848 -->
    <ScalarVariable name="stage[8].te.amplitude[4]" valueReference="847" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 849 -->
    <ScalarVariable name="stage[8].te.amplitude[5]" valueReference="848" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 850 -->
    <ScalarVariable name="stage[8].te.amplitude[6]" valueReference="849" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 851 -->
    <ScalarVariable name="stage[8].te.amplitude[7]" valueReference="850" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 852 -->
    <ScalarVariable name="stage[8].te.amplitude[8]" valueReference="851" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 853 -->
    <ScalarVariable name="stage[8].te.order[1]" valueReference="852" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 854 -->
    <ScalarVariable name="stage[8].te.order[2]" valueReference="853" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 855 -->
    <ScalarVariable name="stage[8].te.order[3]" valueReference="854" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 856 -->
    <ScalarVariable name="stage[8].te.order[4]" valueReference="855" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 857 -->
    <ScalarVariable name="stage[8].te.order[5]" valueReference="856" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 858 -->
    <ScalarVariable name="stage[8].te.order[6]" valueReference="857" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 859 -->
    <ScalarVariable name="stage[8].te.order[7]" valueReference="858" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 860 -->
    <ScalarVariable name="stage[8].te.order[8]" valueReference="859" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 861 -->
    <ScalarVariable name="stage[8].te.phase[1]" valueReference="860" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 862 -->
    <ScalarVariable name="stage[8].te.phase[2]" valueReference="861" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 863 -->
    <ScalarVariable name="stage[8].te.phase[3]" valueReference="862" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 864 -->
    <ScalarVariable name="stage[8].te.phase[4]" valueReference="863" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 865 -->
    <ScalarVariable name="stage[8].te.phase[5]" valueReference="864" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 866 -->
    <ScalarVariable name="stage[8].te.phase[6]" valueReference="865" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 867 -->
    <ScalarVariable name="stage[8].te.phase[7]" valueReference="866" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 868 -->
    <ScalarVariable name="stage[8].te.phase[8]" valueReference="867" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 869 -->
    <ScalarVariable name="stage[8].mesh.stiffnessFromGeometry" valueReference="868" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 870 -->
    <ScalarVariable name="stage[8].geometry.module" valueReference="869" description="normal module m_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 871 -->
    <ScalarVariable name="stage[8].geometry.pressureAngle" valueReference="870" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 872 -->
    <ScalarVariable name="stage[8].geometry.helixAngle" valueReference="871" description="helix angle beta (single-pair stiffness c&apos;, virtual tooth numbers)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 873 -->
    <ScalarVariable name="stage[8].geometry.faceWidth" valueReference="872" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0265"/>
    </ScalarVariable>
    <!-- index 874 -->
    <ScalarVariable name="stage[8].geometry.x_a" valueReference="873" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 875 -->
    <ScalarVariable name="stage[8].geometry.x_b" valueReference="874" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 876 -->
    <ScalarVariable name="stage[8].geometry.addendum" valueReference="875" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 877 -->
    <ScalarVariable name="stage[8].geometry.dedendum" valueReference="876" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 878 -->
    <ScalarVariable name="stage[8].mesh.stiffnessTable" valueReference="877" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 879 -->
    <ScalarVariable name="stage[8].te.table" valueReference="878" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 880 -->
    <ScalarVariable name="stage[8].mesh.dampingModel" valueReference="879" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 881 -->
    <ScalarVariable name="stage[8].mesh.k1" valueReference="880" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 882 -->
    <ScalarVariable name="stage[8].mesh.k2" valueReference="881" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 883 -->
    <ScalarVariable name="stage[8].mesh.k3" valueReference="882" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 884 -->
    <ScalarVariable name="stage[8].mesh.k1m" valueReference="883" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 885 -->
    <ScalarVariable name="stage[8].mesh.k2m" valueReference="884" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 886 -->
    <ScalarVariable name="stage[8].mesh.k3m" valueReference="885" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 887 -->
    <ScalarVariable name="stage[8].mesh.c2" valueReference="886" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 888 -->
    <ScalarVariable name="stage[8].mesh.restitution" valueReference="887" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 889 -->
    <ScalarVariable name="stage[8].mesh.v_min" valueReference="888" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 890 -->
    <ScalarVariable name="stage[8].mesh.E" valueReference="889" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 891 -->
    <ScalarVariable name="stage[8].mesh.nu" valueReference="890" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 892 -->
    <ScalarVariable name="stage[8].mesh.toothWidth" valueReference="891" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 893 -->
    <ScalarVariable name="stage[8].backlash.amplitude[1]" valueReference="892" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 894 -->
    <ScalarVariable name="stage[8].backlash.amplitude[2]" valueReference="893" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 895 -->
    <ScalarVariable name="stage[8].backlash.amplitude[3]" valueReference="894" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 896 -->
    <ScalarVariable name="stage[8].backlash.amplitude[4]" valueReference="895" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 897 -->
    <ScalarVariable name="stage[8].backlash.order[1]" valueReference="896" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 898 -->
    <ScalarVariable name="stage[8].backlash.order[2]" valueReference="897" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 899 -->
    <ScalarVariable name="stage[8].backlash.order[3]" valueReference="898" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 900 -->
    <ScalarVariable name="stage[8].backlash.order[4]" valueReference="899" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 901 -->
    <ScalarVariable name="stage[8].backlash.phase[1]" valueReference="900" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 902 -->
    <ScalarVariable name="stage[8].backlash.phase[2]" valueReference="901" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 903 -->
    <ScalarVariable name="stage[8].backlash.phase[3]" valueReference="902" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 904 -->
    <ScalarVariable name="stage[8].backlash.phase[4]" valueReference="903" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 905 -->
    <ScalarVariable name="stage[8].backlash.b1" valueReference="904" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 906 -->
    <ScalarVariable name="stage[8].backlash.b2" valueReference="905" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 907 -->
    <ScalarVariable name="stage[8].backlash.intensity" valueReference="906" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 908 -->
    <ScalarVariable name="stage[8].backlash.seed" valueReference="907" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 909 -->
    <ScalarVariable name="stage[8].backlash.noiseStep" valueReference="908" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 910 -->
    <ScalarVariable name="stage[8].backlash.wearRate" valueReference="909" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 911 -->
    <ScalarVariable name="shaft[1].shaftModel" valueReference="910" description="shaft model: 0 rigid, 1 massless spring-damper, 2 wave method" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 912 -->
    <ScalarVariable name="shaft[1].c" valueReference="911" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    </ScalarVariable>
    <!-- index 913 -->
    <ScalarVariable name="shaft[1].d" valueReference="912" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="16.353902340967025"/>
    </ScalarVariable>
    <!-- index 914 -->
    <ScalarVariable name="shaft[1].G" valueReference="913" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    </ScalarVariable>
    <!-- index 915 -->
    <ScalarVariable name="shaft[1].rho" valueReference="914" description="density (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 916 -->
    <ScalarVariable name="shaft[1].length" valueReference="915" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10000.0" start="0.68"/>
    </ScalarVariable>
    <!-- index 917 -->
    <ScalarVariable name="shaft[1].d_outer" valueReference="916" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="100.0" start="0.125"/>
    </ScalarVariable>
    <!-- index 918 -->
    <ScalarVariable name="shaft[1].d_inner" valueReference="917" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 919 -->
    <ScalarVariable name="shaft[1].waveCells" valueReference="918" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 920 -->
    <ScalarVariable name="shaft[2].shaftModel" valueReference="919" description="shaft model: 0 rigid, 1 massless spring-damper, 2 wave method" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 921 -->
    <ScalarVariable name="shaft[2].c" valueReference="920" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    </ScalarVariable>
    <!-- index 922 -->
    <ScalarVariable name="shaft[2].d" valueReference="921" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="133.2902575198275"/>
    </ScalarVariable>
    <!-- index 923 -->
    <ScalarVariable name="shaft[2].G" valueReference="922" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    </ScalarVariable>
    <!-- index 924 -->
    <ScalarVariable name="shaft[2].rho" valueReference="923" description="density (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 925 -->
    <ScalarVariable name="shaft[2].length" valueReference="924" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10000.0" start="0.67"/>
    </ScalarVariable>
    <!-- index 926 -->
    <ScalarVariable name="shaft[2].d_outer" valueReference="925" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="100.0" start="0.195"/>
    </ScalarVariable>
    <!-- index 927 -->
    <ScalarVariable name="shaft[2].d_inner" valueReference="926" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 928 -->
    <ScalarVariable name="shaft[2].waveCells" valueReference="927" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 929 -->
    <ScalarVariable name="shaft[3].shaftModel" valueReference="928" description="shaft model: 0 rigid, 1 massless spring-damper, 2 wave method" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 930 -->
    <ScalarVariable name="shaft[3].c" valueReference="929" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    </ScalarVariable>
    <!-- index 931 -->
    <ScalarVariable name="shaft[3].d" valueReference="930" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="1033.2959525751946"/>
    </ScalarVariable>
    <!-- index 932 -->
    <ScalarVariable name="shaft[3].G" valueReference="931" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    </ScalarVariable>
    <!-- index 933 -->
    <ScalarVariable name="shaft[3].rho" valueReference="932" description="density (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 934 -->
    <ScalarVariable name="shaft[3].length" valueReference="933" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10000.0" start="0.79"/>
    </ScalarVariable>
    <!-- index 935 -->
    <ScalarVariable name="shaft[3].d_outer" valueReference="934" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="100.0" start="0.33"/>
    </ScalarVariable>
    <!-- index 936 -->
    <ScalarVariable name="shaft[3].d_inner" valueReference="935" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 937 -->
    <ScalarVariable name="shaft[3].waveCells" valueReference="936" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 938 -->
    <ScalarVariable name="shaft[4].shaftModel" valueReference="937" description="shaft model: 0 rigid, 1 massless spring-damper, 2 wave method" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 939 -->
    <ScalarVariable name="shaft[4].c" valueReference="938" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    </ScalarVariable>
    <!-- index 940 -->
    <ScalarVariable name="shaft[4].d" valueReference="939" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="3960.974746121529"/>
    </ScalarVariable>
    <!-- index 941 -->
    <ScalarVariable name="shaft[4].G" valueReference="940" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    </ScalarVariable>
    <!-- index 942 -->
    <ScalarVariable name="shaft[4].rho" valueReference="941" description="density (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 943 -->
    <ScalarVariable name="shaft[4].length" valueReference="942" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10000.0" start="1.27"/>
    </ScalarVariable>
    <!-- index 944 -->
    <ScalarVariable name="shaft[4].d_outer" valueReference="943" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="100.0" start="0.42"/>
    </ScalarVariable>
    <!-- index 945 -->
    <ScalarVariable name="shaft[4].d_inner" valueReference="944" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 946 -->
    <ScalarVariable name="shaft[4].waveCells" valueReference="945" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 947 -->
    <ScalarVariable name="shaft[5].shaftModel" valueReference="946" description="shaft model: 0 rigid, 1 massless spring-damper, 2 wave method" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="2"/>
    </ScalarVariable>
    <!-- index 948 -->
    <ScalarVariable name="shaft[5].c" valueReference="947" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    </ScalarVariable>
    <!-- index 949 -->
    <ScalarVariable name="shaft[5].d" valueReference="948" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="667120.6360639496"/>
    </ScalarVariable>
    <!-- index 950 -->
    <ScalarVariable name="shaft[5].G" valueReference="949" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    </ScalarVariable>
    <!-- index 951 -->
    <ScalarVariable name="shaft[5].rho" valueReference="950" description="density (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 952 -->
    <ScalarVariable name="shaft[5].length" valueReference="951" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10000.0" start="0.59"/>
    </ScalarVariable>
    <!-- index 953 -->
    <ScalarVariable name="shaft[5].d_outer" valueReference="952" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="100.0" start="1.2"/>
    </ScalarVariable>
    <!-- index 954 -->
    <ScalarVariable name="shaft[5].d_inner" valueReference="953" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 955 -->
    <ScalarVariable name="shaft[5].waveCells" valueReference="954" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 956 -->
    <ScalarVariable name="shaft[6].shaftModel" valueReference="955" description="shaft model: 0 rigid, 1 massless spring-damper, 2 wave method" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 957 -->
    <ScalarVariable name="shaft[6].c" valueReference="956" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    </ScalarVariable>
    <!-- index 958 -->
    <ScalarVariable name="shaft[6].d" valueReference="957" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 959 -->
    <ScalarVariable name="shaft[6].G" valueReference="958" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    </ScalarVariable>
    <!-- index 960 -->
    <ScalarVariable name="shaft[6].rho" valueReference="959" description="density (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 961 -->
    <ScalarVariable name="shaft[6].length" valueReference="960" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 962 -->
    <ScalarVariable name="shaft[6].d_outer" valueReference="961" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 963 -->
    <ScalarVariable name="shaft[6].d_inner" valueReference="962" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 964 -->
    <ScalarVariable name="shaft[6].waveCells" valueReference="963" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 965 -->
    <ScalarVariable name="shaft[7].shaftModel" valueReference="964" description="shaft model: 0 rigid, 1 massless spring-damper, 2 wave method" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 966 -->
    <ScalarVariable name="shaft[7].c" valueReference="965" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    </ScalarVariable>
    <!-- index 967 -->
    <ScalarVariable name="shaft[7].d" valueReference="966" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 968 -->
    <ScalarVariable name="shaft[7].G" valueReference="967" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    </ScalarVariable>
    <!-- index 969 -->
    <ScalarVariable name="shaft[7].rho" valueReference="968" description="density (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 970 -->
    <ScalarVariable name="shaft[7].length" valueReference="969" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 971 -->
    <ScalarVariable name="shaft[7].d_outer" valueReference="970" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 972 -->
    <ScalarVariable name="shaft[7].d_inner" valueReference="971" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 973 -->
    <ScalarVariable name="shaft[7].waveCells" valueReference="972" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 974 -->
    <ScalarVariable name="shaft[8].shaftModel" valueReference="973" description="shaft model: 0 rigid, 1 massless spring-damper, 2 wave method" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 975 -->
    <ScalarVariable name="shaft[8].c" valueReference="974" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    </ScalarVariable>
    <!-- index 976 -->
    <ScalarVariable name="shaft[8].d" valueReference="975" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 977 -->
    <ScalarVariable name="shaft[8].G" valueReference="976" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    </ScalarVariable>
    <!-- index 978 -->
    <ScalarVariable name="shaft[8].rho" valueReference="977" description="density (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 979 -->
    <ScalarVariable name="shaft[8].length" valueReference="978" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 980 -->
    <ScalarVariable name="shaft[8].d_outer" valueReference="979" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 981 -->
    <ScalarVariable name="shaft[8].d_inner" valueReference="980" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 982 -->
    <ScalarVariable name="shaft[8].waveCells" valueReference="981" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 983 -->
    <ScalarVariable name="shaft[9].shaftModel" valueReference="982" description="shaft model: 0 rigid, 1 massless spring-damper, 2 wave method" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 984 -->
    <ScalarVariable name="shaft[9].c" valueReference="983" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165"/>
    </ScalarVariable>
    <!-- index 985 -->
    <ScalarVariable name="shaft[9].d" valueReference="984" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 986 -->
    <ScalarVariable name="shaft[9].G" valueReference="985" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0"/>
    </ScalarVariable>
    <!-- index 987 -->
    <ScalarVariable name="shaft[9].rho" valueReference="986" description="density (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.001" max="100000.0" start="7850.0"/>
    </ScalarVariable>
    <!-- index 988 -->
    <ScalarVariable name="shaft[9].length" valueReference="987" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0001" max="10000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 989 -->
    <ScalarVariable name="shaft[9].d_outer" valueReference="988" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="100.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 990 -->
    <ScalarVariable name="shaft[9].d_inner" valueReference="989" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 991 -->
    <ScalarVariable name="shaft[9].waveCells" valueReference="990" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="100000" start="0"/>
    </ScalarVariable>
    <!-- index 992 -->
    <ScalarVariable name="motor.coupling" valueReference="991" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque): 1 torque: the input &lt;flange&gt;.tau, 2 TLM: tau = &lt;flange&gt;.c + &lt;flange&gt;.c_rate*(t - t_step) - &lt;flange&gt;.Zc*w from the transmission-line inputs" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 993 -->
    <ScalarVariable name="motor.c" valueReference="992" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 994 -->
    <ScalarVariable name="motor.c_rate" valueReference="993" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous">
      <Real unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 995 -->
    <ScalarVariable name="motor.Zc" valueReference="994" description="TLM: characteristic impedance of the line" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 996 -->
    <ScalarVariable name="motor.tau_line" valueReference="995" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 997 -->
    <ScalarVariable name="load.coupling" valueReference="996" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque): 1 torque: the input &lt;flange&gt;.tau, 2 TLM: tau = &lt;flange&gt;.c + &lt;flange&gt;.c_rate*(t - t_step) - &lt;flange&gt;.Zc*w from the transmission-line inputs" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 998 -->
    <ScalarVariable name="load.c" valueReference="997" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 999 -->
    <ScalarVariable name="load.c_rate" valueReference="998" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous">
      <Real unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 1000 -->
    <ScalarVariable name="load.Zc" valueReference="999" description="TLM: characteristic impedance of the line" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 1001 -->
    <ScalarVariable name="load.tau_line" valueReference="1000" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 1002 -->
    <ScalarVariable name="state.phi_0" valueReference="1001" description="motor rotor angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="1.0"/>
    </ScalarVariable>
    <!-- index 1003 -->
    <ScalarVariable name="state.w_0" valueReference="1002" description="motor rotor speed" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" nominal="100.0"/>
    </ScalarVariable>
    <!-- index 1004 -->
    <ScalarVariable name="state.q[1]" valueReference="1003" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1005 -->
    <ScalarVariable name="state.q_dot[1]" valueReference="1004" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1006 -->
    <ScalarVariable name="state.q[2]" valueReference="1005" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1007 -->
    <ScalarVariable name="state.q_dot[2]" valueReference="1006" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1008 -->
    <ScalarVariable name="state.q[3]" valueReference="1007" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1009 -->
    <ScalarVariable name="state.q_dot[3]" valueReference="1008" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1010 -->
    <ScalarVariable name="state.q[4]" valueReference="1009" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1011 -->
    <ScalarVariable name="state.q_dot[4]" valueReference="1010" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1012 -->
    <ScalarVariable name="state.q[5]" valueReference="1011" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1013 -->
    <ScalarVariable name="state.q_dot[5]" valueReference="1012" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1014 -->
    <ScalarVariable name="state.q[6]" valueReference="1013" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1015 -->
    <ScalarVariable name="state.q_dot[6]" valueReference="1014" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1016 -->
    <ScalarVariable name="state.q[7]" valueReference="1015" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1017 -->
    <ScalarVariable name="state.q_dot[7]" valueReference="1016" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1018 -->
    <ScalarVariable name="state.q[8]" valueReference="1017" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1019 -->
    <ScalarVariable name="state.q_dot[8]" valueReference="1018" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1020 -->
    <ScalarVariable name="state.q[9]" valueReference="1019" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1021 -->
    <ScalarVariable name="state.q_dot[9]" valueReference="1020" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1022 -->
    <ScalarVariable name="state.q[10]" valueReference="1021" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1023 -->
    <ScalarVariable name="state.q_dot[10]" valueReference="1022" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1024 -->
    <ScalarVariable name="state.q[11]" valueReference="1023" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1025 -->
    <ScalarVariable name="state.q_dot[11]" valueReference="1024" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1026 -->
    <ScalarVariable name="state.q[12]" valueReference="1025" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1027 -->
    <ScalarVariable name="state.q_dot[12]" valueReference="1026" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1028 -->
    <ScalarVariable name="state.q[13]" valueReference="1027" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1029 -->
    <ScalarVariable name="state.q_dot[13]" valueReference="1028" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1030 -->
    <ScalarVariable name="state.q[14]" valueReference="1029" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1031 -->
    <ScalarVariable name="state.q_dot[14]" valueReference="1030" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1032 -->
    <ScalarVariable name="state.q[15]" valueReference="1031" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1033 -->
    <ScalarVariable name="state.q_dot[15]" valueReference="1032" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1034 -->
    <ScalarVariable name="state.q[16]" valueReference="1033" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1035 -->
    <ScalarVariable name="state.q_dot[16]" valueReference="1034" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1036 -->
    <ScalarVariable name="state.q[17]" valueReference="1035" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="1e-5"/>
    </ScalarVariable>
    <!-- index 1037 -->
    <ScalarVariable name="state.q_dot[17]" valueReference="1036" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated">
      <Real nominal="0.001"/>
    </ScalarVariable>
    <!-- index 1038 -->
    <ScalarVariable name="state.psi_qs" valueReference="1037" description="motor flux linkage (synchronous frame; 0 without the built-in motor)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Wb" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 1039 -->
    <ScalarVariable name="state.psi_ds" valueReference="1038" description="motor flux linkage (synchronous frame; 0 without the built-in motor)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Wb" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 1040 -->
    <ScalarVariable name="state.psi_qr" valueReference="1039" description="motor flux linkage (synchronous frame; 0 without the built-in motor)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Wb" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 1041 -->
    <ScalarVariable name="state.psi_dr" valueReference="1040" description="motor flux linkage (synchronous frame; 0 without the built-in motor)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Wb" nominal="10.0"/>
    </ScalarVariable>
    <!-- index 1042 -->
    <ScalarVariable name="der(state.phi_0)" valueReference="1041" description="time derivative of state.phi_0" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1002"/>
    </ScalarVariable>
    <!-- index 1043 -->
    <ScalarVariable name="der(state.w_0)" valueReference="1042" description="time derivative of state.w_0" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1003"/>
    </ScalarVariable>
    <!-- index 1044 -->
    <ScalarVariable name="der(state.q[1])" valueReference="1043" description="time derivative of state.q[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1004"/>
    </ScalarVariable>
    <!-- index 1045 -->
    <ScalarVariable name="der(state.q_dot[1])" valueReference="1044" description="time derivative of state.q_dot[1]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1005"/>
    </ScalarVariable>
    <!-- index 1046 -->
    <ScalarVariable name="der(state.q[2])" valueReference="1045" description="time derivative of state.q[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1006"/>
    </ScalarVariable>
    <!-- index 1047 -->
    <ScalarVariable name="der(state.q_dot[2])" valueReference="1046" description="time derivative of state.q_dot[2]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1007"/>
    </ScalarVariable>
    <!-- index 1048 -->
    <ScalarVariable name="der(state.q[3])" valueReference="1047" description="time derivative of state.q[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1008"/>
    </ScalarVariable>
    <!-- index 1049 -->
    <ScalarVariable name="der(state.q_dot[3])" valueReference="1048" description="time derivative of state.q_dot[3]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1009"/>
    </ScalarVariable>
    <!-- index 1050 -->
    <ScalarVariable name="der(state.q[4])" valueReference="1049" description="time derivative of state.q[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1010"/>
    </ScalarVariable>
    <!-- index 1051 -->
    <ScalarVariable name="der(state.q_dot[4])" valueReference="1050" description="time derivative of state.q_dot[4]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1011"/>
    </ScalarVariable>
    <!-- index 1052 -->
    <ScalarVariable name="der(state.q[5])" valueReference="1051" description="time derivative of state.q[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1012"/>
    </ScalarVariable>
    <!-- index 1053 -->
    <ScalarVariable name="der(state.q_dot[5])" valueReference="1052" description="time derivative of state.q_dot[5]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1013"/>
    </ScalarVariable>
    <!-- index 1054 -->
    <ScalarVariable name="der(state.q[6])" valueReference="1053" description="time derivative of state.q[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1014"/>
    </ScalarVariable>
    <!-- index 1055 -->
    <ScalarVariable name="der(state.q_dot[6])" valueReference="1054" description="time derivative of state.q_dot[6]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1015"/>
    </ScalarVariable>
    <!-- index 1056 -->
    <ScalarVariable name="der(state.q[7])" valueReference="1055" description="time derivative of state.q[7]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1016"/>
    </ScalarVariable>
    <!-- index 1057 -->
    <ScalarVariable name="der(state.q_dot[7])" valueReference="1056" description="time derivative of state.q_dot[7]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1017"/>
    </ScalarVariable>
    <!-- index 1058 -->
    <ScalarVariable name="der(state.q[8])" valueReference="1057" description="time derivative of state.q[8]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1018"/>
    </ScalarVariable>
    <!-- index 1059 -->
    <ScalarVariable name="der(state.q_dot[8])" valueReference="1058" description="time derivative of state.q_dot[8]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1019"/>
    </ScalarVariable>
    <!-- index 1060 -->
    <ScalarVariable name="der(state.q[9])" valueReference="1059" description="time derivative of state.q[9]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1020"/>
    </ScalarVariable>
    <!-- index 1061 -->
    <ScalarVariable name="der(state.q_dot[9])" valueReference="1060" description="time derivative of state.q_dot[9]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1021"/>
    </ScalarVariable>
    <!-- index 1062 -->
    <ScalarVariable name="der(state.q[10])" valueReference="1061" description="time derivative of state.q[10]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1022"/>
    </ScalarVariable>
    <!-- index 1063 -->
    <ScalarVariable name="der(state.q_dot[10])" valueReference="1062" description="time derivative of state.q_dot[10]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1023"/>
    </ScalarVariable>
    <!-- index 1064 -->
    <ScalarVariable name="der(state.q[11])" valueReference="1063" description="time derivative of state.q[11]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1024"/>
    </ScalarVariable>
    <!-- index 1065 -->
    <ScalarVariable name="der(state.q_dot[11])" valueReference="1064" description="time derivative of state.q_dot[11]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1025"/>
    </ScalarVariable>
    <!-- index 1066 -->
    <ScalarVariable name="der(state.q[12])" valueReference="1065" description="time derivative of state.q[12]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1026"/>
    </ScalarVariable>
    <!-- index 1067 -->
    <ScalarVariable name="der(state.q_dot[12])" valueReference="1066" description="time derivative of state.q_dot[12]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1027"/>
    </ScalarVariable>
    <!-- index 1068 -->
    <ScalarVariable name="der(state.q[13])" valueReference="1067" description="time derivative of state.q[13]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1028"/>
    </ScalarVariable>
    <!-- index 1069 -->
    <ScalarVariable name="der(state.q_dot[13])" valueReference="1068" description="time derivative of state.q_dot[13]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1029"/>
    </ScalarVariable>
    <!-- index 1070 -->
    <ScalarVariable name="der(state.q[14])" valueReference="1069" description="time derivative of state.q[14]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1030"/>
    </ScalarVariable>
    <!-- index 1071 -->
    <ScalarVariable name="der(state.q_dot[14])" valueReference="1070" description="time derivative of state.q_dot[14]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1031"/>
    </ScalarVariable>
    <!-- index 1072 -->
    <ScalarVariable name="der(state.q[15])" valueReference="1071" description="time derivative of state.q[15]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1032"/>
    </ScalarVariable>
    <!-- index 1073 -->
    <ScalarVariable name="der(state.q_dot[15])" valueReference="1072" description="time derivative of state.q_dot[15]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1033"/>
    </ScalarVariable>
    <!-- index 1074 -->
    <ScalarVariable name="der(state.q[16])" valueReference="1073" description="time derivative of state.q[16]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1034"/>
    </ScalarVariable>
    <!-- index 1075 -->
    <ScalarVariable name="der(state.q_dot[16])" valueReference="1074" description="time derivative of state.q_dot[16]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1035"/>
    </ScalarVariable>
    <!-- index 1076 -->
    <ScalarVariable name="der(state.q[17])" valueReference="1075" description="time derivative of state.q[17]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1036"/>
    </ScalarVariable>
    <!-- index 1077 -->
    <ScalarVariable name="der(state.q_dot[17])" valueReference="1076" description="time derivative of state.q_dot[17]" causality="local" variability="continuous" initial="calculated">
      <Real derivative="1037"/>
    </ScalarVariable>
    <!-- index 1078 -->
    <ScalarVariable name="der(state.psi_qs)" valueReference="1077" description="time derivative of state.psi_qs" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" derivative="1038"/>
    </ScalarVariable>
    <!-- index 1079 -->
    <ScalarVariable name="der(state.psi_ds)" valueReference="1078" description="time derivative of state.psi_ds" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" derivative="1039"/>
    </ScalarVariable>
    <!-- index 1080 -->
    <ScalarVariable name="der(state.psi_qr)" valueReference="1079" description="time derivative of state.psi_qr" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" derivative="1040"/>
    </ScalarVariable>
    <!-- index 1081 -->
    <ScalarVariable name="der(state.psi_dr)" valueReference="1080" description="time derivative of state.psi_dr" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" derivative="1041"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="6" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="7" dependencies="1 993 995 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="8" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="9" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="10" dependencies="4 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="11" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="12" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="13" dependencies="2 998 1000 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="14" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="18" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="21" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="29" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="30" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="31" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="33" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="67" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="68" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="69" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="70" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="71" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="72" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="73" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="74" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="82" dependencies="1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="996" dependencies="1 993 995 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="1001" dependencies="2 998 1000 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037 1038 1039 1040 1041" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="1042" dependencies="1003"/>
      <Unknown index="1043" dependencies="1 1002 1003 1004 1005 1038 1039 1040 1041"/>
      <Unknown index="1044" dependencies="1005"/>
      <Unknown index="1045" dependencies="1 2 1002 1003 1004 1005 1006 1007 1038 1039 1040 1041"/>
      <Unknown index="1046" dependencies="1007"/>
      <Unknown index="1047" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009"/>
      <Unknown index="1048" dependencies="1009"/>
      <Unknown index="1049" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011"/>
      <Unknown index="1050" dependencies="1011"/>
      <Unknown index="1051" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013"/>
      <Unknown index="1052" dependencies="1013"/>
      <Unknown index="1053" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015"/>
      <Unknown index="1054" dependencies="1015"/>
      <Unknown index="1055" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017"/>
      <Unknown index="1056" dependencies="1017"/>
      <Unknown index="1057" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019"/>
      <Unknown index="1058" dependencies="1019"/>
      <Unknown index="1059" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021"/>
      <Unknown index="1060" dependencies="1021"/>
      <Unknown index="1061" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023"/>
      <Unknown index="1062" dependencies="1023"/>
      <Unknown index="1063" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025"/>
      <Unknown index="1064" dependencies="1025"/>
      <Unknown index="1065" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027"/>
      <Unknown index="1066" dependencies="1027"/>
      <Unknown index="1067" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029"/>
      <Unknown index="1068" dependencies="1029"/>
      <Unknown index="1069" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031"/>
      <Unknown index="1070" dependencies="1031"/>
      <Unknown index="1071" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033"/>
      <Unknown index="1072" dependencies="1033"/>
      <Unknown index="1073" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035"/>
      <Unknown index="1074" dependencies="1035"/>
      <Unknown index="1075" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037"/>
      <Unknown index="1076" dependencies="1037"/>
      <Unknown index="1077" dependencies="2 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1024 1025 1026 1027 1028 1029 1030 1031 1032 1033 1034 1035 1036 1037"/>
      <Unknown index="1078" dependencies="3 4 1038 1039 1040"/>
      <Unknown index="1079" dependencies="4 1038 1039 1041"/>
      <Unknown index="1080" dependencies="4 1003 1038 1040 1041"/>
      <Unknown index="1081" dependencies="4 1003 1039 1040 1041"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="5" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="6" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="7" dependencies="1 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 993 995 997"/>
      <Unknown index="8" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="9" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="10" dependencies="4 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="11" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="12" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="13" dependencies="2 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997 998 1000"/>
      <Unknown index="14" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="15" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="16" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="17" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="18" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="19" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="20" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="21" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="22" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="23" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="24" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="25" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="26" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="27" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="28" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="29" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="30" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="31" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="32" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="33" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="34" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="35" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="36" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="37" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="38" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="39" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="40" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="41" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="42" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="43" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="44" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="45" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="46" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="47" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="48" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="49" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="50" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="51" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="52" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="53" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="54" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="55" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="56" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="57" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="58" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="59" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="60" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="61" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="62" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="63" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="64" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="65" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="66" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="67" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="68" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="69" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="70" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="71" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="72" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="73" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="74" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="75" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="76" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="77" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="78" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="79" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="80" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="81" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="82" dependencies="83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997"/>
      <Unknown index="996" dependencies="1 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 993 995 997"/>
      <Unknown index="1001" dependencies="2 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 912 913 914 915 916 917 918 919 920 921 922 923 924 925 926 927 928 929 930 931 932 933 934 935 936 937 938 939 940 941 942 943 944 945 946 947 948 949 950 951 952 953 954 955 956 957 958 959 960 961 962 963 964 965 966 967 968 969 970 971 972 973 974 975 976 977 978 979 980 981 982 983 984 985 986 987 988 989 990 991 992 997 998 1000"/>
      <Unknown index="1002" dependencies=""/>
      <Unknown index="1003" dependencies="85 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1004" dependencies=""/>
      <Unknown index="1005" dependencies=""/>
      <Unknown index="1006" dependencies=""/>
      <Unknown index="1007" dependencies=""/>
      <Unknown index="1008" dependencies=""/>
      <Unknown index="1009" dependencies=""/>
      <Unknown index="1010" dependencies=""/>
      <Unknown index="1011" dependencies=""/>
      <Unknown index="1012" dependencies=""/>
      <Unknown index="1013" dependencies=""/>
      <Unknown index="1014" dependencies=""/>
      <Unknown index="1015" dependencies=""/>
      <Unknown index="1016" dependencies=""/>
      <Unknown index="1017" dependencies=""/>
      <Unknown index="1018" dependencies=""/>
      <Unknown index="1019" dependencies=""/>
      <Unknown index="1020" dependencies=""/>
      <Unknown index="1021" dependencies=""/>
      <Unknown index="1022" dependencies=""/>
      <Unknown index="1023" dependencies=""/>
      <Unknown index="1024" dependencies=""/>
      <Unknown index="1025" dependencies=""/>
      <Unknown index="1026" dependencies=""/>
      <Unknown index="1027" dependencies=""/>
      <Unknown index="1028" dependencies=""/>
      <Unknown index="1029" dependencies=""/>
      <Unknown index="1030" dependencies=""/>
      <Unknown index="1031" dependencies=""/>
      <Unknown index="1032" dependencies=""/>
      <Unknown index="1033" dependencies=""/>
      <Unknown index="1034" dependencies=""/>
      <Unknown index="1035" dependencies=""/>
      <Unknown index="1036" dependencies=""/>
      <Unknown index="1037" dependencies=""/>
      <Unknown index="1038" dependencies=""/>
      <Unknown index="1039" dependencies=""/>
      <Unknown index="1040" dependencies=""/>
      <Unknown index="1041" dependencies=""/>
      <Unknown index="1042" dependencies="85 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1043" dependencies="1 85 96 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1044" dependencies=""/>
      <Unknown index="1045" dependencies="1 2 83 85 96 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1046" dependencies=""/>
      <Unknown index="1047" dependencies="2 83 85 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1048" dependencies=""/>
      <Unknown index="1049" dependencies="2 83 85 97 98 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1050" dependencies=""/>
      <Unknown index="1051" dependencies="2 83 85 97 98 100 101 102 105 106 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1052" dependencies=""/>
      <Unknown index="1053" dependencies="2 83 85 97 98 100 101 102 105 106 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1054" dependencies=""/>
      <Unknown index="1055" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1056" dependencies=""/>
      <Unknown index="1057" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1058" dependencies=""/>
      <Unknown index="1059" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 307 308 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1060" dependencies=""/>
      <Unknown index="1061" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 307 308 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1062" dependencies=""/>
      <Unknown index="1063" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 307 308 408 409 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1064" dependencies=""/>
      <Unknown index="1065" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 307 308 408 409 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1066" dependencies=""/>
      <Unknown index="1067" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 307 308 408 409 509 510 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1068" dependencies=""/>
      <Unknown index="1069" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 307 308 408 409 509 510 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1070" dependencies=""/>
      <Unknown index="1071" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 307 308 408 409 509 510 610 611 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1072" dependencies=""/>
      <Unknown index="1073" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 307 308 408 409 509 510 610 611 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1074" dependencies=""/>
      <Unknown index="1075" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 307 308 408 409 509 510 610 611 711 712 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1076" dependencies=""/>
      <Unknown index="1077" dependencies="2 83 85 97 98 100 101 102 105 106 206 207 307 308 408 409 509 510 610 611 711 712 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 874 875 876 877 878 879 880 881 882 883 884 885 886 887 888 889 890 891 892 893 894 895 896 897 898 899 900 901 902 903 904 905 906 907 908 909 910 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1078" dependencies="3 84 94 911 920 929 938 947 956 965 974 983 992 997"/>
      <Unknown index="1079" dependencies=""/>
      <Unknown index="1080" dependencies=""/>
      <Unknown index="1081" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
