<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="sun" matchingRule="bus" terminalKind="Modelica.Mechanics.Rotational.Interfaces.Flange_a" description="rotational flange sun: angle, speed, acceleration and torque">
      <TerminalMemberVariable variableName="sun.phi" memberName="phi" variableKind="signal"/>
      <TerminalMemberVariable variableName="sun.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="sun.a" memberName="a" variableKind="signal"/>
      <TerminalMemberVariable variableName="sun.tau" memberName="tau" variableKind="inflow"/>
      <Terminal name="tlm" matchingRule="bus" description="transmission-line coupling of sun: arriving wave, its slope, impedance">
        <TerminalMemberVariable variableName="sun.c" memberName="c" variableKind="signal"/>
        <TerminalMemberVariable variableName="sun.c_rate" memberName="c_rate" variableKind="signal"/>
        <TerminalMemberVariable variableName="sun.Zc" memberName="Zc" variableKind="signal"/>
      </Terminal>
    </Terminal>
    <Terminal name="carrier" matchingRule="bus" terminalKind="Modelica.Mechanics.Rotational.Interfaces.Flange_b" description="rotational flange carrier: angle, speed, acceleration and torque">
      <TerminalMemberVariable variableName="carrier.phi" memberName="phi" variableKind="signal"/>
      <TerminalMemberVariable variableName="carrier.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="carrier.a" memberName="a" variableKind="signal"/>
      <TerminalMemberVariable variableName="carrier.tau" memberName="tau" variableKind="inflow"/>
      <Terminal name="tlm" matchingRule="bus" description="transmission-line coupling of carrier: arriving wave, its slope, impedance">
        <TerminalMemberVariable variableName="carrier.c" memberName="c" variableKind="signal"/>
        <TerminalMemberVariable variableName="carrier.c_rate" memberName="c_rate" variableKind="signal"/>
        <TerminalMemberVariable variableName="carrier.Zc" memberName="Zc" variableKind="signal"/>
      </Terminal>
    </Terminal>
    <Terminal name="ring" matchingRule="bus" terminalKind="Modelica.Mechanics.Rotational.Interfaces.Flange_b" description="rotational flange ring: angle, speed, acceleration and torque">
      <TerminalMemberVariable variableName="ring.phi" memberName="phi" variableKind="signal"/>
      <TerminalMemberVariable variableName="ring.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="ring.a" memberName="a" variableKind="signal"/>
      <TerminalMemberVariable variableName="ring.tau" memberName="tau" variableKind="inflow"/>
      <Terminal name="tlm" matchingRule="bus" description="transmission-line coupling of ring: arriving wave, its slope, impedance">
        <TerminalMemberVariable variableName="ring.c" memberName="c" variableKind="signal"/>
        <TerminalMemberVariable variableName="ring.c_rate" memberName="c_rate" variableKind="signal"/>
        <TerminalMemberVariable variableName="ring.Zc" memberName="Zc" variableKind="signal"/>
      </Terminal>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
