<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ActiveAuxiliaryBearing" description="Piezo-hydraulic active auxiliary bearing: four compression-only piezo stacks drive a rolling-element auxiliary bearing through closed hydraulic lines, with local control of the bearing (the paper&apos;s PID, a re-tuned PID, a contact-force reducing admittance law or a whirl-breaking law)" author="aab developers" version="0.1.0" license="MIT OR Apache-2.0" instantiationToken="{706bd26a-8758-40a2-4b80-3d6761b0d376}" generationTool="aab-fmi-export 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="ActiveAuxiliaryBearing" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" needsExecutionTool="false" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" providesIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N/V">
      <BaseUnit m="-1" s="1" A="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N/(m.s)">
      <BaseUnit kg="1" s="-3"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <EnumerationType name="ControllerType">
      <Item name="paperPid" value="1" description="The paper&apos;s PID, eq. (18), gains pid.kp, pid.ki, pid.kd, pid.cutoff"/>
      <Item name="retunedPid" value="2" description="PID re-tuned on the identified plant (gain margin &gt;= 6 dB, phase margin &gt;= 45 deg on +-30 % plants), gains control.retuned.*"/>
      <Item name="admittance" value="3" description="Contact-force reducing law: the bearing yields under the contact force within the voltage limits and recentres, control.admittance.*"/>
      <Item name="whirlBreaking" value="4" description="Whirl-breaking law: contact-force yield plus active damping of the bearing motion, control.whirl.*"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Calls and events: mode changes, steps refused or retried"/>
    <Category name="logStatusWarning" description="Messages of calls that return Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return Discard"/>
    <Category name="logStatusError" description="Messages of calls that return Error"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.01" tolerance="1e-6" stepSize="1e-5"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time" unit="s"/>
    <Float64 name="contactForce.x" valueReference="1" description="Force the rotor exerts on the auxiliary bearing, x" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="contactForce.y" valueReference="2" description="Force the rotor exerts on the auxiliary bearing, y (up)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="actuatorDisturbance.xNeg" valueReference="3" description="External force on piezo stack xNeg (the paper&apos;s impulse at the actuator), positive into its line" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="actuatorDisturbance.xPos" valueReference="4" description="External force on piezo stack xPos (the paper&apos;s impulse at the actuator), positive into its line" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="actuatorDisturbance.yNeg" valueReference="5" description="External force on piezo stack yNeg (the paper&apos;s impulse at the actuator), positive into its line" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="actuatorDisturbance.yPos" valueReference="6" description="External force on piezo stack yPos (the paper&apos;s impulse at the actuator), positive into its line" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="displacement.x" valueReference="7" description="Auxiliary bearing displacement from its centred rest position, x" causality="output" variability="continuous" unit="m"/>
    <Float64 name="displacement.y" valueReference="8" description="Auxiliary bearing displacement from its centred rest position, y (up)" causality="output" variability="continuous" unit="m"/>
    <Float64 name="velocity.x" valueReference="9" description="Auxiliary bearing velocity, x" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="velocity.y" valueReference="10" description="Auxiliary bearing velocity, y (up)" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="actuator.xNeg.displacement" valueReference="11" description="Piezo stack xNeg displacement x_a, positive into its hydraulic line" causality="output" variability="continuous" unit="m"/>
    <Float64 name="actuator.xNeg.voltage" valueReference="12" description="Voltage v_in applied to piezo stack xNeg, within [0, v_max]" causality="output" variability="continuous" unit="V"/>
    <Float64 name="actuator.xPos.displacement" valueReference="13" description="Piezo stack xPos displacement x_a, positive into its hydraulic line" causality="output" variability="continuous" unit="m"/>
    <Float64 name="actuator.xPos.voltage" valueReference="14" description="Voltage v_in applied to piezo stack xPos, within [0, v_max]" causality="output" variability="continuous" unit="V"/>
    <Float64 name="actuator.yNeg.displacement" valueReference="15" description="Piezo stack yNeg displacement x_a, positive into its hydraulic line" causality="output" variability="continuous" unit="m"/>
    <Float64 name="actuator.yNeg.voltage" valueReference="16" description="Voltage v_in applied to piezo stack yNeg, within [0, v_max]" causality="output" variability="continuous" unit="V"/>
    <Float64 name="actuator.yPos.displacement" valueReference="17" description="Piezo stack yPos displacement x_a, positive into its hydraulic line" causality="output" variability="continuous" unit="m"/>
    <Float64 name="actuator.yPos.voltage" valueReference="18" description="Voltage v_in applied to piezo stack yPos, within [0, v_max]" causality="output" variability="continuous" unit="V"/>
    <Float64 name="controlForce.x" valueReference="19" description="Control signal u_c of the selected controller (eq. (18) for the PIDs), x" causality="output" variability="continuous" unit="N"/>
    <Float64 name="controlForce.y" valueReference="20" description="Control signal u_c of the selected controller (eq. (18) for the PIDs), y" causality="output" variability="continuous" unit="N"/>
    <Boolean name="pid.enabled" valueReference="21" description="Controller on; off holds both voltages of each axis at v_max/2" causality="parameter" variability="fixed" start="false"/>
    <Boolean name="piezo.hysteresis" valueReference="22" description="Rate-independent hysteresis v_c(q) of eq. (6) on (off by default)" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="line.segments" valueReference="23" description="Lumped segments per pipe section of the time-domain line model (resolution)" causality="parameter" variability="fixed" min="1" max="64" start="4"/>
    <Float64 name="seal.stiffness" valueReference="24" description="combined seal stiffness k_s, Table 2" causality="parameter" variability="fixed" unit="N/m" min="1" max="10000000000" start="1000000"/>
    <Float64 name="seal.damping" valueReference="25" description="combined seal damping c_s, Table 2" causality="parameter" variability="fixed" unit="N.s/m" min="0" max="1000000" start="500"/>
    <Float64 name="seal.preload" valueReference="26" description="static plug/bearing contact force N_0 at rest (preload)" causality="parameter" variability="fixed" unit="N" min="0" max="1000000" start="5000"/>
    <Float64 name="isolator.stiffness" valueReference="27" description="isolator stiffness k_i, Table 2" causality="parameter" variability="fixed" unit="N/m" min="0" max="10000000000" start="1000000"/>
    <Float64 name="isolator.damping" valueReference="28" description="isolator damping c_i, Table 2" causality="parameter" variability="fixed" unit="N.s/m" min="0" max="1000000" start="100"/>
    <Float64 name="piezo.mass" valueReference="29" description="piezo stack mass m_a, Table 2" causality="parameter" variability="fixed" unit="kg" min="0.0001" max="100" start="0.275"/>
    <Float64 name="piezo.stiffness" valueReference="30" description="piezo stack stiffness k_a, Table 2" causality="parameter" variability="fixed" unit="N/m" min="1000" max="100000000000" start="100000000"/>
    <Float64 name="piezo.damping" valueReference="31" description="piezo stack damping c_a, Table 2" causality="parameter" variability="fixed" unit="N.s/m" min="0" max="1000000" start="324"/>
    <Float64 name="piezo.transformRatio" valueReference="32" description="electromechanical transform ratio T, eq. (6)" causality="parameter" variability="fixed" unit="N/V" min="0.001" max="10000" start="10"/>
    <Float64 name="piezo.maxVoltage" valueReference="33" description="maximum control voltage v_max, eq. (19)" causality="parameter" variability="fixed" unit="V" min="1" max="10000" start="1000"/>
    <Float64 name="piezo.hysteresisWidth" valueReference="34" description="half-width r of the play hysteresis operator" causality="parameter" variability="fixed" unit="V" min="0" max="10000" start="75"/>
    <Float64 name="plug.mass" valueReference="35" description="plug mass m_p, Table 2" causality="parameter" variability="fixed" unit="kg" min="1e-5" max="10" start="0.025"/>
    <Float64 name="plug.contactStiffness" valueReference="36" description="plug/bearing contact stiffness k_c" causality="parameter" variability="fixed" unit="N/m" min="100000" max="1000000000000" start="1000000000"/>
    <Float64 name="bearing.mass" valueReference="37" description="auxiliary bearing mass m_b" causality="parameter" variability="fixed" unit="kg" min="0.001" max="100" start="0.18"/>
    <Float64 name="line.actuatorChamber.length" valueReference="38" description="actuator chamber length l(a), Table 1" causality="parameter" variability="fixed" unit="m" min="0.0001" max="1" start="0.009"/>
    <Float64 name="line.actuatorChamber.diameter" valueReference="39" description="actuator chamber diameter, Table 1" causality="parameter" variability="fixed" unit="m" min="0.0001" max="0.5" start="0.014"/>
    <Float64 name="line.bearingChamber.length" valueReference="40" description="bearing chamber length l(b), Table 1" causality="parameter" variability="fixed" unit="m" min="0.0001" max="1" start="0.004"/>
    <Float64 name="line.bearingChamber.diameter" valueReference="41" description="bearing chamber diameter, Table 1" causality="parameter" variability="fixed" unit="m" min="0.0001" max="0.5" start="0.014"/>
    <Float64 name="line.internal.length" valueReference="42" description="internal pipe length l(i), Table 1" causality="parameter" variability="fixed" unit="m" min="0.0001" max="10" start="0.07"/>
    <Float64 name="line.internal.innerDiameter" valueReference="43" description="internal pipe inner diameter d_i, Table 1" causality="parameter" variability="fixed" unit="m" min="0.0001" max="0.1" start="0.003"/>
    <Float64 name="line.internal.outerDiameter" valueReference="44" description="internal pipe outer diameter d_o, Table 1" causality="parameter" variability="fixed" unit="m" min="0.0001" max="0.2" start="0.005"/>
    <Float64 name="line.internal.poissonRatio" valueReference="45" description="internal pipe Poisson&apos;s ratio µ, Table 1" causality="parameter" variability="fixed" unit="1" min="0" max="0.4999" start="0.34"/>
    <Float64 name="line.internal.youngsModulus" valueReference="46" description="internal pipe Young&apos;s modulus E, Table 1" causality="parameter" variability="fixed" unit="Pa" min="1000000" max="1000000000000" start="104000000000"/>
    <Float64 name="line.external.length" valueReference="47" description="external pipe length l(e), Table 1" causality="parameter" variability="fixed" unit="m" min="0.0001" max="10" start="0.35"/>
    <Float64 name="line.external.innerDiameter" valueReference="48" description="external pipe inner diameter d_i, Table 1" causality="parameter" variability="fixed" unit="m" min="0.0001" max="0.1" start="0.00336"/>
    <Float64 name="line.external.outerDiameter" valueReference="49" description="external pipe outer diameter d_o, Table 1" causality="parameter" variability="fixed" unit="m" min="0.0001" max="0.2" start="0.0048"/>
    <Float64 name="line.external.poissonRatio" valueReference="50" description="external pipe Poisson&apos;s ratio µ, Table 1" causality="parameter" variability="fixed" unit="1" min="0" max="0.4999" start="0.25"/>
    <Float64 name="line.external.youngsModulus" valueReference="51" description="external pipe Young&apos;s modulus E, Table 1" causality="parameter" variability="fixed" unit="Pa" min="1000000" max="1000000000000" start="210000000000"/>
    <Float64 name="fluid.bulkModulus" valueReference="52" description="fluid bulk modulus β, Table 1" causality="parameter" variability="fixed" unit="Pa" min="1000000" max="100000000000" start="1600000000"/>
    <Float64 name="fluid.viscosity" valueReference="53" description="fluid dynamic viscosity, Table 1" causality="parameter" variability="fixed" unit="Pa.s" min="0" max="10" start="0.003"/>
    <Float64 name="fluid.density" valueReference="54" description="fluid density ρ, Table 1" causality="parameter" variability="fixed" unit="kg/m3" min="1" max="20000" start="860"/>
    <Float64 name="pid.kp" valueReference="55" description="proportional gain g_p, eq. (18)" causality="parameter" variability="fixed" unit="N/m" min="0" max="10000000000" start="10000"/>
    <Float64 name="pid.ki" valueReference="56" description="integral gain g_i, eq. (18)" causality="parameter" variability="fixed" unit="N/(m.s)" min="0" max="10000000000000" start="1000"/>
    <Float64 name="pid.kd" valueReference="57" description="derivative gain g_d, eq. (18)" causality="parameter" variability="fixed" unit="N.s/m" min="0" max="10000000" start="900"/>
    <Float64 name="pid.cutoff" valueReference="58" description="derivative filter cut-off ω_c, eq. (18)" causality="parameter" variability="fixed" unit="rad/s" min="1" max="100000000" start="6283.185307179586"/>
    <Float64 name="control.retuned.kp" valueReference="59" description="re-tuned PID proportional gain (docs/control.md)" causality="parameter" variability="fixed" unit="N/m" min="0" max="10000000000" start="2000000"/>
    <Float64 name="control.retuned.ki" valueReference="60" description="re-tuned PID integral gain" causality="parameter" variability="fixed" unit="N/(m.s)" min="0" max="10000000000000" start="1000000000"/>
    <Float64 name="control.retuned.kd" valueReference="61" description="re-tuned PID derivative gain" causality="parameter" variability="fixed" unit="N.s/m" min="0" max="10000000" start="1000"/>
    <Float64 name="control.retuned.cutoff" valueReference="62" description="re-tuned PID derivative filter cut-off" causality="parameter" variability="fixed" unit="rad/s" min="1" max="100000000" start="6283.185307179586"/>
    <Float64 name="control.admittance.softening" valueReference="63" description="admittance law: positive feedback of the bearing displacement (softening)" causality="parameter" variability="fixed" unit="N/m" min="0" max="10000000000" start="19000000"/>
    <Float64 name="control.admittance.yieldGain" valueReference="64" description="admittance law: feed-forward of the filtered contact force into u_c (yield)" causality="parameter" variability="fixed" unit="1" min="0" max="100" start="0.1"/>
    <Float64 name="control.admittance.damping" valueReference="65" description="admittance law: negative feedback of the bearing velocity" causality="parameter" variability="fixed" unit="N.s/m" min="0" max="10000000" start="3000"/>
    <Float64 name="control.admittance.cutoff" valueReference="66" description="admittance law: low-pass cut-off of both paths" causality="parameter" variability="fixed" unit="rad/s" min="1" max="100000000" start="942.4777960769379"/>
    <Float64 name="control.whirl.softening" valueReference="67" description="whirl-breaking law: positive feedback of the bearing displacement (softening)" causality="parameter" variability="fixed" unit="N/m" min="0" max="10000000000" start="19000000"/>
    <Float64 name="control.whirl.yieldGain" valueReference="68" description="whirl-breaking law: feed-forward of the filtered contact force into u_c" causality="parameter" variability="fixed" unit="1" min="0" max="100" start="0.1"/>
    <Float64 name="control.whirl.damping" valueReference="69" description="whirl-breaking law: negative feedback of the bearing velocity" causality="parameter" variability="fixed" unit="N.s/m" min="0" max="10000000" start="6000"/>
    <Float64 name="control.whirl.cutoff" valueReference="70" description="whirl-breaking law: low-pass cut-off of both paths" causality="parameter" variability="fixed" unit="rad/s" min="1" max="100000000" start="942.4777960769379"/>
    <Enumeration name="controller" valueReference="71" description="Which controller acts when pid.enabled is true (docs/control.md)" causality="parameter" variability="fixed" declaredType="ControllerType" start="1"/>
    <Boolean name="line.cavitation" valueReference="72" description="Column separation at the vapour pressure (discrete vapour cavity model) on (on by default; off: the linear fluid model, warned of below 0 Pa)" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="endStop.travel" valueReference="73" description="travel s_h of the bearing to its housing end stop, along each axis" causality="parameter" variability="fixed" unit="m" min="1e-6" max="0.1" start="0.0002"/>
    <Float64 name="endStop.stiffness" valueReference="74" description="stiffness k_h of the bearing/housing end-stop contact (0: no end stop)" causality="parameter" variability="fixed" unit="N/m" min="0" max="1000000000000" start="1000000000"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="12" dependencies=""/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
  </ModelStructure>
</fmiModelDescription>
