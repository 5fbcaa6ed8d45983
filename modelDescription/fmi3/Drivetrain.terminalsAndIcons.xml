<?xml version="1.0" encoding="UTF-8"?>
<fmiTerminalsAndIcons fmiVersion="3.0">
  <Terminals>
    <Terminal name="motor" matchingRule="bus" terminalKind="Modelica.Mechanics.Rotational.Interfaces.Flange_a" description="rotational flange motor: angle, speed, acceleration and torque">
      <TerminalMemberVariable variableName="motor.phi" memberName="phi" variableKind="signal"/>
      <TerminalMemberVariable variableName="motor.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="motor.a" memberName="a" variableKind="signal"/>
      <TerminalMemberVariable variableName="motor.tau" memberName="tau" variableKind="inflow"/>
      <Terminal name="tlm" matchingRule="bus" description="transmission-line coupling of motor: arriving wave, its slope, impedance">
        <TerminalMemberVariable variableName="motor.c" memberName="c" variableKind="signal"/>
        <TerminalMemberVariable variableName="motor.c_rate" memberName="c_rate" variableKind="signal"/>
        <TerminalMemberVariable variableName="motor.Zc" memberName="Zc" variableKind="signal"/>
      </Terminal>
    </Terminal>
    <Terminal name="load" matchingRule="bus" terminalKind="Modelica.Mechanics.Rotational.Interfaces.Flange_b" description="rotational flange load: angle, speed, acceleration and torque">
      <TerminalMemberVariable variableName="load.phi" memberName="phi" variableKind="signal"/>
      <TerminalMemberVariable variableName="load.w" memberName="w" variableKind="signal"/>
      <TerminalMemberVariable variableName="load.a" memberName="a" variableKind="signal"/>
      <TerminalMemberVariable variableName="load.tau" memberName="tau" variableKind="inflow"/>
      <Terminal name="tlm" matchingRule="bus" description="transmission-line coupling of load: arriving wave, its slope, impedance">
        <TerminalMemberVariable variableName="load.c" memberName="c" variableKind="signal"/>
        <TerminalMemberVariable variableName="load.c_rate" memberName="c_rate" variableKind="signal"/>
        <TerminalMemberVariable variableName="load.Zc" memberName="Zc" variableKind="signal"/>
      </Terminal>
    </Terminal>
  </Terminals>
</fmiTerminalsAndIcons>
