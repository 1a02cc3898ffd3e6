<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="{abc}">
  <CoSimulation modelIdentifier="M" canGetAndSetFMUState="true" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit></UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Force" unit="N"/>
    <EnumerationType name="Mode"><Item name="off" value="0"/><Item name="on" value="1"/></EnumerationType>
  </TypeDefinitions>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent"/>
    <Float64 name="f" valueReference="1" causality="input" declaredType="Force" start="0"/>
    <Float64 name="x" valueReference="2" causality="output" unit="m"/>
    <Boolean name="on" valueReference="3" causality="parameter" variability="fixed" start="true"/>
    <Enumeration name="mode" valueReference="4" causality="parameter" variability="tunable" declaredType="Mode" start="1"/>
    <String name="label" valueReference="5" causality="parameter" variability="fixed"><Start value="a&amp;b"/></String>
    <Float64 name="arr" valueReference="6" causality="output"><Dimension start="3"/></Float64>
  </ModelVariables>
  <ModelStructure><Output valueReference="2"/></ModelStructure>
</fmiModelDescription>