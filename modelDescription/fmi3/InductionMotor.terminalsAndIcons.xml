<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="flange" matchingRule="bus" terminalKind="Modelica.Mechanics.Rotational.Interfaces.Flange_a" description="rotational flange flange: angle, speed, acceleration and torque">
      <TerminalMemberVariable variableName="flange.phi" memberName="phi" variableKind="signal"/>
      <TerminalMemberVariable variableName="flange.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="flange.a" memberName="a" variableKind="signal"/>
      <TerminalMemberVariable variableName="flange.tau" memberName="tau" variableKind="inflow"/>
      <Terminal name="tlm" matchingRule="bus" description="transmission-line coupling of flange: arriving wave, its slope, impedance">
        <TerminalMemberVariable variableName="flange.c" memberName="c" variableKind="signal"/>
        <TerminalMemberVariable variableName="flange.c_rate" memberName="c_rate" variableKind="signal"/>
        <TerminalMemberVariable variableName="flange.Zc" memberName="Zc" variableKind="signal"/>
      </Terminal>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
