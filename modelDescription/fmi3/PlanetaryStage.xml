<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PlanetaryStage" instantiationToken="{8c1f4e2d-6a3b-4f5e-9d7c-2b1a0e3f4c19}" description="Planetary gear set (sun, ring, carrier, N single or double planets): backlash, mesh stiffness, transmission error and damping on every mesh, mesh phasing, load sharing" generationTool="gearfmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PlanetaryStage" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" providesIntermediateUpdate="true" mightReturnEarlyFromDoStep="true" canReturnEarlyAfterIntermediateUpdate="true" hasEventMode="true" providesEvaluateDiscreteStates="false"/>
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
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="N.m/s"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="N.s2/m2"><BaseUnit kg="1" m="-1"/></Unit>
    <Unit name="N.s3/m3"><BaseUnit kg="1" m="-2" s="1"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
    <Unit name="1/s2"><BaseUnit s="-2"/></Unit>
    <Unit name="m2/s3"><BaseUnit m="2" s="-3"/></Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="Coupling">
      <Item name="torque" value="1" description="torque: the input &lt;flange&gt;.tau"/>
      <Item name="TLM" value="2" description="TLM: tau = &lt;flange&gt;.c + &lt;flange&gt;.c_rate*(t - t_step) - &lt;flange&gt;.Zc*w from the transmission-line inputs"/>
    </EnumerationType>
    <EnumerationType name="PlanetType">
      <Item name="single" value="1" description="single planets: sun - planet - ring"/>
      <Item name="double" value="2" description="double planets: sun - planet 1 - planet 2 - ring"/>
    </EnumerationType>
    <EnumerationType name="W_startMember">
      <Item name="sun" value="1" description="sun"/>
      <Item name="carrier" value="2" description="carrier"/>
      <Item name="ring" value="3" description="ring"/>
    </EnumerationType>
    <EnumerationType name="Method">
      <Item name="DOPRI5" value="1" description="DOPRI5: Dormand-Prince 5(4); loose tolerances, short steps with changing inputs"/>
      <Item name="DOP853" value="2" description="DOP853: Dormand-Prince 8(5,3); rtol &lt;= 1e-9, less energy drift at impacts"/>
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
    </EnumerationType>
    <EnumerationType name="DampingModel">
      <Item name="polynomial" value="1" description="polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default)"/>
      <Item name="parabolic" value="2" description="parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2)"/>
      <Item name="exponential" value="3" description="exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b)"/>
      <Item name="restitution" value="4" description="restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)"/>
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
    <Float64 name="time" valueReference="533" description="simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="sun.tau" valueReference="0" description="torque applied to the sun (torque coupling)" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="carrier.tau" valueReference="1" description="torque applied to the carrier (torque coupling)" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="ring.tau" valueReference="2" description="torque applied to the ring (torque coupling; ignored while the ring is held)" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Enumeration name="sun.coupling" valueReference="3" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque)" causality="parameter" variability="fixed" initial="exact" declaredType="Coupling" start="1"/>
    <Float64 name="sun.c" valueReference="4" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="sun.c_rate" valueReference="5" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous" unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    <Float64 name="sun.Zc" valueReference="6" description="TLM: characteristic impedance of the line" causality="input" variability="continuous" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="sun.tau_line" valueReference="7" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Enumeration name="carrier.coupling" valueReference="8" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque)" causality="parameter" variability="fixed" initial="exact" declaredType="Coupling" start="1"/>
    <Float64 name="carrier.c" valueReference="9" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="carrier.c_rate" valueReference="10" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous" unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    <Float64 name="carrier.Zc" valueReference="11" description="TLM: characteristic impedance of the line" causality="input" variability="continuous" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="carrier.tau_line" valueReference="12" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Enumeration name="ring.coupling" valueReference="13" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque)" causality="parameter" variability="fixed" initial="exact" declaredType="Coupling" start="1"/>
    <Float64 name="ring.c" valueReference="14" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous" unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="ring.c_rate" valueReference="15" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous" unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    <Float64 name="ring.Zc" valueReference="16" description="TLM: characteristic impedance of the line" causality="input" variability="continuous" unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="ring.tau_line" valueReference="17" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="sun.phi" valueReference="18" description="sun angle" causality="output" variability="continuous" intermediateUpdate="true" unit="rad"/>
    <Float64 name="sun.w" valueReference="19" description="sun speed" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s"/>
    <Float64 name="sun.a" valueReference="20" description="sun acceleration" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="carrier.phi" valueReference="21" description="carrier angle" causality="output" variability="continuous" intermediateUpdate="true" unit="rad"/>
    <Float64 name="carrier.w" valueReference="22" description="carrier speed" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s"/>
    <Float64 name="carrier.a" valueReference="23" description="carrier acceleration" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="ring.phi" valueReference="24" description="ring angle" causality="output" variability="continuous" intermediateUpdate="true" unit="rad"/>
    <Float64 name="ring.w" valueReference="25" description="ring speed" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s"/>
    <Float64 name="ring.a" valueReference="26" description="ring acceleration" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s2"/>
    <Float64 name="sun.tau_support" valueReference="27" description="torque the support applies to the sun while it is held (0 if free)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="carrier.tau_support" valueReference="28" description="torque the support applies to the carrier while it is held (0 if free)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="ring.tau_support" valueReference="29" description="torque the support applies to the ring while it is held (0 if free)" causality="output" variability="continuous" intermediateUpdate="true" unit="N.m"/>
    <Float64 name="energy.stored" valueReference="30" description="kinetic energy of the members and planets plus the spring energy of every mesh" causality="output" variability="continuous" intermediateUpdate="true" unit="J"/>
    <Float64 name="energy.dissipated" valueReference="31" description="energy dissipated by mesh damping (and noPulling clamping) since the start" causality="output" variability="continuous" intermediateUpdate="true" unit="J"/>
    <Float64 name="energy.input" valueReference="32" description="work of the flange torques since the start" causality="output" variability="continuous" intermediateUpdate="true" unit="J"/>
    <Float64 name="energy.excitation" valueReference="33" description="work of the transmission errors, stiffness variations and backlash variations since the start (input + excitation = stored + dissipated + stored at start)" causality="output" variability="continuous" intermediateUpdate="true" unit="J"/>
    <Int32 name="solver.steps" valueReference="34" description="accepted internal solver steps" causality="output" variability="discrete" intermediateUpdate="true"/>
    <Int32 name="solver.rhsEvaluations" valueReference="35" description="right-hand side evaluations" causality="output" variability="discrete" intermediateUpdate="true"/>
    <Float64 name="sunMesh.force" valueReference="36" description="sun-planet mesh force F (positive pushing the planet on the drive flank) of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="N">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.delta" valueReference="44" description="sun-planet mesh deflection delta on the line of action of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.x" valueReference="52" description="sun-planet spring deflection x = delta - e (- planet.meshError) of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.xdot" valueReference="60" description="sun-planet deflection rate x&apos; of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s">
      <Dimension start="8"/>
    </Float64>
    <Int32 name="sunMesh.contact" valueReference="68" description="sun-planet contact state (1 drive flank, 0 gap, -1 back flank) of planet 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Int32 name="sunMesh.impacts" valueReference="76" description="sun-planet contact onsets from the gap of planet 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="ringMesh.force" valueReference="84" description="ring-planet mesh force of planet (pair) 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="N">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.delta" valueReference="92" description="ring-planet mesh deflection of planet (pair) 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.x" valueReference="100" description="ring-planet spring deflection x = delta - e (- planet.meshError) of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.xdot" valueReference="108" description="ring-planet deflection rate x&apos; of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s">
      <Dimension start="8"/>
    </Float64>
    <Int32 name="ringMesh.contact" valueReference="116" description="ring-planet contact state of planet (pair) 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Int32 name="ringMesh.impacts" valueReference="124" description="ring-planet contact onsets of planet (pair) 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="planetMesh.force" valueReference="132" description="planet 1 - planet 2 mesh force of pair (double planets; 0 otherwise) 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="N">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.delta" valueReference="140" description="planet 1 - planet 2 mesh deflection of pair 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.x" valueReference="148" description="planet 1 - planet 2 spring deflection x = delta - e (- planet.meshError) of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.xdot" valueReference="156" description="planet 1 - planet 2 deflection rate x&apos; of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m/s">
      <Dimension start="8"/>
    </Float64>
    <Int32 name="planetMesh.contact" valueReference="164" description="planet 1 - planet 2 contact state of pair 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Int32 name="planetMesh.impacts" valueReference="172" description="planet 1 - planet 2 contact onsets of pair 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="planet.loadSharing" valueReference="180" description="load-sharing factor N*F_n/sum(F) of the sun-planet mesh forces (1 if no force) of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planet.w" valueReference="188" description="absolute speed of planet (planet 1 of the pair) 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="natural_frequency" valueReference="196" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 1..19" causality="output" variability="continuous" intermediateUpdate="true" unit="Hz">
      <Dimension start="19"/>
    </Float64>
    <Int32 name="N" valueReference="215" description="number of planets (pairs), 1 to 8" causality="parameter" variability="fixed" initial="exact" min="1" max="8" start="3"/>
    <Enumeration name="planetType" valueReference="216" description="planet arrangement" causality="parameter" variability="fixed" initial="exact" declaredType="PlanetType" start="1"/>
    <Boolean name="sunFixed" valueReference="217" description="the sun is held (at most one member may be)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="carrierFixed" valueReference="218" description="the carrier is held (at most one member may be)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="ringFixed" valueReference="219" description="the ring is held (at most one member may be)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Int32 name="z_s" valueReference="220" description="sun teeth" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="21"/>
    <Int32 name="z_p" valueReference="221" description="planet teeth (planet 1 of a double-planet pair)" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="30"/>
    <Int32 name="z_p2" valueReference="222" description="teeth of planet 2 of a double-planet pair (double planets only)" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="30"/>
    <Int32 name="z_r" valueReference="223" description="ring teeth (internal)" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="81"/>
    <Float64 name="module" valueReference="224" description="normal module m_n of every gear of the set" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.003"/>
    <Float64 name="pressureAngle" valueReference="225" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    <Float64 name="helixAngle" valueReference="226" description="helix angle beta (transverse module m_n/cos(beta), base radii m_t*z*cos(alpha_t)/2)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="J_s" valueReference="227" description="sun inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.000364"/>
    <Float64 name="J_r" valueReference="228" description="ring inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.0615"/>
    <Float64 name="J_c" valueReference="229" description="carrier inertia without the planets (their masses m_p*r_c^2 are added)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.05"/>
    <Float64 name="J_p" valueReference="230" description="inertia of a planet (planet 1 of a pair) about its own axis" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.00152"/>
    <Float64 name="J_p2" valueReference="231" description="inertia of planet 2 of a pair (double planets)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.00152"/>
    <Float64 name="m_p" valueReference="232" description="planet mass (in the carrier inertia at the planet-centre radius)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1e-9" max="1000000000.0" start="1.5"/>
    <Float64 name="m_p2" valueReference="233" description="mass of planet 2 of a pair (double planets)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1e-9" max="1000000000.0" start="1.5"/>
    <Boolean name="equallySpaced" valueReference="234" description="planets at 2*pi*(n-1)/N; false: at planet[n].angle" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="planet.angle" valueReference="235" description="carrier angle of planet (pair) n, counterclockwise from planet 1 (equallySpaced = false; planet 1 at 0): planet 1..8" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planet.meshError" valueReference="243" description="mesh error of the planet (pair): opens its sun mesh and its ring mesh by this much on their lines of action (x = delta - e - meshError; a tangential pin position error e_t ahead of its place in the carrier&apos;s positive sense gives e_t*cos(alpha_t)): planet 1..8" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="w_start" valueReference="251" description="start speed of the member w_startMember; the set starts turning rigidly by Willis&apos; equation with the held member at rest (as a whole if none is held)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Enumeration name="w_startMember" valueReference="252" description="the member whose start speed w_start is" causality="parameter" variability="fixed" initial="exact" declaredType="W_startMember" start="1"/>
    <Boolean name="startInEquilibrium" valueReference="253" description="start in static equilibrium under the start torques: every mesh deflected on its loaded flank with the load sharing of the set (else every mesh in the middle of its backlash)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="rtol" valueReference="254" description="relative tolerance of the solver" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-14" max="0.1" start="1e-10"/>
    <Float64 name="maxStep" valueReference="255" description="largest internal solver step" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-12" max="1000.0" start="0.001"/>
    <Enumeration name="solver.method" valueReference="256" description="integration method" causality="parameter" variability="fixed" initial="exact" declaredType="Method" start="1"/>
    <Float64 name="sunMesh.backlash" valueReference="257" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1.0" start="0.0002"/>
    <Float64 name="sunMesh.mesh.d" valueReference="258" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    <Float64 name="sunMesh.mesh.d_gap" valueReference="259" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Boolean name="sunMesh.mesh.noPulling" valueReference="260" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="sunMesh.excitation" valueReference="261" description="mesh excitation" causality="parameter" variability="fixed" initial="exact" declaredType="Excitation" start="1"/>
    <Float64 name="sunMesh.w_ref" valueReference="262" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    <Float64 name="sunMesh.mesh.phase0" valueReference="263" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Enumeration name="sunMesh.mesh.stiffnessModel" valueReference="264" description="mesh stiffness model" causality="parameter" variability="fixed" initial="exact" declaredType="StiffnessModel" start="2"/>
    <Float64 name="sunMesh.mesh.k_mean" valueReference="265" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    <Float64 name="sunMesh.mesh.contactRatio" valueReference="266" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    <Float64 name="sunMesh.mesh.k_min" valueReference="267" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    <Float64 name="sunMesh.mesh.k_max" valueReference="268" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    <Float64 name="sunMesh.mesh.rampFraction" valueReference="269" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    <Float64 name="sunMesh.mesh.k_cos" valueReference="270" description="cosine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.mesh.k_sin" valueReference="278" description="sine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.te.amplitude" valueReference="286" description="transmission error amplitude 1..8" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.te.order" valueReference="294" description="order per pinion revolution of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.te.phase" valueReference="302" description="phase of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="sunMesh.mesh.stiffnessFromGeometry" valueReference="310" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="sunMesh.geometry.faceWidth" valueReference="311" description="face width b" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.0265"/>
    <Float64 name="sunMesh.geometry.x_a" valueReference="312" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    <Float64 name="sunMesh.geometry.x_b" valueReference="313" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="sunMesh.geometry.addendum" valueReference="314" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    <Float64 name="sunMesh.geometry.dedendum" valueReference="315" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    <String name="sunMesh.mesh.stiffnessTable" valueReference="316" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="sunMesh.te.table" valueReference="317" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Enumeration name="sunMesh.mesh.dampingModel" valueReference="318" description="contact damping law" causality="parameter" variability="fixed" initial="exact" declaredType="DampingModel" start="1"/>
    <Float64 name="sunMesh.mesh.k1" valueReference="319" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="sunMesh.mesh.k2" valueReference="320" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="sunMesh.mesh.k3" valueReference="321" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="sunMesh.mesh.k1m" valueReference="322" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="sunMesh.mesh.k2m" valueReference="323" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="sunMesh.mesh.k3m" valueReference="324" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="sunMesh.mesh.c2" valueReference="325" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="sunMesh.mesh.restitution" valueReference="326" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    <Float64 name="sunMesh.mesh.v_min" valueReference="327" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    <Float64 name="sunMesh.mesh.E" valueReference="328" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    <Float64 name="sunMesh.mesh.nu" valueReference="329" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    <Float64 name="sunMesh.mesh.toothWidth" valueReference="330" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.02"/>
    <Float64 name="sunMesh.backlash.amplitude" valueReference="331" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="sunMesh.backlash.order" valueReference="335" description="order per pinion revolution of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 2.0 3.0 4.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="sunMesh.backlash.phase" valueReference="339" description="phase of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="sunMesh.backlash.b1" valueReference="343" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    <Float64 name="sunMesh.backlash.b2" valueReference="344" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    <Float64 name="sunMesh.backlash.intensity" valueReference="345" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact" unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    <Int32 name="sunMesh.backlash.seed" valueReference="346" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact" min="-2147483648" max="2147483647" start="1"/>
    <Float64 name="sunMesh.backlash.noiseStep" valueReference="347" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    <Float64 name="sunMesh.backlash.wearRate" valueReference="348" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="0.01" start="0.0"/>
    <Float64 name="ringMesh.backlash" valueReference="349" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1.0" start="0.0002"/>
    <Float64 name="ringMesh.mesh.d" valueReference="350" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    <Float64 name="ringMesh.mesh.d_gap" valueReference="351" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Boolean name="ringMesh.mesh.noPulling" valueReference="352" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="ringMesh.excitation" valueReference="353" description="mesh excitation" causality="parameter" variability="fixed" initial="exact" declaredType="Excitation" start="1"/>
    <Float64 name="ringMesh.w_ref" valueReference="354" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    <Float64 name="ringMesh.mesh.phase0" valueReference="355" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Enumeration name="ringMesh.mesh.stiffnessModel" valueReference="356" description="mesh stiffness model" causality="parameter" variability="fixed" initial="exact" declaredType="StiffnessModel" start="2"/>
    <Float64 name="ringMesh.mesh.k_mean" valueReference="357" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    <Float64 name="ringMesh.mesh.contactRatio" valueReference="358" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    <Float64 name="ringMesh.mesh.k_min" valueReference="359" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    <Float64 name="ringMesh.mesh.k_max" valueReference="360" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    <Float64 name="ringMesh.mesh.rampFraction" valueReference="361" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    <Float64 name="ringMesh.mesh.k_cos" valueReference="362" description="cosine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.mesh.k_sin" valueReference="370" description="sine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.te.amplitude" valueReference="378" description="transmission error amplitude 1..8" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.te.order" valueReference="386" description="order per pinion revolution of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.te.phase" valueReference="394" description="phase of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="ringMesh.mesh.stiffnessFromGeometry" valueReference="402" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="ringMesh.geometry.faceWidth" valueReference="403" description="face width b" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.0265"/>
    <Float64 name="ringMesh.geometry.x_a" valueReference="404" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    <Float64 name="ringMesh.geometry.x_b" valueReference="405" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="ringMesh.geometry.addendum" valueReference="406" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    <Float64 name="ringMesh.geometry.dedendum" valueReference="407" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    <String name="ringMesh.mesh.stiffnessTable" valueReference="408" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="ringMesh.te.table" valueReference="409" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Enumeration name="ringMesh.mesh.dampingModel" valueReference="410" description="contact damping law" causality="parameter" variability="fixed" initial="exact" declaredType="DampingModel" start="1"/>
    <Float64 name="ringMesh.mesh.k1" valueReference="411" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="ringMesh.mesh.k2" valueReference="412" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="ringMesh.mesh.k3" valueReference="413" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="ringMesh.mesh.k1m" valueReference="414" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="ringMesh.mesh.k2m" valueReference="415" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="ringMesh.mesh.k3m" valueReference="416" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="ringMesh.mesh.c2" valueReference="417" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="ringMesh.mesh.restitution" valueReference="418" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    <Float64 name="ringMesh.mesh.v_min" valueReference="419" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    <Float64 name="ringMesh.mesh.E" valueReference="420" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    <Float64 name="ringMesh.mesh.nu" valueReference="421" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    <Float64 name="ringMesh.mesh.toothWidth" valueReference="422" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.02"/>
    <Float64 name="ringMesh.backlash.amplitude" valueReference="423" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="ringMesh.backlash.order" valueReference="427" description="order per pinion revolution of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 2.0 3.0 4.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="ringMesh.backlash.phase" valueReference="431" description="phase of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="ringMesh.backlash.b1" valueReference="435" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    <Float64 name="ringMesh.backlash.b2" valueReference="436" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    <Float64 name="ringMesh.backlash.intensity" valueReference="437" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact" unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    <Int32 name="ringMesh.backlash.seed" valueReference="438" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact" min="-2147483648" max="2147483647" start="1"/>
    <Float64 name="ringMesh.backlash.noiseStep" valueReference="439" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    <Float64 name="ringMesh.backlash.wearRate" valueReference="440" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="0.01" start="0.0"/>
    <Float64 name="planetMesh.backlash" valueReference="441" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1.0" start="0.0002"/>
    <Float64 name="planetMesh.mesh.d" valueReference="442" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    <Float64 name="planetMesh.mesh.d_gap" valueReference="443" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Boolean name="planetMesh.mesh.noPulling" valueReference="444" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="planetMesh.excitation" valueReference="445" description="mesh excitation" causality="parameter" variability="fixed" initial="exact" declaredType="Excitation" start="1"/>
    <Float64 name="planetMesh.w_ref" valueReference="446" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    <Float64 name="planetMesh.mesh.phase0" valueReference="447" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Enumeration name="planetMesh.mesh.stiffnessModel" valueReference="448" description="mesh stiffness model" causality="parameter" variability="fixed" initial="exact" declaredType="StiffnessModel" start="2"/>
    <Float64 name="planetMesh.mesh.k_mean" valueReference="449" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    <Float64 name="planetMesh.mesh.contactRatio" valueReference="450" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    <Float64 name="planetMesh.mesh.k_min" valueReference="451" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    <Float64 name="planetMesh.mesh.k_max" valueReference="452" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    <Float64 name="planetMesh.mesh.rampFraction" valueReference="453" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    <Float64 name="planetMesh.mesh.k_cos" valueReference="454" description="cosine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.mesh.k_sin" valueReference="462" description="sine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.te.amplitude" valueReference="470" description="transmission error amplitude 1..8" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.te.order" valueReference="478" description="order per pinion revolution of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.te.phase" valueReference="486" description="phase of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="planetMesh.mesh.stiffnessFromGeometry" valueReference="494" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="planetMesh.geometry.faceWidth" valueReference="495" description="face width b" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.0265"/>
    <Float64 name="planetMesh.geometry.x_a" valueReference="496" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    <Float64 name="planetMesh.geometry.x_b" valueReference="497" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="planetMesh.geometry.addendum" valueReference="498" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    <Float64 name="planetMesh.geometry.dedendum" valueReference="499" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    <String name="planetMesh.mesh.stiffnessTable" valueReference="500" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="planetMesh.te.table" valueReference="501" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Enumeration name="planetMesh.mesh.dampingModel" valueReference="502" description="contact damping law" causality="parameter" variability="fixed" initial="exact" declaredType="DampingModel" start="1"/>
    <Float64 name="planetMesh.mesh.k1" valueReference="503" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="planetMesh.mesh.k2" valueReference="504" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="planetMesh.mesh.k3" valueReference="505" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="planetMesh.mesh.k1m" valueReference="506" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="planetMesh.mesh.k2m" valueReference="507" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="planetMesh.mesh.k3m" valueReference="508" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="planetMesh.mesh.c2" valueReference="509" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="planetMesh.mesh.restitution" valueReference="510" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    <Float64 name="planetMesh.mesh.v_min" valueReference="511" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    <Float64 name="planetMesh.mesh.E" valueReference="512" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    <Float64 name="planetMesh.mesh.nu" valueReference="513" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    <Float64 name="planetMesh.mesh.toothWidth" valueReference="514" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.02"/>
    <Float64 name="planetMesh.backlash.amplitude" valueReference="515" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="planetMesh.backlash.order" valueReference="519" description="order per pinion revolution of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 2.0 3.0 4.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="planetMesh.backlash.phase" valueReference="523" description="phase of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="planetMesh.backlash.b1" valueReference="527" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    <Float64 name="planetMesh.backlash.b2" valueReference="528" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    <Float64 name="planetMesh.backlash.intensity" valueReference="529" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact" unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    <Int32 name="planetMesh.backlash.seed" valueReference="530" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact" min="-2147483648" max="2147483647" start="1"/>
    <Float64 name="planetMesh.backlash.noiseStep" valueReference="531" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    <Float64 name="planetMesh.backlash.wearRate" valueReference="532" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="0.01" start="0.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies="0 4 6" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="12" dependencies="1 9 11" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="17" dependencies="2 14 16" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies="0 4 6" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies="1 9 11" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies="2 14 16" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="27" dependencies="0 4 6" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="28" dependencies="1 9 11" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="29" dependencies="2 14 16" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="60" dependencies=""/>
    <Output valueReference="68" dependencies=""/>
    <Output valueReference="76" dependencies=""/>
    <Output valueReference="84" dependencies=""/>
    <Output valueReference="92" dependencies=""/>
    <Output valueReference="100" dependencies=""/>
    <Output valueReference="108" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="132" dependencies=""/>
    <Output valueReference="140" dependencies=""/>
    <Output valueReference="148" dependencies=""/>
    <Output valueReference="156" dependencies=""/>
    <Output valueReference="164" dependencies=""/>
    <Output valueReference="172" dependencies=""/>
    <Output valueReference="180" dependencies=""/>
    <Output valueReference="188" dependencies=""/>
    <Output valueReference="196" dependencies=""/>
    <InitialUnknown valueReference="7" dependencies="0 3 4 6 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="12" dependencies="1 3 8 9 11 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="17" dependencies="2 3 8 13 14 16 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="18" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="19" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="20" dependencies="0 3 4 6 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="21" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="22" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="23" dependencies="1 3 8 9 11 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="24" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="25" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="26" dependencies="2 3 8 13 14 16 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="27" dependencies="0 3 4 6 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="28" dependencies="1 3 8 9 11 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="29" dependencies="2 3 8 13 14 16 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="30" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="31" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="32" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="33" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="34" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="35" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="36" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="44" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="52" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="60" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="68" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="76" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="84" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="92" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="100" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="108" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="116" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="124" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="132" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="140" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="148" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="156" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="164" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="172" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="180" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="188" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
    <InitialUnknown valueReference="196" dependencies="3 8 13 215 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 243 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 278 286 294 302 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 335 339 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 370 378 386 394 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 427 431 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 462 470 478 486 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 519 523 527 528 529 530 531 532"/>
  </ModelStructure>
</fmiModelDescription>
