<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="flange_a" matchingRule="bus" terminalKind="Modelica.Mechanics.Rotational.Interfaces.Flange_a" description="rotational flange flange_a: angle, speed, acceleration and torque">
      <TerminalMemberVariable variableName="flange_a.phi" memberName="phi" variableKind="signal"/>
      <TerminalMemberVariable variableName="flange_a.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="flange_a.a" memberName="a" variableKind="signal"/>
      <TerminalMemberVariable variableName="flange_a.tau" memberName="tau" variableKind="inflow"/>
      <Terminal name="tlm" matchingRule="bus" description="transmission-line coupling of flange_a: arriving wave, its slope, impedance">
        <TerminalMemberVariable variableName="flange_a.c" memberName="c" variableKind="signal"/>
        <TerminalMemberVariable variableName="flange_a.c_rate" memberName="c_rate" variableKind="signal"/>
        <TerminalMemberVariable variableName="flange_a.Zc" memberName="Zc" variableKind="signal"/>
      </Terminal>
    </Terminal>
    <Terminal name="flange_b" matchingRule="bus" terminalKind="Modelica.Mechanics.Rotational.Interfaces.Flange_b" description="rotational flange flange_b: angle, speed, acceleration and torque">
      <TerminalMemberVariable variableName="flange_b.phi" memberName="phi" variableKind="signal"/>
      <TerminalMemberVariable variableName="flange_b.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="flange_b.a" memberName="a" variableKind="signal"/>
      <TerminalMemberVariable variableName="flange_b.tau" memberName="tau" variableKind="inflow"/>
      <Terminal name="tlm" matchingRule="bus" description="transmission-line coupling of flange_b: arriving wave, its slope, impedance">
        <TerminalMemberVariable variableName="flange_b.c" memberName="c" variableKind="signal"/>
        <TerminalMemberVariable variableName="flange_b.c_rate" memberName="c_rate" variableKind="signal"/>
        <TerminalMemberVariable variableName="flange_b.Zc" memberName="Zc" variableKind="signal"/>
      </Terminal>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
