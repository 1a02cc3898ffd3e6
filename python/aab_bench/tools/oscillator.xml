<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Oscillator" instantiationToken="{aab-test-oscillator-1}"
  description="mass-spring-damper test model" generationTool="aab bench">
  <CoSimulation modelIdentifier="Osc" canGetAndSetFMUState="true" canSerializeFMUState="false"
    canHandleVariableCommunicationStepSize="true"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="m" valueReference="1" causality="parameter" variability="fixed" start="1"/>
    <Float64 name="k" valueReference="2" causality="parameter" variability="fixed" start="100"/>
    <Float64 name="c" valueReference="3" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="x0" valueReference="4" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="v0" valueReference="5" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="maxStep" valueReference="6" causality="parameter" variability="fixed" start="0"/>
    <Float64 name="F" valueReference="7" causality="input" start="0"/>
    <Float64 name="x" valueReference="8" causality="output"/>
    <Float64 name="v" valueReference="9" causality="output"/>
    <Float64 name="springForce" valueReference="13" causality="output"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="8"/><Output valueReference="9"/><Output valueReference="13"/>
  </ModelStructure>
</fmiModelDescription>
