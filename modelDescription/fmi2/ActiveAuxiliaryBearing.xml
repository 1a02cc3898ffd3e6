<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="ActiveAuxiliaryBearing" guid="{9c91bd4e-c023-37e7-8297-72d422b1ac5b}" description="Piezo-hydraulic active auxiliary bearing: four compression-only piezo stacks drive a rolling-element auxiliary bearing through closed hydraulic lines, with local control of the bearing (the paper&apos;s PID, a re-tuned PID, a contact-force reducing admittance law or a whirl-breaking law)" author="aab developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="aab-fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="64">
  <ModelExchange modelIdentifier="ActiveAuxiliaryBearing" completedIntegratorStepNotNeeded="true" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="ActiveAuxiliaryBearing" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <SimpleType name="ControllerType">
      <Enumeration>
        <Item name="paperPid" value="1" description="The paper&apos;s PID, eq. (18), gains pid.kp, pid.ki, pid.kd, pid.cutoff"/>
        <Item name="retunedPid" value="2" description="PID re-tuned on the identified plant (gain margin &gt;= 6 dB, phase margin &gt;= 45 deg on +-30 % plants), gains control.retuned.*"/>
        <Item name="admittance" value="3" description="Contact-force reducing law: the bearing yields under the contact force within the voltage limits and recentres, control.admittance.*"/>
        <Item name="whirlBreaking" value="4" description="Whirl-breaking law: contact-force yield plus active damping of the bearing motion, control.whirl.*"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Calls and events: mode changes, steps refused or retried"/>
    <Category name="logStatusWarning" description="Messages of calls that return Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return Discard"/>
    <Category name="logStatusError" description="Messages of calls that return Error"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.01" tolerance="1e-6" stepSize="1e-5"/>
  <ModelVariables>
    <ScalarVariable name="contactForce.x" valueReference="1" description="Force the rotor exerts on the auxiliary bearing, x" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="contactForce.y" valueReference="2" description="Force the rotor exerts on the auxiliary bearing, y (up)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="actuatorDisturbance.xNeg" valueReference="3" description="External force on piezo stack xNeg (the paper&apos;s impulse at the actuator), positive into its line" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="actuatorDisturbance.xPos" valueReference="4" description="External force on piezo stack xPos (the paper&apos;s impulse at the actuator), positive into its line" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="actuatorDisturbance.yNeg" valueReference="5" description="External force on piezo stack yNeg (the paper&apos;s impulse at the actuator), positive into its line" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="actuatorDisturbance.yPos" valueReference="6" description="External force on piezo stack yPos (the paper&apos;s impulse at the actuator), positive into its line" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="displacement.x" valueReference="7" description="Auxiliary bearing displacement from its centred rest position, x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="displacement.y" valueReference="8" description="Auxiliary bearing displacement from its centred rest position, y (up)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="velocity.x" valueReference="9" description="Auxiliary bearing velocity, x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="velocity.y" valueReference="10" description="Auxiliary bearing velocity, y (up)" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.xNeg.displacement" valueReference="11" description="Piezo stack xNeg displacement x_a, positive into its hydraulic line" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.xNeg.voltage" valueReference="12" description="Voltage v_in applied to piezo stack xNeg, within [0, v_max]" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.xPos.displacement" valueReference="13" description="Piezo stack xPos displacement x_a, positive into its hydraulic line" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.xPos.voltage" valueReference="14" description="Voltage v_in applied to piezo stack xPos, within [0, v_max]" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.yNeg.displacement" valueReference="15" description="Piezo stack yNeg displacement x_a, positive into its hydraulic line" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.yNeg.voltage" valueReference="16" description="Voltage v_in applied to piezo stack yNeg, within [0, v_max]" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.yPos.displacement" valueReference="17" description="Piezo stack yPos displacement x_a, positive into its hydraulic line" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="actuator.yPos.voltage" valueReference="18" description="Voltage v_in applied to piezo stack yPos, within [0, v_max]" causality="output" variability="continuous">
      <Real unit="V"/>
    </ScalarVariable>
    <ScalarVariable name="controlForce.x" valueReference="19" description="Control signal u_c of the selected controller (eq. (18) for the PIDs), x" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="controlForce.y" valueReference="20" description="Control signal u_c of the selected controller (eq. (18) for the PIDs), y" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="pid.enabled" valueReference="21" description="Control on: the law selected by the parameter controller acts, whichever it is, not only the PID (the name is kept from when the PID was the only law); off holds both voltages of each axis at v_max/2, the passive bearing" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="piezo.hysteresis" valueReference="22" description="Rate-independent hysteresis v_c(q) of eq. (6) on (off by default)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="line.segments" valueReference="23" description="Lumped segments per pipe section of the time-domain line model (resolution)" causality="parameter" variability="fixed">
      <Integer min="1" max="64" start="4"/>
    </ScalarVariable>
    <ScalarVariable name="seal.stiffness" valueReference="24" description="combined seal stiffness k_s, Table 2" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1" max="10000000000" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="seal.damping" valueReference="25" description="combined seal damping c_s, Table 2" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="1000000" start="500"/>
    </ScalarVariable>
    <ScalarVariable name="seal.preload" valueReference="26" description="static plug/bearing contact force N_0 at rest (preload)" causality="parameter" variability="fixed">
      <Real unit="N" min="0" max="1000000" start="5000"/>
    </ScalarVariable>
    <ScalarVariable name="isolator.stiffness" valueReference="27" description="isolator stiffness k_i, Table 2" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="10000000000" start="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="isolator.damping" valueReference="28" description="isolator damping c_i, Table 2" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="piezo.mass" valueReference="29" description="piezo stack mass m_a, Table 2" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.0001" max="100" start="0.275"/>
    </ScalarVariable>
    <ScalarVariable name="piezo.stiffness" valueReference="30" description="piezo stack stiffness k_a, Table 2" causality="parameter" variability="fixed">
      <Real unit="N/m" min="1000" max="100000000000" start="100000000"/>
    </ScalarVariable>
    <ScalarVariable name="piezo.damping" valueReference="31" description="piezo stack damping c_a, Table 2" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="1000000" start="324"/>
    </ScalarVariable>
    <ScalarVariable name="piezo.transformRatio" valueReference="32" description="electromechanical transform ratio T, eq. (6)" causality="parameter" variability="fixed">
      <Real unit="N/V" min="0.001" max="10000" start="10"/>
    </ScalarVariable>
    <ScalarVariable name="piezo.maxVoltage" valueReference="33" description="maximum control voltage v_max, eq. (19)" causality="parameter" variability="fixed">
      <Real unit="V" min="1" max="10000" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="piezo.hysteresisWidth" valueReference="34" description="half-width r of the play hysteresis operator" causality="parameter" variability="fixed">
      <Real unit="V" min="0" max="10000" start="75"/>
    </ScalarVariable>
    <ScalarVariable name="plug.mass" valueReference="35" description="plug mass m_p, Table 2" causality="parameter" variability="fixed">
      <Real unit="kg" min="1e-5" max="10" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="plug.contactStiffness" valueReference="36" description="plug/bearing contact stiffness k_c" causality="parameter" variability="fixed">
      <Real unit="N/m" min="100000" max="1000000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="bearing.mass" valueReference="37" description="auxiliary bearing mass m_b" causality="parameter" variability="fixed">
      <Real unit="kg" min="0.001" max="100" start="0.18"/>
    </ScalarVariable>
    <ScalarVariable name="line.actuatorChamber.length" valueReference="38" description="actuator chamber length l(a), Table 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="1" start="0.009"/>
    </ScalarVariable>
    <ScalarVariable name="line.actuatorChamber.diameter" valueReference="39" description="actuator chamber diameter, Table 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="0.5" start="0.014"/>
    </ScalarVariable>
    <ScalarVariable name="line.bearingChamber.length" valueReference="40" description="bearing chamber length l(b), Table 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="1" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="line.bearingChamber.diameter" valueReference="41" description="bearing chamber diameter, Table 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="0.5" start="0.014"/>
    </ScalarVariable>
    <ScalarVariable name="line.internal.length" valueReference="42" description="internal pipe length l(i), Table 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="10" start="0.07"/>
    </ScalarVariable>
    <ScalarVariable name="line.internal.innerDiameter" valueReference="43" description="internal pipe inner diameter d_i, Table 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="0.1" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="line.internal.outerDiameter" valueReference="44" description="internal pipe outer diameter d_o, Table 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="0.2" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="line.internal.poissonRatio" valueReference="45" description="internal pipe Poisson&apos;s ratio µ, Table 1" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.4999" start="0.34"/>
    </ScalarVariable>
    <ScalarVariable name="line.internal.youngsModulus" valueReference="46" description="internal pipe Young&apos;s modulus E, Table 1" causality="parameter" variability="fixed">
      <Real unit="Pa" min="1000000" max="1000000000000" start="104000000000"/>
    </ScalarVariable>
    <ScalarVariable name="line.external.length" valueReference="47" description="external pipe length l(e), Table 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="10" start="0.35"/>
    </ScalarVariable>
    <ScalarVariable name="line.external.innerDiameter" valueReference="48" description="external pipe inner diameter d_i, Table 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="0.1" start="0.00336"/>
    </ScalarVariable>
    <ScalarVariable name="line.external.outerDiameter" valueReference="49" description="external pipe outer diameter d_o, Table 1" causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="0.2" start="0.0048"/>
    </ScalarVariable>
    <ScalarVariable name="line.external.poissonRatio" valueReference="50" description="external pipe Poisson&apos;s ratio µ, Table 1" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.4999" start="0.25"/>
    </ScalarVariable>
    <ScalarVariable name="line.external.youngsModulus" valueReference="51" description="external pipe Young&apos;s modulus E, Table 1" causality="parameter" variability="fixed">
      <Real unit="Pa" min="1000000" max="1000000000000" start="210000000000"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.bulkModulus" valueReference="52" description="fluid bulk modulus β, Table 1" causality="parameter" variability="fixed">
      <Real unit="Pa" min="1000000" max="100000000000" start="1600000000"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.viscosity" valueReference="53" description="fluid dynamic viscosity, Table 1" causality="parameter" variability="fixed">
      <Real unit="Pa.s" min="0" max="10" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="fluid.density" valueReference="54" description="fluid density ρ, Table 1" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="1" max="20000" start="860"/>
    </ScalarVariable>
    <ScalarVariable name="pid.kp" valueReference="55" description="proportional gain g_p, eq. (18)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="10000000000" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="pid.ki" valueReference="56" description="integral gain g_i, eq. (18)" causality="parameter" variability="fixed">
      <Real unit="N/(m.s)" min="0" max="10000000000000" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="pid.kd" valueReference="57" description="derivative gain g_d, eq. (18)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="10000000" start="900"/>
    </ScalarVariable>
    <ScalarVariable name="pid.cutoff" valueReference="58" description="derivative filter cut-off ω_c, eq. (18)" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="1" max="100000000" start="6283.185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="control.retuned.kp" valueReference="59" description="re-tuned PID proportional gain (docs/control.md)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="10000000000" start="2000000"/>
    </ScalarVariable>
    <ScalarVariable name="control.retuned.ki" valueReference="60" description="re-tuned PID integral gain" causality="parameter" variability="fixed">
      <Real unit="N/(m.s)" min="0" max="10000000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="control.retuned.kd" valueReference="61" description="re-tuned PID derivative gain" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="10000000" start="1000"/>
    </ScalarVariable>
    <ScalarVariable name="control.retuned.cutoff" valueReference="62" description="re-tuned PID derivative filter cut-off" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="1" max="100000000" start="6283.185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="control.admittance.softening" valueReference="63" description="admittance law: positive feedback of the bearing displacement (softening)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="10000000000" start="19000000"/>
    </ScalarVariable>
    <ScalarVariable name="control.admittance.yieldGain" valueReference="64" description="admittance law: feed-forward of the filtered contact force into u_c (yield)" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="100" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="control.admittance.damping" valueReference="65" description="admittance law: negative feedback of the bearing velocity" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="10000000" start="3000"/>
    </ScalarVariable>
    <ScalarVariable name="control.admittance.cutoff" valueReference="66" description="admittance law: low-pass cut-off of both paths" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="1" max="100000000" start="942.4777960769379"/>
    </ScalarVariable>
    <ScalarVariable name="control.whirl.softening" valueReference="67" description="whirl-breaking law: positive feedback of the bearing displacement (softening)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="10000000000" start="19000000"/>
    </ScalarVariable>
    <ScalarVariable name="control.whirl.yieldGain" valueReference="68" description="whirl-breaking law: feed-forward of the filtered contact force into u_c" causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="100" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="control.whirl.damping" valueReference="69" description="whirl-breaking law: negative feedback of the bearing velocity" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="10000000" start="6000"/>
    </ScalarVariable>
    <ScalarVariable name="control.whirl.cutoff" valueReference="70" description="whirl-breaking law: low-pass cut-off of both paths" causality="parameter" variability="fixed">
      <Real unit="rad/s" min="1" max="100000000" start="942.4777960769379"/>
    </ScalarVariable>
    <ScalarVariable name="controller" valueReference="71" description="Which controller acts when pid.enabled is true (docs/control.md)" causality="parameter" variability="fixed">
      <Enumeration declaredType="ControllerType" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="line.cavitation" valueReference="72" description="Column separation at the vapour pressure (discrete vapour cavity model) on (on by default; off: the linear fluid model, warned of below 0 Pa)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="endStop.travel" valueReference="73" description="travel s_h of the bearing to its housing end stop, along each axis" causality="parameter" variability="fixed">
      <Real unit="m" min="1e-6" max="0.1" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="endStop.stiffness" valueReference="74" description="stiffness k_h of the bearing/housing end-stop contact (0: no end stop)" causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="1000000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="stepPrediction.horizon" valueReference="75" description="Step the prediction is for: the last communication step if it repeated the one before, else 0 (no prediction: velocity extrapolation, zero compliance)" causality="output" variability="continuous">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="stepPrediction.displacement.x" valueReference="76" description="Displacement at the end of a step of the horizon with no contact force, x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stepPrediction.displacement.y" valueReference="77" description="Displacement at the end of a step of the horizon with no contact force, y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="stepPrediction.velocity.x" valueReference="78" description="Velocity at the end of a step of the horizon with no contact force, x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="stepPrediction.velocity.y" valueReference="79" description="Velocity at the end of a step of the horizon with no contact force, y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="stepPrediction.compliance.x" valueReference="80" description="Displacement at the end of a step of the horizon per unit contact force held over it, x" causality="output" variability="continuous">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="stepPrediction.compliance.y" valueReference="81" description="Displacement at the end of a step of the horizon per unit contact force held over it, y" causality="output" variability="continuous">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="stepPrediction.velocityCompliance.x" valueReference="82" description="Velocity at the end of a step of the horizon per unit contact force held over it, x" causality="output" variability="continuous">
      <Real unit="s/kg"/>
    </ScalarVariable>
    <ScalarVariable name="stepPrediction.velocityCompliance.y" valueReference="83" description="Velocity at the end of a step of the horizon per unit contact force held over it, y" causality="output" variability="continuous">
      <Real unit="s/kg"/>
    </ScalarVariable>
    <ScalarVariable name="solver.modalUpdate" valueReference="84" description="Each regime&apos;s update in its modal (block-diagonal) form where it has one (on by default; off: the dense update in every regime, the same results to round-off)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="line.modeCutoff" valueReference="85" description="cut-off above which the line&apos;s modes take their static value (0: the full line; at least 1 kHz, and only with line.cavitation = false)" causality="parameter" variability="fixed">
      <Real unit="Hz" min="0" max="1000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.maxSubstepsPerCall" valueReference="90" description="Most substeps of 5 us one fmi3DoStep/fmi2DoStep takes (0.5 s of simulated time and about 0.3 s of wall time at the default): a longer step returns early (FMI 3.0 with earlyReturnAllowed) or ends with fmi2Discard at fmi2LastSuccessfulTime (FMI 2.0), or else is refused with fmi3Discard" causality="parameter" variability="fixed">
      <Integer min="100" max="1000000000" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="validity.endStop.x" valueReference="91" description="Bearing displacement along x over the travel to the housing end stop (endStop.travel), signed, at the communication point: at 1 or -1 and beyond the bearing is on its end stop, beyond the design&apos;s stroke (warned of once per episode)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="validity.endStop.y" valueReference="92" description="Bearing displacement along y over the travel to the housing end stop (endStop.travel), signed, at the communication point: at 1 or -1 and beyond the bearing is on its end stop, beyond the design&apos;s stroke (warned of once per episode)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="validity.stroke.xNeg" valueReference="93" description="Piezo stack xNeg displacement (positive into its line) over its free stroke T*v_max/k_a (100 um for the defaults), signed, at the communication point: within its rating (voltage in [0, v_max], line load at most the blocked force T*v_max) it stays within -1..1; at -1 and below the line loads the stack beyond its blocked force (the line above T*v_max/A_a at the actuator piston, 65 MPa), at 1 and above it extends past its stroke (warned of once per episode)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="validity.stroke.xPos" valueReference="94" description="Piezo stack xPos displacement (positive into its line) over its free stroke T*v_max/k_a (100 um for the defaults), signed, at the communication point: within its rating (voltage in [0, v_max], line load at most the blocked force T*v_max) it stays within -1..1; at -1 and below the line loads the stack beyond its blocked force (the line above T*v_max/A_a at the actuator piston, 65 MPa), at 1 and above it extends past its stroke (warned of once per episode)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="validity.stroke.yNeg" valueReference="95" description="Piezo stack yNeg displacement (positive into its line) over its free stroke T*v_max/k_a (100 um for the defaults), signed, at the communication point: within its rating (voltage in [0, v_max], line load at most the blocked force T*v_max) it stays within -1..1; at -1 and below the line loads the stack beyond its blocked force (the line above T*v_max/A_a at the actuator piston, 65 MPa), at 1 and above it extends past its stroke (warned of once per episode)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="validity.stroke.yPos" valueReference="96" description="Piezo stack yPos displacement (positive into its line) over its free stroke T*v_max/k_a (100 um for the defaults), signed, at the communication point: within its rating (voltage in [0, v_max], line load at most the blocked force T*v_max) it stays within -1..1; at -1 and below the line loads the stack beyond its blocked force (the line above T*v_max/A_a at the actuator piston, 65 MPa), at 1 and above it extends past its stroke (warned of once per episode)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.stack.x" valueReference="100" description="Piezo stack xNeg displacement x_a from rest, positive into its line" causality="local" variability="continuous">
      <Real unit="m" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.stack.v" valueReference="101" description="Piezo stack xNeg velocity" causality="local" variability="continuous">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[0]" valueReference="102" description="Line xNeg, node 0 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[1]" valueReference="103" description="Line xNeg, node 1 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[2]" valueReference="104" description="Line xNeg, node 2 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[3]" valueReference="105" description="Line xNeg, node 3 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[4]" valueReference="106" description="Line xNeg, node 4 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[5]" valueReference="107" description="Line xNeg, node 5 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[6]" valueReference="108" description="Line xNeg, node 6 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[7]" valueReference="109" description="Line xNeg, node 7 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[8]" valueReference="110" description="Line xNeg, node 8 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[9]" valueReference="111" description="Line xNeg, node 9 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.y[10]" valueReference="112" description="Line xNeg, node 10 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.q[0]" valueReference="113" description="Line xNeg, branch 0 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.q[1]" valueReference="114" description="Line xNeg, branch 1 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.q[2]" valueReference="115" description="Line xNeg, branch 2 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.q[3]" valueReference="116" description="Line xNeg, branch 3 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.q[4]" valueReference="117" description="Line xNeg, branch 4 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.q[5]" valueReference="118" description="Line xNeg, branch 5 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.q[6]" valueReference="119" description="Line xNeg, branch 6 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.q[7]" valueReference="120" description="Line xNeg, branch 7 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.q[8]" valueReference="121" description="Line xNeg, branch 8 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.line.q[9]" valueReference="122" description="Line xNeg, branch 9 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.plug.x" valueReference="123" description="Plug xNeg displacement x_p from rest, positive out of its line" causality="local" variability="continuous">
      <Real unit="m" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.xNeg.plug.v" valueReference="124" description="Plug xNeg velocity" causality="local" variability="continuous">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.x.bearing.x" valueReference="125" description="Bearing displacement along x from its centred rest position" causality="local" variability="continuous">
      <Real unit="m" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.x.bearing.v" valueReference="126" description="Bearing velocity along x" causality="local" variability="continuous">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.plug.x" valueReference="127" description="Plug xPos displacement x_p from rest, positive out of its line" causality="local" variability="continuous">
      <Real unit="m" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.plug.v" valueReference="128" description="Plug xPos velocity" causality="local" variability="continuous">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[0]" valueReference="129" description="Line xPos, node 0 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[1]" valueReference="130" description="Line xPos, node 1 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[2]" valueReference="131" description="Line xPos, node 2 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[3]" valueReference="132" description="Line xPos, node 3 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[4]" valueReference="133" description="Line xPos, node 4 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[5]" valueReference="134" description="Line xPos, node 5 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[6]" valueReference="135" description="Line xPos, node 6 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[7]" valueReference="136" description="Line xPos, node 7 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[8]" valueReference="137" description="Line xPos, node 8 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[9]" valueReference="138" description="Line xPos, node 9 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.y[10]" valueReference="139" description="Line xPos, node 10 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.q[0]" valueReference="140" description="Line xPos, branch 0 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.q[1]" valueReference="141" description="Line xPos, branch 1 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.q[2]" valueReference="142" description="Line xPos, branch 2 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.q[3]" valueReference="143" description="Line xPos, branch 3 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.q[4]" valueReference="144" description="Line xPos, branch 4 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.q[5]" valueReference="145" description="Line xPos, branch 5 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.q[6]" valueReference="146" description="Line xPos, branch 6 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.q[7]" valueReference="147" description="Line xPos, branch 7 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.q[8]" valueReference="148" description="Line xPos, branch 8 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.line.q[9]" valueReference="149" description="Line xPos, branch 9 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.stack.x" valueReference="150" description="Piezo stack xPos displacement x_a from rest, positive into its line" causality="local" variability="continuous">
      <Real unit="m" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.xPos.stack.v" valueReference="151" description="Piezo stack xPos velocity" causality="local" variability="continuous">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.x.controller.z" valueReference="152" description="Controller state z of axis x: the PIDs&apos; integral of x_b [m.s], the contact-force laws&apos; low-passed x_b [m] (docs/control.md)" causality="local" variability="continuous">
      <Real nominal="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="state.x.controller.w" valueReference="153" description="Controller state w of axis x: the PIDs&apos; derivative filter of x_b [m], the contact-force laws&apos; filtered contact force [N] (docs/control.md)" causality="local" variability="continuous">
      <Real nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.stack.x" valueReference="154" description="Piezo stack yNeg displacement x_a from rest, positive into its line" causality="local" variability="continuous">
      <Real unit="m" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.stack.v" valueReference="155" description="Piezo stack yNeg velocity" causality="local" variability="continuous">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[0]" valueReference="156" description="Line yNeg, node 0 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[1]" valueReference="157" description="Line yNeg, node 1 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[2]" valueReference="158" description="Line yNeg, node 2 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[3]" valueReference="159" description="Line yNeg, node 3 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[4]" valueReference="160" description="Line yNeg, node 4 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[5]" valueReference="161" description="Line yNeg, node 5 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[6]" valueReference="162" description="Line yNeg, node 6 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[7]" valueReference="163" description="Line yNeg, node 7 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[8]" valueReference="164" description="Line yNeg, node 8 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[9]" valueReference="165" description="Line yNeg, node 9 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.y[10]" valueReference="166" description="Line yNeg, node 10 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.q[0]" valueReference="167" description="Line yNeg, branch 0 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.q[1]" valueReference="168" description="Line yNeg, branch 1 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.q[2]" valueReference="169" description="Line yNeg, branch 2 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.q[3]" valueReference="170" description="Line yNeg, branch 3 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.q[4]" valueReference="171" description="Line yNeg, branch 4 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.q[5]" valueReference="172" description="Line yNeg, branch 5 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.q[6]" valueReference="173" description="Line yNeg, branch 6 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.q[7]" valueReference="174" description="Line yNeg, branch 7 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.q[8]" valueReference="175" description="Line yNeg, branch 8 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.line.q[9]" valueReference="176" description="Line yNeg, branch 9 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.plug.x" valueReference="177" description="Plug yNeg displacement x_p from rest, positive out of its line" causality="local" variability="continuous">
      <Real unit="m" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.yNeg.plug.v" valueReference="178" description="Plug yNeg velocity" causality="local" variability="continuous">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.y.bearing.x" valueReference="179" description="Bearing displacement along y from its centred rest position" causality="local" variability="continuous">
      <Real unit="m" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.y.bearing.v" valueReference="180" description="Bearing velocity along y" causality="local" variability="continuous">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.plug.x" valueReference="181" description="Plug yPos displacement x_p from rest, positive out of its line" causality="local" variability="continuous">
      <Real unit="m" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.plug.v" valueReference="182" description="Plug yPos velocity" causality="local" variability="continuous">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[0]" valueReference="183" description="Line yPos, node 0 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[1]" valueReference="184" description="Line yPos, node 1 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[2]" valueReference="185" description="Line yPos, node 2 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[3]" valueReference="186" description="Line yPos, node 3 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[4]" valueReference="187" description="Line yPos, node 4 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[5]" valueReference="188" description="Line yPos, node 5 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[6]" valueReference="189" description="Line yPos, node 6 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[7]" valueReference="190" description="Line yPos, node 7 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[8]" valueReference="191" description="Line yPos, node 8 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[9]" valueReference="192" description="Line yPos, node 9 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.y[10]" valueReference="193" description="Line yPos, node 10 from the stack: equivalent pressure p - V/C, deviation from the static pressure [Pa] (V the vapour cavity volume, C the node compliance; the pressure itself while the node is liquid)" causality="local" variability="continuous">
      <Real unit="Pa" nominal="1000000"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.q[0]" valueReference="194" description="Line yPos, branch 0 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.q[1]" valueReference="195" description="Line yPos, branch 1 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.q[2]" valueReference="196" description="Line yPos, branch 2 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.q[3]" valueReference="197" description="Line yPos, branch 3 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.q[4]" valueReference="198" description="Line yPos, branch 4 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.q[5]" valueReference="199" description="Line yPos, branch 5 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.q[6]" valueReference="200" description="Line yPos, branch 6 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.q[7]" valueReference="201" description="Line yPos, branch 7 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.q[8]" valueReference="202" description="Line yPos, branch 8 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.line.q[9]" valueReference="203" description="Line yPos, branch 9 from the stack: flow towards the bearing" causality="local" variability="continuous">
      <Real unit="m3/s" nominal="1.5393804002589986e-7"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.stack.x" valueReference="204" description="Piezo stack yPos displacement x_a from rest, positive into its line" causality="local" variability="continuous">
      <Real unit="m" nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="state.yPos.stack.v" valueReference="205" description="Piezo stack yPos velocity" causality="local" variability="continuous">
      <Real unit="m/s" nominal="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="state.y.controller.z" valueReference="206" description="Controller state z of axis y: the PIDs&apos; integral of x_b [m.s], the contact-force laws&apos; low-passed x_b [m] (docs/control.md)" causality="local" variability="continuous">
      <Real nominal="1e-9"/>
    </ScalarVariable>
    <ScalarVariable name="state.y.controller.w" valueReference="207" description="Controller state w of axis y: the PIDs&apos; derivative filter of x_b [m], the contact-force laws&apos; filtered contact force [N] (docs/control.md)" causality="local" variability="continuous">
      <Real nominal="1e-6"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.stack.x)" valueReference="2000" description="Time derivative of state.xNeg.stack.x" causality="local" variability="continuous">
      <Real derivative="93" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.stack.v)" valueReference="2001" description="Time derivative of state.xNeg.stack.v" causality="local" variability="continuous">
      <Real derivative="94" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[0])" valueReference="2002" description="Time derivative of state.xNeg.line.y[0]" causality="local" variability="continuous">
      <Real derivative="95" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[1])" valueReference="2003" description="Time derivative of state.xNeg.line.y[1]" causality="local" variability="continuous">
      <Real derivative="96" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[2])" valueReference="2004" description="Time derivative of state.xNeg.line.y[2]" causality="local" variability="continuous">
      <Real derivative="97" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[3])" valueReference="2005" description="Time derivative of state.xNeg.line.y[3]" causality="local" variability="continuous">
      <Real derivative="98" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[4])" valueReference="2006" description="Time derivative of state.xNeg.line.y[4]" causality="local" variability="continuous">
      <Real derivative="99" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[5])" valueReference="2007" description="Time derivative of state.xNeg.line.y[5]" causality="local" variability="continuous">
      <Real derivative="100" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[6])" valueReference="2008" description="Time derivative of state.xNeg.line.y[6]" causality="local" variability="continuous">
      <Real derivative="101" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[7])" valueReference="2009" description="Time derivative of state.xNeg.line.y[7]" causality="local" variability="continuous">
      <Real derivative="102" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[8])" valueReference="2010" description="Time derivative of state.xNeg.line.y[8]" causality="local" variability="continuous">
      <Real derivative="103" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[9])" valueReference="2011" description="Time derivative of state.xNeg.line.y[9]" causality="local" variability="continuous">
      <Real derivative="104" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.y[10])" valueReference="2012" description="Time derivative of state.xNeg.line.y[10]" causality="local" variability="continuous">
      <Real derivative="105" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.q[0])" valueReference="2013" description="Time derivative of state.xNeg.line.q[0]" causality="local" variability="continuous">
      <Real derivative="106" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.q[1])" valueReference="2014" description="Time derivative of state.xNeg.line.q[1]" causality="local" variability="continuous">
      <Real derivative="107" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.q[2])" valueReference="2015" description="Time derivative of state.xNeg.line.q[2]" causality="local" variability="continuous">
      <Real derivative="108" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.q[3])" valueReference="2016" description="Time derivative of state.xNeg.line.q[3]" causality="local" variability="continuous">
      <Real derivative="109" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.q[4])" valueReference="2017" description="Time derivative of state.xNeg.line.q[4]" causality="local" variability="continuous">
      <Real derivative="110" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.q[5])" valueReference="2018" description="Time derivative of state.xNeg.line.q[5]" causality="local" variability="continuous">
      <Real derivative="111" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.q[6])" valueReference="2019" description="Time derivative of state.xNeg.line.q[6]" causality="local" variability="continuous">
      <Real derivative="112" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.q[7])" valueReference="2020" description="Time derivative of state.xNeg.line.q[7]" causality="local" variability="continuous">
      <Real derivative="113" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.q[8])" valueReference="2021" description="Time derivative of state.xNeg.line.q[8]" causality="local" variability="continuous">
      <Real derivative="114" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.line.q[9])" valueReference="2022" description="Time derivative of state.xNeg.line.q[9]" causality="local" variability="continuous">
      <Real derivative="115" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.plug.x)" valueReference="2023" description="Time derivative of state.xNeg.plug.x" causality="local" variability="continuous">
      <Real derivative="116" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xNeg.plug.v)" valueReference="2024" description="Time derivative of state.xNeg.plug.v" causality="local" variability="continuous">
      <Real derivative="117" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x.bearing.x)" valueReference="2025" description="Time derivative of state.x.bearing.x" causality="local" variability="continuous">
      <Real derivative="118" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x.bearing.v)" valueReference="2026" description="Time derivative of state.x.bearing.v" causality="local" variability="continuous">
      <Real derivative="119" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.plug.x)" valueReference="2027" description="Time derivative of state.xPos.plug.x" causality="local" variability="continuous">
      <Real derivative="120" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.plug.v)" valueReference="2028" description="Time derivative of state.xPos.plug.v" causality="local" variability="continuous">
      <Real derivative="121" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[0])" valueReference="2029" description="Time derivative of state.xPos.line.y[0]" causality="local" variability="continuous">
      <Real derivative="122" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[1])" valueReference="2030" description="Time derivative of state.xPos.line.y[1]" causality="local" variability="continuous">
      <Real derivative="123" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[2])" valueReference="2031" description="Time derivative of state.xPos.line.y[2]" causality="local" variability="continuous">
      <Real derivative="124" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[3])" valueReference="2032" description="Time derivative of state.xPos.line.y[3]" causality="local" variability="continuous">
      <Real derivative="125" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[4])" valueReference="2033" description="Time derivative of state.xPos.line.y[4]" causality="local" variability="continuous">
      <Real derivative="126" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[5])" valueReference="2034" description="Time derivative of state.xPos.line.y[5]" causality="local" variability="continuous">
      <Real derivative="127" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[6])" valueReference="2035" description="Time derivative of state.xPos.line.y[6]" causality="local" variability="continuous">
      <Real derivative="128" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[7])" valueReference="2036" description="Time derivative of state.xPos.line.y[7]" causality="local" variability="continuous">
      <Real derivative="129" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[8])" valueReference="2037" description="Time derivative of state.xPos.line.y[8]" causality="local" variability="continuous">
      <Real derivative="130" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[9])" valueReference="2038" description="Time derivative of state.xPos.line.y[9]" causality="local" variability="continuous">
      <Real derivative="131" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.y[10])" valueReference="2039" description="Time derivative of state.xPos.line.y[10]" causality="local" variability="continuous">
      <Real derivative="132" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.q[0])" valueReference="2040" description="Time derivative of state.xPos.line.q[0]" causality="local" variability="continuous">
      <Real derivative="133" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.q[1])" valueReference="2041" description="Time derivative of state.xPos.line.q[1]" causality="local" variability="continuous">
      <Real derivative="134" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.q[2])" valueReference="2042" description="Time derivative of state.xPos.line.q[2]" causality="local" variability="continuous">
      <Real derivative="135" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.q[3])" valueReference="2043" description="Time derivative of state.xPos.line.q[3]" causality="local" variability="continuous">
      <Real derivative="136" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.q[4])" valueReference="2044" description="Time derivative of state.xPos.line.q[4]" causality="local" variability="continuous">
      <Real derivative="137" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.q[5])" valueReference="2045" description="Time derivative of state.xPos.line.q[5]" causality="local" variability="continuous">
      <Real derivative="138" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.q[6])" valueReference="2046" description="Time derivative of state.xPos.line.q[6]" causality="local" variability="continuous">
      <Real derivative="139" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.q[7])" valueReference="2047" description="Time derivative of state.xPos.line.q[7]" causality="local" variability="continuous">
      <Real derivative="140" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.q[8])" valueReference="2048" description="Time derivative of state.xPos.line.q[8]" causality="local" variability="continuous">
      <Real derivative="141" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.line.q[9])" valueReference="2049" description="Time derivative of state.xPos.line.q[9]" causality="local" variability="continuous">
      <Real derivative="142" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.stack.x)" valueReference="2050" description="Time derivative of state.xPos.stack.x" causality="local" variability="continuous">
      <Real derivative="143" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.xPos.stack.v)" valueReference="2051" description="Time derivative of state.xPos.stack.v" causality="local" variability="continuous">
      <Real derivative="144" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x.controller.z)" valueReference="2052" description="Time derivative of state.x.controller.z" causality="local" variability="continuous">
      <Real derivative="145"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.x.controller.w)" valueReference="2053" description="Time derivative of state.x.controller.w" causality="local" variability="continuous">
      <Real derivative="146"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.stack.x)" valueReference="2054" description="Time derivative of state.yNeg.stack.x" causality="local" variability="continuous">
      <Real derivative="147" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.stack.v)" valueReference="2055" description="Time derivative of state.yNeg.stack.v" causality="local" variability="continuous">
      <Real derivative="148" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[0])" valueReference="2056" description="Time derivative of state.yNeg.line.y[0]" causality="local" variability="continuous">
      <Real derivative="149" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[1])" valueReference="2057" description="Time derivative of state.yNeg.line.y[1]" causality="local" variability="continuous">
      <Real derivative="150" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[2])" valueReference="2058" description="Time derivative of state.yNeg.line.y[2]" causality="local" variability="continuous">
      <Real derivative="151" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[3])" valueReference="2059" description="Time derivative of state.yNeg.line.y[3]" causality="local" variability="continuous">
      <Real derivative="152" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[4])" valueReference="2060" description="Time derivative of state.yNeg.line.y[4]" causality="local" variability="continuous">
      <Real derivative="153" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[5])" valueReference="2061" description="Time derivative of state.yNeg.line.y[5]" causality="local" variability="continuous">
      <Real derivative="154" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[6])" valueReference="2062" description="Time derivative of state.yNeg.line.y[6]" causality="local" variability="continuous">
      <Real derivative="155" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[7])" valueReference="2063" description="Time derivative of state.yNeg.line.y[7]" causality="local" variability="continuous">
      <Real derivative="156" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[8])" valueReference="2064" description="Time derivative of state.yNeg.line.y[8]" causality="local" variability="continuous">
      <Real derivative="157" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[9])" valueReference="2065" description="Time derivative of state.yNeg.line.y[9]" causality="local" variability="continuous">
      <Real derivative="158" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.y[10])" valueReference="2066" description="Time derivative of state.yNeg.line.y[10]" causality="local" variability="continuous">
      <Real derivative="159" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.q[0])" valueReference="2067" description="Time derivative of state.yNeg.line.q[0]" causality="local" variability="continuous">
      <Real derivative="160" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.q[1])" valueReference="2068" description="Time derivative of state.yNeg.line.q[1]" causality="local" variability="continuous">
      <Real derivative="161" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.q[2])" valueReference="2069" description="Time derivative of state.yNeg.line.q[2]" causality="local" variability="continuous">
      <Real derivative="162" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.q[3])" valueReference="2070" description="Time derivative of state.yNeg.line.q[3]" causality="local" variability="continuous">
      <Real derivative="163" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.q[4])" valueReference="2071" description="Time derivative of state.yNeg.line.q[4]" causality="local" variability="continuous">
      <Real derivative="164" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.q[5])" valueReference="2072" description="Time derivative of state.yNeg.line.q[5]" causality="local" variability="continuous">
      <Real derivative="165" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.q[6])" valueReference="2073" description="Time derivative of state.yNeg.line.q[6]" causality="local" variability="continuous">
      <Real derivative="166" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.q[7])" valueReference="2074" description="Time derivative of state.yNeg.line.q[7]" causality="local" variability="continuous">
      <Real derivative="167" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.q[8])" valueReference="2075" description="Time derivative of state.yNeg.line.q[8]" causality="local" variability="continuous">
      <Real derivative="168" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.line.q[9])" valueReference="2076" description="Time derivative of state.yNeg.line.q[9]" causality="local" variability="continuous">
      <Real derivative="169" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.plug.x)" valueReference="2077" description="Time derivative of state.yNeg.plug.x" causality="local" variability="continuous">
      <Real derivative="170" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yNeg.plug.v)" valueReference="2078" description="Time derivative of state.yNeg.plug.v" causality="local" variability="continuous">
      <Real derivative="171" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.y.bearing.x)" valueReference="2079" description="Time derivative of state.y.bearing.x" causality="local" variability="continuous">
      <Real derivative="172" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.y.bearing.v)" valueReference="2080" description="Time derivative of state.y.bearing.v" causality="local" variability="continuous">
      <Real derivative="173" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.plug.x)" valueReference="2081" description="Time derivative of state.yPos.plug.x" causality="local" variability="continuous">
      <Real derivative="174" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.plug.v)" valueReference="2082" description="Time derivative of state.yPos.plug.v" causality="local" variability="continuous">
      <Real derivative="175" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[0])" valueReference="2083" description="Time derivative of state.yPos.line.y[0]" causality="local" variability="continuous">
      <Real derivative="176" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[1])" valueReference="2084" description="Time derivative of state.yPos.line.y[1]" causality="local" variability="continuous">
      <Real derivative="177" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[2])" valueReference="2085" description="Time derivative of state.yPos.line.y[2]" causality="local" variability="continuous">
      <Real derivative="178" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[3])" valueReference="2086" description="Time derivative of state.yPos.line.y[3]" causality="local" variability="continuous">
      <Real derivative="179" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[4])" valueReference="2087" description="Time derivative of state.yPos.line.y[4]" causality="local" variability="continuous">
      <Real derivative="180" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[5])" valueReference="2088" description="Time derivative of state.yPos.line.y[5]" causality="local" variability="continuous">
      <Real derivative="181" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[6])" valueReference="2089" description="Time derivative of state.yPos.line.y[6]" causality="local" variability="continuous">
      <Real derivative="182" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[7])" valueReference="2090" description="Time derivative of state.yPos.line.y[7]" causality="local" variability="continuous">
      <Real derivative="183" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[8])" valueReference="2091" description="Time derivative of state.yPos.line.y[8]" causality="local" variability="continuous">
      <Real derivative="184" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[9])" valueReference="2092" description="Time derivative of state.yPos.line.y[9]" causality="local" variability="continuous">
      <Real derivative="185" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.y[10])" valueReference="2093" description="Time derivative of state.yPos.line.y[10]" causality="local" variability="continuous">
      <Real derivative="186" unit="Pa/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.q[0])" valueReference="2094" description="Time derivative of state.yPos.line.q[0]" causality="local" variability="continuous">
      <Real derivative="187" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.q[1])" valueReference="2095" description="Time derivative of state.yPos.line.q[1]" causality="local" variability="continuous">
      <Real derivative="188" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.q[2])" valueReference="2096" description="Time derivative of state.yPos.line.q[2]" causality="local" variability="continuous">
      <Real derivative="189" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.q[3])" valueReference="2097" description="Time derivative of state.yPos.line.q[3]" causality="local" variability="continuous">
      <Real derivative="190" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.q[4])" valueReference="2098" description="Time derivative of state.yPos.line.q[4]" causality="local" variability="continuous">
      <Real derivative="191" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.q[5])" valueReference="2099" description="Time derivative of state.yPos.line.q[5]" causality="local" variability="continuous">
      <Real derivative="192" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.q[6])" valueReference="2100" description="Time derivative of state.yPos.line.q[6]" causality="local" variability="continuous">
      <Real derivative="193" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.q[7])" valueReference="2101" description="Time derivative of state.yPos.line.q[7]" causality="local" variability="continuous">
      <Real derivative="194" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.q[8])" valueReference="2102" description="Time derivative of state.yPos.line.q[8]" causality="local" variability="continuous">
      <Real derivative="195" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.line.q[9])" valueReference="2103" description="Time derivative of state.yPos.line.q[9]" causality="local" variability="continuous">
      <Real derivative="196" unit="m3/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.stack.x)" valueReference="2104" description="Time derivative of state.yPos.stack.x" causality="local" variability="continuous">
      <Real derivative="197" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.yPos.stack.v)" valueReference="2105" description="Time derivative of state.yPos.stack.v" causality="local" variability="continuous">
      <Real derivative="198" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.y.controller.z)" valueReference="2106" description="Time derivative of state.y.controller.z" causality="local" variability="continuous">
      <Real derivative="199"/>
    </ScalarVariable>
    <ScalarVariable name="der(state.y.controller.w)" valueReference="2107" description="Time derivative of state.y.controller.w" causality="local" variability="continuous">
      <Real derivative="200"/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.contact" valueReference="3000" description="Contact force of plug xNeg, N_0 + k_c delta [N]: lifted off below 0" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.contact" valueReference="3001" description="Contact force of plug xPos, N_0 + k_c delta [N]: lifted off below 0" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.x.saturation.upper" valueReference="3002" description="u_lin - U of axis x [N]: saturated at +U above 0 (1 with the controller off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.x.saturation.lower" valueReference="3003" description="u_lin + U of axis x [N]: saturated at -U below 0 (1 with the controller off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.x.endStop.upper" valueReference="3004" description="x_b - s_h of axis x [m]: on the end stop above 0 (1 without end stop)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.x.endStop.lower" valueReference="3005" description="x_b + s_h of axis x [m]: on the end stop below 0 (1 without end stop)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[0]" valueReference="3006" description="Line xNeg, node 0: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[1]" valueReference="3007" description="Line xNeg, node 1: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[2]" valueReference="3008" description="Line xNeg, node 2: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[3]" valueReference="3009" description="Line xNeg, node 3: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[4]" valueReference="3010" description="Line xNeg, node 4: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[5]" valueReference="3011" description="Line xNeg, node 5: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[6]" valueReference="3012" description="Line xNeg, node 6: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[7]" valueReference="3013" description="Line xNeg, node 7: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[8]" valueReference="3014" description="Line xNeg, node 8: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[9]" valueReference="3015" description="Line xNeg, node 9: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.line.cavity[10]" valueReference="3016" description="Line xNeg, node 10: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[0]" valueReference="3017" description="Line xPos, node 0: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[1]" valueReference="3018" description="Line xPos, node 1: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[2]" valueReference="3019" description="Line xPos, node 2: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[3]" valueReference="3020" description="Line xPos, node 3: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[4]" valueReference="3021" description="Line xPos, node 4: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[5]" valueReference="3022" description="Line xPos, node 5: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[6]" valueReference="3023" description="Line xPos, node 6: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[7]" valueReference="3024" description="Line xPos, node 7: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[8]" valueReference="3025" description="Line xPos, node 8: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[9]" valueReference="3026" description="Line xPos, node 9: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.line.cavity[10]" valueReference="3027" description="Line xPos, node 10: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.play.upper" valueReference="3028" description="Play operator of stack xNeg: v_in - y - r [V] while its output y holds (dragged up above 0), dv_in/dt [V/s] while dragged up (released below 0), 1 while dragged down or with piezo.hysteresis off" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xNeg.play.lower" valueReference="3029" description="Play operator of stack xNeg: v_in - y + r [V] while its output y holds (dragged down below 0), dv_in/dt [V/s] while dragged down (released above 0), 1 while dragged up or with piezo.hysteresis off" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.play.upper" valueReference="3030" description="Play operator of stack xPos: v_in - y - r [V] while its output y holds (dragged up above 0), dv_in/dt [V/s] while dragged up (released below 0), 1 while dragged down or with piezo.hysteresis off" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.xPos.play.lower" valueReference="3031" description="Play operator of stack xPos: v_in - y + r [V] while its output y holds (dragged down below 0), dv_in/dt [V/s] while dragged down (released above 0), 1 while dragged up or with piezo.hysteresis off" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.contact" valueReference="3032" description="Contact force of plug yNeg, N_0 + k_c delta [N]: lifted off below 0" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.contact" valueReference="3033" description="Contact force of plug yPos, N_0 + k_c delta [N]: lifted off below 0" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.y.saturation.upper" valueReference="3034" description="u_lin - U of axis y [N]: saturated at +U above 0 (1 with the controller off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.y.saturation.lower" valueReference="3035" description="u_lin + U of axis y [N]: saturated at -U below 0 (1 with the controller off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.y.endStop.upper" valueReference="3036" description="x_b - s_h of axis y [m]: on the end stop above 0 (1 without end stop)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.y.endStop.lower" valueReference="3037" description="x_b + s_h of axis y [m]: on the end stop below 0 (1 without end stop)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[0]" valueReference="3038" description="Line yNeg, node 0: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[1]" valueReference="3039" description="Line yNeg, node 1: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[2]" valueReference="3040" description="Line yNeg, node 2: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[3]" valueReference="3041" description="Line yNeg, node 3: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[4]" valueReference="3042" description="Line yNeg, node 4: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[5]" valueReference="3043" description="Line yNeg, node 5: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[6]" valueReference="3044" description="Line yNeg, node 6: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[7]" valueReference="3045" description="Line yNeg, node 7: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[8]" valueReference="3046" description="Line yNeg, node 8: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[9]" valueReference="3047" description="Line yNeg, node 9: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.line.cavity[10]" valueReference="3048" description="Line yNeg, node 10: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[0]" valueReference="3049" description="Line yPos, node 0: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[1]" valueReference="3050" description="Line yPos, node 1: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[2]" valueReference="3051" description="Line yPos, node 2: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[3]" valueReference="3052" description="Line yPos, node 3: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[4]" valueReference="3053" description="Line yPos, node 4: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[5]" valueReference="3054" description="Line yPos, node 5: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[6]" valueReference="3055" description="Line yPos, node 6: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[7]" valueReference="3056" description="Line yPos, node 7: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[8]" valueReference="3057" description="Line yPos, node 8: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[9]" valueReference="3058" description="Line yPos, node 9: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.line.cavity[10]" valueReference="3059" description="Line yPos, node 10: p - p_v while liquid, -V/C while a vapour cavity is open [Pa]: a cavity below 0 (1 with line.cavitation off)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.play.upper" valueReference="3060" description="Play operator of stack yNeg: v_in - y - r [V] while its output y holds (dragged up above 0), dv_in/dt [V/s] while dragged up (released below 0), 1 while dragged down or with piezo.hysteresis off" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yNeg.play.lower" valueReference="3061" description="Play operator of stack yNeg: v_in - y + r [V] while its output y holds (dragged down below 0), dv_in/dt [V/s] while dragged down (released above 0), 1 while dragged up or with piezo.hysteresis off" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.play.upper" valueReference="3062" description="Play operator of stack yPos: v_in - y - r [V] while its output y holds (dragged up above 0), dv_in/dt [V/s] while dragged up (released below 0), 1 while dragged down or with piezo.hysteresis off" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="indicator.yPos.play.lower" valueReference="3063" description="Play operator of stack yPos: v_in - y + r [V] while its output y holds (dragged down below 0), dv_in/dt [V/s] while dragged down (released above 0), 1 while dragged up or with piezo.hysteresis off" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="7" dependencies="118"/>
      <Unknown index="8" dependencies="172"/>
      <Unknown index="9" dependencies="119"/>
      <Unknown index="10" dependencies="173"/>
      <Unknown index="11" dependencies="93"/>
      <Unknown index="12" dependencies="118 119 145 146"/>
      <Unknown index="13" dependencies="143"/>
      <Unknown index="14" dependencies="118 119 145 146"/>
      <Unknown index="15" dependencies="147"/>
      <Unknown index="16" dependencies="172 173 199 200"/>
      <Unknown index="17" dependencies="197"/>
      <Unknown index="18" dependencies="172 173 199 200"/>
      <Unknown index="19" dependencies="118 119 145 146"/>
      <Unknown index="20" dependencies="172 173 199 200"/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies="93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="77" dependencies="147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200"/>
      <Unknown index="78" dependencies="93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146"/>
      <Unknown index="79" dependencies="147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200"/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
      <Unknown index="87" dependencies="118"/>
      <Unknown index="88" dependencies="172"/>
      <Unknown index="89" dependencies="93"/>
      <Unknown index="90" dependencies="143"/>
      <Unknown index="91" dependencies="147"/>
      <Unknown index="92" dependencies="197"/>
    </Outputs>
    <Derivatives>
      <Unknown index="201" dependencies="94" dependenciesKind="discrete"/>
      <Unknown index="202" dependencies="3 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117 118 119 145 146" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="203" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="204" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="205" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="206" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="207" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="208" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="209" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="210" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="211" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="212" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="213" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="214" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="215" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="216" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="217" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="218" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="219" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="220" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="221" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="222" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="223" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 117" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="224" dependencies="117" dependenciesKind="discrete"/>
      <Unknown index="225" dependencies="94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="226" dependencies="119" dependenciesKind="discrete"/>
      <Unknown index="227" dependencies="1 116 118 119 120" dependenciesKind="discrete discrete discrete discrete discrete"/>
      <Unknown index="228" dependencies="121" dependenciesKind="discrete"/>
      <Unknown index="229" dependencies="118 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="230" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="231" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="232" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="233" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="234" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="235" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="236" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="237" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="238" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="239" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="240" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="241" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="242" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="243" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="244" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="245" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="246" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="247" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="248" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="249" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="250" dependencies="121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 144" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="251" dependencies="144" dependenciesKind="discrete"/>
      <Unknown index="252" dependencies="4 118 119 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 142 143 144 145 146" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="253" dependencies="118 145" dependenciesKind="discrete discrete"/>
      <Unknown index="254" dependencies="1 118 119 146" dependenciesKind="discrete discrete discrete discrete"/>
      <Unknown index="255" dependencies="148" dependenciesKind="discrete"/>
      <Unknown index="256" dependencies="5 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171 172 173 199 200" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="257" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="258" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="259" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="260" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="261" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="262" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="263" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="264" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="265" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="266" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="267" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="268" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="269" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="270" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="271" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="272" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="273" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="274" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="275" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="276" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="277" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 171" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="278" dependencies="171" dependenciesKind="discrete"/>
      <Unknown index="279" dependencies="148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 165 166 167 168 169 170 171 172" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="280" dependencies="173" dependenciesKind="discrete"/>
      <Unknown index="281" dependencies="2 170 172 173 174" dependenciesKind="discrete discrete discrete discrete discrete"/>
      <Unknown index="282" dependencies="175" dependenciesKind="discrete"/>
      <Unknown index="283" dependencies="172 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="284" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="285" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="286" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="287" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="288" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="289" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="290" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="291" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="292" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="293" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="294" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="295" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="296" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="297" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="298" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="299" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="300" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="301" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="302" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="303" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="304" dependencies="175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 198" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="305" dependencies="198" dependenciesKind="discrete"/>
      <Unknown index="306" dependencies="6 172 173 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 199 200" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="307" dependencies="172 199" dependenciesKind="discrete discrete"/>
      <Unknown index="308" dependencies="2 172 173 200" dependenciesKind="discrete discrete discrete discrete"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
      <Unknown index="195"/>
      <Unknown index="196"/>
      <Unknown index="197"/>
      <Unknown index="198"/>
      <Unknown index="199"/>
      <Unknown index="200"/>
      <Unknown index="201"/>
      <Unknown index="202"/>
      <Unknown index="203"/>
      <Unknown index="204"/>
      <Unknown index="205"/>
      <Unknown index="206"/>
      <Unknown index="207"/>
      <Unknown index="208"/>
      <Unknown index="209"/>
      <Unknown index="210"/>
      <Unknown index="211"/>
      <Unknown index="212"/>
      <Unknown index="213"/>
      <Unknown index="214"/>
      <Unknown index="215"/>
      <Unknown index="216"/>
      <Unknown index="217"/>
      <Unknown index="218"/>
      <Unknown index="219"/>
      <Unknown index="220"/>
      <Unknown index="221"/>
      <Unknown index="222"/>
      <Unknown index="223"/>
      <Unknown index="224"/>
      <Unknown index="225"/>
      <Unknown index="226"/>
      <Unknown index="227"/>
      <Unknown index="228"/>
      <Unknown index="229"/>
      <Unknown index="230"/>
      <Unknown index="231"/>
      <Unknown index="232"/>
      <Unknown index="233"/>
      <Unknown index="234"/>
      <Unknown index="235"/>
      <Unknown index="236"/>
      <Unknown index="237"/>
      <Unknown index="238"/>
      <Unknown index="239"/>
      <Unknown index="240"/>
      <Unknown index="241"/>
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
