<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PlanetaryStage" guid="{8c1f4e2d-6a3b-4f5e-9d7c-2b1a0e3f4c19}" description="Planetary gear set (sun, ring, carrier, N single or double planets): backlash, mesh stiffness, transmission error and damping on every mesh, mesh phasing, load sharing" generationTool="gearfmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PlanetaryStage" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  <LogCategories>
    <Category name="logEvents" description="contact changes, stiffness switches, state-machine transitions"/>
    <Category name="logStatusWarning" description="messages returned with fmi2Warning"/>
    <Category name="logStatusError" description="messages returned with fmi2Error or fmi2Fatal"/>
    <Category name="logAll" description="every FMI call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.1" stepSize="0.0001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="sun.tau" valueReference="0" description="torque applied to the sun (torque coupling)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="carrier.tau" valueReference="1" description="torque applied to the carrier (torque coupling)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="ring.tau" valueReference="2" description="torque applied to the ring (torque coupling; ignored while the ring is held)" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="sun.coupling" valueReference="3" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque): 1 torque: the input &lt;flange&gt;.tau, 2 TLM: tau = &lt;flange&gt;.c + &lt;flange&gt;.c_rate*(t - t_step) - &lt;flange&gt;.Zc*w from the transmission-line inputs" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="sun.c" valueReference="4" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="sun.c_rate" valueReference="5" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous">
      <Real unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="sun.Zc" valueReference="6" description="TLM: characteristic impedance of the line" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="sun.tau_line" valueReference="7" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="carrier.coupling" valueReference="8" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque): 1 torque: the input &lt;flange&gt;.tau, 2 TLM: tau = &lt;flange&gt;.c + &lt;flange&gt;.c_rate*(t - t_step) - &lt;flange&gt;.Zc*w from the transmission-line inputs" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="carrier.c" valueReference="9" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="carrier.c_rate" valueReference="10" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous">
      <Real unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="carrier.Zc" valueReference="11" description="TLM: characteristic impedance of the line" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="carrier.tau_line" valueReference="12" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="ring.coupling" valueReference="13" description="coupling of the flange (TLM: the wave, its slope and the impedance of a line instead of a torque): 1 torque: the input &lt;flange&gt;.tau, 2 TLM: tau = &lt;flange&gt;.c + &lt;flange&gt;.c_rate*(t - t_step) - &lt;flange&gt;.Zc*w from the transmission-line inputs" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="ring.c" valueReference="14" description="TLM: wave torque arriving from the line at the start of the communication step" causality="input" variability="continuous">
      <Real unit="N.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="ring.c_rate" valueReference="15" description="TLM: slope of the arriving wave over the communication step (0 if unconnected: the wave held at c)" causality="input" variability="continuous">
      <Real unit="N.m/s" min="-1e18" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="ring.Zc" valueReference="16" description="TLM: characteristic impedance of the line" causality="input" variability="continuous">
      <Real unit="N.m.s/rad" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="ring.tau_line" valueReference="17" description="torque the outside applies to the flange: tau (torque coupling) or the line&apos;s c + c_rate*(t - t_step) - Zc*w (TLM; between steps where the last step ended, until the flange&apos;s c, c_rate or Zc is set)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="sun.phi" valueReference="18" description="sun angle" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="sun.w" valueReference="19" description="sun speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="sun.a" valueReference="20" description="sun acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="carrier.phi" valueReference="21" description="carrier angle" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="carrier.w" valueReference="22" description="carrier speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="carrier.a" valueReference="23" description="carrier acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="ring.phi" valueReference="24" description="ring angle" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="ring.w" valueReference="25" description="ring speed" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="ring.a" valueReference="26" description="ring acceleration" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="sun.tau_support" valueReference="27" description="torque the support applies to the sun while it is held (0 if free)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="carrier.tau_support" valueReference="28" description="torque the support applies to the carrier while it is held (0 if free)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="ring.tau_support" valueReference="29" description="torque the support applies to the ring while it is held (0 if free)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="energy.stored" valueReference="30" description="kinetic energy of the members and planets plus the spring energy of every mesh" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="energy.dissipated" valueReference="31" description="energy dissipated by mesh damping (and noPulling clamping) since the start" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="energy.input" valueReference="32" description="work of the flange torques since the start" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="energy.excitation" valueReference="33" description="work of the transmission errors, stiffness variations and backlash variations since the start (input + excitation = stored + dissipated + stored at start)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="solver.steps" valueReference="34" description="accepted internal solver steps" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="solver.rhsEvaluations" valueReference="35" description="right-hand side evaluations" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="sunMesh.force[1]" valueReference="36" description="sun-planet mesh force F (positive pushing the planet on the drive flank) of planet 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="sunMesh.force[2]" valueReference="37" description="sun-planet mesh force F (positive pushing the planet on the drive flank) of planet 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="sunMesh.force[3]" valueReference="38" description="sun-planet mesh force F (positive pushing the planet on the drive flank) of planet 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="sunMesh.force[4]" valueReference="39" description="sun-planet mesh force F (positive pushing the planet on the drive flank) of planet 4" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="sunMesh.force[5]" valueReference="40" description="sun-planet mesh force F (positive pushing the planet on the drive flank) of planet 5" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="sunMesh.force[6]" valueReference="41" description="sun-planet mesh force F (positive pushing the planet on the drive flank) of planet 6" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="sunMesh.force[7]" valueReference="42" description="sun-planet mesh force F (positive pushing the planet on the drive flank) of planet 7" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="sunMesh.force[8]" valueReference="43" description="sun-planet mesh force F (positive pushing the planet on the drive flank) of planet 8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="sunMesh.delta[1]" valueReference="44" description="sun-planet mesh deflection delta on the line of action of planet 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="sunMesh.delta[2]" valueReference="45" description="sun-planet mesh deflection delta on the line of action of planet 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="sunMesh.delta[3]" valueReference="46" description="sun-planet mesh deflection delta on the line of action of planet 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="sunMesh.delta[4]" valueReference="47" description="sun-planet mesh deflection delta on the line of action of planet 4" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="sunMesh.delta[5]" valueReference="48" description="sun-planet mesh deflection delta on the line of action of planet 5" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="sunMesh.delta[6]" valueReference="49" description="sun-planet mesh deflection delta on the line of action of planet 6" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="sunMesh.delta[7]" valueReference="50" description="sun-planet mesh deflection delta on the line of action of planet 7" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="sunMesh.delta[8]" valueReference="51" description="sun-planet mesh deflection delta on the line of action of planet 8" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="sunMesh.x[1]" valueReference="52" description="sun-planet spring deflection x = delta - e (- planet.meshError) of planet 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="sunMesh.x[2]" valueReference="53" description="sun-planet spring deflection x = delta - e (- planet.meshError) of planet 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="sunMesh.x[3]" valueReference="54" description="sun-planet spring deflection x = delta - e (- planet.meshError) of planet 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="sunMesh.x[4]" valueReference="55" description="sun-planet spring deflection x = delta - e (- planet.meshError) of planet 4" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="sunMesh.x[5]" valueReference="56" description="sun-planet spring deflection x = delta - e (- planet.meshError) of planet 5" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="sunMesh.x[6]" valueReference="57" description="sun-planet spring deflection x = delta - e (- planet.meshError) of planet 6" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="sunMesh.x[7]" valueReference="58" description="sun-planet spring deflection x = delta - e (- planet.meshError) of planet 7" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="sunMesh.x[8]" valueReference="59" description="sun-planet spring deflection x = delta - e (- planet.meshError) of planet 8" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="sunMesh.xdot[1]" valueReference="60" description="sun-planet deflection rate x&apos; of planet 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="sunMesh.xdot[2]" valueReference="61" description="sun-planet deflection rate x&apos; of planet 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="sunMesh.xdot[3]" valueReference="62" description="sun-planet deflection rate x&apos; of planet 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="sunMesh.xdot[4]" valueReference="63" description="sun-planet deflection rate x&apos; of planet 4" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="sunMesh.xdot[5]" valueReference="64" description="sun-planet deflection rate x&apos; of planet 5" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="sunMesh.xdot[6]" valueReference="65" description="sun-planet deflection rate x&apos; of planet 6" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="sunMesh.xdot[7]" valueReference="66" description="sun-planet deflection rate x&apos; of planet 7" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="sunMesh.xdot[8]" valueReference="67" description="sun-planet deflection rate x&apos; of planet 8" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="sunMesh.contact[1]" valueReference="68" description="sun-planet contact state (1 drive flank, 0 gap, -1 back flank) of planet 1" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="sunMesh.contact[2]" valueReference="69" description="sun-planet contact state (1 drive flank, 0 gap, -1 back flank) of planet 2" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="sunMesh.contact[3]" valueReference="70" description="sun-planet contact state (1 drive flank, 0 gap, -1 back flank) of planet 3" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="sunMesh.contact[4]" valueReference="71" description="sun-planet contact state (1 drive flank, 0 gap, -1 back flank) of planet 4" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="sunMesh.contact[5]" valueReference="72" description="sun-planet contact state (1 drive flank, 0 gap, -1 back flank) of planet 5" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="sunMesh.contact[6]" valueReference="73" description="sun-planet contact state (1 drive flank, 0 gap, -1 back flank) of planet 6" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="sunMesh.contact[7]" valueReference="74" description="sun-planet contact state (1 drive flank, 0 gap, -1 back flank) of planet 7" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="sunMesh.contact[8]" valueReference="75" description="sun-planet contact state (1 drive flank, 0 gap, -1 back flank) of planet 8" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="sunMesh.impacts[1]" valueReference="76" description="sun-planet contact onsets from the gap of planet 1" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="sunMesh.impacts[2]" valueReference="77" description="sun-planet contact onsets from the gap of planet 2" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="sunMesh.impacts[3]" valueReference="78" description="sun-planet contact onsets from the gap of planet 3" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="sunMesh.impacts[4]" valueReference="79" description="sun-planet contact onsets from the gap of planet 4" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="sunMesh.impacts[5]" valueReference="80" description="sun-planet contact onsets from the gap of planet 5" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="sunMesh.impacts[6]" valueReference="81" description="sun-planet contact onsets from the gap of planet 6" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="sunMesh.impacts[7]" valueReference="82" description="sun-planet contact onsets from the gap of planet 7" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="sunMesh.impacts[8]" valueReference="83" description="sun-planet contact onsets from the gap of planet 8" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="ringMesh.force[1]" valueReference="84" description="ring-planet mesh force of planet (pair) 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="ringMesh.force[2]" valueReference="85" description="ring-planet mesh force of planet (pair) 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="ringMesh.force[3]" valueReference="86" description="ring-planet mesh force of planet (pair) 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="ringMesh.force[4]" valueReference="87" description="ring-planet mesh force of planet (pair) 4" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="ringMesh.force[5]" valueReference="88" description="ring-planet mesh force of planet (pair) 5" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="ringMesh.force[6]" valueReference="89" description="ring-planet mesh force of planet (pair) 6" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="ringMesh.force[7]" valueReference="90" description="ring-planet mesh force of planet (pair) 7" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="ringMesh.force[8]" valueReference="91" description="ring-planet mesh force of planet (pair) 8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="ringMesh.delta[1]" valueReference="92" description="ring-planet mesh deflection of planet (pair) 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="ringMesh.delta[2]" valueReference="93" description="ring-planet mesh deflection of planet (pair) 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="ringMesh.delta[3]" valueReference="94" description="ring-planet mesh deflection of planet (pair) 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="ringMesh.delta[4]" valueReference="95" description="ring-planet mesh deflection of planet (pair) 4" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="ringMesh.delta[5]" valueReference="96" description="ring-planet mesh deflection of planet (pair) 5" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="ringMesh.delta[6]" valueReference="97" description="ring-planet mesh deflection of planet (pair) 6" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="ringMesh.delta[7]" valueReference="98" description="ring-planet mesh deflection of planet (pair) 7" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="ringMesh.delta[8]" valueReference="99" description="ring-planet mesh deflection of planet (pair) 8" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="ringMesh.x[1]" valueReference="100" description="ring-planet spring deflection x = delta - e (- planet.meshError) of planet 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="ringMesh.x[2]" valueReference="101" description="ring-planet spring deflection x = delta - e (- planet.meshError) of planet 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="ringMesh.x[3]" valueReference="102" description="ring-planet spring deflection x = delta - e (- planet.meshError) of planet 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="ringMesh.x[4]" valueReference="103" description="ring-planet spring deflection x = delta - e (- planet.meshError) of planet 4" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="ringMesh.x[5]" valueReference="104" description="ring-planet spring deflection x = delta - e (- planet.meshError) of planet 5" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="ringMesh.x[6]" valueReference="105" description="ring-planet spring deflection x = delta - e (- planet.meshError) of planet 6" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="ringMesh.x[7]" valueReference="106" description="ring-planet spring deflection x = delta - e (- planet.meshError) of planet 7" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="ringMesh.x[8]" valueReference="107" description="ring-planet spring deflection x = delta - e (- planet.meshError) of planet 8" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="ringMesh.xdot[1]" valueReference="108" description="ring-planet deflection rate x&apos; of planet 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="ringMesh.xdot[2]" valueReference="109" description="ring-planet deflection rate x&apos; of planet 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="ringMesh.xdot[3]" valueReference="110" description="ring-planet deflection rate x&apos; of planet 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="ringMesh.xdot[4]" valueReference="111" description="ring-planet deflection rate x&apos; of planet 4" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="ringMesh.xdot[5]" valueReference="112" description="ring-planet deflection rate x&apos; of planet 5" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="ringMesh.xdot[6]" valueReference="113" description="ring-planet deflection rate x&apos; of planet 6" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="ringMesh.xdot[7]" valueReference="114" description="ring-planet deflection rate x&apos; of planet 7" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="ringMesh.xdot[8]" valueReference="115" description="ring-planet deflection rate x&apos; of planet 8" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="ringMesh.contact[1]" valueReference="116" description="ring-planet contact state of planet (pair) 1" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="ringMesh.contact[2]" valueReference="117" description="ring-planet contact state of planet (pair) 2" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="ringMesh.contact[3]" valueReference="118" description="ring-planet contact state of planet (pair) 3" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="ringMesh.contact[4]" valueReference="119" description="ring-planet contact state of planet (pair) 4" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="ringMesh.contact[5]" valueReference="120" description="ring-planet contact state of planet (pair) 5" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="ringMesh.contact[6]" valueReference="121" description="ring-planet contact state of planet (pair) 6" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="ringMesh.contact[7]" valueReference="122" description="ring-planet contact state of planet (pair) 7" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="ringMesh.contact[8]" valueReference="123" description="ring-planet contact state of planet (pair) 8" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="ringMesh.impacts[1]" valueReference="124" description="ring-planet contact onsets of planet (pair) 1" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="ringMesh.impacts[2]" valueReference="125" description="ring-planet contact onsets of planet (pair) 2" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="ringMesh.impacts[3]" valueReference="126" description="ring-planet contact onsets of planet (pair) 3" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="ringMesh.impacts[4]" valueReference="127" description="ring-planet contact onsets of planet (pair) 4" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="ringMesh.impacts[5]" valueReference="128" description="ring-planet contact onsets of planet (pair) 5" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="ringMesh.impacts[6]" valueReference="129" description="ring-planet contact onsets of planet (pair) 6" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="ringMesh.impacts[7]" valueReference="130" description="ring-planet contact onsets of planet (pair) 7" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="ringMesh.impacts[8]" valueReference="131" description="ring-planet contact onsets of planet (pair) 8" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="planetMesh.force[1]" valueReference="132" description="planet 1 - planet 2 mesh force of pair (double planets; 0 otherwise) 1" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="planetMesh.force[2]" valueReference="133" description="planet 1 - planet 2 mesh force of pair (double planets; 0 otherwise) 2" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="planetMesh.force[3]" valueReference="134" description="planet 1 - planet 2 mesh force of pair (double planets; 0 otherwise) 3" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="planetMesh.force[4]" valueReference="135" description="planet 1 - planet 2 mesh force of pair (double planets; 0 otherwise) 4" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="planetMesh.force[5]" valueReference="136" description="planet 1 - planet 2 mesh force of pair (double planets; 0 otherwise) 5" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="planetMesh.force[6]" valueReference="137" description="planet 1 - planet 2 mesh force of pair (double planets; 0 otherwise) 6" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="planetMesh.force[7]" valueReference="138" description="planet 1 - planet 2 mesh force of pair (double planets; 0 otherwise) 7" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="planetMesh.force[8]" valueReference="139" description="planet 1 - planet 2 mesh force of pair (double planets; 0 otherwise) 8" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="planetMesh.delta[1]" valueReference="140" description="planet 1 - planet 2 mesh deflection of pair 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="planetMesh.delta[2]" valueReference="141" description="planet 1 - planet 2 mesh deflection of pair 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="planetMesh.delta[3]" valueReference="142" description="planet 1 - planet 2 mesh deflection of pair 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="planetMesh.delta[4]" valueReference="143" description="planet 1 - planet 2 mesh deflection of pair 4" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="planetMesh.delta[5]" valueReference="144" description="planet 1 - planet 2 mesh deflection of pair 5" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="planetMesh.delta[6]" valueReference="145" description="planet 1 - planet 2 mesh deflection of pair 6" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="planetMesh.delta[7]" valueReference="146" description="planet 1 - planet 2 mesh deflection of pair 7" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="planetMesh.delta[8]" valueReference="147" description="planet 1 - planet 2 mesh deflection of pair 8" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="planetMesh.x[1]" valueReference="148" description="planet 1 - planet 2 spring deflection x = delta - e (- planet.meshError) of planet 1" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="planetMesh.x[2]" valueReference="149" description="planet 1 - planet 2 spring deflection x = delta - e (- planet.meshError) of planet 2" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="planetMesh.x[3]" valueReference="150" description="planet 1 - planet 2 spring deflection x = delta - e (- planet.meshError) of planet 3" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="planetMesh.x[4]" valueReference="151" description="planet 1 - planet 2 spring deflection x = delta - e (- planet.meshError) of planet 4" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="planetMesh.x[5]" valueReference="152" description="planet 1 - planet 2 spring deflection x = delta - e (- planet.meshError) of planet 5" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="planetMesh.x[6]" valueReference="153" description="planet 1 - planet 2 spring deflection x = delta - e (- planet.meshError) of planet 6" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="planetMesh.x[7]" valueReference="154" description="planet 1 - planet 2 spring deflection x = delta - e (- planet.meshError) of planet 7" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="planetMesh.x[8]" valueReference="155" description="planet 1 - planet 2 spring deflection x = delta - e (- planet.meshError) of planet 8" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="planetMesh.xdot[1]" valueReference="156" description="planet 1 - planet 2 deflection rate x&apos; of planet 1" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="planetMesh.xdot[2]" valueReference="157" description="planet 1 - planet 2 deflection rate x&apos; of planet 2" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="planetMesh.xdot[3]" valueReference="158" description="planet 1 - planet 2 deflection rate x&apos; of planet 3" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="planetMesh.xdot[4]" valueReference="159" description="planet 1 - planet 2 deflection rate x&apos; of planet 4" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="planetMesh.xdot[5]" valueReference="160" description="planet 1 - planet 2 deflection rate x&apos; of planet 5" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="planetMesh.xdot[6]" valueReference="161" description="planet 1 - planet 2 deflection rate x&apos; of planet 6" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="planetMesh.xdot[7]" valueReference="162" description="planet 1 - planet 2 deflection rate x&apos; of planet 7" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="planetMesh.xdot[8]" valueReference="163" description="planet 1 - planet 2 deflection rate x&apos; of planet 8" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="planetMesh.contact[1]" valueReference="164" description="planet 1 - planet 2 contact state of pair 1" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="planetMesh.contact[2]" valueReference="165" description="planet 1 - planet 2 contact state of pair 2" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="planetMesh.contact[3]" valueReference="166" description="planet 1 - planet 2 contact state of pair 3" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="planetMesh.contact[4]" valueReference="167" description="planet 1 - planet 2 contact state of pair 4" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="planetMesh.contact[5]" valueReference="168" description="planet 1 - planet 2 contact state of pair 5" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="planetMesh.contact[6]" valueReference="169" description="planet 1 - planet 2 contact state of pair 6" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="planetMesh.contact[7]" valueReference="170" description="planet 1 - planet 2 contact state of pair 7" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="planetMesh.contact[8]" valueReference="171" description="planet 1 - planet 2 contact state of pair 8" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="planetMesh.impacts[1]" valueReference="172" description="planet 1 - planet 2 contact onsets of pair 1" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="planetMesh.impacts[2]" valueReference="173" description="planet 1 - planet 2 contact onsets of pair 2" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="planetMesh.impacts[3]" valueReference="174" description="planet 1 - planet 2 contact onsets of pair 3" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="planetMesh.impacts[4]" valueReference="175" description="planet 1 - planet 2 contact onsets of pair 4" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="planetMesh.impacts[5]" valueReference="176" description="planet 1 - planet 2 contact onsets of pair 5" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="planetMesh.impacts[6]" valueReference="177" description="planet 1 - planet 2 contact onsets of pair 6" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="planetMesh.impacts[7]" valueReference="178" description="planet 1 - planet 2 contact onsets of pair 7" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="planetMesh.impacts[8]" valueReference="179" description="planet 1 - planet 2 contact onsets of pair 8" causality="output" variability="discrete">
      <Integer/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="planet.loadSharing[1]" valueReference="180" description="load-sharing factor N*F_n/sum(F) of the sun-planet mesh forces (1 if no force) of planet 1" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="planet.loadSharing[2]" valueReference="181" description="load-sharing factor N*F_n/sum(F) of the sun-planet mesh forces (1 if no force) of planet 2" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="planet.loadSharing[3]" valueReference="182" description="load-sharing factor N*F_n/sum(F) of the sun-planet mesh forces (1 if no force) of planet 3" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="planet.loadSharing[4]" valueReference="183" description="load-sharing factor N*F_n/sum(F) of the sun-planet mesh forces (1 if no force) of planet 4" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="planet.loadSharing[5]" valueReference="184" description="load-sharing factor N*F_n/sum(F) of the sun-planet mesh forces (1 if no force) of planet 5" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="planet.loadSharing[6]" valueReference="185" description="load-sharing factor N*F_n/sum(F) of the sun-planet mesh forces (1 if no force) of planet 6" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="planet.loadSharing[7]" valueReference="186" description="load-sharing factor N*F_n/sum(F) of the sun-planet mesh forces (1 if no force) of planet 7" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="planet.loadSharing[8]" valueReference="187" description="load-sharing factor N*F_n/sum(F) of the sun-planet mesh forces (1 if no force) of planet 8" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="planet.w[1]" valueReference="188" description="absolute speed of planet (planet 1 of the pair) 1" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="planet.w[2]" valueReference="189" description="absolute speed of planet (planet 1 of the pair) 2" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="planet.w[3]" valueReference="190" description="absolute speed of planet (planet 1 of the pair) 3" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="planet.w[4]" valueReference="191" description="absolute speed of planet (planet 1 of the pair) 4" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="planet.w[5]" valueReference="192" description="absolute speed of planet (planet 1 of the pair) 5" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="planet.w[6]" valueReference="193" description="absolute speed of planet (planet 1 of the pair) 6" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="planet.w[7]" valueReference="194" description="absolute speed of planet (planet 1 of the pair) 7" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="planet.w[8]" valueReference="195" description="absolute speed of planet (planet 1 of the pair) 8" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="natural_frequency[1]" valueReference="196" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 1" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="natural_frequency[2]" valueReference="197" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 2" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="natural_frequency[3]" valueReference="198" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 3" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="natural_frequency[4]" valueReference="199" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 4" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="natural_frequency[5]" valueReference="200" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 5" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="natural_frequency[6]" valueReference="201" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 6" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="natural_frequency[7]" valueReference="202" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 7" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="natural_frequency[8]" valueReference="203" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 8" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="natural_frequency[9]" valueReference="204" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 9" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="natural_frequency[10]" valueReference="205" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 10" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="natural_frequency[11]" valueReference="206" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 11" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="natural_frequency[12]" valueReference="207" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 12" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="natural_frequency[13]" valueReference="208" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 13" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="natural_frequency[14]" valueReference="209" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 14" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="natural_frequency[15]" valueReference="210" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 15" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="natural_frequency[16]" valueReference="211" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 16" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="natural_frequency[17]" valueReference="212" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 17" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="natural_frequency[18]" valueReference="213" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 18" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="natural_frequency[19]" valueReference="214" description="natural frequency of the set linearised at mean mesh stiffness, in contact, ascending (0 where the set has fewer degrees of freedom); mode types in the log: 19" causality="output" variability="continuous">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="N" valueReference="215" description="number of planets (pairs), 1 to 8" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="8" start="3"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="planetType" valueReference="216" description="planet arrangement: 1 single planets: sun - planet - ring, 2 double planets: sun - planet 1 - planet 2 - ring" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="sunFixed" valueReference="217" description="the sun is held (at most one member may be)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="carrierFixed" valueReference="218" description="the carrier is held (at most one member may be)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="ringFixed" valueReference="219" description="the ring is held (at most one member may be)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="z_s" valueReference="220" description="sun teeth" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="21"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="z_p" valueReference="221" description="planet teeth (planet 1 of a double-planet pair)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="30"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="z_p2" valueReference="222" description="teeth of planet 2 of a double-planet pair (double planets only)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="30"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="z_r" valueReference="223" description="ring teeth (internal)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="10000" start="81"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="module" valueReference="224" description="normal module m_n of every gear of the set" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.003"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="pressureAngle" valueReference="225" description="normal pressure angle alpha_n" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.3490658503988659"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="helixAngle" valueReference="226" description="helix angle beta (transverse module m_n/cos(beta), base radii m_t*z*cos(alpha_t)/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="J_s" valueReference="227" description="sun inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.000364"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="J_r" valueReference="228" description="ring inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.0615"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="J_c" valueReference="229" description="carrier inertia without the planets (their masses m_p*r_c^2 are added)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.05"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="J_p" valueReference="230" description="inertia of a planet (planet 1 of a pair) about its own axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.00152"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="J_p2" valueReference="231" description="inertia of planet 2 of a pair (double planets)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" min="1e-12" max="1000000000000.0" start="0.00152"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="m_p" valueReference="232" description="planet mass (in the carrier inertia at the planet-centre radius)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-9" max="1000000000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="m_p2" valueReference="233" description="mass of planet 2 of a pair (double planets)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1e-9" max="1000000000.0" start="1.5"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="equallySpaced" valueReference="234" description="planets at 2*pi*(n-1)/N; false: at planet[n].angle" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="planet.angle[1]" valueReference="235" description="carrier angle of planet (pair) n, counterclockwise from planet 1 (equallySpaced = false; planet 1 at 0): planet 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="planet.angle[2]" valueReference="236" description="carrier angle of planet (pair) n, counterclockwise from planet 1 (equallySpaced = false; planet 1 at 0): planet 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="planet.angle[3]" valueReference="237" description="carrier angle of planet (pair) n, counterclockwise from planet 1 (equallySpaced = false; planet 1 at 0): planet 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="planet.angle[4]" valueReference="238" description="carrier angle of planet (pair) n, counterclockwise from planet 1 (equallySpaced = false; planet 1 at 0): planet 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="planet.angle[5]" valueReference="239" description="carrier angle of planet (pair) n, counterclockwise from planet 1 (equallySpaced = false; planet 1 at 0): planet 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="planet.angle[6]" valueReference="240" description="carrier angle of planet (pair) n, counterclockwise from planet 1 (equallySpaced = false; planet 1 at 0): planet 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="planet.angle[7]" valueReference="241" description="carrier angle of planet (pair) n, counterclockwise from planet 1 (equallySpaced = false; planet 1 at 0): planet 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="planet.angle[8]" valueReference="242" description="carrier angle of planet (pair) n, counterclockwise from planet 1 (equallySpaced = false; planet 1 at 0): planet 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="planet.meshError[1]" valueReference="243" description="mesh error of the planet (pair): opens its sun mesh and its ring mesh by this much on their lines of action (x = delta - e - meshError; a tangential pin position error e_t ahead of its place in the carrier&apos;s positive sense gives e_t*cos(alpha_t)): planet 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="planet.meshError[2]" valueReference="244" description="mesh error of the planet (pair): opens its sun mesh and its ring mesh by this much on their lines of action (x = delta - e - meshError; a tangential pin position error e_t ahead of its place in the carrier&apos;s positive sense gives e_t*cos(alpha_t)): planet 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="planet.meshError[3]" valueReference="245" description="mesh error of the planet (pair): opens its sun mesh and its ring mesh by this much on their lines of action (x = delta - e - meshError; a tangential pin position error e_t ahead of its place in the carrier&apos;s positive sense gives e_t*cos(alpha_t)): planet 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="planet.meshError[4]" valueReference="246" description="mesh error of the planet (pair): opens its sun mesh and its ring mesh by this much on their lines of action (x = delta - e - meshError; a tangential pin position error e_t ahead of its place in the carrier&apos;s positive sense gives e_t*cos(alpha_t)): planet 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="planet.meshError[5]" valueReference="247" description="mesh error of the planet (pair): opens its sun mesh and its ring mesh by this much on their lines of action (x = delta - e - meshError; a tangential pin position error e_t ahead of its place in the carrier&apos;s positive sense gives e_t*cos(alpha_t)): planet 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="planet.meshError[6]" valueReference="248" description="mesh error of the planet (pair): opens its sun mesh and its ring mesh by this much on their lines of action (x = delta - e - meshError; a tangential pin position error e_t ahead of its place in the carrier&apos;s positive sense gives e_t*cos(alpha_t)): planet 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="planet.meshError[7]" valueReference="249" description="mesh error of the planet (pair): opens its sun mesh and its ring mesh by this much on their lines of action (x = delta - e - meshError; a tangential pin position error e_t ahead of its place in the carrier&apos;s positive sense gives e_t*cos(alpha_t)): planet 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="planet.meshError[8]" valueReference="250" description="mesh error of the planet (pair): opens its sun mesh and its ring mesh by this much on their lines of action (x = delta - e - meshError; a tangential pin position error e_t ahead of its place in the carrier&apos;s positive sense gives e_t*cos(alpha_t)): planet 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="w_start" valueReference="251" description="start speed of the member w_startMember; the set starts turning rigidly by Willis&apos; equation with the held member at rest (as a whole if none is held)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="w_startMember" valueReference="252" description="the member whose start speed w_start is: 1 sun, 2 carrier, 3 ring" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="startInEquilibrium" valueReference="253" description="start in static equilibrium under the start torques: every mesh deflected on its loaded flank with the load sharing of the set (else every mesh in the middle of its backlash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="rtol" valueReference="254" description="relative tolerance of the solver" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="1e-14" max="0.1" start="1e-10"/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="maxStep" valueReference="255" description="largest internal solver step" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-12" max="1000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="solver.method" valueReference="256" description="integration method: 1 DOPRI5: Dormand-Prince 5(4); loose tolerances, short steps with changing inputs, 2 DOP853: Dormand-Prince 8(5,3); rtol &lt;= 1e-9, less energy drift at impacts" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="sunMesh.backlash" valueReference="257" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0002"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="sunMesh.mesh.d" valueReference="258" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="sunMesh.mesh.d_gap" valueReference="259" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="sunMesh.mesh.noPulling" valueReference="260" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="sunMesh.excitation" valueReference="261" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="sunMesh.w_ref" valueReference="262" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="sunMesh.mesh.phase0" valueReference="263" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="sunMesh.mesh.stiffnessModel" valueReference="264" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="sunMesh.mesh.k_mean" valueReference="265" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    </ScalarVariable>
    <!-- index 267 -->
    <ScalarVariable name="sunMesh.mesh.contactRatio" valueReference="266" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 268 -->
    <ScalarVariable name="sunMesh.mesh.k_min" valueReference="267" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 269 -->
    <ScalarVariable name="sunMesh.mesh.k_max" valueReference="268" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 270 -->
    <ScalarVariable name="sunMesh.mesh.rampFraction" valueReference="269" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 271 -->
    <ScalarVariable name="sunMesh.mesh.k_cos[1]" valueReference="270" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0"/>
    </ScalarVariable>
    <!-- index 272 -->
    <ScalarVariable name="sunMesh.mesh.k_cos[2]" valueReference="271" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 273 -->
    <ScalarVariable name="sunMesh.mesh.k_cos[3]" valueReference="272" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 274 -->
    <ScalarVariable name="sunMesh.mesh.k_cos[4]" valueReference="273" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 275 -->
    <ScalarVariable name="sunMesh.mesh.k_cos[5]" valueReference="274" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 276 -->
    <ScalarVariable name="sunMesh.mesh.k_cos[6]" valueReference="275" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 277 -->
    <ScalarVariable name="sunMesh.mesh.k_cos[7]" valueReference="276" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 278 -->
    <ScalarVariable name="sunMesh.mesh.k_cos[8]" valueReference="277" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 279 -->
    <ScalarVariable name="sunMesh.mesh.k_sin[1]" valueReference="278" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 280 -->
    <ScalarVariable name="sunMesh.mesh.k_sin[2]" valueReference="279" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 281 -->
    <ScalarVariable name="sunMesh.mesh.k_sin[3]" valueReference="280" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 282 -->
    <ScalarVariable name="sunMesh.mesh.k_sin[4]" valueReference="281" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 283 -->
    <ScalarVariable name="sunMesh.mesh.k_sin[5]" valueReference="282" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 284 -->
    <ScalarVariable name="sunMesh.mesh.k_sin[6]" valueReference="283" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 285 -->
    <ScalarVariable name="sunMesh.mesh.k_sin[7]" valueReference="284" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 286 -->
    <ScalarVariable name="sunMesh.mesh.k_sin[8]" valueReference="285" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 287 -->
    <ScalarVariable name="sunMesh.te.amplitude[1]" valueReference="286" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="1e-5"/>
    </ScalarVariable>
    <!-- index 288 -->
    <ScalarVariable name="sunMesh.te.amplitude[2]" valueReference="287" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 289 -->
    <ScalarVariable name="sunMesh.te.amplitude[3]" valueReference="288" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 290 -->
    <ScalarVariable name="sunMesh.te.amplitude[4]" valueReference="289" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 291 -->
    <ScalarVariable name="sunMesh.te.amplitude[5]" valueReference="290" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 292 -->
    <ScalarVariable name="sunMesh.te.amplitude[6]" valueReference="291" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 293 -->
    <ScalarVariable name="sunMesh.te.amplitude[7]" valueReference="292" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 294 -->
    <ScalarVariable name="sunMesh.te.amplitude[8]" valueReference="293" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 295 -->
    <ScalarVariable name="sunMesh.te.order[1]" valueReference="294" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 296 -->
    <ScalarVariable name="sunMesh.te.order[2]" valueReference="295" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 297 -->
    <ScalarVariable name="sunMesh.te.order[3]" valueReference="296" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 298 -->
    <ScalarVariable name="sunMesh.te.order[4]" valueReference="297" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 299 -->
    <ScalarVariable name="sunMesh.te.order[5]" valueReference="298" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 300 -->
    <ScalarVariable name="sunMesh.te.order[6]" valueReference="299" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 301 -->
    <ScalarVariable name="sunMesh.te.order[7]" valueReference="300" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 302 -->
    <ScalarVariable name="sunMesh.te.order[8]" valueReference="301" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 303 -->
    <ScalarVariable name="sunMesh.te.phase[1]" valueReference="302" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 304 -->
    <ScalarVariable name="sunMesh.te.phase[2]" valueReference="303" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 305 -->
    <ScalarVariable name="sunMesh.te.phase[3]" valueReference="304" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 306 -->
    <ScalarVariable name="sunMesh.te.phase[4]" valueReference="305" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 307 -->
    <ScalarVariable name="sunMesh.te.phase[5]" valueReference="306" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 308 -->
    <ScalarVariable name="sunMesh.te.phase[6]" valueReference="307" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 309 -->
    <ScalarVariable name="sunMesh.te.phase[7]" valueReference="308" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 310 -->
    <ScalarVariable name="sunMesh.te.phase[8]" valueReference="309" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 311 -->
    <ScalarVariable name="sunMesh.mesh.stiffnessFromGeometry" valueReference="310" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 312 -->
    <ScalarVariable name="sunMesh.geometry.faceWidth" valueReference="311" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0265"/>
    </ScalarVariable>
    <!-- index 313 -->
    <ScalarVariable name="sunMesh.geometry.x_a" valueReference="312" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 314 -->
    <ScalarVariable name="sunMesh.geometry.x_b" valueReference="313" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 315 -->
    <ScalarVariable name="sunMesh.geometry.addendum" valueReference="314" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 316 -->
    <ScalarVariable name="sunMesh.geometry.dedendum" valueReference="315" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 317 -->
    <ScalarVariable name="sunMesh.mesh.stiffnessTable" valueReference="316" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 318 -->
    <ScalarVariable name="sunMesh.te.table" valueReference="317" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 319 -->
    <ScalarVariable name="sunMesh.mesh.dampingModel" valueReference="318" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 320 -->
    <ScalarVariable name="sunMesh.mesh.k1" valueReference="319" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 321 -->
    <ScalarVariable name="sunMesh.mesh.k2" valueReference="320" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 322 -->
    <ScalarVariable name="sunMesh.mesh.k3" valueReference="321" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 323 -->
    <ScalarVariable name="sunMesh.mesh.k1m" valueReference="322" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 324 -->
    <ScalarVariable name="sunMesh.mesh.k2m" valueReference="323" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 325 -->
    <ScalarVariable name="sunMesh.mesh.k3m" valueReference="324" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 326 -->
    <ScalarVariable name="sunMesh.mesh.c2" valueReference="325" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 327 -->
    <ScalarVariable name="sunMesh.mesh.restitution" valueReference="326" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 328 -->
    <ScalarVariable name="sunMesh.mesh.v_min" valueReference="327" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 329 -->
    <ScalarVariable name="sunMesh.mesh.E" valueReference="328" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 330 -->
    <ScalarVariable name="sunMesh.mesh.nu" valueReference="329" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 331 -->
    <ScalarVariable name="sunMesh.mesh.toothWidth" valueReference="330" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 332 -->
    <ScalarVariable name="sunMesh.backlash.amplitude[1]" valueReference="331" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 333 -->
    <ScalarVariable name="sunMesh.backlash.amplitude[2]" valueReference="332" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 334 -->
    <ScalarVariable name="sunMesh.backlash.amplitude[3]" valueReference="333" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 335 -->
    <ScalarVariable name="sunMesh.backlash.amplitude[4]" valueReference="334" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 336 -->
    <ScalarVariable name="sunMesh.backlash.order[1]" valueReference="335" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 337 -->
    <ScalarVariable name="sunMesh.backlash.order[2]" valueReference="336" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 338 -->
    <ScalarVariable name="sunMesh.backlash.order[3]" valueReference="337" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 339 -->
    <ScalarVariable name="sunMesh.backlash.order[4]" valueReference="338" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 340 -->
    <ScalarVariable name="sunMesh.backlash.phase[1]" valueReference="339" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 341 -->
    <ScalarVariable name="sunMesh.backlash.phase[2]" valueReference="340" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 342 -->
    <ScalarVariable name="sunMesh.backlash.phase[3]" valueReference="341" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 343 -->
    <ScalarVariable name="sunMesh.backlash.phase[4]" valueReference="342" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 344 -->
    <ScalarVariable name="sunMesh.backlash.b1" valueReference="343" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 345 -->
    <ScalarVariable name="sunMesh.backlash.b2" valueReference="344" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 346 -->
    <ScalarVariable name="sunMesh.backlash.intensity" valueReference="345" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 347 -->
    <ScalarVariable name="sunMesh.backlash.seed" valueReference="346" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 348 -->
    <ScalarVariable name="sunMesh.backlash.noiseStep" valueReference="347" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 349 -->
    <ScalarVariable name="sunMesh.backlash.wearRate" valueReference="348" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 350 -->
    <ScalarVariable name="ringMesh.backlash" valueReference="349" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0002"/>
    </ScalarVariable>
    <!-- index 351 -->
    <ScalarVariable name="ringMesh.mesh.d" valueReference="350" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    </ScalarVariable>
    <!-- index 352 -->
    <ScalarVariable name="ringMesh.mesh.d_gap" valueReference="351" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 353 -->
    <ScalarVariable name="ringMesh.mesh.noPulling" valueReference="352" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 354 -->
    <ScalarVariable name="ringMesh.excitation" valueReference="353" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 355 -->
    <ScalarVariable name="ringMesh.w_ref" valueReference="354" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 356 -->
    <ScalarVariable name="ringMesh.mesh.phase0" valueReference="355" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 357 -->
    <ScalarVariable name="ringMesh.mesh.stiffnessModel" valueReference="356" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 358 -->
    <ScalarVariable name="ringMesh.mesh.k_mean" valueReference="357" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    </ScalarVariable>
    <!-- index 359 -->
    <ScalarVariable name="ringMesh.mesh.contactRatio" valueReference="358" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 360 -->
    <ScalarVariable name="ringMesh.mesh.k_min" valueReference="359" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 361 -->
    <ScalarVariable name="ringMesh.mesh.k_max" valueReference="360" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 362 -->
    <ScalarVariable name="ringMesh.mesh.rampFraction" valueReference="361" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 363 -->
    <ScalarVariable name="ringMesh.mesh.k_cos[1]" valueReference="362" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0"/>
    </ScalarVariable>
    <!-- index 364 -->
    <ScalarVariable name="ringMesh.mesh.k_cos[2]" valueReference="363" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 365 -->
    <ScalarVariable name="ringMesh.mesh.k_cos[3]" valueReference="364" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 366 -->
    <ScalarVariable name="ringMesh.mesh.k_cos[4]" valueReference="365" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 367 -->
    <ScalarVariable name="ringMesh.mesh.k_cos[5]" valueReference="366" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 368 -->
    <ScalarVariable name="ringMesh.mesh.k_cos[6]" valueReference="367" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 369 -->
    <ScalarVariable name="ringMesh.mesh.k_cos[7]" valueReference="368" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 370 -->
    <ScalarVariable name="ringMesh.mesh.k_cos[8]" valueReference="369" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 371 -->
    <ScalarVariable name="ringMesh.mesh.k_sin[1]" valueReference="370" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 372 -->
    <ScalarVariable name="ringMesh.mesh.k_sin[2]" valueReference="371" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 373 -->
    <ScalarVariable name="ringMesh.mesh.k_sin[3]" valueReference="372" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 374 -->
    <ScalarVariable name="ringMesh.mesh.k_sin[4]" valueReference="373" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 375 -->
    <ScalarVariable name="ringMesh.mesh.k_sin[5]" valueReference="374" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 376 -->
    <ScalarVariable name="ringMesh.mesh.k_sin[6]" valueReference="375" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 377 -->
    <ScalarVariable name="ringMesh.mesh.k_sin[7]" valueReference="376" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 378 -->
    <ScalarVariable name="ringMesh.mesh.k_sin[8]" valueReference="377" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 379 -->
    <ScalarVariable name="ringMesh.te.amplitude[1]" valueReference="378" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="1e-5"/>
    </ScalarVariable>
    <!-- index 380 -->
    <ScalarVariable name="ringMesh.te.amplitude[2]" valueReference="379" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 381 -->
    <ScalarVariable name="ringMesh.te.amplitude[3]" valueReference="380" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 382 -->
    <ScalarVariable name="ringMesh.te.amplitude[4]" valueReference="381" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 383 -->
    <ScalarVariable name="ringMesh.te.amplitude[5]" valueReference="382" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 384 -->
    <ScalarVariable name="ringMesh.te.amplitude[6]" valueReference="383" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 385 -->
    <ScalarVariable name="ringMesh.te.amplitude[7]" valueReference="384" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 386 -->
    <ScalarVariable name="ringMesh.te.amplitude[8]" valueReference="385" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 387 -->
    <ScalarVariable name="ringMesh.te.order[1]" valueReference="386" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 388 -->
    <ScalarVariable name="ringMesh.te.order[2]" valueReference="387" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 389 -->
    <ScalarVariable name="ringMesh.te.order[3]" valueReference="388" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 390 -->
    <ScalarVariable name="ringMesh.te.order[4]" valueReference="389" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 391 -->
    <ScalarVariable name="ringMesh.te.order[5]" valueReference="390" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 392 -->
    <ScalarVariable name="ringMesh.te.order[6]" valueReference="391" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 393 -->
    <ScalarVariable name="ringMesh.te.order[7]" valueReference="392" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 394 -->
    <ScalarVariable name="ringMesh.te.order[8]" valueReference="393" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 395 -->
    <ScalarVariable name="ringMesh.te.phase[1]" valueReference="394" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 396 -->
    <ScalarVariable name="ringMesh.te.phase[2]" valueReference="395" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 397 -->
    <ScalarVariable name="ringMesh.te.phase[3]" valueReference="396" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 398 -->
    <ScalarVariable name="ringMesh.te.phase[4]" valueReference="397" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 399 -->
    <ScalarVariable name="ringMesh.te.phase[5]" valueReference="398" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 400 -->
    <ScalarVariable name="ringMesh.te.phase[6]" valueReference="399" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 401 -->
    <ScalarVariable name="ringMesh.te.phase[7]" valueReference="400" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 402 -->
    <ScalarVariable name="ringMesh.te.phase[8]" valueReference="401" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 403 -->
    <ScalarVariable name="ringMesh.mesh.stiffnessFromGeometry" valueReference="402" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 404 -->
    <ScalarVariable name="ringMesh.geometry.faceWidth" valueReference="403" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0265"/>
    </ScalarVariable>
    <!-- index 405 -->
    <ScalarVariable name="ringMesh.geometry.x_a" valueReference="404" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 406 -->
    <ScalarVariable name="ringMesh.geometry.x_b" valueReference="405" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 407 -->
    <ScalarVariable name="ringMesh.geometry.addendum" valueReference="406" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 408 -->
    <ScalarVariable name="ringMesh.geometry.dedendum" valueReference="407" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 409 -->
    <ScalarVariable name="ringMesh.mesh.stiffnessTable" valueReference="408" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 410 -->
    <ScalarVariable name="ringMesh.te.table" valueReference="409" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 411 -->
    <ScalarVariable name="ringMesh.mesh.dampingModel" valueReference="410" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 412 -->
    <ScalarVariable name="ringMesh.mesh.k1" valueReference="411" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 413 -->
    <ScalarVariable name="ringMesh.mesh.k2" valueReference="412" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 414 -->
    <ScalarVariable name="ringMesh.mesh.k3" valueReference="413" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 415 -->
    <ScalarVariable name="ringMesh.mesh.k1m" valueReference="414" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 416 -->
    <ScalarVariable name="ringMesh.mesh.k2m" valueReference="415" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 417 -->
    <ScalarVariable name="ringMesh.mesh.k3m" valueReference="416" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 418 -->
    <ScalarVariable name="ringMesh.mesh.c2" valueReference="417" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 419 -->
    <ScalarVariable name="ringMesh.mesh.restitution" valueReference="418" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 420 -->
    <ScalarVariable name="ringMesh.mesh.v_min" valueReference="419" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 421 -->
    <ScalarVariable name="ringMesh.mesh.E" valueReference="420" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 422 -->
    <ScalarVariable name="ringMesh.mesh.nu" valueReference="421" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 423 -->
    <ScalarVariable name="ringMesh.mesh.toothWidth" valueReference="422" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 424 -->
    <ScalarVariable name="ringMesh.backlash.amplitude[1]" valueReference="423" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 425 -->
    <ScalarVariable name="ringMesh.backlash.amplitude[2]" valueReference="424" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 426 -->
    <ScalarVariable name="ringMesh.backlash.amplitude[3]" valueReference="425" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 427 -->
    <ScalarVariable name="ringMesh.backlash.amplitude[4]" valueReference="426" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 428 -->
    <ScalarVariable name="ringMesh.backlash.order[1]" valueReference="427" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 429 -->
    <ScalarVariable name="ringMesh.backlash.order[2]" valueReference="428" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 430 -->
    <ScalarVariable name="ringMesh.backlash.order[3]" valueReference="429" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 431 -->
    <ScalarVariable name="ringMesh.backlash.order[4]" valueReference="430" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 432 -->
    <ScalarVariable name="ringMesh.backlash.phase[1]" valueReference="431" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 433 -->
    <ScalarVariable name="ringMesh.backlash.phase[2]" valueReference="432" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 434 -->
    <ScalarVariable name="ringMesh.backlash.phase[3]" valueReference="433" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 435 -->
    <ScalarVariable name="ringMesh.backlash.phase[4]" valueReference="434" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 436 -->
    <ScalarVariable name="ringMesh.backlash.b1" valueReference="435" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 437 -->
    <ScalarVariable name="ringMesh.backlash.b2" valueReference="436" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 438 -->
    <ScalarVariable name="ringMesh.backlash.intensity" valueReference="437" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 439 -->
    <ScalarVariable name="ringMesh.backlash.seed" valueReference="438" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 440 -->
    <ScalarVariable name="ringMesh.backlash.noiseStep" valueReference="439" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 441 -->
    <ScalarVariable name="ringMesh.backlash.wearRate" valueReference="440" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
    <!-- index 442 -->
    <ScalarVariable name="planetMesh.backlash" valueReference="441" description="total backlash on the line of action (half gap b = backlash/2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="1.0" start="0.0002"/>
    </ScalarVariable>
    <!-- index 443 -->
    <ScalarVariable name="planetMesh.mesh.d" valueReference="442" description="linear mesh damping in contact (damping models 1 to 3; model 4 replaces it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="2666.15313437827"/>
    </ScalarVariable>
    <!-- index 444 -->
    <ScalarVariable name="planetMesh.mesh.d_gap" valueReference="443" description="damping in the backlash gap (oil film)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 445 -->
    <ScalarVariable name="planetMesh.mesh.noPulling" valueReference="444" description="contact force never pulls the teeth together (Modelica ElastoBacklash)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 446 -->
    <ScalarVariable name="planetMesh.excitation" valueReference="445" description="mesh excitation: 1 angle-driven (phase follows phi_a), 2 time-driven (phi_a -&gt; w_ref*t)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>
    <!-- index 447 -->
    <ScalarVariable name="planetMesh.w_ref" valueReference="446" description="reference pinion speed of the time-driven excitation (tunable: the excitation angle is integrated, theta&apos; = w_ref, so the mesh phase stays continuous when it changes)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" min="-1000000.0" max="1000000.0" start="151.84364492350667"/>
    </ScalarVariable>
    <!-- index 448 -->
    <ScalarVariable name="planetMesh.mesh.phase0" valueReference="447" description="mesh phase at phi_a = 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 449 -->
    <ScalarVariable name="planetMesh.mesh.stiffnessModel" valueReference="448" description="mesh stiffness model: 1 constant, 2 Fourier, 3 rectangular, 4 trapezoidal, 5 table (mesh.stiffnessTable), 6 Hertzian (Chou and Yang), load-independent: rectangular with k = m*pi*E*w/(4*(1-nu^2)), m = 1 or 2 pairs from mesh.contactRatio" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="6" start="2"/>
    </ScalarVariable>
    <!-- index 450 -->
    <ScalarVariable name="planetMesh.mesh.k_mean" valueReference="449" description="mean mesh stiffness (stiffness models 1, 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="503000000.0"/>
    </ScalarVariable>
    <!-- index 451 -->
    <ScalarVariable name="planetMesh.mesh.contactRatio" valueReference="450" description="contact ratio, 1 &lt;= eps &lt; 2 (stiffness models 3, 4, 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.569"/>
    </ScalarVariable>
    <!-- index 452 -->
    <ScalarVariable name="planetMesh.mesh.k_min" valueReference="451" description="single-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="359580653.77902734"/>
    </ScalarVariable>
    <!-- index 453 -->
    <ScalarVariable name="planetMesh.mesh.k_max" valueReference="452" description="two-pair stiffness (stiffness models 3, 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000000000.0" start="611635743.7983116"/>
    </ScalarVariable>
    <!-- index 454 -->
    <ScalarVariable name="planetMesh.mesh.rampFraction" valueReference="453" description="ramp width as a fraction of a mesh cycle (stiffness model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.1"/>
    </ScalarVariable>
    <!-- index 455 -->
    <ScalarVariable name="planetMesh.mesh.k_cos[1]" valueReference="454" description="cosine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="32700000.0"/>
    </ScalarVariable>
    <!-- index 456 -->
    <ScalarVariable name="planetMesh.mesh.k_cos[2]" valueReference="455" description="cosine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 457 -->
    <ScalarVariable name="planetMesh.mesh.k_cos[3]" valueReference="456" description="cosine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 458 -->
    <ScalarVariable name="planetMesh.mesh.k_cos[4]" valueReference="457" description="cosine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 459 -->
    <ScalarVariable name="planetMesh.mesh.k_cos[5]" valueReference="458" description="cosine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 460 -->
    <ScalarVariable name="planetMesh.mesh.k_cos[6]" valueReference="459" description="cosine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 461 -->
    <ScalarVariable name="planetMesh.mesh.k_cos[7]" valueReference="460" description="cosine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 462 -->
    <ScalarVariable name="planetMesh.mesh.k_cos[8]" valueReference="461" description="cosine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 463 -->
    <ScalarVariable name="planetMesh.mesh.k_sin[1]" valueReference="462" description="sine coefficient of harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 464 -->
    <ScalarVariable name="planetMesh.mesh.k_sin[2]" valueReference="463" description="sine coefficient of harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 465 -->
    <ScalarVariable name="planetMesh.mesh.k_sin[3]" valueReference="464" description="sine coefficient of harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 466 -->
    <ScalarVariable name="planetMesh.mesh.k_sin[4]" valueReference="465" description="sine coefficient of harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 467 -->
    <ScalarVariable name="planetMesh.mesh.k_sin[5]" valueReference="466" description="sine coefficient of harmonic 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 468 -->
    <ScalarVariable name="planetMesh.mesh.k_sin[6]" valueReference="467" description="sine coefficient of harmonic 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 469 -->
    <ScalarVariable name="planetMesh.mesh.k_sin[7]" valueReference="468" description="sine coefficient of harmonic 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 470 -->
    <ScalarVariable name="planetMesh.mesh.k_sin[8]" valueReference="469" description="sine coefficient of harmonic 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="-100000000000000.0" max="100000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 471 -->
    <ScalarVariable name="planetMesh.te.amplitude[1]" valueReference="470" description="transmission error amplitude 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="1e-5"/>
    </ScalarVariable>
    <!-- index 472 -->
    <ScalarVariable name="planetMesh.te.amplitude[2]" valueReference="471" description="transmission error amplitude 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 473 -->
    <ScalarVariable name="planetMesh.te.amplitude[3]" valueReference="472" description="transmission error amplitude 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 474 -->
    <ScalarVariable name="planetMesh.te.amplitude[4]" valueReference="473" description="transmission error amplitude 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 475 -->
    <ScalarVariable name="planetMesh.te.amplitude[5]" valueReference="474" description="transmission error amplitude 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 476 -->
    <ScalarVariable name="planetMesh.te.amplitude[6]" valueReference="475" description="transmission error amplitude 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 477 -->
    <ScalarVariable name="planetMesh.te.amplitude[7]" valueReference="476" description="transmission error amplitude 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 478 -->
    <ScalarVariable name="planetMesh.te.amplitude[8]" valueReference="477" description="transmission error amplitude 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 479 -->
    <ScalarVariable name="planetMesh.te.order[1]" valueReference="478" description="order per pinion revolution of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="14.0"/>
    </ScalarVariable>
    <!-- index 480 -->
    <ScalarVariable name="planetMesh.te.order[2]" valueReference="479" description="order per pinion revolution of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="28.0"/>
    </ScalarVariable>
    <!-- index 481 -->
    <ScalarVariable name="planetMesh.te.order[3]" valueReference="480" description="order per pinion revolution of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="42.0"/>
    </ScalarVariable>
    <!-- index 482 -->
    <ScalarVariable name="planetMesh.te.order[4]" valueReference="481" description="order per pinion revolution of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="56.0"/>
    </ScalarVariable>
    <!-- index 483 -->
    <ScalarVariable name="planetMesh.te.order[5]" valueReference="482" description="order per pinion revolution of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="70.0"/>
    </ScalarVariable>
    <!-- index 484 -->
    <ScalarVariable name="planetMesh.te.order[6]" valueReference="483" description="order per pinion revolution of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="84.0"/>
    </ScalarVariable>
    <!-- index 485 -->
    <ScalarVariable name="planetMesh.te.order[7]" valueReference="484" description="order per pinion revolution of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="98.0"/>
    </ScalarVariable>
    <!-- index 486 -->
    <ScalarVariable name="planetMesh.te.order[8]" valueReference="485" description="order per pinion revolution of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="112.0"/>
    </ScalarVariable>
    <!-- index 487 -->
    <ScalarVariable name="planetMesh.te.phase[1]" valueReference="486" description="phase of transmission error 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 488 -->
    <ScalarVariable name="planetMesh.te.phase[2]" valueReference="487" description="phase of transmission error 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 489 -->
    <ScalarVariable name="planetMesh.te.phase[3]" valueReference="488" description="phase of transmission error 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 490 -->
    <ScalarVariable name="planetMesh.te.phase[4]" valueReference="489" description="phase of transmission error 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 491 -->
    <ScalarVariable name="planetMesh.te.phase[5]" valueReference="490" description="phase of transmission error 5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 492 -->
    <ScalarVariable name="planetMesh.te.phase[6]" valueReference="491" description="phase of transmission error 6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 493 -->
    <ScalarVariable name="planetMesh.te.phase[7]" valueReference="492" description="phase of transmission error 7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 494 -->
    <ScalarVariable name="planetMesh.te.phase[8]" valueReference="493" description="phase of transmission error 8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 495 -->
    <ScalarVariable name="planetMesh.mesh.stiffnessFromGeometry" valueReference="494" description="take the mesh stiffness from the gear geometry (ISO 6336-1 method B): k_mean = c_gamma_alpha*b (models 1, 2); k_min = c&apos;*b, k_max = 1.75*c&apos;*b and the contact ratio from the tip circles (models 3, 4); refused with model 5, no effect on model 6 (the geometry is still validated)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 496 -->
    <ScalarVariable name="planetMesh.geometry.faceWidth" valueReference="495" description="face width b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.0265"/>
    </ScalarVariable>
    <!-- index 497 -->
    <ScalarVariable name="planetMesh.geometry.x_a" valueReference="496" description="profile shift coefficient of the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.2"/>
    </ScalarVariable>
    <!-- index 498 -->
    <ScalarVariable name="planetMesh.geometry.x_b" valueReference="497" description="profile shift coefficient of the wheel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 499 -->
    <ScalarVariable name="planetMesh.geometry.addendum" valueReference="498" description="basic rack addendum h_aP/m_n (tip diameters d + 2 m_n (h_aP + x))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 500 -->
    <ScalarVariable name="planetMesh.geometry.dedendum" valueReference="499" description="basic rack dedendum h_fP/m_n (ISO 6336 basic rack factor C_B)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 501 -->
    <ScalarVariable name="planetMesh.mesh.stiffnessTable" valueReference="500" description="CSV file of the mesh stiffness [N/m] over one mesh cycle (model 5): rows &apos;x, k&apos;, x spanning one cycle in any unit, last row closing the period; a path, or a file of the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 502 -->
    <ScalarVariable name="planetMesh.te.table" valueReference="501" description="CSV file of a transmission error [m] over one pinion revolution, added to the harmonic terms (rows &apos;x, e&apos;, x spanning one revolution); empty: none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <!-- index 503 -->
    <ScalarVariable name="planetMesh.mesh.dampingModel" valueReference="502" description="contact damping law: 1 polynomial: (d + k1)*v + 3/2*k2*v^2*sgn(v) + 2*k3*v^3 (linear d*v by default), 2 parabolic in x (Laschet): linear coefficient (d + k1)*(1 + c2*(x/b)^2), 3 exponential in x (Laschet): linear coefficient (d + k1)*exp(c2*|x|/b), 4 restitution (Chou and Yang): chi(e0)*k*|g|*v/max(|v0|, v_min)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="1" max="4" start="1"/>
    </ScalarVariable>
    <!-- index 504 -->
    <ScalarVariable name="planetMesh.mesh.k1" valueReference="503" description="linear tooth-material damping in contact, added to mesh.d (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 505 -->
    <ScalarVariable name="planetMesh.mesh.k2" valueReference="504" description="quadratic tooth-material damping in contact: 3/2*k2*v^2*sgn(v) (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 506 -->
    <ScalarVariable name="planetMesh.mesh.k3" valueReference="505" description="cubic tooth-material damping in contact: 2*k3*v^3 (damping models 1 to 3)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 507 -->
    <ScalarVariable name="planetMesh.mesh.k1m" valueReference="506" description="linear oil-film damping in the gap, added to mesh.d_gap (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 508 -->
    <ScalarVariable name="planetMesh.mesh.k2m" valueReference="507" description="quadratic oil-film damping in the gap: 3/2*k2m*v^2*sgn(v) (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s2/m2" min="0.0" max="1000000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 509 -->
    <ScalarVariable name="planetMesh.mesh.k3m" valueReference="508" description="cubic oil-film damping in the gap: 2*k3m*v^3 (every damping model)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s3/m3" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 510 -->
    <ScalarVariable name="planetMesh.mesh.c2" valueReference="509" description="shape coefficient c2 of the parabolic (damping model 2, &gt;= 0) and exponential (model 3, |c2| &lt;= 50) laws" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 511 -->
    <ScalarVariable name="planetMesh.mesh.restitution" valueReference="510" description="coefficient of restitution e0 in (0, 1] (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.8"/>
    </ScalarVariable>
    <!-- index 512 -->
    <ScalarVariable name="planetMesh.mesh.v_min" valueReference="511" description="smallest impact speed the restitution damping divides by (damping model 4)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-9" max="10000.0" start="0.001"/>
    </ScalarVariable>
    <!-- index 513 -->
    <ScalarVariable name="planetMesh.mesh.E" valueReference="512" description="Young&apos;s modulus of both gears (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="1000.0" max="10000000000000.0" start="206000000000.0"/>
    </ScalarVariable>
    <!-- index 514 -->
    <ScalarVariable name="planetMesh.mesh.nu" valueReference="513" description="Poisson&apos;s ratio of both gears, 0 &lt;= nu &lt; 0.5 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 515 -->
    <ScalarVariable name="planetMesh.mesh.toothWidth" valueReference="514" description="length of the contact line w (the tooth thickness of the Hertzian formula: the face width), W = w*rb_b^2 (stiffness model 6)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="100.0" start="0.02"/>
    </ScalarVariable>
    <!-- index 516 -->
    <ScalarVariable name="planetMesh.backlash.amplitude[1]" valueReference="515" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 517 -->
    <ScalarVariable name="planetMesh.backlash.amplitude[2]" valueReference="516" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 518 -->
    <ScalarVariable name="planetMesh.backlash.amplitude[3]" valueReference="517" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 519 -->
    <ScalarVariable name="planetMesh.backlash.amplitude[4]" valueReference="518" description="amplitude of the backlash variation A_j sin(o_j*theta + p_j), harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 520 -->
    <ScalarVariable name="planetMesh.backlash.order[1]" valueReference="519" description="order per pinion revolution of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 521 -->
    <ScalarVariable name="planetMesh.backlash.order[2]" valueReference="520" description="order per pinion revolution of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 522 -->
    <ScalarVariable name="planetMesh.backlash.order[3]" valueReference="521" description="order per pinion revolution of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="3.0"/>
    </ScalarVariable>
    <!-- index 523 -->
    <ScalarVariable name="planetMesh.backlash.order[4]" valueReference="522" description="order per pinion revolution of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" min="-1000000.0" max="1000000.0" start="4.0"/>
    </ScalarVariable>
    <!-- index 524 -->
    <ScalarVariable name="planetMesh.backlash.phase[1]" valueReference="523" description="phase of backlash harmonic 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 525 -->
    <ScalarVariable name="planetMesh.backlash.phase[2]" valueReference="524" description="phase of backlash harmonic 2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 526 -->
    <ScalarVariable name="planetMesh.backlash.phase[3]" valueReference="525" description="phase of backlash harmonic 3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 527 -->
    <ScalarVariable name="planetMesh.backlash.phase[4]" valueReference="526" description="phase of backlash harmonic 4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 528 -->
    <ScalarVariable name="planetMesh.backlash.b1" valueReference="527" description="random backlash filter e_r&apos;&apos; + b1*e_r&apos; + b2*e_r = G: coefficient b1 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" min="1e-6" max="1000000000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 529 -->
    <ScalarVariable name="planetMesh.backlash.b2" valueReference="528" description="random backlash filter coefficient b2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s2" min="1e-6" max="1000000000000000.0" start="100000.0"/>
    </ScalarVariable>
    <!-- index 530 -->
    <ScalarVariable name="planetMesh.backlash.intensity" valueReference="529" description="white-noise intensity q, E[G(t)G(t&apos;)] = q*delta(t-t&apos;); variance of e_r = q/(2*b1*b2); 0: no random part" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s3" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 531 -->
    <ScalarVariable name="planetMesh.backlash.seed" valueReference="530" description="seed of the random backlash generator (PCG-64)" causality="parameter" variability="fixed" initial="exact">
      <Integer min="-2147483648" max="2147483647" start="1"/>
    </ScalarVariable>
    <!-- index 532 -->
    <ScalarVariable name="planetMesh.backlash.noiseStep" valueReference="531" description="time grid of the exactly discretized random backlash (cubic Hermite in between)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-9" max="1000.0" start="0.0001"/>
    </ScalarVariable>
    <!-- index 533 -->
    <ScalarVariable name="planetMesh.backlash.wearRate" valueReference="532" description="wear: growth of the total backlash per mesh cycle (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.01" start="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="1 5 7" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="13" dependencies="2 10 12" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="18" dependencies="3 15 17" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies="1 5 7" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies="2 10 12" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies="3 15 17" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 5 7" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="29" dependencies="2 10 12" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="30" dependencies="3 15 17" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="84" dependencies=""/>
      <Unknown index="85" dependencies=""/>
      <Unknown index="86" dependencies=""/>
      <Unknown index="87" dependencies=""/>
      <Unknown index="88" dependencies=""/>
      <Unknown index="89" dependencies=""/>
      <Unknown index="90" dependencies=""/>
      <Unknown index="91" dependencies=""/>
      <Unknown index="92" dependencies=""/>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies=""/>
      <Unknown index="98" dependencies=""/>
      <Unknown index="99" dependencies=""/>
      <Unknown index="100" dependencies=""/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies=""/>
      <Unknown index="104" dependencies=""/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies=""/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies=""/>
      <Unknown index="115" dependencies=""/>
      <Unknown index="116" dependencies=""/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies=""/>
      <Unknown index="120" dependencies=""/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies=""/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies=""/>
      <Unknown index="137" dependencies=""/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies=""/>
      <Unknown index="140" dependencies=""/>
      <Unknown index="141" dependencies=""/>
      <Unknown index="142" dependencies=""/>
      <Unknown index="143" dependencies=""/>
      <Unknown index="144" dependencies=""/>
      <Unknown index="145" dependencies=""/>
      <Unknown index="146" dependencies=""/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies=""/>
      <Unknown index="153" dependencies=""/>
      <Unknown index="154" dependencies=""/>
      <Unknown index="155" dependencies=""/>
      <Unknown index="156" dependencies=""/>
      <Unknown index="157" dependencies=""/>
      <Unknown index="158" dependencies=""/>
      <Unknown index="159" dependencies=""/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies=""/>
      <Unknown index="162" dependencies=""/>
      <Unknown index="163" dependencies=""/>
      <Unknown index="164" dependencies=""/>
      <Unknown index="165" dependencies=""/>
      <Unknown index="166" dependencies=""/>
      <Unknown index="167" dependencies=""/>
      <Unknown index="168" dependencies=""/>
      <Unknown index="169" dependencies=""/>
      <Unknown index="170" dependencies=""/>
      <Unknown index="171" dependencies=""/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="173" dependencies=""/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies=""/>
      <Unknown index="178" dependencies=""/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies=""/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies=""/>
      <Unknown index="184" dependencies=""/>
      <Unknown index="185" dependencies=""/>
      <Unknown index="186" dependencies=""/>
      <Unknown index="187" dependencies=""/>
      <Unknown index="188" dependencies=""/>
      <Unknown index="189" dependencies=""/>
      <Unknown index="190" dependencies=""/>
      <Unknown index="191" dependencies=""/>
      <Unknown index="192" dependencies=""/>
      <Unknown index="193" dependencies=""/>
      <Unknown index="194" dependencies=""/>
      <Unknown index="195" dependencies=""/>
      <Unknown index="196" dependencies=""/>
      <Unknown index="197" dependencies=""/>
      <Unknown index="198" dependencies=""/>
      <Unknown index="199" dependencies=""/>
      <Unknown index="200" dependencies=""/>
      <Unknown index="201" dependencies=""/>
      <Unknown index="202" dependencies=""/>
      <Unknown index="203" dependencies=""/>
      <Unknown index="204" dependencies=""/>
      <Unknown index="205" dependencies=""/>
      <Unknown index="206" dependencies=""/>
      <Unknown index="207" dependencies=""/>
      <Unknown index="208" dependencies=""/>
      <Unknown index="209" dependencies=""/>
      <Unknown index="210" dependencies=""/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies=""/>
      <Unknown index="214" dependencies=""/>
      <Unknown index="215" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 4 5 7 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="13" dependencies="2 4 9 10 12 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="18" dependencies="3 4 9 14 15 17 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="19" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="20" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="21" dependencies="1 4 5 7 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="22" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="23" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="24" dependencies="2 4 9 10 12 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="25" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="26" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="27" dependencies="3 4 9 14 15 17 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="28" dependencies="1 4 5 7 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="29" dependencies="2 4 9 10 12 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="30" dependencies="3 4 9 14 15 17 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="31" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="32" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="33" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="34" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="35" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="36" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="37" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="38" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="39" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="40" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="41" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="42" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="43" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="44" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="45" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="46" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="47" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="48" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="49" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="50" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="51" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="52" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="53" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="54" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="55" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="56" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="57" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="58" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="59" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="60" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="61" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="62" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="63" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="64" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="65" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="66" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="67" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="68" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="69" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="70" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="71" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="72" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="73" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="74" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="75" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="76" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="77" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="78" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="79" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="80" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="81" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="82" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="83" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="84" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="85" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="86" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="87" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="88" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="89" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="90" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="91" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="92" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="93" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="94" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="95" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="96" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="97" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="98" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="99" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="100" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="101" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="102" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="103" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="104" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="105" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="106" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="107" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="108" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="109" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="110" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="111" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="112" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="113" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="114" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="115" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="116" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="117" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="118" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="119" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="120" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="121" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="122" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="123" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="124" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="125" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="126" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="127" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="128" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="129" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="130" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="131" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="132" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="133" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="134" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="135" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="136" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="137" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="138" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="139" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="140" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="141" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="142" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="143" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="144" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="145" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="146" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="147" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="148" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="149" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="150" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="151" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="152" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="153" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="154" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="155" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="156" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="157" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="158" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="159" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="160" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="161" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="162" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="163" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="164" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="165" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="166" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="167" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="168" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="169" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="170" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="171" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="172" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="173" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="174" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="175" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="176" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="177" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="178" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="179" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="180" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="181" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="182" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="183" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="184" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="185" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="186" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="187" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="188" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="189" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="190" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="191" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="192" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="193" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="194" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="195" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="196" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="197" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="198" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="199" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="200" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="201" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="202" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="203" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="204" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="205" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="206" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="207" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="208" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="209" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="210" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="211" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="212" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="213" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="214" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
      <Unknown index="215" dependencies="4 9 14 216 217 218 219 220 221 222 223 224 225 226 227 228 229 230 231 232 233 234 235 236 237 238 239 240 241 242 243 244 245 246 247 248 249 250 251 252 253 254 255 256 257 258 259 260 261 262 263 264 265 266 267 268 269 270 271 272 273 274 275 276 277 278 279 280 281 282 283 284 285 286 287 288 289 290 291 292 293 294 295 296 297 298 299 300 301 302 303 304 305 306 307 308 309 310 311 312 313 314 315 316 317 318 319 320 321 322 323 324 325 326 327 328 329 330 331 332 333 334 335 336 337 338 339 340 341 342 343 344 345 346 347 348 349 350 351 352 353 354 355 356 357 358 359 360 361 362 363 364 365 366 367 368 369 370 371 372 373 374 375 376 377 378 379 380 381 382 383 384 385 386 387 388 389 390 391 392 393 394 395 396 397 398 399 400 401 402 403 404 405 406 407 408 409 410 411 412 413 414 415 416 417 418 419 420 421 422 423 424 425 426 427 428 429 430 431 432 433 434 435 436 437 438 439 440 441 442 443 444 445 446 447 448 449 450 451 452 453 454 455 456 457 458 459 460 461 462 463 464 465 466 467 468 469 470 471 472 473 474 475 476 477 478 479 480 481 482 483 484 485 486 487 488 489 490 491 492 493 494 495 496 497 498 499 500 501 502 503 504 505 506 507 508 509 510 511 512 513 514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
