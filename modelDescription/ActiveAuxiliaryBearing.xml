<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="ActiveAuxiliaryBearing" description="Piezo-hydraulic active auxiliary bearing: four compression-only piezo stacks drive a rolling-element auxiliary bearing through closed hydraulic lines, with local control of the bearing (the paper&apos;s PID, a re-tuned PID, a contact-force reducing admittance law or a whirl-breaking law)" author="aab developers" version="0.1.0" license="MIT OR Apache-2.0" instantiationToken="{9c91bd4e-c023-37e7-8297-72d422b1ac5b}" generationTool="aab-fmi-export 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="ActiveAuxiliaryBearing" needsCompletedIntegratorStep="false" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" needsExecutionTool="false" providesDirectionalDerivatives="true" providesAdjointDerivatives="false" providesPerElementDependencies="false"/>
  <CoSimulation modelIdentifier="ActiveAuxiliaryBearing" canHandleVariableCommunicationStepSize="true" canGetAndSetFMUState="true" canSerializeFMUState="true" canBeInstantiatedOnlyOncePerProcess="false" needsExecutionTool="false" providesDirectionalDerivatives="true" providesAdjointDerivatives="false" providesPerElementDependencies="false" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="true" hasEventMode="false"/>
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
    <Unit name="m/N">
      <BaseUnit kg="-1" s="2"/>
    </Unit>
    <Unit name="s/kg">
      <BaseUnit kg="-1" s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
    </Unit>
    <Unit name="m3/s2">
      <BaseUnit m="3" s="-2"/>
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
    <Boolean name="pid.enabled" valueReference="21" description="Control on: the law selected by the parameter controller acts, whichever it is, not only the PID (the name is kept from when the PID was the only law); off holds both voltages of each axis at v_max/2, the passive bearing" causality="parameter" variability="fixed" start="false"/>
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
    <Float64 name="stepPrediction.horizon" valueReference="75" description="Step the prediction is for: the last communication step if it repeated the one before, else 0 (no prediction: velocity extrapolation, zero compliance)" causality="output" variability="continuous" unit="s"/>
    <Float64 name="stepPrediction.displacement.x" valueReference="76" description="Displacement at the end of a step of the horizon with no contact force, x" causality="output" variability="continuous" unit="m"/>
    <Float64 name="stepPrediction.displacement.y" valueReference="77" description="Displacement at the end of a step of the horizon with no contact force, y" causality="output" variability="continuous" unit="m"/>
    <Float64 name="stepPrediction.velocity.x" valueReference="78" description="Velocity at the end of a step of the horizon with no contact force, x" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="stepPrediction.velocity.y" valueReference="79" description="Velocity at the end of a step of the horizon with no contact force, y" causality="output" variability="continuous" unit="m/s"/>
    <Float64 name="stepPrediction.compliance.x" valueReference="80" description="Displacement at the end of a step of the horizon per unit contact force held over it, x" causality="output" variability="continuous" unit="m/N"/>
    <Float64 name="stepPrediction.compliance.y" valueReference="81" description="Displacement at the end of a step of the horizon per unit contact force held over it, y" causality="output" variability="continuous" unit="m/N"/>
    <Float64 name="stepPrediction.velocityCompliance.x" valueReference="82" description="Velocity at the end of a step of the horizon per unit contact force held over it, x" causality="output" variability="continuous" unit="s/kg"/>
    <Float64 name="stepPrediction.velocityCompliance.y" valueReference="83" description="Velocity at the end of a step of the horizon per unit contact force held over it, y" causality="output" variability="continuous" unit="s/kg"/>
    <Boolean name="solver.modalUpdate" valueReference="84" description="Each regime&apos;s update in its modal (block-diagonal) form where it has one (on by default; off: the dense update in every regime, the same results to round-off)" causality="parameter" variability="fixed" start="true"/>
    <Float64 name="line.modeCutoff" valueReference="85" description="cut-off above which the line&apos;s modes take their static value (0: the full line; at least 1 kHz, and only with line.cavitation = false)" causality="parameter" variability="fixed" unit="Hz" min="0" max="1000000000" start="0"/>
    <Int32 name="solver.maxSubstepsPerCall" valueReference="90" description="Most substeps of 5 us one fmi3DoStep/fmi2DoStep takes (0.5 s of simulated time and about 0.3 s of wall time at the default): a longer step returns early (FMI 3.0 with earlyReturnAllowed) or ends with fmi2Discard at fmi2LastSuccessfulTime (FMI 2.0), or else is refused with fmi3Discard" causality="parameter" variability="fixed" min="100" max="1000000000" start="100000"/>
    <Float64 name="validity.endStop.x" valueReference="91" description="Bearing displacement along x over the travel to the housing end stop (endStop.travel), signed, at the communication point: at 1 or -1 and beyond the bearing is on its end stop, beyond the design&apos;s stroke (warned of once per episode)" causality="output" variability="continuous" unit="1"/>
    <Float64 name="validity.endStop.y" valueReference="92" description="Bearing displacement along y over the travel to the housing end stop (endStop.travel), signed, at the communication point: at 1 or -1 and beyond the bearing is on its end stop, beyond the design&apos;s stroke (warned of once per episode)" causality="output" variability="continuous" unit="1"/>
    <Float64 name="validity.stroke.xNeg" valueReference="93" description="Piezo stack xNeg displacement (positive into its line) over its free stroke T*v_max/k_a (100 um for the defaults), signed, at the communication point: within its rating (voltage in [0, v_max], line load at most the blocked force T*v_max) it stays within -1..1; at -1 and below the line loads the stack beyond its blocked force (the line above T*v_max/A_a at the actuator piston, 65 MPa), at 1 and above it extends past its stroke (warned of once per episode)" causality="output" variability="continuous" unit="1"/>
    <Float64 name="validity.stroke.xPos" valueReference="94" description="Piezo stack xPos displacement (positive into its line) over its free stroke T*v_max/k_a (100 um for the defaults), signed, at the communication point: within its rating (voltage in [0, v_max], line load at most the blocked force T*v_max) it stays within -1..1; at -1 and below the line loads the stack beyond its blocked force (the line above T*v_max/A_a at the actuator piston, 65 MPa), at 1 and above it extends past its stroke (warned of once per episode)" causality="output" variability="continuous" unit="1"/>
    <Float64 name="validity.stroke.yNeg" valueReference="95" description="Piezo stack yNeg displacement (positive into its line) over its free stroke T*v_max/k_a (100 um for the defaults), signed, at the communication point: within its rating (voltage in [0, v_max], line load at most the blocked force T*v_max) it stays within -1..1; at -1 and below the line loads the stack beyond its blocked force (the line above T*v_max/A_a at the actuator piston, 65 MPa), at 1 and above it extends past its stroke (warned of once per episode)" causality="output" variability="continuous" unit="1"/>
    <Float64 name="validity.stroke.yPos" valueReference="96" description="Piezo stack yPos displacement (positive into its line) over its free stroke T*v_max/k_a (100 um for the defaults), signed, at the communication point: within its rating (voltage in [0, v_max], line load at most the blocked force T*v_max) it stays within -1..1; at -1 and below the line loads the stack beyond its blocked force (the line above T*v_max/A_a at the actuator piston, 65 MPa), at 1 and above it extends past its stroke (warned of once per episode)" causality="output" variability="continuous" unit="1"/>
    <Float64 name="state.xNeg.stack.x" valueReference="100" description="Piezo stack xNeg displacement x_a from rest, positive into its line" causality="local" variability="continuous" unit="m" nominal="1e-6"/>
    <Float64 name="state.xNeg.stack.v" valueReference="101" description="Piezo stack xNeg velocity" causality="local" variability="continuous" unit="m/s" nominal="0.001"/>
    <Float64 name="state.xNeg.line.y[0]" valueReference="102" description="Line xNeg, node 0 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.y[1]" valueReference="103" description="Line xNeg, node 1 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.y[2]" valueReference="104" description="Line xNeg, node 2 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.y[3]" valueReference="105" description="Line xNeg, node 3 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.y[4]" valueReference="106" description="Line xNeg, node 4 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.y[5]" valueReference="107" description="Line xNeg, node 5 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.y[6]" valueReference="108" description="Line xNeg, node 6 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.y[7]" valueReference="109" description="Line xNeg, node 7 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.y[8]" valueReference="110" description="Line xNeg, node 8 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.y[9]" valueReference="111" description="Line xNeg, node 9 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.y[10]" valueReference="112" description="Line xNeg, node 10 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xNeg.line.q[0]" valueReference="113" description="Line xNeg, branch 0 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xNeg.line.q[1]" valueReference="114" description="Line xNeg, branch 1 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xNeg.line.q[2]" valueReference="115" description="Line xNeg, branch 2 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xNeg.line.q[3]" valueReference="116" description="Line xNeg, branch 3 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xNeg.line.q[4]" valueReference="117" description="Line xNeg, branch 4 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xNeg.line.q[5]" valueReference="118" description="Line xNeg, branch 5 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xNeg.line.q[6]" valueReference="119" description="Line xNeg, branch 6 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xNeg.line.q[7]" valueReference="120" description="Line xNeg, branch 7 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xNeg.line.q[8]" valueReference="121" description="Line xNeg, branch 8 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xNeg.line.q[9]" valueReference="122" description="Line xNeg, branch 9 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xNeg.plug.x" valueReference="123" description="Plug xNeg displacement x_p from rest, positive out of its line" causality="local" variability="continuous" unit="m" nominal="1e-6"/>
    <Float64 name="state.xNeg.plug.v" valueReference="124" description="Plug xNeg velocity" causality="local" variability="continuous" unit="m/s" nominal="0.001"/>
    <Float64 name="state.x.bearing.x" valueReference="125" description="Bearing displacement along x from its centred rest position" causality="local" variability="continuous" unit="m" nominal="1e-6"/>
    <Float64 name="state.x.bearing.v" valueReference="126" description="Bearing velocity along x" causality="local" variability="continuous" unit="m/s" nominal="0.001"/>
    <Float64 name="state.xPos.plug.x" valueReference="127" description="Plug xPos displacement x_p from rest, positive out of its line" causality="local" variability="continuous" unit="m" nominal="1e-6"/>
    <Float64 name="state.xPos.plug.v" valueReference="128" description="Plug xPos velocity" causality="local" variability="continuous" unit="m/s" nominal="0.001"/>
    <Float64 name="state.xPos.line.y[0]" valueReference="129" description="Line xPos, node 0 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.y[1]" valueReference="130" description="Line xPos, node 1 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.y[2]" valueReference="131" description="Line xPos, node 2 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.y[3]" valueReference="132" description="Line xPos, node 3 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.y[4]" valueReference="133" description="Line xPos, node 4 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.y[5]" valueReference="134" description="Line xPos, node 5 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.y[6]" valueReference="135" description="Line xPos, node 6 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.y[7]" valueReference="136" description="Line xPos, node 7 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.y[8]" valueReference="137" description="Line xPos, node 8 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.y[9]" valueReference="138" description="Line xPos, node 9 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.y[10]" valueReference="139" description="Line xPos, node 10 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.xPos.line.q[0]" valueReference="140" description="Line xPos, branch 0 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xPos.line.q[1]" valueReference="141" description="Line xPos, branch 1 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xPos.line.q[2]" valueReference="142" description="Line xPos, branch 2 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xPos.line.q[3]" valueReference="143" description="Line xPos, branch 3 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xPos.line.q[4]" valueReference="144" description="Line xPos, branch 4 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xPos.line.q[5]" valueReference="145" description="Line xPos, branch 5 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xPos.line.q[6]" valueReference="146" description="Line xPos, branch 6 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xPos.line.q[7]" valueReference="147" description="Line xPos, branch 7 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xPos.line.q[8]" valueReference="148" description="Line xPos, branch 8 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xPos.line.q[9]" valueReference="149" description="Line xPos, branch 9 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.xPos.stack.x" valueReference="150" description="Piezo stack xPos displacement x_a from rest, positive into its line" causality="local" variability="continuous" unit="m" nominal="1e-6"/>
    <Float64 name="state.xPos.stack.v" valueReference="151" description="Piezo stack xPos velocity" causality="local" variability="continuous" unit="m/s" nominal="0.001"/>
    <Float64 name="state.x.controller.z" valueReference="152" description="Controller state z of axis x: the PIDs&apos; integral of x_b [m.s], the contact-force laws&apos; low-passed x_b [m] (docs/control.md)" causality="local" variability="continuous" nominal="1e-9"/>
    <Float64 name="state.x.controller.w" valueReference="153" description="Controller state w of axis x: the PIDs&apos; derivative filter of x_b [m], the contact-force laws&apos; filtered contact force [N] (docs/control.md)" causality="local" variability="continuous" nominal="1e-6"/>
    <Float64 name="state.yNeg.stack.x" valueReference="154" description="Piezo stack yNeg displacement x_a from rest, positive into its line" causality="local" variability="continuous" unit="m" nominal="1e-6"/>
    <Float64 name="state.yNeg.stack.v" valueReference="155" description="Piezo stack yNeg velocity" causality="local" variability="continuous" unit="m/s" nominal="0.001"/>
    <Float64 name="state.yNeg.line.y[0]" valueReference="156" description="Line yNeg, node 0 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.y[1]" valueReference="157" description="Line yNeg, node 1 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.y[2]" valueReference="158" description="Line yNeg, node 2 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.y[3]" valueReference="159" description="Line yNeg, node 3 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.y[4]" valueReference="160" description="Line yNeg, node 4 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.y[5]" valueReference="161" description="Line yNeg, node 5 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.y[6]" valueReference="162" description="Line yNeg, node 6 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.y[7]" valueReference="163" description="Line yNeg, node 7 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.y[8]" valueReference="164" description="Line yNeg, node 8 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.y[9]" valueReference="165" description="Line yNeg, node 9 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.y[10]" valueReference="166" description="Line yNeg, node 10 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yNeg.line.q[0]" valueReference="167" description="Line yNeg, branch 0 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yNeg.line.q[1]" valueReference="168" description="Line yNeg, branch 1 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yNeg.line.q[2]" valueReference="169" description="Line yNeg, branch 2 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yNeg.line.q[3]" valueReference="170" description="Line yNeg, branch 3 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yNeg.line.q[4]" valueReference="171" description="Line yNeg, branch 4 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yNeg.line.q[5]" valueReference="172" description="Line yNeg, branch 5 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yNeg.line.q[6]" valueReference="173" description="Line yNeg, branch 6 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yNeg.line.q[7]" valueReference="174" description="Line yNeg, branch 7 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yNeg.line.q[8]" valueReference="175" description="Line yNeg, branch 8 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yNeg.line.q[9]" valueReference="176" description="Line yNeg, branch 9 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yNeg.plug.x" valueReference="177" description="Plug yNeg displacement x_p from rest, positive out of its line" causality="local" variability="continuous" unit="m" nominal="1e-6"/>
    <Float64 name="state.yNeg.plug.v" valueReference="178" description="Plug yNeg velocity" causality="local" variability="continuous" unit="m/s" nominal="0.001"/>
    <Float64 name="state.y.bearing.x" valueReference="179" description="Bearing displacement along y from its centred rest position" causality="local" variability="continuous" unit="m" nominal="1e-6"/>
    <Float64 name="state.y.bearing.v" valueReference="180" description="Bearing velocity along y" causality="local" variability="continuous" unit="m/s" nominal="0.001"/>
    <Float64 name="state.yPos.plug.x" valueReference="181" description="Plug yPos displacement x_p from rest, positive out of its line" causality="local" variability="continuous" unit="m" nominal="1e-6"/>
    <Float64 name="state.yPos.plug.v" valueReference="182" description="Plug yPos velocity" causality="local" variability="continuous" unit="m/s" nominal="0.001"/>
    <Float64 name="state.yPos.line.y[0]" valueReference="183" description="Line yPos, node 0 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.y[1]" valueReference="184" description="Line yPos, node 1 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.y[2]" valueReference="185" description="Line yPos, node 2 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.y[3]" valueReference="186" description="Line yPos, node 3 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.y[4]" valueReference="187" description="Line yPos, node 4 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.y[5]" valueReference="188" description="Line yPos, node 5 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.y[6]" valueReference="189" description="Line yPos, node 6 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.y[7]" valueReference="190" description="Line yPos, node 7 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.y[8]" valueReference="191" description="Line yPos, node 8 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.y[9]" valueReference="192" description="Line yPos, node 9 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.y[10]" valueReference="193" description="Line yPos, node 10 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous" unit="Pa" nominal="1000000"/>
    <Float64 name="state.yPos.line.q[0]" valueReference="194" description="Line yPos, branch 0 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yPos.line.q[1]" valueReference="195" description="Line yPos, branch 1 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yPos.line.q[2]" valueReference="196" description="Line yPos, branch 2 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yPos.line.q[3]" valueReference="197" description="Line yPos, branch 3 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yPos.line.q[4]" valueReference="198" description="Line yPos, branch 4 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yPos.line.q[5]" valueReference="199" description="Line yPos, branch 5 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yPos.line.q[6]" valueReference="200" description="Line yPos, branch 6 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yPos.line.q[7]" valueReference="201" description="Line yPos, branch 7 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yPos.line.q[8]" valueReference="202" description="Line yPos, branch 8 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yPos.line.q[9]" valueReference="203" description="Line yPos, branch 9 from the stack: flow towards the bearing" causality="local" variability="continuous" unit="m3/s" nominal="1.5393804002589986e-7"/>
    <Float64 name="state.yPos.stack.x" valueReference="204" description="Piezo stack yPos displacement x_a from rest, positive into its line" causality="local" variability="continuous" unit="m" nominal="1e-6"/>
    <Float64 name="state.yPos.stack.v" valueReference="205" description="Piezo stack yPos velocity" causality="local" variability="continuous" unit="m/s" nominal="0.001"/>
    <Float64 name="state.y.controller.z" valueReference="206" description="Controller state z of axis y: the PIDs&apos; integral of x_b [m.s], the contact-force laws&apos; low-passed x_b [m] (docs/control.md)" causality="local" variability="continuous" nominal="1e-9"/>
    <Float64 name="state.y.controller.w" valueReference="207" description="Controller state w of axis y: the PIDs&apos; derivative filter of x_b [m], the contact-force laws&apos; filtered contact force [N] (docs/control.md)" causality="local" variability="continuous" nominal="1e-6"/>
    <Float64 name="der(state.xNeg.stack.x)" valueReference="2000" description="Time derivative of state.xNeg.stack.x" causality="local" variability="continuous" derivative="100" unit="m/s"/>
    <Float64 name="der(state.xNeg.stack.v)" valueReference="2001" description="Time derivative of state.xNeg.stack.v" causality="local" variability="continuous" derivative="101" unit="m/s2"/>
    <Float64 name="der(state.xNeg.line.y[0])" valueReference="2002" description="Time derivative of state.xNeg.line.y[0]" causality="local" variability="continuous" derivative="102" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.y[1])" valueReference="2003" description="Time derivative of state.xNeg.line.y[1]" causality="local" variability="continuous" derivative="103" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.y[2])" valueReference="2004" description="Time derivative of state.xNeg.line.y[2]" causality="local" variability="continuous" derivative="104" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.y[3])" valueReference="2005" description="Time derivative of state.xNeg.line.y[3]" causality="local" variability="continuous" derivative="105" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.y[4])" valueReference="2006" description="Time derivative of state.xNeg.line.y[4]" causality="local" variability="continuous" derivative="106" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.y[5])" valueReference="2007" description="Time derivative of state.xNeg.line.y[5]" causality="local" variability="continuous" derivative="107" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.y[6])" valueReference="2008" description="Time derivative of state.xNeg.line.y[6]" causality="local" variability="continuous" derivative="108" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.y[7])" valueReference="2009" description="Time derivative of state.xNeg.line.y[7]" causality="local" variability="continuous" derivative="109" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.y[8])" valueReference="2010" description="Time derivative of state.xNeg.line.y[8]" causality="local" variability="continuous" derivative="110" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.y[9])" valueReference="2011" description="Time derivative of state.xNeg.line.y[9]" causality="local" variability="continuous" derivative="111" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.y[10])" valueReference="2012" description="Time derivative of state.xNeg.line.y[10]" causality="local" variability="continuous" derivative="112" unit="Pa/s"/>
    <Float64 name="der(state.xNeg.line.q[0])" valueReference="2013" description="Time derivative of state.xNeg.line.q[0]" causality="local" variability="continuous" derivative="113" unit="m3/s2"/>
    <Float64 name="der(state.xNeg.line.q[1])" valueReference="2014" description="Time derivative of state.xNeg.line.q[1]" causality="local" variability="continuous" derivative="114" unit="m3/s2"/>
    <Float64 name="der(state.xNeg.line.q[2])" valueReference="2015" description="Time derivative of state.xNeg.line.q[2]" causality="local" variability="continuous" derivative="115" unit="m3/s2"/>
    <Float64 name="der(state.xNeg.line.q[3])" valueReference="2016" description="Time derivative of state.xNeg.line.q[3]" causality="local" variability="continuous" derivative="116" unit="m3/s2"/>
    <Float64 name="der(state.xNeg.line.q[4])" valueReference="2017" description="Time derivative of state.xNeg.line.q[4]" causality="local" variability="continuous" derivative="117" unit="m3/s2"/>
    <Float64 name="der(state.xNeg.line.q[5])" valueReference="2018" description="Time derivative of state.xNeg.line.q[5]" causality="local" variability="continuous" derivative="118" unit="m3/s2"/>
    <Float64 name="der(state.xNeg.line.q[6])" valueReference="2019" description="Time derivative of state.xNeg.line.q[6]" causality="local" variability="continuous" derivative="119" unit="m3/s2"/>
    <Float64 name="der(state.xNeg.line.q[7])" valueReference="2020" description="Time derivative of state.xNeg.line.q[7]" causality="local" variability="continuous" derivative="120" unit="m3/s2"/>
    <Float64 name="der(state.xNeg.line.q[8])" valueReference="2021" description="Time derivative of state.xNeg.line.q[8]" causality="local" variability="continuous" derivative="121" unit="m3/s2"/>
    <Float64 name="der(state.xNeg.line.q[9])" valueReference="2022" description="Time derivative of state.xNeg.line.q[9]" causality="local" variability="continuous" derivative="122" unit="m3/s2"/>
    <Float64 name="der(state.xNeg.plug.x)" valueReference="2023" description="Time derivative of state.xNeg.plug.x" causality="local" variability="continuous" derivative="123" unit="m/s"/>
    <Float64 name="der(state.xNeg.plug.v)" valueReference="2024" description="Time derivative of state.xNeg.plug.v" causality="local" variability="continuous" derivative="124" unit="m/s2"/>
    <Float64 name="der(state.x.bearing.x)" valueReference="2025" description="Time derivative of state.x.bearing.x" causality="local" variability="continuous" derivative="125" unit="m/s"/>
    <Float64 name="der(state.x.bearing.v)" valueReference="2026" description="Time derivative of state.x.bearing.v" causality="local" variability="continuous" derivative="126" unit="m/s2"/>
    <Float64 name="der(state.xPos.plug.x)" valueReference="2027" description="Time derivative of state.xPos.plug.x" causality="local" variability="continuous" derivative="127" unit="m/s"/>
    <Float64 name="der(state.xPos.plug.v)" valueReference="2028" description="Time derivative of state.xPos.plug.v" causality="local" variability="continuous" derivative="128" unit="m/s2"/>
    <Float64 name="der(state.xPos.line.y[0])" valueReference="2029" description="Time derivative of state.xPos.line.y[0]" causality="local" variability="continuous" derivative="129" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.y[1])" valueReference="2030" description="Time derivative of state.xPos.line.y[1]" causality="local" variability="continuous" derivative="130" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.y[2])" valueReference="2031" description="Time derivative of state.xPos.line.y[2]" causality="local" variability="continuous" derivative="131" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.y[3])" valueReference="2032" description="Time derivative of state.xPos.line.y[3]" causality="local" variability="continuous" derivative="132" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.y[4])" valueReference="2033" description="Time derivative of state.xPos.line.y[4]" causality="local" variability="continuous" derivative="133" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.y[5])" valueReference="2034" description="Time derivative of state.xPos.line.y[5]" causality="local" variability="continuous" derivative="134" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.y[6])" valueReference="2035" description="Time derivative of state.xPos.line.y[6]" causality="local" variability="continuous" derivative="135" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.y[7])" valueReference="2036" description="Time derivative of state.xPos.line.y[7]" causality="local" variability="continuous" derivative="136" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.y[8])" valueReference="2037" description="Time derivative of state.xPos.line.y[8]" causality="local" variability="continuous" derivative="137" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.y[9])" valueReference="2038" description="Time derivative of state.xPos.line.y[9]" causality="local" variability="continuous" derivative="138" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.y[10])" valueReference="2039" description="Time derivative of state.xPos.line.y[10]" causality="local" variability="continuous" derivative="139" unit="Pa/s"/>
    <Float64 name="der(state.xPos.line.q[0])" valueReference="2040" description="Time derivative of state.xPos.line.q[0]" causality="local" variability="continuous" derivative="140" unit="m3/s2"/>
    <Float64 name="der(state.xPos.line.q[1])" valueReference="2041" description="Time derivative of state.xPos.line.q[1]" causality="local" variability="continuous" derivative="141" unit="m3/s2"/>
    <Float64 name="der(state.xPos.line.q[2])" valueReference="2042" description="Time derivative of state.xPos.line.q[2]" causality="local" variability="continuous" derivative="142" unit="m3/s2"/>
    <Float64 name="der(state.xPos.line.q[3])" valueReference="2043" description="Time derivative of state.xPos.line.q[3]" causality="local" variability="continuous" derivative="143" unit="m3/s2"/>
    <Float64 name="der(state.xPos.line.q[4])" valueReference="2044" description="Time derivative of state.xPos.line.q[4]" causality="local" variability="continuous" derivative="144" unit="m3/s2"/>
    <Float64 name="der(state.xPos.line.q[5])" valueReference="2045" description="Time derivative of state.xPos.line.q[5]" causality="local" variability="continuous" derivative="145" unit="m3/s2"/>
    <Float64 name="der(state.xPos.line.q[6])" valueReference="2046" description="Time derivative of state.xPos.line.q[6]" causality="local" variability="continuous" derivative="146" unit="m3/s2"/>
    <Float64 name="der(state.xPos.line.q[7])" valueReference="2047" description="Time derivative of state.xPos.line.q[7]" causality="local" variability="continuous" derivative="147" unit="m3/s2"/>
    <Float64 name="der(state.xPos.line.q[8])" valueReference="2048" description="Time derivative of state.xPos.line.q[8]" causality="local" variability="continuous" derivative="148" unit="m3/s2"/>
    <Float64 name="der(state.xPos.line.q[9])" valueReference="2049" description="Time derivative of state.xPos.line.q[9]" causality="local" variability="continuous" derivative="149" unit="m3/s2"/>
    <Float64 name="der(state.xPos.stack.x)" valueReference="2050" description="Time derivative of state.xPos.stack.x" causality="local" variability="continuous" derivative="150" unit="m/s"/>
    <Float64 name="der(state.xPos.stack.v)" valueReference="2051" description="Time derivative of state.xPos.stack.v" causality="local" variability="continuous" derivative="151" unit="m/s2"/>
    <Float64 name="der(state.x.controller.z)" valueReference="2052" description="Time derivative of state.x.controller.z" causality="local" variability="continuous" derivative="152"/>
    <Float64 name="der(state.x.controller.w)" valueReference="2053" description="Time derivative of state.x.controller.w" causality="local" variability="continuous" derivative="153"/>
    <Float64 name="der(state.yNeg.stack.x)" valueReference="2054" description="Time derivative of state.yNeg.stack.x" causality="local" variability="continuous" derivative="154" unit="m/s"/>
    <Float64 name="der(state.yNeg.stack.v)" valueReference="2055" description="Time derivative of state.yNeg.stack.v" causality="local" variability="continuous" derivative="155" unit="m/s2"/>
    <Float64 name="der(state.yNeg.line.y[0])" valueReference="2056" description="Time derivative of state.yNeg.line.y[0]" causality="local" variability="continuous" derivative="156" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.y[1])" valueReference="2057" description="Time derivative of state.yNeg.line.y[1]" causality="local" variability="continuous" derivative="157" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.y[2])" valueReference="2058" description="Time derivative of state.yNeg.line.y[2]" causality="local" variability="continuous" derivative="158" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.y[3])" valueReference="2059" description="Time derivative of state.yNeg.line.y[3]" causality="local" variability="continuous" derivative="159" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.y[4])" valueReference="2060" description="Time derivative of state.yNeg.line.y[4]" causality="local" variability="continuous" derivative="160" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.y[5])" valueReference="2061" description="Time derivative of state.yNeg.line.y[5]" causality="local" variability="continuous" derivative="161" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.y[6])" valueReference="2062" description="Time derivative of state.yNeg.line.y[6]" causality="local" variability="continuous" derivative="162" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.y[7])" valueReference="2063" description="Time derivative of state.yNeg.line.y[7]" causality="local" variability="continuous" derivative="163" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.y[8])" valueReference="2064" description="Time derivative of state.yNeg.line.y[8]" causality="local" variability="continuous" derivative="164" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.y[9])" valueReference="2065" description="Time derivative of state.yNeg.line.y[9]" causality="local" variability="continuous" derivative="165" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.y[10])" valueReference="2066" description="Time derivative of state.yNeg.line.y[10]" causality="local" variability="continuous" derivative="166" unit="Pa/s"/>
    <Float64 name="der(state.yNeg.line.q[0])" valueReference="2067" description="Time derivative of state.yNeg.line.q[0]" causality="local" variability="continuous" derivative="167" unit="m3/s2"/>
    <Float64 name="der(state.yNeg.line.q[1])" valueReference="2068" description="Time derivative of state.yNeg.line.q[1]" causality="local" variability="continuous" derivative="168" unit="m3/s2"/>
    <Float64 name="der(state.yNeg.line.q[2])" valueReference="2069" description="Time derivative of state.yNeg.line.q[2]" causality="local" variability="continuous" derivative="169" unit="m3/s2"/>
    <Float64 name="der(state.yNeg.line.q[3])" valueReference="2070" description="Time derivative of state.yNeg.line.q[3]" causality="local" variability="continuous" derivative="170" unit="m3/s2"/>
    <Float64 name="der(state.yNeg.line.q[4])" valueReference="2071" description="Time derivative of state.yNeg.line.q[4]" causality="local" variability="continuous" derivative="171" unit="m3/s2"/>
    <Float64 name="der(state.yNeg.line.q[5])" valueReference="2072" description="Time derivative of state.yNeg.line.q[5]" causality="local" variability="continuous" derivative="172" unit="m3/s2"/>
    <Float64 name="der(state.yNeg.line.q[6])" valueReference="2073" description="Time derivative of state.yNeg.line.q[6]" causality="local" variability="continuous" derivative="173" unit="m3/s2"/>
    <Float64 name="der(state.yNeg.line.q[7])" valueReference="2074" description="Time derivative of state.yNeg.line.q[7]" causality="local" variability="continuous" derivative="174" unit="m3/s2"/>
    <Float64 name="der(state.yNeg.line.q[8])" valueReference="2075" description="Time derivative of state.yNeg.line.q[8]" causality="local" variability="continuous" derivative="175" unit="m3/s2"/>
    <Float64 name="der(state.yNeg.line.q[9])" valueReference="2076" description="Time derivative of state.yNeg.line.q[9]" causality="local" variability="continuous" derivative="176" unit="m3/s2"/>
    <Float64 name="der(state.yNeg.plug.x)" valueReference="2077" description="Time derivative of state.yNeg.plug.x" causality="local" variability="continuous" derivative="177" unit="m/s"/>
    <Float64 name="der(state.yNeg.plug.v)" valueReference="2078" description="Time derivative of state.yNeg.plug.v" causality="local" variability="continuous" derivative="178" unit="m/s2"/>
    <Float64 name="der(state.y.bearing.x)" valueReference="2079" description="Time derivative of state.y.bearing.x" causality="local" variability="continuous" derivative="179" unit="m/s"/>
    <Float64 name="der(state.y.bearing.v)" valueReference="2080" description="Time derivative of state.y.bearing.v" causality="local" variability="continuous" derivative="180" unit="m/s2"/>
    <Float64 name="der(state.yPos.plug.x)" valueReference="2081" description="Time derivative of state.yPos.plug.x" causality="local" variability="continuous" derivative="181" unit="m/s"/>
    <Float64 name="der(state.yPos.plug.v)" valueReference="2082" description="Time derivative of state.yPos.plug.v" causality="local" variability="continuous" derivative="182" unit="m/s2"/>
    <Float64 name="der(state.yPos.line.y[0])" valueReference="2083" description="Time derivative of state.yPos.line.y[0]" causality="local" variability="continuous" derivative="183" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.y[1])" valueReference="2084" description="Time derivative of state.yPos.line.y[1]" causality="local" variability="continuous" derivative="184" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.y[2])" valueReference="2085" description="Time derivative of state.yPos.line.y[2]" causality="local" variability="continuous" derivative="185" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.y[3])" valueReference="2086" description="Time derivative of state.yPos.line.y[3]" causality="local" variability="continuous" derivative="186" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.y[4])" valueReference="2087" description="Time derivative of state.yPos.line.y[4]" causality="local" variability="continuous" derivative="187" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.y[5])" valueReference="2088" description="Time derivative of state.yPos.line.y[5]" causality="local" variability="continuous" derivative="188" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.y[6])" valueReference="2089" description="Time derivative of state.yPos.line.y[6]" causality="local" variability="continuous" derivative="189" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.y[7])" valueReference="2090" description="Time derivative of state.yPos.line.y[7]" causality="local" variability="continuous" derivative="190" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.y[8])" valueReference="2091" description="Time derivative of state.yPos.line.y[8]" causality="local" variability="continuous" derivative="191" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.y[9])" valueReference="2092" description="Time derivative of state.yPos.line.y[9]" causality="local" variability="continuous" derivative="192" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.y[10])" valueReference="2093" description="Time derivative of state.yPos.line.y[10]" causality="local" variability="continuous" derivative="193" unit="Pa/s"/>
    <Float64 name="der(state.yPos.line.q[0])" valueReference="2094" description="Time derivative of state.yPos.line.q[0]" causality="local" variability="continuous" derivative="194" unit="m3/s2"/>
    <Float64 name="der(state.yPos.line.q[1])" valueReference="2095" description="Time derivative of state.yPos.line.q[1]" causality="local" variability="continuous" derivative="195" unit="m3/s2"/>
    <Float64 name="der(state.yPos.line.q[2])" valueReference="2096" description="Time derivative of state.yPos.line.q[2]" causality="local" variability="continuous" derivative="196" unit="m3/s2"/>
    <Float64 name="der(state.yPos.line.q[3])" valueReference="2097" description="Time derivative of state.yPos.line.q[3]" causality="local" variability="continuous" derivative="197" unit="m3/s2"/>
    <Float64 name="der(state.yPos.line.q[4])" valueReference="2098" description="Time derivative of state.yPos.line.q[4]" causality="local" variability="continuous" derivative="198" unit="m3/s2"/>
    <Float64 name="der(state.yPos.line.q[5])" valueReference="2099" description="Time derivative of state.yPos.line.q[5]" causality="local" variability="continuous" derivative="199" unit="m3/s2"/>
    <Float64 name="der(state.yPos.line.q[6])" valueReference="2100" description="Time derivative of state.yPos.line.q[6]" causality="local" variability="continuous" derivative="200" unit="m3/s2"/>
    <Float64 name="der(state.yPos.line.q[7])" valueReference="2101" description="Time derivative of state.yPos.line.q[7]" causality="local" variability="continuous" derivative="201" unit="m3/s2"/>
    <Float64 name="der(state.yPos.line.q[8])" valueReference="2102" description="Time derivative of state.yPos.line.q[8]" causality="local" variability="continuous" derivative="202" unit="m3/s2"/>
    <Float64 name="der(state.yPos.line.q[9])" valueReference="2103" description="Time derivative of state.yPos.line.q[9]" causality="local" variability="continuous" derivative="203" unit="m3/s2"/>
    <Float64 name="der(state.yPos.stack.x)" valueReference="2104" description="Time derivative of state.yPos.stack.x" causality="local" variability="continuous" derivative="204" unit="m/s"/>
    <Float64 name="der(state.yPos.stack.v)" valueReference="2105" description="Time derivative of state.yPos.stack.v" causality="local" variability="continuous" derivative="205" unit="m/s2"/>
    <Float64 name="der(state.y.controller.z)" valueReference="2106" description="Time derivative of state.y.controller.z" causality="local" variability="continuous" derivative="206"/>
    <Float64 name="der(state.y.controller.w)" valueReference="2107" description="Time derivative of state.y.controller.w" causality="local" variability="continuous" derivative="207"/>
    <Float64 name="indicator.xNeg.contact" valueReference="3000" description="Contact force of plug xNeg, N_0 + k_c delta [N]: lifted off below 0" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.contact" valueReference="3001" description="Contact force of plug xPos, N_0 + k_c delta [N]: lifted off below 0" causality="local" variability="continuous"/>
    <Float64 name="indicator.x.saturation.upper" valueReference="3002" description="u_lin - U of axis x [N]: saturated at +U above 0 (1 with the controller off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.x.saturation.lower" valueReference="3003" description="u_lin + U of axis x [N]: saturated at -U below 0 (1 with the controller off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.x.endStop.upper" valueReference="3004" description="x_b - s_h of axis x [m]: on the end stop above 0 (1 without end stop)" causality="local" variability="continuous"/>
    <Float64 name="indicator.x.endStop.lower" valueReference="3005" description="x_b + s_h of axis x [m]: on the end stop below 0 (1 without end stop)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[0]" valueReference="3006" description="Line xNeg, node 0: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[1]" valueReference="3007" description="Line xNeg, node 1: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[2]" valueReference="3008" description="Line xNeg, node 2: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[3]" valueReference="3009" description="Line xNeg, node 3: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[4]" valueReference="3010" description="Line xNeg, node 4: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[5]" valueReference="3011" description="Line xNeg, node 5: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[6]" valueReference="3012" description="Line xNeg, node 6: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[7]" valueReference="3013" description="Line xNeg, node 7: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[8]" valueReference="3014" description="Line xNeg, node 8: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[9]" valueReference="3015" description="Line xNeg, node 9: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.line.cavity[10]" valueReference="3016" description="Line xNeg, node 10: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[0]" valueReference="3017" description="Line xPos, node 0: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[1]" valueReference="3018" description="Line xPos, node 1: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[2]" valueReference="3019" description="Line xPos, node 2: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[3]" valueReference="3020" description="Line xPos, node 3: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[4]" valueReference="3021" description="Line xPos, node 4: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[5]" valueReference="3022" description="Line xPos, node 5: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[6]" valueReference="3023" description="Line xPos, node 6: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[7]" valueReference="3024" description="Line xPos, node 7: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[8]" valueReference="3025" description="Line xPos, node 8: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[9]" valueReference="3026" description="Line xPos, node 9: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.line.cavity[10]" valueReference="3027" description="Line xPos, node 10: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.play.upper" valueReference="3028" description="Play operator of stack xNeg: v_in - y - r [V] while its output y holds (dragged up above 0), dv_in/dt [V/s] while dragged up (released below 0), 1 while dragged down or with piezo.hysteresis off" causality="local" variability="continuous"/>
    <Float64 name="indicator.xNeg.play.lower" valueReference="3029" description="Play operator of stack xNeg: v_in - y + r [V] while its output y holds (dragged down below 0), dv_in/dt [V/s] while dragged down (released above 0), 1 while dragged up or with piezo.hysteresis off" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.play.upper" valueReference="3030" description="Play operator of stack xPos: v_in - y - r [V] while its output y holds (dragged up above 0), dv_in/dt [V/s] while dragged up (released below 0), 1 while dragged down or with piezo.hysteresis off" causality="local" variability="continuous"/>
    <Float64 name="indicator.xPos.play.lower" valueReference="3031" description="Play operator of stack xPos: v_in - y + r [V] while its output y holds (dragged down below 0), dv_in/dt [V/s] while dragged down (released above 0), 1 while dragged up or with piezo.hysteresis off" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.contact" valueReference="3032" description="Contact force of plug yNeg, N_0 + k_c delta [N]: lifted off below 0" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.contact" valueReference="3033" description="Contact force of plug yPos, N_0 + k_c delta [N]: lifted off below 0" causality="local" variability="continuous"/>
    <Float64 name="indicator.y.saturation.upper" valueReference="3034" description="u_lin - U of axis y [N]: saturated at +U above 0 (1 with the controller off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.y.saturation.lower" valueReference="3035" description="u_lin + U of axis y [N]: saturated at -U below 0 (1 with the controller off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.y.endStop.upper" valueReference="3036" description="x_b - s_h of axis y [m]: on the end stop above 0 (1 without end stop)" causality="local" variability="continuous"/>
    <Float64 name="indicator.y.endStop.lower" valueReference="3037" description="x_b + s_h of axis y [m]: on the end stop below 0 (1 without end stop)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[0]" valueReference="3038" description="Line yNeg, node 0: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[1]" valueReference="3039" description="Line yNeg, node 1: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[2]" valueReference="3040" description="Line yNeg, node 2: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[3]" valueReference="3041" description="Line yNeg, node 3: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[4]" valueReference="3042" description="Line yNeg, node 4: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[5]" valueReference="3043" description="Line yNeg, node 5: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[6]" valueReference="3044" description="Line yNeg, node 6: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[7]" valueReference="3045" description="Line yNeg, node 7: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[8]" valueReference="3046" description="Line yNeg, node 8: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[9]" valueReference="3047" description="Line yNeg, node 9: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.line.cavity[10]" valueReference="3048" description="Line yNeg, node 10: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[0]" valueReference="3049" description="Line yPos, node 0: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[1]" valueReference="3050" description="Line yPos, node 1: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[2]" valueReference="3051" description="Line yPos, node 2: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[3]" valueReference="3052" description="Line yPos, node 3: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[4]" valueReference="3053" description="Line yPos, node 4: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[5]" valueReference="3054" description="Line yPos, node 5: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[6]" valueReference="3055" description="Line yPos, node 6: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[7]" valueReference="3056" description="Line yPos, node 7: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[8]" valueReference="3057" description="Line yPos, node 8: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[9]" valueReference="3058" description="Line yPos, node 9: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.line.cavity[10]" valueReference="3059" description="Line yPos, node 10: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.play.upper" valueReference="3060" description="Play operator of stack yNeg: v_in - y - r [V] while its output y holds (dragged up above 0), dv_in/dt [V/s] while dragged up (released below 0), 1 while dragged down or with piezo.hysteresis off" causality="local" variability="continuous"/>
    <Float64 name="indicator.yNeg.play.lower" valueReference="3061" description="Play operator of stack yNeg: v_in - y + r [V] while its output y holds (dragged down below 0), dv_in/dt [V/s] while dragged down (released above 0), 1 while dragged up or with piezo.hysteresis off" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.play.upper" valueReference="3062" description="Play operator of stack yPos: v_in - y - r [V] while its output y holds (dragged up above 0), dv_in/dt [V/s] while dragged up (released below 0), 1 while dragged down or with piezo.hysteresis off" causality="local" variability="continuous"/>
    <Float64 name="indicator.yPos.play.lower" valueReference="3063" description="Play operator of stack yPos: v_in - y + r [V] while its output y holds (dragged down below 0), dv_in/dt [V/s] while dragged down (released above 0), 1 while dragged up or with piezo.hysteresis off" causality="local" variability="continuous"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="7" dependencies="125"/>
    <Output valueReference="8" dependencies="179"/>
    <Output valueReference="9" dependencies="126"/>
    <Output valueReference="10" dependencies="180"/>
    <Output valueReference="11" dependencies="100"/>
    <Output valueReference="12" dependencies="125 126 152 153"/>
    <Output valueReference="13" dependencies="150"/>
    <Output valueReference="14" dependencies="125 126 152 153"/>
    <Output valueReference="15" dependencies="154"/>
    <Output valueReference="16" dependencies="179 180 206 207"/>
    <Output valueReference="17" dependencies="204"/>
    <Output valueReference="18" dependencies="179 180 206 207"/>
    <Output valueReference="19" dependencies="125 126 152 153"/>
    <Output valueReference="20" dependencies="179 180 206 207"/>
    <Output valueReference="75" dependencies=""/>
    <Output valueReference="76" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153"/>
    <Output valueReference="77" dependencies="154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207"/>
    <Output valueReference="78" dependencies="100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153"/>
    <Output valueReference="79" dependencies="154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207"/>
    <Output valueReference="80" dependencies=""/>
    <Output valueReference="81" dependencies=""/>
    <Output valueReference="82" dependencies=""/>
    <Output valueReference="83" dependencies=""/>
    <Output valueReference="91" dependencies="125"/>
    <Output valueReference="92" dependencies="179"/>
    <Output valueReference="93" dependencies="100"/>
    <Output valueReference="94" dependencies="150"/>
    <Output valueReference="95" dependencies="154"/>
    <Output valueReference="96" dependencies="204"/>
    <ContinuousStateDerivative valueReference="2000" dependencies="101" dependenciesKind="discrete"/>
    <ContinuousStateDerivative valueReference="2001" dependencies="3 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124 125 126 152 153" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2002" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2003" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2004" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2005" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2006" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2007" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2008" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2009" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2010" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2011" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2012" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2013" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2014" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2015" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2016" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2017" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2018" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2019" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2020" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2021" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2022" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 124" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2023" dependencies="124" dependenciesKind="discrete"/>
    <ContinuousStateDerivative valueReference="2024" dependencies="101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2025" dependencies="126" dependenciesKind="discrete"/>
    <ContinuousStateDerivative valueReference="2026" dependencies="1 123 125 126 127" dependenciesKind="discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2027" dependencies="128" dependenciesKind="discrete"/>
    <ContinuousStateDerivative valueReference="2028" dependencies="125 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2029" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2030" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2031" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2032" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2033" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2034" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2035" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2036" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2037" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2038" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2039" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2040" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2041" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2042" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2043" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2044" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2045" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2046" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2047" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2048" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2049" dependencies="128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 151" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2050" dependencies="151" dependenciesKind="discrete"/>
    <ContinuousStateDerivative valueReference="2051" dependencies="4 125 126 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2052" dependencies="125 152" dependenciesKind="discrete discrete"/>
    <ContinuousStateDerivative valueReference="2053" dependencies="1 125 126 153" dependenciesKind="discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2054" dependencies="155" dependenciesKind="discrete"/>
    <ContinuousStateDerivative valueReference="2055" dependencies="5 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178 179 180 206 207" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2056" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2057" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2058" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2059" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2060" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2061" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2062" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2063" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2064" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2065" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2066" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2067" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2068" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2069" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2070" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2071" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2072" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2073" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2074" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2075" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2076" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 178" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2077" dependencies="178" dependenciesKind="discrete"/>
    <ContinuousStateDerivative valueReference="2078" dependencies="155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2079" dependencies="180" dependenciesKind="discrete"/>
    <ContinuousStateDerivative valueReference="2080" dependencies="2 177 179 180 181" dependenciesKind="discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2081" dependencies="182" dependenciesKind="discrete"/>
    <ContinuousStateDerivative valueReference="2082" dependencies="179 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2083" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2084" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2085" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2086" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2087" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2088" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2089" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2090" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2091" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2092" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2093" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2094" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2095" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2096" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2097" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2098" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2099" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2100" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2101" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2102" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2103" dependencies="182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 205" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2104" dependencies="205" dependenciesKind="discrete"/>
    <ContinuousStateDerivative valueReference="2105" dependencies="6 179 180 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200 201 202 203 204 205 206 207" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
    <ContinuousStateDerivative valueReference="2106" dependencies="179 206" dependenciesKind="discrete discrete"/>
    <ContinuousStateDerivative valueReference="2107" dependencies="2 179 180 207" dependenciesKind="discrete discrete discrete discrete"/>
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
    <InitialUnknown valueReference="75"/>
    <InitialUnknown valueReference="76"/>
    <InitialUnknown valueReference="77"/>
    <InitialUnknown valueReference="78"/>
    <InitialUnknown valueReference="79"/>
    <InitialUnknown valueReference="80"/>
    <InitialUnknown valueReference="81"/>
    <InitialUnknown valueReference="82"/>
    <InitialUnknown valueReference="83"/>
    <InitialUnknown valueReference="91"/>
    <InitialUnknown valueReference="92"/>
    <InitialUnknown valueReference="93"/>
    <InitialUnknown valueReference="94"/>
    <InitialUnknown valueReference="95"/>
    <InitialUnknown valueReference="96"/>
    <InitialUnknown valueReference="100"/>
    <InitialUnknown valueReference="101"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="107"/>
    <InitialUnknown valueReference="108"/>
    <InitialUnknown valueReference="109"/>
    <InitialUnknown valueReference="110"/>
    <InitialUnknown valueReference="111"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="117"/>
    <InitialUnknown valueReference="118"/>
    <InitialUnknown valueReference="119"/>
    <InitialUnknown valueReference="120"/>
    <InitialUnknown valueReference="121"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="127"/>
    <InitialUnknown valueReference="128"/>
    <InitialUnknown valueReference="129"/>
    <InitialUnknown valueReference="130"/>
    <InitialUnknown valueReference="131"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="137"/>
    <InitialUnknown valueReference="138"/>
    <InitialUnknown valueReference="139"/>
    <InitialUnknown valueReference="140"/>
    <InitialUnknown valueReference="141"/>
    <InitialUnknown valueReference="142"/>
    <InitialUnknown valueReference="143"/>
    <InitialUnknown valueReference="144"/>
    <InitialUnknown valueReference="145"/>
    <InitialUnknown valueReference="146"/>
    <InitialUnknown valueReference="147"/>
    <InitialUnknown valueReference="148"/>
    <InitialUnknown valueReference="149"/>
    <InitialUnknown valueReference="150"/>
    <InitialUnknown valueReference="151"/>
    <InitialUnknown valueReference="152"/>
    <InitialUnknown valueReference="153"/>
    <InitialUnknown valueReference="154"/>
    <InitialUnknown valueReference="155"/>
    <InitialUnknown valueReference="156"/>
    <InitialUnknown valueReference="157"/>
    <InitialUnknown valueReference="158"/>
    <InitialUnknown valueReference="159"/>
    <InitialUnknown valueReference="160"/>
    <InitialUnknown valueReference="161"/>
    <InitialUnknown valueReference="162"/>
    <InitialUnknown valueReference="163"/>
    <InitialUnknown valueReference="164"/>
    <InitialUnknown valueReference="165"/>
    <InitialUnknown valueReference="166"/>
    <InitialUnknown valueReference="167"/>
    <InitialUnknown valueReference="168"/>
    <InitialUnknown valueReference="169"/>
    <InitialUnknown valueReference="170"/>
    <InitialUnknown valueReference="171"/>
    <InitialUnknown valueReference="172"/>
    <InitialUnknown valueReference="173"/>
    <InitialUnknown valueReference="174"/>
    <InitialUnknown valueReference="175"/>
    <InitialUnknown valueReference="176"/>
    <InitialUnknown valueReference="177"/>
    <InitialUnknown valueReference="178"/>
    <InitialUnknown valueReference="179"/>
    <InitialUnknown valueReference="180"/>
    <InitialUnknown valueReference="181"/>
    <InitialUnknown valueReference="182"/>
    <InitialUnknown valueReference="183"/>
    <InitialUnknown valueReference="184"/>
    <InitialUnknown valueReference="185"/>
    <InitialUnknown valueReference="186"/>
    <InitialUnknown valueReference="187"/>
    <InitialUnknown valueReference="188"/>
    <InitialUnknown valueReference="189"/>
    <InitialUnknown valueReference="190"/>
    <InitialUnknown valueReference="191"/>
    <InitialUnknown valueReference="192"/>
    <InitialUnknown valueReference="193"/>
    <InitialUnknown valueReference="194"/>
    <InitialUnknown valueReference="195"/>
    <InitialUnknown valueReference="196"/>
    <InitialUnknown valueReference="197"/>
    <InitialUnknown valueReference="198"/>
    <InitialUnknown valueReference="199"/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="203"/>
    <InitialUnknown valueReference="204"/>
    <InitialUnknown valueReference="205"/>
    <InitialUnknown valueReference="206"/>
    <InitialUnknown valueReference="207"/>
    <InitialUnknown valueReference="2000"/>
    <InitialUnknown valueReference="2001"/>
    <InitialUnknown valueReference="2002"/>
    <InitialUnknown valueReference="2003"/>
    <InitialUnknown valueReference="2004"/>
    <InitialUnknown valueReference="2005"/>
    <InitialUnknown valueReference="2006"/>
    <InitialUnknown valueReference="2007"/>
    <InitialUnknown valueReference="2008"/>
    <InitialUnknown valueReference="2009"/>
    <InitialUnknown valueReference="2010"/>
    <InitialUnknown valueReference="2011"/>
    <InitialUnknown valueReference="2012"/>
    <InitialUnknown valueReference="2013"/>
    <InitialUnknown valueReference="2014"/>
    <InitialUnknown valueReference="2015"/>
    <InitialUnknown valueReference="2016"/>
    <InitialUnknown valueReference="2017"/>
    <InitialUnknown valueReference="2018"/>
    <InitialUnknown valueReference="2019"/>
    <InitialUnknown valueReference="2020"/>
    <InitialUnknown valueReference="2021"/>
    <InitialUnknown valueReference="2022"/>
    <InitialUnknown valueReference="2023"/>
    <InitialUnknown valueReference="2024"/>
    <InitialUnknown valueReference="2025"/>
    <InitialUnknown valueReference="2026"/>
    <InitialUnknown valueReference="2027"/>
    <InitialUnknown valueReference="2028"/>
    <InitialUnknown valueReference="2029"/>
    <InitialUnknown valueReference="2030"/>
    <InitialUnknown valueReference="2031"/>
    <InitialUnknown valueReference="2032"/>
    <InitialUnknown valueReference="2033"/>
    <InitialUnknown valueReference="2034"/>
    <InitialUnknown valueReference="2035"/>
    <InitialUnknown valueReference="2036"/>
    <InitialUnknown valueReference="2037"/>
    <InitialUnknown valueReference="2038"/>
    <InitialUnknown valueReference="2039"/>
    <InitialUnknown valueReference="2040"/>
    <InitialUnknown valueReference="2041"/>
    <InitialUnknown valueReference="2042"/>
    <InitialUnknown valueReference="2043"/>
    <InitialUnknown valueReference="2044"/>
    <InitialUnknown valueReference="2045"/>
    <InitialUnknown valueReference="2046"/>
    <InitialUnknown valueReference="2047"/>
    <InitialUnknown valueReference="2048"/>
    <InitialUnknown valueReference="2049"/>
    <InitialUnknown valueReference="2050"/>
    <InitialUnknown valueReference="2051"/>
    <InitialUnknown valueReference="2052"/>
    <InitialUnknown valueReference="2053"/>
    <InitialUnknown valueReference="2054"/>
    <InitialUnknown valueReference="2055"/>
    <InitialUnknown valueReference="2056"/>
    <InitialUnknown valueReference="2057"/>
    <InitialUnknown valueReference="2058"/>
    <InitialUnknown valueReference="2059"/>
    <InitialUnknown valueReference="2060"/>
    <InitialUnknown valueReference="2061"/>
    <InitialUnknown valueReference="2062"/>
    <InitialUnknown valueReference="2063"/>
    <InitialUnknown valueReference="2064"/>
    <InitialUnknown valueReference="2065"/>
    <InitialUnknown valueReference="2066"/>
    <InitialUnknown valueReference="2067"/>
    <InitialUnknown valueReference="2068"/>
    <InitialUnknown valueReference="2069"/>
    <InitialUnknown valueReference="2070"/>
    <InitialUnknown valueReference="2071"/>
    <InitialUnknown valueReference="2072"/>
    <InitialUnknown valueReference="2073"/>
    <InitialUnknown valueReference="2074"/>
    <InitialUnknown valueReference="2075"/>
    <InitialUnknown valueReference="2076"/>
    <InitialUnknown valueReference="2077"/>
    <InitialUnknown valueReference="2078"/>
    <InitialUnknown valueReference="2079"/>
    <InitialUnknown valueReference="2080"/>
    <InitialUnknown valueReference="2081"/>
    <InitialUnknown valueReference="2082"/>
    <InitialUnknown valueReference="2083"/>
    <InitialUnknown valueReference="2084"/>
    <InitialUnknown valueReference="2085"/>
    <InitialUnknown valueReference="2086"/>
    <InitialUnknown valueReference="2087"/>
    <InitialUnknown valueReference="2088"/>
    <InitialUnknown valueReference="2089"/>
    <InitialUnknown valueReference="2090"/>
    <InitialUnknown valueReference="2091"/>
    <InitialUnknown valueReference="2092"/>
    <InitialUnknown valueReference="2093"/>
    <InitialUnknown valueReference="2094"/>
    <InitialUnknown valueReference="2095"/>
    <InitialUnknown valueReference="2096"/>
    <InitialUnknown valueReference="2097"/>
    <InitialUnknown valueReference="2098"/>
    <InitialUnknown valueReference="2099"/>
    <InitialUnknown valueReference="2100"/>
    <InitialUnknown valueReference="2101"/>
    <InitialUnknown valueReference="2102"/>
    <InitialUnknown valueReference="2103"/>
    <InitialUnknown valueReference="2104"/>
    <InitialUnknown valueReference="2105"/>
    <InitialUnknown valueReference="2106"/>
    <InitialUnknown valueReference="2107"/>
    <EventIndicator valueReference="3000"/>
    <EventIndicator valueReference="3001"/>
    <EventIndicator valueReference="3002"/>
    <EventIndicator valueReference="3003"/>
    <EventIndicator valueReference="3004"/>
    <EventIndicator valueReference="3005"/>
    <EventIndicator valueReference="3006"/>
    <EventIndicator valueReference="3007"/>
    <EventIndicator valueReference="3008"/>
    <EventIndicator valueReference="3009"/>
    <EventIndicator valueReference="3010"/>
    <EventIndicator valueReference="3011"/>
    <EventIndicator valueReference="3012"/>
    <EventIndicator valueReference="3013"/>
    <EventIndicator valueReference="3014"/>
    <EventIndicator valueReference="3015"/>
    <EventIndicator valueReference="3016"/>
    <EventIndicator valueReference="3017"/>
    <EventIndicator valueReference="3018"/>
    <EventIndicator valueReference="3019"/>
    <EventIndicator valueReference="3020"/>
    <EventIndicator valueReference="3021"/>
    <EventIndicator valueReference="3022"/>
    <EventIndicator valueReference="3023"/>
    <EventIndicator valueReference="3024"/>
    <EventIndicator valueReference="3025"/>
    <EventIndicator valueReference="3026"/>
    <EventIndicator valueReference="3027"/>
    <EventIndicator valueReference="3028"/>
    <EventIndicator valueReference="3029"/>
    <EventIndicator valueReference="3030"/>
    <EventIndicator valueReference="3031"/>
    <EventIndicator valueReference="3032"/>
    <EventIndicator valueReference="3033"/>
    <EventIndicator valueReference="3034"/>
    <EventIndicator valueReference="3035"/>
    <EventIndicator valueReference="3036"/>
    <EventIndicator valueReference="3037"/>
    <EventIndicator valueReference="3038"/>
    <EventIndicator valueReference="3039"/>
    <EventIndicator valueReference="3040"/>
    <EventIndicator valueReference="3041"/>
    <EventIndicator valueReference="3042"/>
    <EventIndicator valueReference="3043"/>
    <EventIndicator valueReference="3044"/>
    <EventIndicator valueReference="3045"/>
    <EventIndicator valueReference="3046"/>
    <EventIndicator valueReference="3047"/>
    <EventIndicator valueReference="3048"/>
    <EventIndicator valueReference="3049"/>
    <EventIndicator valueReference="3050"/>
    <EventIndicator valueReference="3051"/>
    <EventIndicator valueReference="3052"/>
    <EventIndicator valueReference="3053"/>
    <EventIndicator valueReference="3054"/>
    <EventIndicator valueReference="3055"/>
    <EventIndicator valueReference="3056"/>
    <EventIndicator valueReference="3057"/>
    <EventIndicator valueReference="3058"/>
    <EventIndicator valueReference="3059"/>
    <EventIndicator valueReference="3060"/>
    <EventIndicator valueReference="3061"/>
    <EventIndicator valueReference="3062"/>
    <EventIndicator valueReference="3063"/>
  </ModelStructure>
</fmiModelDescription>
