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
    <Float64 name="time" valueReference="485" description="simulation time" causality="independent" variability="continuous" unit="s"/>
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
    <Int32 name="sunMesh.contact" valueReference="52" description="sun-planet contact state (1 drive flank, 0 gap, -1 back flank) of planet 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Int32 name="sunMesh.impacts" valueReference="60" description="sun-planet contact onsets from the gap of planet 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="ringMesh.force" valueReference="68" description="ring-planet mesh force of planet (pair) 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="N">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.delta" valueReference="76" description="ring-planet mesh deflection of planet (pair) 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m">
      <Dimension start="8"/>
    </Float64>
    <Int32 name="ringMesh.contact" valueReference="84" description="ring-planet contact state of planet (pair) 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Int32 name="ringMesh.impacts" valueReference="92" description="ring-planet contact onsets of planet (pair) 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="planetMesh.force" valueReference="100" description="planet 1 - planet 2 mesh force of pair (double planets; 0 otherwise) 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="N">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.delta" valueReference="108" description="planet 1 - planet 2 mesh deflection of pair 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="m">
      <Dimension start="8"/>
    </Float64>
    <Int32 name="planetMesh.contact" valueReference="116" description="planet 1 - planet 2 contact state of pair 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Int32 name="planetMesh.impacts" valueReference="124" description="planet 1 - planet 2 contact onsets of pair 1..8" causality="output" variability="discrete" intermediateUpdate="true">
      <Dimension start="8"/>
    </Int32>
    <Float64 name="planet.loadSharing" valueReference="132" description="load-sharing factor N*F_n/sum(F) of the sun-planet mesh forces (1 if no force) of planet 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="1">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planet.w" valueReference="140" description="absolute speed of planet (planet 1 of the pair) 1..8" causality="output" variability="continuous" intermediateUpdate="true" unit="rad/s">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="natural_frequency" valueReference="148" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 1..19" causality="output" variability="continuous" intermediateUpdate="true" unit="Hz">
      <Dimension start="19"/>
    </Float64>
    <Int32 name="N" valueReference="167" description="number of planets (pairs), 1 to 8" causality="parameter" variability="fixed" initial="exact" min="1" max="8" start="3"/>
    <Enumeration name="planetType" valueReference="168" description="planet arrangement" causality="parameter" variability="fixed" initial="exact" declaredType="PlanetType" start="1"/>
    <Boolean name="sunFixed" valueReference="169" description="the sun is held (at most one member may be)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="carrierFixed" valueReference="170" description="the carrier is held (at most one member may be)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="ringFixed" valueReference="171" description="the ring is held (at most one member may be)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Int32 name="z_s" valueReference="172" description="sun teeth" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="21"/>
    <Int32 name="z_p" valueReference="173" description="planet teeth (planet 1 of a double-planet pair)" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="30"/>
    <Int32 name="z_p2" valueReference="174" description="teeth of planet 2 of a double-planet pair (double planets only)" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="30"/>
    <Int32 name="z_r" valueReference="175" description="ring teeth (internal)" causality="parameter" variability="fixed" initial="exact" min="1" max="10000" start="81"/>
    <Float64 name="module" valueReference="176" description="normal module m_n of every gear of the set" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.003"/>
    <Float64 name="pressureAngle" valueReference="177" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    <Float64 name="helixAngle" valueReference="178" description="helix angle beta (transverse module m_n/cos(beta), base radii m_t*z*cos(alpha_t)/2)" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="J_s" valueReference="179" description="sun inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.000364"/>
    <Float64 name="J_r" valueReference="180" description="ring inertia" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.0615"/>
    <Float64 name="J_c" valueReference="181" description="carrier inertia without the planets (their masses m_p*r_c^2 are added)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.05"/>
    <Float64 name="J_p" valueReference="182" description="inertia of a planet (planet 1 of a pair) about its own axis" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.00152"/>
    <Float64 name="J_p2" valueReference="183" description="inertia of planet 2 of a pair (double planets)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.00152"/>
    <Float64 name="m_p" valueReference="184" description="planet mass (in the carrier inertia at the planet-centre radius)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1e-9" max="1000000000.0" start="1.5"/>
    <Float64 name="m_p2" valueReference="185" description="mass of planet 2 of a pair (double planets)" causality="parameter" variability="fixed" initial="exact" unit="kg" min="1e-9" max="1000000000.0" start="1.5"/>
    <Boolean name="equallySpaced" valueReference="186" description="planets at 2*pi*(n-1)/N; false: at planet[n].angle" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="planet.angle" valueReference="187" description="carrier angle of planet (pair) n, counterclockwise from planet 1 (equallySpaced = false; planet 1 at 0): planet 1..8" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planet.meshError" valueReference="195" description="mesh error of the planet (pair): opens its sun mesh and its ring mesh by this much on their lines of action (x = delta - e - meshError; a tangential pin position error e_t ahead of its place in the carrier&apos;s positive sense gives e_t*cos(alpha_t)): planet 1..8" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="w_start" valueReference="203" description="start speed of the member w_startMember; the set starts turning rigidly by Willis&apos; equation with the held member at rest (as a whole if none is held)" causality="parameter" variability="fixed" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Enumeration name="w_startMember" valueReference="204" description="the member whose start speed w_start is" causality="parameter" variability="fixed" initial="exact" declaredType="W_startMember" start="1"/>
    <Boolean name="startInEquilibrium" valueReference="205" description="start in static equilibrium under the start torques: every mesh deflected on its loaded flank with the load sharing of the set (else every mesh in the middle of its backlash)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="rtol" valueReference="206" description="relative tolerance of the solver" causality="parameter" variability="fixed" initial="exact" unit="1" min="1e-14" max="0.1" start="1e-10"/>
    <Float64 name="maxStep" valueReference="207" description="largest internal solver step" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-12" max="1000.0" start="0.001"/>
    <Enumeration name="solver.method" valueReference="208" description="integration method" causality="parameter" variability="fixed" initial="exact" declaredType="Method" start="1"/>
    <Float64 name="sunMesh.backlash" valueReference="209" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1.0" start="0.0002"/>
    <Float64 name="sunMesh.mesh.d" valueReference="210" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    <Float64 name="sunMesh.mesh.d_gap" valueReference="211" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Boolean name="sunMesh.mesh.noPulling" valueReference="212" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="sunMesh.excitation" valueReference="213" description="mesh excitation" causality="parameter" variability="fixed" initial="exact" declaredType="Excitation" start="1"/>
    <Float64 name="sunMesh.w_ref" valueReference="214" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    <Float64 name="sunMesh.mesh.phase0" valueReference="215" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Enumeration name="sunMesh.mesh.stiffnessModel" valueReference="216" description="mesh stiffness model" causality="parameter" variability="fixed" initial="exact" declaredType="StiffnessModel" start="2"/>
    <Float64 name="sunMesh.mesh.k_mean" valueReference="217" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    <Float64 name="sunMesh.mesh.contactRatio" valueReference="218" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    <Float64 name="sunMesh.mesh.k_min" valueReference="219" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    <Float64 name="sunMesh.mesh.k_max" valueReference="220" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    <Float64 name="sunMesh.mesh.rampFraction" valueReference="221" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    <Float64 name="sunMesh.mesh.k_cos" valueReference="222" description="cosine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.mesh.k_sin" valueReference="230" description="sine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.te.amplitude" valueReference="238" description="transmission error amplitude 1..8" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.te.order" valueReference="246" description="order per pinion revolution of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="sunMesh.te.phase" valueReference="254" description="phase of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="sunMesh.mesh.stiffnessFromGeometry" valueReference="262" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="sunMesh.geometry.faceWidth" valueReference="263" description="face width b" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.0265"/>
    <Float64 name="sunMesh.geometry.x_a" valueReference="264" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    <Float64 name="sunMesh.geometry.x_b" valueReference="265" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="sunMesh.geometry.addendum" valueReference="266" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    <Float64 name="sunMesh.geometry.dedendum" valueReference="267" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    <String name="sunMesh.mesh.stiffnessTable" valueReference="268" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="sunMesh.te.table" valueReference="269" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Enumeration name="sunMesh.mesh.dampingModel" valueReference="270" description="contact damping law" causality="parameter" variability="fixed" initial="exact" declaredType="DampingModel" start="1"/>
    <Float64 name="sunMesh.mesh.k1" valueReference="271" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="sunMesh.mesh.k2" valueReference="272" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="sunMesh.mesh.k3" valueReference="273" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="sunMesh.mesh.k1m" valueReference="274" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="sunMesh.mesh.k2m" valueReference="275" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="sunMesh.mesh.k3m" valueReference="276" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="sunMesh.mesh.c2" valueReference="277" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="sunMesh.mesh.restitution" valueReference="278" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    <Float64 name="sunMesh.mesh.v_min" valueReference="279" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    <Float64 name="sunMesh.mesh.E" valueReference="280" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    <Float64 name="sunMesh.mesh.nu" valueReference="281" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    <Float64 name="sunMesh.mesh.toothWidth" valueReference="282" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.02"/>
    <Float64 name="sunMesh.backlash.amplitude" valueReference="283" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="sunMesh.backlash.order" valueReference="287" description="order per pinion revolution of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 2.0 3.0 4.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="sunMesh.backlash.phase" valueReference="291" description="phase of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="sunMesh.backlash.b1" valueReference="295" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    <Float64 name="sunMesh.backlash.b2" valueReference="296" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    <Float64 name="sunMesh.backlash.intensity" valueReference="297" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact" unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    <Int32 name="sunMesh.backlash.seed" valueReference="298" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact" min="-2147483648" max="2147483647" start="1"/>
    <Float64 name="sunMesh.backlash.noiseStep" valueReference="299" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    <Float64 name="sunMesh.backlash.wearRate" valueReference="300" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="0.01" start="0.0"/>
    <Float64 name="ringMesh.backlash" valueReference="301" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1.0" start="0.0002"/>
    <Float64 name="ringMesh.mesh.d" valueReference="302" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    <Float64 name="ringMesh.mesh.d_gap" valueReference="303" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Boolean name="ringMesh.mesh.noPulling" valueReference="304" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="ringMesh.excitation" valueReference="305" description="mesh excitation" causality="parameter" variability="fixed" initial="exact" declaredType="Excitation" start="1"/>
    <Float64 name="ringMesh.w_ref" valueReference="306" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    <Float64 name="ringMesh.mesh.phase0" valueReference="307" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Enumeration name="ringMesh.mesh.stiffnessModel" valueReference="308" description="mesh stiffness model" causality="parameter" variability="fixed" initial="exact" declaredType="StiffnessModel" start="2"/>
    <Float64 name="ringMesh.mesh.k_mean" valueReference="309" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    <Float64 name="ringMesh.mesh.contactRatio" valueReference="310" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    <Float64 name="ringMesh.mesh.k_min" valueReference="311" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    <Float64 name="ringMesh.mesh.k_max" valueReference="312" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    <Float64 name="ringMesh.mesh.rampFraction" valueReference="313" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    <Float64 name="ringMesh.mesh.k_cos" valueReference="314" description="cosine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.mesh.k_sin" valueReference="322" description="sine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.te.amplitude" valueReference="330" description="transmission error amplitude 1..8" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.te.order" valueReference="338" description="order per pinion revolution of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="ringMesh.te.phase" valueReference="346" description="phase of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="ringMesh.mesh.stiffnessFromGeometry" valueReference="354" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="ringMesh.geometry.faceWidth" valueReference="355" description="face width b" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.0265"/>
    <Float64 name="ringMesh.geometry.x_a" valueReference="356" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    <Float64 name="ringMesh.geometry.x_b" valueReference="357" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="ringMesh.geometry.addendum" valueReference="358" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    <Float64 name="ringMesh.geometry.dedendum" valueReference="359" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    <String name="ringMesh.mesh.stiffnessTable" valueReference="360" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="ringMesh.te.table" valueReference="361" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Enumeration name="ringMesh.mesh.dampingModel" valueReference="362" description="contact damping law" causality="parameter" variability="fixed" initial="exact" declaredType="DampingModel" start="1"/>
    <Float64 name="ringMesh.mesh.k1" valueReference="363" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="ringMesh.mesh.k2" valueReference="364" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="ringMesh.mesh.k3" valueReference="365" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="ringMesh.mesh.k1m" valueReference="366" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="ringMesh.mesh.k2m" valueReference="367" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="ringMesh.mesh.k3m" valueReference="368" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="ringMesh.mesh.c2" valueReference="369" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="ringMesh.mesh.restitution" valueReference="370" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    <Float64 name="ringMesh.mesh.v_min" valueReference="371" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    <Float64 name="ringMesh.mesh.E" valueReference="372" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    <Float64 name="ringMesh.mesh.nu" valueReference="373" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    <Float64 name="ringMesh.mesh.toothWidth" valueReference="374" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.02"/>
    <Float64 name="ringMesh.backlash.amplitude" valueReference="375" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="ringMesh.backlash.order" valueReference="379" description="order per pinion revolution of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 2.0 3.0 4.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="ringMesh.backlash.phase" valueReference="383" description="phase of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="ringMesh.backlash.b1" valueReference="387" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    <Float64 name="ringMesh.backlash.b2" valueReference="388" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    <Float64 name="ringMesh.backlash.intensity" valueReference="389" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact" unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    <Int32 name="ringMesh.backlash.seed" valueReference="390" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact" min="-2147483648" max="2147483647" start="1"/>
    <Float64 name="ringMesh.backlash.noiseStep" valueReference="391" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    <Float64 name="ringMesh.backlash.wearRate" valueReference="392" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="0.01" start="0.0"/>
    <Float64 name="planetMesh.backlash" valueReference="393" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="1.0" start="0.0002"/>
    <Float64 name="planetMesh.mesh.d" valueReference="394" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    <Float64 name="planetMesh.mesh.d_gap" valueReference="395" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Boolean name="planetMesh.mesh.noPulling" valueReference="396" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Enumeration name="planetMesh.excitation" valueReference="397" description="mesh excitation" causality="parameter" variability="fixed" initial="exact" declaredType="Excitation" start="1"/>
    <Float64 name="planetMesh.w_ref" valueReference="398" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact" unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    <Float64 name="planetMesh.mesh.phase0" valueReference="399" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    <Enumeration name="planetMesh.mesh.stiffnessModel" valueReference="400" description="mesh stiffness model" causality="parameter" variability="fixed" initial="exact" declaredType="StiffnessModel" start="2"/>
    <Float64 name="planetMesh.mesh.k_mean" valueReference="401" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    <Float64 name="planetMesh.mesh.contactRatio" valueReference="402" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    <Float64 name="planetMesh.mesh.k_min" valueReference="403" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    <Float64 name="planetMesh.mesh.k_max" valueReference="404" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    <Float64 name="planetMesh.mesh.rampFraction" valueReference="405" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    <Float64 name="planetMesh.mesh.k_cos" valueReference="406" description="cosine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.mesh.k_sin" valueReference="414" description="sine coefficient of harmonic 1..8" causality="parameter" variability="fixed" initial="exact" unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.te.amplitude" valueReference="422" description="transmission error amplitude 1..8" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="1e-5 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.te.order" valueReference="430" description="order per pinion revolution of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="14.0 28.0 42.0 56.0 70.0 84.0 98.0 112.0">
      <Dimension start="8"/>
    </Float64>
    <Float64 name="planetMesh.te.phase" valueReference="438" description="phase of transmission error 1..8" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="8"/>
    </Float64>
    <Boolean name="planetMesh.mesh.stiffnessFromGeometry" valueReference="446" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="planetMesh.geometry.faceWidth" valueReference="447" description="face width b" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.0265"/>
    <Float64 name="planetMesh.geometry.x_a" valueReference="448" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    <Float64 name="planetMesh.geometry.x_b" valueReference="449" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="planetMesh.geometry.addendum" valueReference="450" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    <Float64 name="planetMesh.geometry.dedendum" valueReference="451" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    <String name="planetMesh.mesh.stiffnessTable" valueReference="452" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <String name="planetMesh.te.table" valueReference="453" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Enumeration name="planetMesh.mesh.dampingModel" valueReference="454" description="contact damping law" causality="parameter" variability="fixed" initial="exact" declaredType="DampingModel" start="1"/>
    <Float64 name="planetMesh.mesh.k1" valueReference="455" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="planetMesh.mesh.k2" valueReference="456" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="planetMesh.mesh.k3" valueReference="457" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="planetMesh.mesh.k1m" valueReference="458" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    <Float64 name="planetMesh.mesh.k2m" valueReference="459" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    <Float64 name="planetMesh.mesh.k3m" valueReference="460" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact" unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="planetMesh.mesh.c2" valueReference="461" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    <Float64 name="planetMesh.mesh.restitution" valueReference="462" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    <Float64 name="planetMesh.mesh.v_min" valueReference="463" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact" unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    <Float64 name="planetMesh.mesh.E" valueReference="464" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    <Float64 name="planetMesh.mesh.nu" valueReference="465" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    <Float64 name="planetMesh.mesh.toothWidth" valueReference="466" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact" unit="m" min="1e-6" max="100.0" start="0.02"/>
    <Float64 name="planetMesh.backlash.amplitude" valueReference="467" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="m" min="-1.0" max="1.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="planetMesh.backlash.order" valueReference="471" description="order per pinion revolution of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="1" min="-1000000.0" max="1000000.0" start="1.0 2.0 3.0 4.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="planetMesh.backlash.phase" valueReference="475" description="phase of backlash harmonic 1..4" causality="parameter" variability="fixed" initial="exact" unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="planetMesh.backlash.b1" valueReference="479" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    <Float64 name="planetMesh.backlash.b2" valueReference="480" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact" unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    <Float64 name="planetMesh.backlash.intensity" valueReference="481" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact" unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    <Int32 name="planetMesh.backlash.seed" valueReference="482" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact" min="-2147483648" max="2147483647" start="1"/>
    <Float64 name="planetMesh.backlash.noiseStep" valueReference="483" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact" unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    <Float64 name="planetMesh.backlash.wearRate" valueReference="484" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact" unit="m" min="0.0" max="0.01" start="0.0"/>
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
    <InitialUnknown valueReference="7" dependencies="0 3 4 6 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="12" dependencies="1 3 8 9 11 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="17" dependencies="2 3 8 13 14 16 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="18" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="19" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="20" dependencies="0 3 4 6 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="21" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="22" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="23" dependencies="1 3 8 9 11 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="24" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="25" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="26" dependencies="2 3 8 13 14 16 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="27" dependencies="0 3 4 6 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="28" dependencies="1 3 8 9 11 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="29" dependencies="2 3 8 13 14 16 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="30" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="31" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="32" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="33" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="34" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="35" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="36" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="44" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="52" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="60" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="68" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="76" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="84" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="92" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="100" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="108" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="116" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="124" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="132" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="140" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
    <InitialUnknown valueReference="148" dependencies="3 8 13 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 195 203 204 205 206 207 208 209 210 211 212 213 214 215 216 217 218 219 220 221 222 230 238 246 254 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 287 291 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 322 330 338 346 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 379 383 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 414 422 430 438 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 471 475 479 480 481 482 483 484"/>
  </ModelStructure>
</fmiModelDescription>
