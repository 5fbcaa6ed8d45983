<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Drivetrain" instantiationToken="{7d4e2b19-6a3c-4f8e-9b1d-2c5a8e0f3b05}" description="Monolithic drive train: dq induction motor, n spur or planetary gear stages with the GearStage mesh, rigid, massless or wave-method shafts, driven machine" generationTool="gearfmu 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="Drivetrain" needsCompletedIntegratorStep="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true"/>
  <CoSimulation modelIdentifier="Drivetrain" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="true" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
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
    <Unit name="m2/s"><BaseUnit m="2" s="-1"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="Wb"><BaseUnit kg="1" m="2" s="-2" A="-1"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="MotorModel">
      <Item name="built_in" value="1" description="built-in dq induction machine (motor.* parameters)"/>
      <Item name="none" value="2" description="none: the rotor (inertia motor.J) is driven by the input motor.tau only"/>
    </EnumerationType>
    <EnumerationType name="Law">
      <Item name="none" value="0" description="none: the input load.tau only"/>
      <Item name="constant" value="1" description="constant tau0"/>
      <Item name="ramp" value="2" description="ramp to the plateau tau0 at t_ramp"/>
      <Item name="fan_pump" value="3" description="fan/pump -c_fan*w*|w|"/>
      <Item name="table" value="4" description="table over time from load.table.file"/>
    </EnumerationType>
    <EnumerationType name="Excitation">
      <Item name="angle_driven" value="1" description="angle-driven (phase follows phi_a)"/>
      <Item name="time_driven" value="2" description="time-driven (phi_a -&gt; w_ref*t)"/>
    </EnumerationType>
    <EnumerationType name="StiffnessModel">
      <Item name="constant" value="1" description="constant"/>
      <Item name="Fourier" value="2" description="Fourier"/>
      <Item name="rectangular" value="3" description="rectangular"/>
      <Item name="trapezoidal" value="4" description="trapezoidal"/>
      <Item name="table" value="5" description="table (mesh.stiffnessTable)"/>
      <Item name="Hertzian" value="6" description="Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio"/>
      <Item name="Hertzian_7" value="7" description="Hertzian line contact, load-dependent (Palmgren): each of the m pairs deflects 3.84e-5*(F/m)^0.9/l^0.8 mm (F in N, l = mesh.toothWidth in mm, steel), m from mesh.contactRatio"/>
    </EnumerationType>
    <EnumerationType name="DampingModel">
      <Item name="polynomial" value="1" description="polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default)"/>
      <Item name="parabolic" value="2" description="parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2)"/>
      <Item name="exponential" value="3" description="exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b)"/>
      <Item name="restitution" value="4" description="restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)"/>
    </EnumerationType>
    <EnumerationType name="ShaftModel">
      <Item name="rigid" value="0" description="rigid"/>
      <Item name="massless" value="1" description="massless spring-damper"/>
      <Item name="wave" value="2" description="wave method"/>
    </EnumerationType>
    <EnumerationType name="Coupling">
      <Item name="torque" value="1" description="torque: the input &lt;flange&gt;.tau"/>
      <Item name="TLM" value="2" description="TLM: tau = &lt;flange&gt;.c + &lt;flange&gt;.c_rate*(t - t_step) - &lt;flange&gt;.Zc*w from the transmission-line inputs"/>
    </EnumerationType>
    <EnumerationType name="Type">
      <Item name="spur" value="1" description="spur stage: pinion, wheel and one mesh"/>
      <Item name="planetary" value="2" description="planetary stage, ring held: sun, carrier and N planets (the stage&apos;s mesh block is the sun mesh&apos;s)"/>
    </EnumerationType>
    <EnumerationType name="Input">
      <Item name="sun" value="1" description="sun in (the motor side), carrier out: a reduction"/>
      <Item name="carrier" value="2" description="carrier in (the motor side), sun out: a speed-up (wind turbine)"/>
    </EnumerationType>
    <EnumerationType name="FrictionModel">
      <Item name="none" value="0" description="none (no losses but the damping)"/>
      <Item name="constant" value="1" description="constant efficiency: the member the mesh drives receives (1 - lambda)*F, lambda = (1 - eta)*tanh(|v|/friction.v_s), eta = friction.eta (a drives) or friction.etaReverse (b drives); plus the drag of the drag.* rows"/>
      <Item name="sliding" value="2" description="sliding friction along the path of contact: mu*|F_j| on each pair, reversing at the pitch point (friction.muModel); plus the drag of the drag.* rows"/>
      <Item name="load_independent" value="3" description="load-independent losses only: the drag of the drag.* rows"/>
    </EnumerationType>
    <EnumerationType name="MuModel">
      <Item name="constant" value="1" description="constant friction.mu"/>
      <Item name="Benedict_Kelley" value="2" description="Benedict-Kelley: mu = 0.0127*C_R*log10(29.66*w&apos;/(nu0*v_s*v_e^2)), w&apos; = F_j/mesh.toothWidth, clipped to [0, friction.mu_max]"/>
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
    <Float64 name="time" valueReference="2404" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="motor.tau" valueReference="0" description="torque the outside applies to the motor rotor (added to the air-gap torque; read with motor.coupling = 1)" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="load.tau" valueReference="1" description="torque the outside applies to the driven machine (added to the load law; read with load.coupling = 1)" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="motor.voltageScale" valueReference="2" description="supply voltage / V_rated (soft starter), &gt;= 0" causality="input" variability="continuous" unit="1" min="0.0" max="100.0" start="1.0"/>
    <Float64 name="motor.frequencyScale" valueReference="3" description="supply frequency / f_rated (VFD), &gt; 0" causality="input" variability="continuous" unit="1" min="1e-6" max="100.0" start="1.0"/>
    <Float64 name="motor.phi" valueReference="4" description="motor rotor angle" causality="output" variability="continuous" intermediateUpdate="true" unit="rad"/>
    <Float64 name="motor.w" valueReference="5" description="motor rotor speed" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s"/>
    <Float64 name="motor.a" valueReference="6" description="motor rotor acceleration" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="motor.tau_el" valueReference="7" description="air-gap (electromagnetic) torque (0 with motorModel = 2)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="motor.i_s" valueReference="8" description="stator current amplitude (0 with motorModel = 2)" causality="output" variability="continuous" intermediateUpdate="true" unit="A"/>
    <Float64 name="motor.slip" valueReference="9" description="(w_sync - w)/w_sync (0 with motorModel = 2)" causality="output" variability="continuous" intermediateUpdate="true" unit="1"/>
    <Float64 name="load.phi" valueReference="10" description="driven machine angle" causality="output" variability="continuous" intermediateUpdate="true" unit="rad"/>
    <Float64 name="load.w" valueReference="11" description="driven machine speed" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s"/>
    <Float64 name="load.a" valueReference="12" description="driven machine acceleration" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="load.tau_law" valueReference="13" description="torque of the load law on the driven machine" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Int32 name="solver.steps" valueReference="14" description="accepted internal solver steps" causality="output" variability="discrete" intermediateUpdate="true"/>
    <Int32 name="solver.rhsEvaluations" valueReference="15" description="right-hand-side evaluations" causality="output" variability="discrete" intermediateUpdate="true"/>
    <Float64 name="stage.force" valueReference="16" description="mesh force on the line of action" causality="output" variability="continuous" intermediateUpdate="true" unit="N">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.delta" valueReference="17" description="mesh deflection rb_a*phi_a - rb_b*phi_b" causality="output" variability="continuous" intermediateUpdate="true" unit="m">
      <Dimension start="8"/>
    </Float64>
    <Int32 name="stage.contact" valueReference="18" description="1 drive flank, 0 gap, -1 back flank" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="stage.tau" valueReference="19" description="dynamic torque the mesh applies to the wheel, rb_b*F" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="shaft.tau_a" valueReference="48" description="torque the shaft applies to the body at its end a (motor side)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="shaft.tau_b" valueReference="49" description="torque the shaft applies to the body at its end b (load side)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="natural_frequency" valueReference="66" description="undamped natural frequency of the linearised drive (0 if the drive has fewer), mode 1..16" causality="output" variability="continuous" intermediateUpdate="true" unit="Hz">
      <Dimension start="16"/>
    </Float64>
    <Int32 name="n" valueReference="82" description="number of gear stages, 1..8" causality="parameter" variability="fixed" initial="exact" min="1" max="8" start="4"/>
    <Enumeration name="motorModel" valueReference="83" description="motor model" causality="parameter" variability="fixed" initial="exact" declaredType="MotorModel" start="1"/>
    <Float64 name="w_start" valueReference="84" description="initial motor speed: all bodies turn with it at their ratios, shafts untwisted, every mesh at zero deflection (the middle of its backlash when its transmission error is 0 at the start), all bodies at angle 0, motor fluxes 0" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="rtol" valueReference="85" description="solver relative tolerance" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-14" max="0.1" start="1e-6"/>
    <Float64 name="maxStep" valueReference="86" description="largest internal solver step" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-12" max="1000.0" start="0.0001"/>
    <Float64 name="motor.Rs" valueReference="87" description="stator resistance" causality="parameter" variability="fixed" initial="exact" unit="Ohm" min="1e-9" max="1000000.0" start="0.262"/>
    <Float64 name="motor.Rr" valueReference="88" description="rotor resistance referred to the stator" causality="parameter" variability="fixed" initial="exact" unit="Ohm" min="1e-9" max="1000000.0" start="0.187"/>
    <Float64 name="motor.Ls_sigma" valueReference="89" description="stator leakage inductance" causality="parameter" variability="fixed" initial="exact" unit="H" min="1e-9" max="1000.0" start="0.0031990143561470966"/>
    <Float64 name="motor.Lr_sigma" valueReference="90" description="rotor leakage inductance referred to the stator" causality="parameter" variability="fixed" initial="exact" unit="H" min="1e-9" max="1000.0" start="0.0031990143561470966"/>
    <Float64 name="motor.Lm" valueReference="91" description="magnetizing inductance" causality="parameter" variability="fixed" initial="exact" unit="H" min="1e-9" max="1000.0" start="0.14329250043040312"/>
    <Int32 name="motor.polePairs" valueReference="92" description="pole pairs" causality="parameter" variability="fixed" initial="exact" min="1" max="64" start="2"/>
    <Float64 name="motor.V_rated" valueReference="93" description="rated line-to-line voltage (RMS)" causality="parameter" variability="fixed" initial="exact" unit="V" min="0.001" max="10000000.0" start="2300.0"/>
    <Float64 name="motor.f_rated" valueReference="94" description="rated supply frequency" causality="parameter" variability="fixed" initial="exact" unit="Hz" min="0.001" max="100000.0" start="60.0"/>
    <Float64 name="motor.J" valueReference="95" description="rotor inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="11.06"/>
    <Enumeration name="load.law" valueReference="96" description="load torque law" causality="parameter" variability="fixed" initial="exact" declaredType="Law" start="2"/>
    <Float64 name="load.tau0" valueReference="97" description="constant torque (law 1), plateau (law 2)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="-140000.0"/>
    <Float64 name="load.t_ramp" valueReference="98" description="time at which the ramp reaches tau0 (law 2)" causality="parameter" variability="fixed" initial="exact" unit="s" min="0.0" max="10000000000.0" start="0.5"/>
    <Float64 name="load.c_fan" valueReference="99" description="fan/pump coefficient (law 3)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2/rad2" min="0.0" max="1000000000.0" start="1.0"/>
    <String name="load.table.file" valueReference="100" description="CSV file of rows &apos;time, torque&apos; over the simulation time (law 4): a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="load.J" valueReference="101" description="rotor inertia of the driven machine" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="20000.0"/>
    <Float64 name="stage.J_a" valueReference="102" description="pinion inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.009367565692915924 0.10352571962836533 0.8944084117940847 8.052408397897013 0.0011 0.0011 0.0011 0.0011">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.J_b" valueReference="103" description="wheel inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="1.876108424534512 20.97345141161364 183.1055640455569 1592.3952154044389 1.12 1.12 1.12 1.12">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.rb_a" valueReference="104" description="pinion base radius" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.04933386259126019 0.08269295062915993 0.12967758166845536 0.2029736060897562 0.0328892417275068 0.0328892417275068 0.0328892417275068 0.0328892417275068">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.rb_b" valueReference="105" description="wheel base radius" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.18558929260521692 0.3119779501009216 0.4905195480502442 0.7611510228365858 0.1996846819170055 0.1996846819170055 0.1996846819170055 0.1996846819170055">
      <Dimension start="8"/>
    </Float64>
    <Int32 name="stage.z_a" valueReference="106" description="pinion teeth" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="21 22 23 24 14 14 14 14">
      <Dimension start="8"/>
    </Int32>
    <Int32 name="stage.z_b" valueReference="107" description="wheel teeth" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="79 83 87 90 85 85 85 85">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="stage.backlash" valueReference="108" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1.0" start="0.0 0.0 0.0 0.0 0.0002 0.0002 0.0002 0.0002">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.d" valueReference="109" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="8479.24350319012 19901.720904208298 44592.66179588775 104636.13557897207 2666.15313437827 2666.15313437827 2666.15313437827 2666.15313437827">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.d_gap" valueReference="110" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="stage.mesh.noPulling" valueReference="111" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact" start="true true true true true true true true">
      <Dimension start="8"/>
    </Boolean>
    <Enumeration name="stage.excitation" valueReference="112" description="mesh excitation" causality="parameter" variability="fixed" initial="exact" declaredType="Excitation" start="1 1 1 1 1 1 1 1">
      <Dimension start="8"/>
    </Enumeration>
    <Float64 name="stage.w_ref" valueReference="113" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667 151.84364492350667 151.84364492350667 151.84364492350667 151.84364492350667 151.84364492350667 151.84364492350667 151.84364492350667">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.phase0" valueReference="114" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Enumeration name="stage.mesh.stiffnessModel" valueReference="115" description="mesh stiffness model" causality="parameter" variability="fixed" initial="exact" declaredType="StiffnessModel" start="2 2 2 2 2 2 2 2">
      <Dimension start="8"/>
    </Enumeration>
    <Float64 name="stage.mesh.k_mean" valueReference="116" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="2000000000.0 2800000000.0000005 4000000000.0 6000000000.0 503000000.0 503000000.0 503000000.0 503000000.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.contactRatio" valueReference="117" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.569 1.569 1.569 1.569 1.569 1.569 1.569 1.569">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.k_min" valueReference="118" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734 359580653.77902734 359580653.77902734 359580653.77902734 359580653.77902734 359580653.77902734 359580653.77902734 359580653.77902734">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.k_max" valueReference="119" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116 611635743.7983116 611635743.7983116 611635743.7983116 611635743.7983116 611635743.7983116 611635743.7983116 611635743.7983116">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.rampFraction" valueReference="120" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.1 0.1 0.1 0.1 0.1 0.1 0.1 0.1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.k_cos" valueReference="121" description="cosine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="200000000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 280000000.00000006 0.0 0.0 0.0 0.0 0.0 0.0 0.0 400000000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 600000000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.k_sin" valueReference="129" description="sine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.te.amplitude" valueReference="137" description="transmission error amplitude 1..8" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.te.order" valueReference="145" description="order per pinion revolution of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.te.phase" valueReference="153" description="phase of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Boolean name="stage.mesh.stiffnessFromGeometry" valueReference="161" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact" start="false false false false false false false false">
      <Dimension start="8"/>
    </Boolean>
    <Float64 name="stage.geometry.module" valueReference="162" description="normal module m_n" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.005 0.008 0.012 0.018 0.005 0.005 0.005 0.005">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.geometry.pressureAngle" valueReference="163" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659 0.3490658503988659 0.3490658503988659 0.3490658503988659 0.3490658503988659 0.3490658503988659 0.3490658503988659 0.3490658503988659">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.geometry.helixAngle" valueReference="164" description="helix angle beta (single-pair stiffness c&apos;, virtual tooth numbers)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.geometry.faceWidth" valueReference="165" description="face width b" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.1 0.14 0.2 0.3 0.0265 0.0265 0.0265 0.0265">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.geometry.x_a" valueReference="166" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.2 0.2 0.2 0.2 0.2 0.2 0.2 0.2">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.geometry.x_b" valueReference="167" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.geometry.addendum" valueReference="168" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 1.0 1.0 1.0 1.0 1.0 1.0 1.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.geometry.dedendum" valueReference="169" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.25 1.25 1.25 1.25 1.25 1.25 1.25 1.25">
      <Dimension start="8"/>
    </Float64>
    <String name="stage.mesh.stiffnessTable" valueReference="170" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Dimension start="8"/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
    </String>
    <String name="stage.te.table" valueReference="171" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <Dimension start="8"/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
    </String>
    <Enumeration name="stage.mesh.dampingModel" valueReference="172" description="contact damping law" causality="parameter" variability="fixed" initial="exact" declaredType="DampingModel" start="1 1 1 1 1 1 1 1">
      <Dimension start="8"/>
    </Enumeration>
    <Float64 name="stage.mesh.k1" valueReference="173" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.k2" valueReference="174" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.k3" valueReference="175" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.k1m" valueReference="176" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.k2m" valueReference="177" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.k3m" valueReference="178" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.c2" valueReference="179" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.restitution" valueReference="180" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.8 0.8 0.8 0.8 0.8 0.8 0.8 0.8">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.v_min" valueReference="181" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="10000.0" start="0.001 0.001 0.001 0.001 0.001 0.001 0.001 0.001">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.E" valueReference="182" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0 206000000000.0 206000000000.0 206000000000.0 206000000000.0 206000000000.0 206000000000.0 206000000000.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.nu" valueReference="183" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.3 0.3 0.3 0.3 0.3 0.3 0.3 0.3">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.toothWidth" valueReference="184" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.02 0.02 0.02 0.02 0.02 0.02 0.02 0.02">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.backlash.amplitude" valueReference="185" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="4"/>
    </Float64>
    <Float64 name="stage.backlash.order" valueReference="189" description="order per pinion revolution of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0">
      <Dimension start="8"/>
      <Dimension start="4"/>
    </Float64>
    <Float64 name="stage.backlash.phase" valueReference="193" description="phase of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="4"/>
    </Float64>
    <Float64 name="stage.backlash.b1" valueReference="197" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="1000000000.0" start="100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.backlash.b2" valueReference="198" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0 100000.0 100000.0 100000.0 100000.0 100000.0 100000.0 100000.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.backlash.intensity" valueReference="199" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact" unit="m2/s3" min="0.0" max="1000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Int32 name="stage.backlash.seed" valueReference="200" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact" min="-2147483648" max="2147483647" start="1 1 1 1 1 1 1 1">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="stage.backlash.noiseStep" valueReference="201" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-9" max="1000.0" start="0.0001 0.0001 0.0001 0.0001 0.0001 0.0001 0.0001 0.0001">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.backlash.wearRate" valueReference="202" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="0.01" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Enumeration name="shaft.shaftModel" valueReference="910" description="shaft model" causality="parameter" variability="fixed" initial="exact" declaredType="ShaftModel" start="2 2 2 2 2 1 1 1 1">
      <Dimension start="9"/>
    </Enumeration>
    <Float64 name="shaft.c" valueReference="911" description="torsional stiffness (model 1)" causality="parameter" variability="fixed" initial="exact" unit="N.m/rad" min="0.0" max="100000000000000.0" start="795215.6404399165 795215.6404399165 795215.6404399165 795215.6404399165 795215.6404399165 795215.6404399165 795215.6404399165 795215.6404399165 795215.6404399165">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="shaft.d" valueReference="912" description="material damping between the ends (c_l of the wave-method paper)" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="16.353902340967025 133.2902575198275 1033.2959525751946 3960.974746121529 667120.6360639496 0.0 0.0 0.0 0.0">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="shaft.G" valueReference="913" description="shear modulus (model 2)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="10000000000000.0" start="81000000000.0 81000000000.0 81000000000.0 81000000000.0 81000000000.0 81000000000.0 81000000000.0 81000000000.0 81000000000.0">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="shaft.rho" valueReference="914" description="density (model 2)" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" min="0.001" max="100000.0" start="7850.0 7850.0 7850.0 7850.0 7850.0 7850.0 7850.0 7850.0 7850.0">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="shaft.length" valueReference="915" description="shaft length (model 2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0001" max="10000.0" start="0.68 0.67 0.79 1.27 0.59 1.0 1.0 1.0 1.0">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="shaft.d_outer" valueReference="916" description="outer diameter (model 2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-5" max="100.0" start="0.125 0.195 0.33 0.42 1.2 0.1 0.1 0.1 0.1">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="shaft.d_inner" valueReference="917" description="bore diameter, 0 for a solid shaft (model 2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="100.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="9"/>
    </Float64>
    <Int32 name="shaft.waveCells" valueReference="918" description="cells per travel time of the wave line, 2..100000 (Drivetrain: below 8 taken as 8); 0: automatic, the Shaft T_d/(4h) for its first step h, the Drivetrain 32 (model 2, torque coupling)" causality="parameter" variability="fixed" initial="exact" min="0" max="100000" start="0 0 0 0 0 0 0 0 0">
      <Dimension start="9"/>
    </Int32>
    <Enumeration name="motor.coupling" valueReference="991" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque)" causality="parameter" variability="fixed" initial="exact" declaredType="Coupling" start="1"/>
    <Float64 name="motor.c" valueReference="992" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="motor.c_rate" valueReference="993" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous" unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    <Float64 name="motor.Zc" valueReference="994" description="TLM: characteristic impedance of the line" causality="input" variability="continuous" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="motor.tau_line" valueReference="995" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Enumeration name="load.coupling" valueReference="996" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque)" causality="parameter" variability="fixed" initial="exact" declaredType="Coupling" start="1"/>
    <Float64 name="load.c" valueReference="997" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="load.c_rate" valueReference="998" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous" unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    <Float64 name="load.Zc" valueReference="999" description="TLM: characteristic impedance of the line" causality="input" variability="continuous" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="load.tau_line" valueReference="1000" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Boolean name="startInEquilibrium" valueReference="1001" description="start in the quasi-static state under the start torques (motor, load law and both flanges at t0): every shaft twisted and every mesh deflected on its loaded flank (x = F/k(phase0) + b sign F, teeth following the TE; planetary stages with their load sharing), the drive accelerating as one rigid body if the torques do not balance; false: the w_start state" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Enumeration name="stage.type" valueReference="1002" description="stage kind" causality="parameter" variability="fixed" initial="exact" declaredType="Type" start="1 1 1 1 1 1 1 1">
      <Dimension start="8"/>
    </Enumeration>
    <Int32 name="stage.N" valueReference="1003" description="planetary stage: number of planets, equally spaced, 1..8 (at most 8 in all the stages)" causality="parameter" variability="fixed" initial="exact" min="1" max="8" start="3 3 3 3 3 3 3 3">
      <Dimension start="8"/>
    </Int32>
    <Enumeration name="stage.input" valueReference="1004" description="planetary stage: the member on the motor side" causality="parameter" variability="fixed" initial="exact" declaredType="Input" start="1 1 1 1 1 1 1 1">
      <Dimension start="8"/>
    </Enumeration>
    <Int32 name="stage.z_r" valueReference="1005" description="planetary stage: ring teeth (internal; z_r = z_a + 2 z_b, the stage&apos;s z_a the sun&apos;s and z_b the planets&apos; teeth)" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="81 81 81 81 81 81 81 81">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="stage.J_s" valueReference="1006" description="planetary stage: sun inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.000364 0.000364 0.000364 0.000364 0.000364 0.000364 0.000364 0.000364">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.J_c" valueReference="1007" description="planetary stage: carrier inertia without the planets (their masses N m_p r_c^2 are added)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.05 0.05 0.05 0.05 0.05 0.05 0.05 0.05">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.J_p" valueReference="1008" description="planetary stage: inertia of one planet about its own axis" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.00152 0.00152 0.00152 0.00152 0.00152 0.00152 0.00152 0.00152">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.m_p" valueReference="1009" description="planetary stage: planet mass (in the carrier inertia at the planet-centre radius)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1e-9" max="1000000000.0" start="1.5 1.5 1.5 1.5 1.5 1.5 1.5 1.5">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.backlash" valueReference="1010" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1.0" start="0.0002 0.0002 0.0002 0.0002 0.0002 0.0002 0.0002 0.0002">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.d" valueReference="1011" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827 2666.15313437827 2666.15313437827 2666.15313437827 2666.15313437827 2666.15313437827 2666.15313437827 2666.15313437827">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.d_gap" valueReference="1012" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="stage.ringMesh.mesh.noPulling" valueReference="1013" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact" start="true true true true true true true true">
      <Dimension start="8"/>
    </Boolean>
    <Enumeration name="stage.ringMesh.excitation" valueReference="1014" description="mesh excitation" causality="parameter" variability="fixed" initial="exact" declaredType="Excitation" start="1 1 1 1 1 1 1 1">
      <Dimension start="8"/>
    </Enumeration>
    <Float64 name="stage.ringMesh.w_ref" valueReference="1015" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667 151.84364492350667 151.84364492350667 151.84364492350667 151.84364492350667 151.84364492350667 151.84364492350667 151.84364492350667">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.phase0" valueReference="1016" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Enumeration name="stage.ringMesh.mesh.stiffnessModel" valueReference="1017" description="mesh stiffness model" causality="parameter" variability="fixed" initial="exact" declaredType="StiffnessModel" start="2 2 2 2 2 2 2 2">
      <Dimension start="8"/>
    </Enumeration>
    <Float64 name="stage.ringMesh.mesh.k_mean" valueReference="1018" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0 503000000.0 503000000.0 503000000.0 503000000.0 503000000.0 503000000.0 503000000.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.contactRatio" valueReference="1019" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.569 1.569 1.569 1.569 1.569 1.569 1.569 1.569">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.k_min" valueReference="1020" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734 359580653.77902734 359580653.77902734 359580653.77902734 359580653.77902734 359580653.77902734 359580653.77902734 359580653.77902734">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.k_max" valueReference="1021" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116 611635743.7983116 611635743.7983116 611635743.7983116 611635743.7983116 611635743.7983116 611635743.7983116 611635743.7983116">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.rampFraction" valueReference="1022" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.1 0.1 0.1 0.1 0.1 0.1 0.1 0.1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.k_cos" valueReference="1023" description="cosine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.k_sin" valueReference="1031" description="sine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.te.amplitude" valueReference="1039" description="transmission error amplitude 1..8" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0 1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.te.order" valueReference="1047" description="order per pinion revolution of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0 14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.te.phase" valueReference="1055" description="phase of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.geometry.faceWidth" valueReference="1063" description="face width b" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.0265 0.0265 0.0265 0.0265 0.0265 0.0265 0.0265 0.0265">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.geometry.x_a" valueReference="1064" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.2 0.2 0.2 0.2 0.2 0.2 0.2 0.2">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.geometry.x_b" valueReference="1065" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.geometry.addendum" valueReference="1066" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 1.0 1.0 1.0 1.0 1.0 1.0 1.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.geometry.dedendum" valueReference="1067" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.25 1.25 1.25 1.25 1.25 1.25 1.25 1.25">
      <Dimension start="8"/>
    </Float64>
    <String name="stage.ringMesh.mesh.stiffnessTable" valueReference="1068" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Dimension start="8"/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
    </String>
    <String name="stage.ringMesh.te.table" valueReference="1069" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <Dimension start="8"/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
      <Start value=""/>
    </String>
    <Enumeration name="stage.ringMesh.mesh.dampingModel" valueReference="1070" description="contact damping law" causality="parameter" variability="fixed" initial="exact" declaredType="DampingModel" start="1 1 1 1 1 1 1 1">
      <Dimension start="8"/>
    </Enumeration>
    <Float64 name="stage.ringMesh.mesh.k1" valueReference="1071" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.k2" valueReference="1072" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.k3" valueReference="1073" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.k1m" valueReference="1074" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.k2m" valueReference="1075" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.k3m" valueReference="1076" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.c2" valueReference="1077" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.restitution" valueReference="1078" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.8 0.8 0.8 0.8 0.8 0.8 0.8 0.8">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.v_min" valueReference="1079" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="10000.0" start="0.001 0.001 0.001 0.001 0.001 0.001 0.001 0.001">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.E" valueReference="1080" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0 206000000000.0 206000000000.0 206000000000.0 206000000000.0 206000000000.0 206000000000.0 206000000000.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.nu" valueReference="1081" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.3 0.3 0.3 0.3 0.3 0.3 0.3 0.3">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.mesh.toothWidth" valueReference="1082" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.02 0.02 0.02 0.02 0.02 0.02 0.02 0.02">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.backlash.amplitude" valueReference="1083" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="4"/>
    </Float64>
    <Float64 name="stage.ringMesh.backlash.order" valueReference="1087" description="order per pinion revolution of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0 1.0 2.0 3.0 4.0">
      <Dimension start="8"/>
      <Dimension start="4"/>
    </Float64>
    <Float64 name="stage.ringMesh.backlash.phase" valueReference="1091" description="phase of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
      <Dimension start="4"/>
    </Float64>
    <Float64 name="stage.ringMesh.backlash.b1" valueReference="1095" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="1000000000.0" start="100.0 100.0 100.0 100.0 100.0 100.0 100.0 100.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.backlash.b2" valueReference="1096" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0 100000.0 100000.0 100000.0 100000.0 100000.0 100000.0 100000.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.backlash.intensity" valueReference="1097" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact" unit="m2/s3" min="0.0" max="1000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Int32 name="stage.ringMesh.backlash.seed" valueReference="1098" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact" min="-2147483648" max="2147483647" start="1 1 1 1 1 1 1 1">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="stage.ringMesh.backlash.noiseStep" valueReference="1099" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-9" max="1000.0" start="0.0001 0.0001 0.0001 0.0001 0.0001 0.0001 0.0001 0.0001">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.backlash.wearRate" valueReference="1100" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="0.01" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.sunMesh.force" valueReference="1794" description="planetary stage: sun-planet mesh force of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="N">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.force" valueReference="1802" description="planetary stage: ring-planet mesh force of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="N">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.loadSharing" valueReference="1810" description="planetary stage: load-sharing factor N F_sn/sum(F_s) (1 if no force) of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="1">
      <Dimension start="8"/>
      <Dimension start="8"/>
    </Float64>
    <Enumeration name="stage.mesh.frictionModel" valueReference="1986" description="mesh friction and gear losses" causality="parameter" variability="fixed" initial="exact" declaredType="FrictionModel" start="0 0 0 0 0 0 0 0">
      <Dimension start="8"/>
    </Enumeration>
    <Float64 name="stage.friction.eta" valueReference="1987" description="mesh efficiency in (0, 1] when the pinion drives (friction model 1)" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-6" max="1.0" start="0.98 0.98 0.98 0.98 0.98 0.98 0.98 0.98">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.friction.etaReverse" valueReference="1988" description="mesh efficiency in (0, 1] when the wheel drives (friction model 1)" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-6" max="1.0" start="0.98 0.98 0.98 0.98 0.98 0.98 0.98 0.98">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.friction.v_s" valueReference="1989" description="pitch-line speed below which the efficiency loss fades out (tanh), and the sliding friction turns with the rolling direction (friction models 1, 2)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="10000.0" start="0.01 0.01 0.01 0.01 0.01 0.01 0.01 0.01">
      <Dimension start="8"/>
    </Float64>
    <Enumeration name="stage.friction.muModel" valueReference="1990" description="friction coefficient law (friction model 2)" causality="parameter" variability="fixed" initial="exact" declaredType="MuModel" start="1 1 1 1 1 1 1 1">
      <Dimension start="8"/>
    </Enumeration>
    <Float64 name="stage.friction.mu" valueReference="1991" description="constant coefficient of sliding friction (friction.muModel 1)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.05 0.05 0.05 0.05 0.05 0.05 0.05 0.05">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.friction.approachRatio" valueReference="1992" description="approach contact ratio eps_1: the pitch point lies eps_1 base pitches after the start of contact, 0 &lt; eps_1 &lt; mesh.contactRatio (friction model 2)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.75 0.75 0.75 0.75 0.75 0.75 0.75 0.75">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.friction.nu0" valueReference="1993" description="kinematic viscosity of the oil at the contact (Benedict-Kelley; 1e-4 m2/s = 100 cSt)" causality="parameter" variability="fixed" initial="exact" unit="m2/s" min="1e-9" max="1.0" start="0.0001 0.0001 0.0001 0.0001 0.0001 0.0001 0.0001 0.0001">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.friction.C_R" valueReference="1994" description="roughness factor C_R &gt; 0 (Benedict-Kelley)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 1.0 1.0 1.0 1.0 1.0 1.0 1.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.friction.mu_max" valueReference="1995" description="largest coefficient of the Benedict-Kelley law (it grows without bound at the pitch point)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.1 0.1 0.1 0.1 0.1 0.1 0.1 0.1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.drag.c_a" valueReference="1996" description="viscous bearing drag of the pinion shaft" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.drag.T_a" valueReference="1997" description="Coulomb bearing drag of the pinion shaft, T*tanh(w/drag.w_s)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.drag.c_ch_a" valueReference="1998" description="churning/windage drag of the pinion, c*w*|w|" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2/rad2" min="0.0" max="1000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.drag.c_b" valueReference="1999" description="viscous bearing drag of the wheel shaft" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.drag.T_b" valueReference="2000" description="Coulomb bearing drag of the wheel shaft" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.drag.c_ch_b" valueReference="2001" description="churning/windage drag of the wheel" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2/rad2" min="0.0" max="1000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.drag.w_s" valueReference="2002" description="speed of the Coulomb drag&apos;s tanh" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="1e-9" max="1000000.0" start="0.1 0.1 0.1 0.1 0.1 0.1 0.1 0.1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="loss.power" valueReference="2122" description="power lost to mesh friction (or the efficiency loss) and drag in all the stages" causality="output" variability="continuous" intermediateUpdate="true" unit="W"/>
    <Float64 name="loss.energy" valueReference="2123" description="energy lost to mesh friction and drag since the start, the integral of loss.power (0 without losses)" causality="output" variability="continuous" intermediateUpdate="true" unit="J"/>
    <Float64 name="stage.loss.power" valueReference="2124" description="power the stage loses to mesh friction (or the efficiency loss) and to the drag of pinion and wheel (0 with mesh.frictionModel = 0); a planetary stage: of all its sun and ring meshes and their members&apos; drag" causality="output" variability="continuous" intermediateUpdate="true" unit="W">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.mesh.friction" valueReference="2125" description="friction force of the mesh: sum of xi*mu*|F_j| over the pairs (sliding friction), or the force the driven member misses (efficiency model); 0 otherwise; a planetary stage: the sum over its sun meshes" causality="output" variability="continuous" intermediateUpdate="true" unit="N">
      <Dimension start="8"/>
    </Float64>
    <Enumeration name="stage.ringMesh.mesh.frictionModel" valueReference="2140" description="mesh friction and gear losses" causality="parameter" variability="fixed" initial="exact" declaredType="FrictionModel" start="0 0 0 0 0 0 0 0">
      <Dimension start="8"/>
    </Enumeration>
    <Float64 name="stage.ringMesh.friction.eta" valueReference="2141" description="mesh efficiency in (0, 1] when the pinion drives (friction model 1)" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-6" max="1.0" start="0.98 0.98 0.98 0.98 0.98 0.98 0.98 0.98">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.friction.etaReverse" valueReference="2142" description="mesh efficiency in (0, 1] when the wheel drives (friction model 1)" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-6" max="1.0" start="0.98 0.98 0.98 0.98 0.98 0.98 0.98 0.98">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.friction.v_s" valueReference="2143" description="pitch-line speed below which the efficiency loss fades out (tanh), and the sliding friction turns with the rolling direction (friction models 1, 2)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="10000.0" start="0.01 0.01 0.01 0.01 0.01 0.01 0.01 0.01">
      <Dimension start="8"/>
    </Float64>
    <Enumeration name="stage.ringMesh.friction.muModel" valueReference="2144" description="friction coefficient law (friction model 2)" causality="parameter" variability="fixed" initial="exact" declaredType="MuModel" start="1 1 1 1 1 1 1 1">
      <Dimension start="8"/>
    </Enumeration>
    <Float64 name="stage.ringMesh.friction.mu" valueReference="2145" description="constant coefficient of sliding friction (friction.muModel 1)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.05 0.05 0.05 0.05 0.05 0.05 0.05 0.05">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.friction.approachRatio" valueReference="2146" description="approach contact ratio eps_1: the pitch point lies eps_1 base pitches after the start of contact, 0 &lt; eps_1 &lt; mesh.contactRatio (friction model 2)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.75 0.75 0.75 0.75 0.75 0.75 0.75 0.75">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.friction.nu0" valueReference="2147" description="kinematic viscosity of the oil at the contact (Benedict-Kelley; 1e-4 m2/s = 100 cSt)" causality="parameter" variability="fixed" initial="exact" unit="m2/s" min="1e-9" max="1.0" start="0.0001 0.0001 0.0001 0.0001 0.0001 0.0001 0.0001 0.0001">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.friction.C_R" valueReference="2148" description="roughness factor C_R &gt; 0 (Benedict-Kelley)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 1.0 1.0 1.0 1.0 1.0 1.0 1.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.friction.mu_max" valueReference="2149" description="largest coefficient of the Benedict-Kelley law (it grows without bound at the pitch point)" causality="parameter" variability="fixed" initial="exact" unit="1" min="0.0" max="1.0" start="0.1 0.1 0.1 0.1 0.1 0.1 0.1 0.1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.drag.c_a" valueReference="2150" description="viscous bearing drag of the pinion shaft" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.drag.T_a" valueReference="2151" description="Coulomb bearing drag of the pinion shaft, T*tanh(w/drag.w_s)" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.drag.c_ch_a" valueReference="2152" description="churning/windage drag of the pinion, c*w*|w|" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2/rad2" min="0.0" max="1000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.drag.c_b" valueReference="2153" description="viscous bearing drag of the wheel shaft" causality="parameter" variability="fixed" initial="exact" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.drag.T_b" valueReference="2154" description="Coulomb bearing drag of the wheel shaft" causality="parameter" variability="fixed" initial="exact" unit="N.m" min="0.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.drag.c_ch_b" valueReference="2155" description="churning/windage drag of the wheel" causality="parameter" variability="fixed" initial="exact" unit="N.m.s2/rad2" min="0.0" max="1000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="stage.ringMesh.drag.w_s" valueReference="2156" description="speed of the Coulomb drag&apos;s tanh" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="1e-9" max="1000000.0" start="0.1 0.1 0.1 0.1 0.1 0.1 0.1 0.1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="state.phi_0" valueReference="2276" description="motor rotor angle" causality="local" variability="continuous" initial="calculated" unit="rad" nominal="1.0"/>
    <Float64 name="state.w_0" valueReference="2277" description="motor rotor speed" causality="local" variability="continuous" initial="calculated" unit="rad/s" nominal="100.0"/>
    <Float64 name="state.q[1]" valueReference="2278" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[1]" valueReference="2279" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[2]" valueReference="2280" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[2]" valueReference="2281" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[3]" valueReference="2282" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[3]" valueReference="2283" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[4]" valueReference="2284" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[4]" valueReference="2285" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[5]" valueReference="2286" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[5]" valueReference="2287" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[6]" valueReference="2288" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[6]" valueReference="2289" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[7]" valueReference="2290" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[7]" valueReference="2291" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[8]" valueReference="2292" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[8]" valueReference="2293" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[9]" valueReference="2294" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[9]" valueReference="2295" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[10]" valueReference="2296" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[10]" valueReference="2297" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[11]" valueReference="2298" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[11]" valueReference="2299" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[12]" valueReference="2300" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[12]" valueReference="2301" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[13]" valueReference="2302" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[13]" valueReference="2303" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[14]" valueReference="2304" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[14]" valueReference="2305" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[15]" valueReference="2306" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[15]" valueReference="2307" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[16]" valueReference="2308" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[16]" valueReference="2309" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.q[17]" valueReference="2310" description="relative coordinate of the connection left of this degree of freedom: shaft twist [rad] or mesh deflection rb_a phi_k - rb_b phi_k+1 [m] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="1e-5"/>
    <Float64 name="state.q_dot[17]" valueReference="2311" description="rate of that relative coordinate [rad/s or m/s] (0 if unused)" causality="local" variability="continuous" initial="calculated" nominal="0.001"/>
    <Float64 name="state.psi_qs" valueReference="2312" description="motor flux linkage (synchronous frame; 0 without the built-in motor)" causality="local" variability="continuous" initial="calculated" unit="Wb" nominal="10.0"/>
    <Float64 name="state.psi_ds" valueReference="2313" description="motor flux linkage (synchronous frame; 0 without the built-in motor)" causality="local" variability="continuous" initial="calculated" unit="Wb" nominal="10.0"/>
    <Float64 name="state.psi_qr" valueReference="2314" description="motor flux linkage (synchronous frame; 0 without the built-in motor)" causality="local" variability="continuous" initial="calculated" unit="Wb" nominal="10.0"/>
    <Float64 name="state.psi_dr" valueReference="2315" description="motor flux linkage (synchronous frame; 0 without the built-in motor)" causality="local" variability="continuous" initial="calculated" unit="Wb" nominal="10.0"/>
    <Float64 name="der(state.phi_0)" valueReference="2316" description="time derivative of state.phi_0" causality="local" variability="continuous" initial="calculated" unit="rad/s" derivative="2276"/>
    <Float64 name="der(state.w_0)" valueReference="2317" description="time derivative of state.w_0" causality="local" variability="continuous" initial="calculated" unit="rad/s2" derivative="2277"/>
    <Float64 name="der(state.q[1])" valueReference="2318" description="time derivative of state.q[1]" causality="local" variability="continuous" initial="calculated" derivative="2278"/>
    <Float64 name="der(state.q_dot[1])" valueReference="2319" description="time derivative of state.q_dot[1]" causality="local" variability="continuous" initial="calculated" derivative="2279"/>
    <Float64 name="der(state.q[2])" valueReference="2320" description="time derivative of state.q[2]" causality="local" variability="continuous" initial="calculated" derivative="2280"/>
    <Float64 name="der(state.q_dot[2])" valueReference="2321" description="time derivative of state.q_dot[2]" causality="local" variability="continuous" initial="calculated" derivative="2281"/>
    <Float64 name="der(state.q[3])" valueReference="2322" description="time derivative of state.q[3]" causality="local" variability="continuous" initial="calculated" derivative="2282"/>
    <Float64 name="der(state.q_dot[3])" valueReference="2323" description="time derivative of state.q_dot[3]" causality="local" variability="continuous" initial="calculated" derivative="2283"/>
    <Float64 name="der(state.q[4])" valueReference="2324" description="time derivative of state.q[4]" causality="local" variability="continuous" initial="calculated" derivative="2284"/>
    <Float64 name="der(state.q_dot[4])" valueReference="2325" description="time derivative of state.q_dot[4]" causality="local" variability="continuous" initial="calculated" derivative="2285"/>
    <Float64 name="der(state.q[5])" valueReference="2326" description="time derivative of state.q[5]" causality="local" variability="continuous" initial="calculated" derivative="2286"/>
    <Float64 name="der(state.q_dot[5])" valueReference="2327" description="time derivative of state.q_dot[5]" causality="local" variability="continuous" initial="calculated" derivative="2287"/>
    <Float64 name="der(state.q[6])" valueReference="2328" description="time derivative of state.q[6]" causality="local" variability="continuous" initial="calculated" derivative="2288"/>
    <Float64 name="der(state.q_dot[6])" valueReference="2329" description="time derivative of state.q_dot[6]" causality="local" variability="continuous" initial="calculated" derivative="2289"/>
    <Float64 name="der(state.q[7])" valueReference="2330" description="time derivative of state.q[7]" causality="local" variability="continuous" initial="calculated" derivative="2290"/>
    <Float64 name="der(state.q_dot[7])" valueReference="2331" description="time derivative of state.q_dot[7]" causality="local" variability="continuous" initial="calculated" derivative="2291"/>
    <Float64 name="der(state.q[8])" valueReference="2332" description="time derivative of state.q[8]" causality="local" variability="continuous" initial="calculated" derivative="2292"/>
    <Float64 name="der(state.q_dot[8])" valueReference="2333" description="time derivative of state.q_dot[8]" causality="local" variability="continuous" initial="calculated" derivative="2293"/>
    <Float64 name="der(state.q[9])" valueReference="2334" description="time derivative of state.q[9]" causality="local" variability="continuous" initial="calculated" derivative="2294"/>
    <Float64 name="der(state.q_dot[9])" valueReference="2335" description="time derivative of state.q_dot[9]" causality="local" variability="continuous" initial="calculated" derivative="2295"/>
    <Float64 name="der(state.q[10])" valueReference="2336" description="time derivative of state.q[10]" causality="local" variability="continuous" initial="calculated" derivative="2296"/>
    <Float64 name="der(state.q_dot[10])" valueReference="2337" description="time derivative of state.q_dot[10]" causality="local" variability="continuous" initial="calculated" derivative="2297"/>
    <Float64 name="der(state.q[11])" valueReference="2338" description="time derivative of state.q[11]" causality="local" variability="continuous" initial="calculated" derivative="2298"/>
    <Float64 name="der(state.q_dot[11])" valueReference="2339" description="time derivative of state.q_dot[11]" causality="local" variability="continuous" initial="calculated" derivative="2299"/>
    <Float64 name="der(state.q[12])" valueReference="2340" description="time derivative of state.q[12]" causality="local" variability="continuous" initial="calculated" derivative="2300"/>
    <Float64 name="der(state.q_dot[12])" valueReference="2341" description="time derivative of state.q_dot[12]" causality="local" variability="continuous" initial="calculated" derivative="2301"/>
    <Float64 name="der(state.q[13])" valueReference="2342" description="time derivative of state.q[13]" causality="local" variability="continuous" initial="calculated" derivative="2302"/>
    <Float64 name="der(state.q_dot[13])" valueReference="2343" description="time derivative of state.q_dot[13]" causality="local" variability="continuous" initial="calculated" derivative="2303"/>
    <Float64 name="der(state.q[14])" valueReference="2344" description="time derivative of state.q[14]" causality="local" variability="continuous" initial="calculated" derivative="2304"/>
    <Float64 name="der(state.q_dot[14])" valueReference="2345" description="time derivative of state.q_dot[14]" causality="local" variability="continuous" initial="calculated" derivative="2305"/>
    <Float64 name="der(state.q[15])" valueReference="2346" description="time derivative of state.q[15]" causality="local" variability="continuous" initial="calculated" derivative="2306"/>
    <Float64 name="der(state.q_dot[15])" valueReference="2347" description="time derivative of state.q_dot[15]" causality="local" variability="continuous" initial="calculated" derivative="2307"/>
    <Float64 name="der(state.q[16])" valueReference="2348" description="time derivative of state.q[16]" causality="local" variability="continuous" initial="calculated" derivative="2308"/>
    <Float64 name="der(state.q_dot[16])" valueReference="2349" description="time derivative of state.q_dot[16]" causality="local" variability="continuous" initial="calculated" derivative="2309"/>
    <Float64 name="der(state.q[17])" valueReference="2350" description="time derivative of state.q[17]" causality="local" variability="continuous" initial="calculated" derivative="2310"/>
    <Float64 name="der(state.q_dot[17])" valueReference="2351" description="time derivative of state.q_dot[17]" causality="local" variability="continuous" initial="calculated" derivative="2311"/>
    <Float64 name="der(state.psi_qs)" valueReference="2352" description="time derivative of state.psi_qs" causality="local" variability="continuous" initial="calculated" unit="V" derivative="2312"/>
    <Float64 name="der(state.psi_ds)" valueReference="2353" description="time derivative of state.psi_ds" causality="local" variability="continuous" initial="calculated" unit="V" derivative="2313"/>
    <Float64 name="der(state.psi_qr)" valueReference="2354" description="time derivative of state.psi_qr" causality="local" variability="continuous" initial="calculated" unit="V" derivative="2314"/>
    <Float64 name="der(state.psi_dr)" valueReference="2355" description="time derivative of state.psi_dr" causality="local" variability="continuous" initial="calculated" unit="V" derivative="2315"/>
    <Float64 name="eventIndicator_1" valueReference="2356" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_2" valueReference="2357" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_3" valueReference="2358" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_4" valueReference="2359" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_5" valueReference="2360" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_6" valueReference="2361" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_7" valueReference="2362" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_8" valueReference="2363" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_9" valueReference="2364" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_10" valueReference="2365" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_11" valueReference="2366" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_12" valueReference="2367" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_13" valueReference="2368" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_14" valueReference="2369" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_15" valueReference="2370" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_16" valueReference="2371" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_17" valueReference="2372" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_18" valueReference="2373" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_19" valueReference="2374" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_20" valueReference="2375" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_21" valueReference="2376" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_22" valueReference="2377" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_23" valueReference="2378" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_24" valueReference="2379" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_25" valueReference="2380" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_26" valueReference="2381" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_27" valueReference="2382" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_28" valueReference="2383" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_29" valueReference="2384" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_30" valueReference="2385" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_31" valueReference="2386" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_32" valueReference="2387" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_33" valueReference="2388" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_34" valueReference="2389" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_35" valueReference="2390" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_36" valueReference="2391" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_37" valueReference="2392" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_38" valueReference="2393" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_39" valueReference="2394" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_40" valueReference="2395" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_41" valueReference="2396" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_42" valueReference="2397" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_43" valueReference="2398" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_44" valueReference="2399" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_45" valueReference="2400" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_46" valueReference="2401" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_47" valueReference="2402" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
    <Float64 name="eventIndicator_48" valueReference="2403" description="Model Exchange event indicator: an event where it changes sign" causality="local" variability="continuous" initial="calculated"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="5" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="6" dependencies="0 992 994 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="7" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="8" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="9" dependencies="3 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="10" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="11" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="12" dependencies="1 997 999 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="13" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="14" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="15" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="16" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="17" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="18" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="19" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="48" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="49" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="66" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="995" dependencies="0 992 994 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="1000" dependencies="1 997 999 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="1794" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="1802" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="1810" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="2122" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="2123" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="2124" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="2125" dependencies="2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311 2312 2313 2314 2315" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="2316" dependencies="2277"/>
    <ContinuousStateDerivative valueReference="2317" dependencies="0 2276 2277 2278 2279 2312 2313 2314 2315"/>
    <ContinuousStateDerivative valueReference="2318" dependencies="2279"/>
    <ContinuousStateDerivative valueReference="2319" dependencies="0 1 2276 2277 2278 2279 2280 2281 2312 2313 2314 2315"/>
    <ContinuousStateDerivative valueReference="2320" dependencies="2281"/>
    <ContinuousStateDerivative valueReference="2321" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283"/>
    <ContinuousStateDerivative valueReference="2322" dependencies="2283"/>
    <ContinuousStateDerivative valueReference="2323" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285"/>
    <ContinuousStateDerivative valueReference="2324" dependencies="2285"/>
    <ContinuousStateDerivative valueReference="2325" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287"/>
    <ContinuousStateDerivative valueReference="2326" dependencies="2287"/>
    <ContinuousStateDerivative valueReference="2327" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289"/>
    <ContinuousStateDerivative valueReference="2328" dependencies="2289"/>
    <ContinuousStateDerivative valueReference="2329" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291"/>
    <ContinuousStateDerivative valueReference="2330" dependencies="2291"/>
    <ContinuousStateDerivative valueReference="2331" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293"/>
    <ContinuousStateDerivative valueReference="2332" dependencies="2293"/>
    <ContinuousStateDerivative valueReference="2333" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295"/>
    <ContinuousStateDerivative valueReference="2334" dependencies="2295"/>
    <ContinuousStateDerivative valueReference="2335" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297"/>
    <ContinuousStateDerivative valueReference="2336" dependencies="2297"/>
    <ContinuousStateDerivative valueReference="2337" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299"/>
    <ContinuousStateDerivative valueReference="2338" dependencies="2299"/>
    <ContinuousStateDerivative valueReference="2339" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301"/>
    <ContinuousStateDerivative valueReference="2340" dependencies="2301"/>
    <ContinuousStateDerivative valueReference="2341" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303"/>
    <ContinuousStateDerivative valueReference="2342" dependencies="2303"/>
    <ContinuousStateDerivative valueReference="2343" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305"/>
    <ContinuousStateDerivative valueReference="2344" dependencies="2305"/>
    <ContinuousStateDerivative valueReference="2345" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307"/>
    <ContinuousStateDerivative valueReference="2346" dependencies="2307"/>
    <ContinuousStateDerivative valueReference="2347" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309"/>
    <ContinuousStateDerivative valueReference="2348" dependencies="2309"/>
    <ContinuousStateDerivative valueReference="2349" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311"/>
    <ContinuousStateDerivative valueReference="2350" dependencies="2311"/>
    <ContinuousStateDerivative valueReference="2351" dependencies="1 2276 2277 2278 2279 2280 2281 2282 2283 2284 2285 2286 2287 2288 2289 2290 2291 2292 2293 2294 2295 2296 2297 2298 2299 2300 2301 2302 2303 2304 2305 2306 2307 2308 2309 2310 2311"/>
    <ContinuousStateDerivative valueReference="2352" dependencies="2 3 2312 2313 2314"/>
    <ContinuousStateDerivative valueReference="2353" dependencies="3 2312 2313 2315"/>
    <ContinuousStateDerivative valueReference="2354" dependencies="3 2277 2312 2314 2315"/>
    <ContinuousStateDerivative valueReference="2355" dependencies="3 2277 2313 2314 2315"/>
    <InitialUnknown valueReference="4" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="5" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="6" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="7" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="8" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="9" dependencies="3 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="10" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="11" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="12" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="13" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="14" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="15" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="16" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="17" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="18" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="19" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="48" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="49" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="66" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="995" dependencies="0 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="1000" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="1794" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="1802" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="1810" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="2122" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="2123" dependencies="82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="2124" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="2125" dependencies="0 1 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 992 994 996 997 999 1001 1002 1003 1004 1005 1006 1007 1008 1009 1010 1011 1012 1013 1014 1015 1016 1017 1018 1019 1020 1021 1022 1023 1031 1039 1047 1055 1063 1064 1065 1066 1067 1068 1069 1070 1071 1072 1073 1074 1075 1076 1077 1078 1079 1080 1081 1082 1083 1087 1091 1095 1096 1097 1098 1099 1100 1986 1987 1988 1989 1990 1991 1992 1993 1994 1995 1996 1997 1998 1999 2000 2001 2002 2140 2141 2142 2143 2144 2145 2146 2147 2148 2149 2150 2151 2152 2153 2154 2155 2156"/>
    <InitialUnknown valueReference="2276" dependencies=""/>
    <InitialUnknown valueReference="2277" dependencies="84 910 991 996 1986"/>
    <InitialUnknown valueReference="2278" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2279" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2280" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2281" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2282" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2283" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2284" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2285" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2286" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2287" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2288" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2289" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2290" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2291" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2292" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2293" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2294" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2295" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2296" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2297" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2298" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2299" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2300" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2301" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2302" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2303" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2304" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2305" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2306" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2307" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2308" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2309" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2310" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2311" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2312" dependencies=""/>
    <InitialUnknown valueReference="2313" dependencies=""/>
    <InitialUnknown valueReference="2314" dependencies=""/>
    <InitialUnknown valueReference="2315" dependencies=""/>
    <InitialUnknown valueReference="2316" dependencies="84 910 991 996 1986"/>
    <InitialUnknown valueReference="2317" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2318" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2319" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2320" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2321" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2322" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2323" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2324" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2325" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2326" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2327" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2328" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2329" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2330" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2331" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2332" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2333" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2334" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2335" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2336" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2337" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2338" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2339" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2340" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2341" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2342" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2343" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2344" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2345" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2346" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2347" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2348" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2349" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2350" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2351" dependencies="0 1 82 84 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 129 137 145 153 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 189 193 197 198 199 200 201 202 910 911 912 913 914 915 916 917 918 991 996 1001 1986"/>
    <InitialUnknown valueReference="2352" dependencies="2 83 93 910 991 996 1986"/>
    <InitialUnknown valueReference="2353" dependencies=""/>
    <InitialUnknown valueReference="2354" dependencies=""/>
    <InitialUnknown valueReference="2355" dependencies=""/>
    <EventIndicator valueReference="2356"/>
    <EventIndicator valueReference="2357"/>
    <EventIndicator valueReference="2358"/>
    <EventIndicator valueReference="2359"/>
    <EventIndicator valueReference="2360"/>
    <EventIndicator valueReference="2361"/>
    <EventIndicator valueReference="2362"/>
    <EventIndicator valueReference="2363"/>
    <EventIndicator valueReference="2364"/>
    <EventIndicator valueReference="2365"/>
    <EventIndicator valueReference="2366"/>
    <EventIndicator valueReference="2367"/>
    <EventIndicator valueReference="2368"/>
    <EventIndicator valueReference="2369"/>
    <EventIndicator valueReference="2370"/>
    <EventIndicator valueReference="2371"/>
    <EventIndicator valueReference="2372"/>
    <EventIndicator valueReference="2373"/>
    <EventIndicator valueReference="2374"/>
    <EventIndicator valueReference="2375"/>
    <EventIndicator valueReference="2376"/>
    <EventIndicator valueReference="2377"/>
    <EventIndicator valueReference="2378"/>
    <EventIndicator valueReference="2379"/>
    <EventIndicator valueReference="2380"/>
    <EventIndicator valueReference="2381"/>
    <EventIndicator valueReference="2382"/>
    <EventIndicator valueReference="2383"/>
    <EventIndicator valueReference="2384"/>
    <EventIndicator valueReference="2385"/>
    <EventIndicator valueReference="2386"/>
    <EventIndicator valueReference="2387"/>
    <EventIndicator valueReference="2388"/>
    <EventIndicator valueReference="2389"/>
    <EventIndicator valueReference="2390"/>
    <EventIndicator valueReference="2391"/>
    <EventIndicator valueReference="2392"/>
    <EventIndicator valueReference="2393"/>
    <EventIndicator valueReference="2394"/>
    <EventIndicator valueReference="2395"/>
    <EventIndicator valueReference="2396"/>
    <EventIndicator valueReference="2397"/>
    <EventIndicator valueReference="2398"/>
    <EventIndicator valueReference="2399"/>
    <EventIndicator valueReference="2400"/>
    <EventIndicator valueReference="2401"/>
    <EventIndicator valueReference="2402"/>
    <EventIndicator valueReference="2403"/>
  </ModelStructure>
</fmiModelDescription>
