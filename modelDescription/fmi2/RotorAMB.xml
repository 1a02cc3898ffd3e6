<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RotorAMB" guid="{a8fc4c87-9a09-eb17-a569-1df1f3782153}" description="Flexible rotor (0.6 m, 30 mm, 6.5 kg) on two 8-pole active magnetic bearings with PID control, with Hertzian contact and dry friction at auxiliary bearings A and B" author="aab developers" version="0.1.0" license="MIT OR Apache-2.0" generationTool="aab-fmi-export 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="2">
  <ModelExchange modelIdentifier="RotorAMB" completedIntegratorStepNotNeeded="true" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="RotorAMB" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg.m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N/(m.s)">
      <BaseUnit kg="1" s="-3"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="s/m">
      <BaseUnit m="-1" s="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m/N">
      <BaseUnit kg="-1" s="2"/>
    </Unit>
    <Unit name="s/kg">
      <BaseUnit kg="-1" s="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
    </Unit>
    <Unit name="m.s">
      <BaseUnit m="1" s="1"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Calls and events: mode changes, steps refused or retried"/>
    <Category name="logStatusWarning" description="Messages of calls that return Warning"/>
    <Category name="logStatusDiscard" description="Messages of calls that return Discard"/>
    <Category name="logStatusError" description="Messages of calls that return Error"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="0.05" tolerance="1e-6" stepSize="1e-5"/>
  <ModelVariables>
    <ScalarVariable name="auxBearingA.displacement.x" valueReference="1" description="Displacement of auxiliary bearing A along x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.velocity.x" valueReference="2" description="Velocity of auxiliary bearing A along x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.displacement.y" valueReference="3" description="Displacement of auxiliary bearing A along y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.velocity.y" valueReference="4" description="Velocity of auxiliary bearing A along y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.displacement.x" valueReference="5" description="Displacement of auxiliary bearing B along x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.velocity.x" valueReference="6" description="Velocity of auxiliary bearing B along x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.displacement.y" valueReference="7" description="Displacement of auxiliary bearing B along y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.velocity.y" valueReference="8" description="Velocity of auxiliary bearing B along y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.contactForce.x" valueReference="9" description="Force the rotor exerts on auxiliary bearing A along x (zero out of contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.contactForce.y" valueReference="10" description="Force the rotor exerts on auxiliary bearing A along y (zero out of contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.contactForce.x" valueReference="11" description="Force the rotor exerts on auxiliary bearing B along x (zero out of contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.contactForce.y" valueReference="12" description="Force the rotor exerts on auxiliary bearing B along y (zero out of contact)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotorA.x" valueReference="13" description="Rotor displacement at the node of auxiliary bearing A, x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotorA.y" valueReference="14" description="Rotor displacement at the node of auxiliary bearing A, y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotorB.x" valueReference="15" description="Rotor displacement at the node of auxiliary bearing B, x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotorB.y" valueReference="16" description="Rotor displacement at the node of auxiliary bearing B, y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rotorA.velocity.x" valueReference="17" description="Rotor velocity at the node of auxiliary bearing A, x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotorA.velocity.y" valueReference="18" description="Rotor velocity at the node of auxiliary bearing A, y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotorB.velocity.x" valueReference="19" description="Rotor velocity at the node of auxiliary bearing B, x" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotorB.velocity.y" valueReference="20" description="Rotor velocity at the node of auxiliary bearing B, y" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ambA.force.x" valueReference="21" description="Force of AMB A on the rotor along x (zero after amb.failureTime)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ambA.force.y" valueReference="22" description="Force of AMB A on the rotor along y (zero after amb.failureTime)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ambB.force.x" valueReference="23" description="Force of AMB B on the rotor along x (zero after amb.failureTime)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ambB.force.y" valueReference="24" description="Force of AMB B on the rotor along y (zero after amb.failureTime)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="ambA.displacement.x" valueReference="25" description="Rotor displacement at AMB A, x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ambA.displacement.y" valueReference="26" description="Rotor displacement at AMB A, y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ambB.displacement.x" valueReference="27" description="Rotor displacement at AMB B, x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ambB.displacement.y" valueReference="28" description="Rotor displacement at AMB B, y" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.normalForce" valueReference="29" description="Normal contact force magnitude f_c at auxiliary bearing A, eq. (3)-(4)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.normalForce" valueReference="30" description="Normal contact force magnitude f_c at auxiliary bearing B, eq. (3)-(4)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.frictionForce" valueReference="31" description="Friction force on the rotor along z x n at auxiliary bearing A (signed)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.frictionForce" valueReference="32" description="Friction force on the rotor along z x n at auxiliary bearing B (signed)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.penetration" valueReference="33" description="Penetration beyond the clearance at auxiliary bearing A (zero out of contact)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.penetration" valueReference="34" description="Penetration beyond the clearance at auxiliary bearing B (zero out of contact)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.eccentricity" valueReference="35" description="Radial excursion of the rotor relative to auxiliary bearing A" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.eccentricity" valueReference="36" description="Radial excursion of the rotor relative to auxiliary bearing B" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.dragTorque" valueReference="37" description="Friction drag torque on the spin at auxiliary bearing A" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.dragTorque" valueReference="38" description="Friction drag torque on the spin at auxiliary bearing B" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="midspan.x" valueReference="39" description="Rotor displacement at mid-span, x" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="midspan.y" valueReference="40" description="Rotor displacement at mid-span, y (up)" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="spinSpeed" valueReference="41" description="Spin speed of the rotor (slowed by contact friction)" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="speed" valueReference="42" description="Ω: running (spin) speed at t = 0 [rad/s]. The paper gives no running speed; the  default 500 rad/s (4775 rpm) lies below the rigid-body modes. After t = 0 the spin is a  state: it is only changed by the friction drag torque of the auxiliary-bearing contacts  (no drive torque: the motor is assumed off / torque-free during the events studied)." causality="parameter" variability="fixed">
      <Real unit="rad/s" min="0" max="5000" start="500"/>
    </ScalarVariable>
    <ScalarVariable name="clearance" valueReference="43" description="c_i: radial clearance of auxiliary bearings A and B [m], eq. (2)-(4). Paper: collars allow  0.4 to 0.75 mm; default 0.5 mm." causality="parameter" variability="fixed">
      <Real unit="m" min="0.0004" max="0.00075" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="friction" valueReference="44" description="μ: dry (Coulomb) friction coefficient between rotor collar and auxiliary bearing [1].  Not in the paper; 0.1 is typical of lubricated/dry steel on steel rubs." causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="amb.failureTime" valueReference="45" description="t_f: time from which both AMBs stop acting (coil currents and bias off: no control  force and no negative stiffness), i.e. a rotor drop [s]. Default: never (1e9 s)." causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="1000000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="shock.acceleration" valueReference="46" description="a_s: base-motion (housing) acceleration along -y during the shock [m/s²]. In the housing  frame, in which every position of this model is measured, the rotor then feels an  inertial load m·a_s along +y (a positive value throws the rotor towards the top of the  bearings; a negative value adds to gravity). Paper: up to 20 g." causality="parameter" variability="fixed">
      <Real unit="m/s2" min="-196.13299999999998" max="196.13299999999998" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shock.start" valueReference="47" description="Start time of the rectangular base-motion shock pulse [s]." causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="shock.duration" valueReference="48" description="Duration of the rectangular base-motion shock pulse [s] (0: no shock)." causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="1000000000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="unbalance" valueReference="49" description="m·e: static unbalance at mid-span [kg m]; force m e Ω² rotating with the spin angle.  Default 3.25e-5 kg m = balance grade G 2.5 for 6.5 kg at 500 rad/s (e = 5 µm)." causality="parameter" variability="fixed">
      <Real unit="kg.m" min="0" max="0.001" start="3.25e-5"/>
    </ScalarVariable>
    <ScalarVariable name="amb.kp" valueReference="50" description="k_p: AMB proportional gain, per axis and bearing [N/m]. Paper: 5.1 MN/m." causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="100000000" start="5100000"/>
    </ScalarVariable>
    <ScalarVariable name="amb.ki" valueReference="51" description="k_i: AMB integral gain, per axis and bearing [N/(m s)]. Paper: &quot;0.01 MNsm&quot;, read as  0.01 MN/(m s) = 1e4 N/(m s) (the only unit that makes it an integral gain)." causality="parameter" variability="fixed">
      <Real unit="N/(m.s)" min="0" max="10000000000" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="amb.kd" valueReference="52" description="k_d: AMB derivative gain, per axis and bearing [N s/m]. Paper: 0.01 MNs/m = 1e4 N s/m." causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0" max="1000000" start="10000"/>
    </ScalarVariable>
    <ScalarVariable name="amb.negativeStiffness" valueReference="53" description="k_s: AMB negative (open-loop, bias-flux) stiffness per axis and bearing [N/m]. Paper:  3.9 MN/m at 0.8 mm AMB clearance. The net static stiffness is k_p - k_s." causality="parameter" variability="fixed">
      <Real unit="N/m" min="0" max="100000000" start="3900000"/>
    </ScalarVariable>
    <ScalarVariable name="amb.forceCapacity" valueReference="54" description="F_max: force capacity of one AMB along each of its two control axes (at ±45° from the  vertical) [N]. Paper: 2.6 kN. The commanded force per axis saturates at ±F_max." causality="parameter" variability="fixed">
      <Real unit="N" min="1" max="1000000" start="2600"/>
    </ScalarVariable>
    <ScalarVariable name="amb.rolloff" valueReference="55" description="ω_r: AMB force roll-off (first-order low-pass of the actuator/amplifier, applied to the  PID command) [rad/s]. Paper: 275 Hz = 1727.9 rad/s." causality="parameter" variability="fixed">
      <Real unit="rad/s" min="1" max="10000000" start="1727.8759594743863"/>
    </ScalarVariable>
    <ScalarVariable name="amb.clearance" valueReference="56" description="AMB stator/core radial air gap [m]. Paper: 0.8 mm. Only checked: the auxiliary  clearance must be smaller, so that the auxiliary bearings protect the AMBs." causality="parameter" variability="fixed">
      <Real unit="m" min="0.0001" max="0.005" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="contact.youngsModulus" valueReference="57" description="E: Young&apos;s modulus of collar and auxiliary bearing in eq. (3)-(4) [Pa] (steel). Bounds:  metals, magnesium (45 GPa) to tungsten carbide (≈ 650 GPa)." causality="parameter" variability="fixed">
      <Real unit="Pa" min="40000000000" max="700000000000" start="210000000000"/>
    </ScalarVariable>
    <ScalarVariable name="contact.poissonRatio" valueReference="58" description="ν: Poisson&apos;s ratio of collar and auxiliary bearing in eq. (3) [1] (steel)." causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.499" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.length" valueReference="59" description="L_i: axial length of the auxiliary-bearing contact, eq. (3)-(4) [m]. Not in the paper:  10 mm, the width of a thin-section rolling bearing of 40 mm bore." causality="parameter" variability="fixed">
      <Real unit="m" min="0.001" max="0.1" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="contact.rotorRadius" valueReference="60" description="R_i: outer radius of the rotor collar at A and B, eq. (3)-(4) [m]. Choice: 20 mm (40 mm  collar on the 30 mm shaft). The bearing inner radius is r_i = R_i + c_i." causality="parameter" variability="fixed">
      <Real unit="m" min="0.015" max="0.05" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="contact.frictionVelocity" valueReference="61" description="v_ε: slip velocity of the regularised Coulomb law, μ f_n v/√(v²+v_ε²) [m/s]." causality="parameter" variability="fixed">
      <Real unit="m/s" min="1e-6" max="10" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="contact.damping" valueReference="62" description="χ: Hunt-Crossley contact damping factor [s/m], f_n = f(δ)(1 + χ δ̇) with f(δ) from eq.  (3)-(4). Not in the paper (eq. (3) is purely elastic); 5 s/m gives a coefficient of  restitution ≈ 1 - 2χv/3 ≈ 0.67 for the 0.1 m/s impact of a 0.5 mm drop. 0: elastic." causality="parameter" variability="fixed">
      <Real unit="s/m" min="0" max="1000" start="5"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.youngsModulus" valueReference="63" description="E: Young&apos;s modulus of the shaft, eq. (1) [Pa] (steel). Bounds as for the contact: a much  softer shaft would sag more than the clearance under its own weight." causality="parameter" variability="fixed">
      <Real unit="Pa" min="40000000000" max="700000000000" start="210000000000"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.poissonRatio" valueReference="64" description="ν: Poisson&apos;s ratio of the shaft (shear modulus G = E/(2(1+ν)), Timoshenko) [1]." causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.499" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.density" valueReference="65" description="ρ: density of shaft, collars and AMB cores [kg/m³] (steel)." causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="1000" max="20000" start="7850"/>
    </ScalarVariable>
    <ScalarVariable name="rotor.dampingRatio" valueReference="66" description="ζ: modal damping ratio of the flexible shaft modes (stationary damping C_r of eq. (1))  [1]. Choice: 0.002, typical of a solid steel shaft with shrink-fitted parts." causality="parameter" variability="fixed">
      <Real unit="1" min="0" max="0.5" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="67" description="g: gravity along -y [m/s²]." causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0" max="100" start="9.80665"/>
    </ScalarVariable>
    <ScalarVariable name="solver.maxStep" valueReference="68" description="Largest internal substep out of contact [s] (the linear part is integrated exactly, so  this only bounds how late a contact onset is detected and the explicit AMB saturation)." causality="parameter" variability="fixed">
      <Real unit="s" min="1e-7" max="0.0001" start="1e-5"/>
    </ScalarVariable>
    <ScalarVariable name="solver.contactStep" valueReference="69" description="Largest internal substep in contact [s] (implicit first-order-hold contact solve).  0 (the default): chosen per step, as long as the communication step (at most 10 µs)  when both bearings predict that step (the interface-Jacobian coupling,  docs/coupling.md), else 1 µs; a positive value overrides both." causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="1e-5" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.meanContactForce.x" valueReference="70" description="Force the rotor exerts on auxiliary bearing A along x, mean over the last communication step (impulse / step): the input a bearing holds over the next step" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.meanContactForce.y" valueReference="71" description="Force the rotor exerts on auxiliary bearing A along y, mean over the last communication step (impulse / step): the input a bearing holds over the next step" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.meanContactForce.x" valueReference="72" description="Force the rotor exerts on auxiliary bearing B along x, mean over the last communication step (impulse / step): the input a bearing holds over the next step" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.meanContactForce.y" valueReference="73" description="Force the rotor exerts on auxiliary bearing B along y, mean over the last communication step (impulse / step): the input a bearing holds over the next step" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.stepPrediction.horizon" valueReference="74" description="Step of the prediction of auxiliary bearing A (0: none; used only when it is the communication step)" causality="input" variability="continuous">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.stepPrediction.displacement.x" valueReference="75" description="Displacement at the end of the step with no contact force (auxiliary bearing A), x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.stepPrediction.velocity.x" valueReference="76" description="Velocity at the end of the step with no contact force (auxiliary bearing A), x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.stepPrediction.compliance.x" valueReference="77" description="Displacement at the end of the step per unit contact force held over it (auxiliary bearing A), x" causality="input" variability="continuous">
      <Real unit="m/N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.stepPrediction.velocityCompliance.x" valueReference="78" description="Velocity at the end of the step per unit contact force held over it (auxiliary bearing A), x" causality="input" variability="continuous">
      <Real unit="s/kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.stepPrediction.displacement.y" valueReference="79" description="Displacement at the end of the step with no contact force (auxiliary bearing A), y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.stepPrediction.velocity.y" valueReference="80" description="Velocity at the end of the step with no contact force (auxiliary bearing A), y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.stepPrediction.compliance.y" valueReference="81" description="Displacement at the end of the step per unit contact force held over it (auxiliary bearing A), y" causality="input" variability="continuous">
      <Real unit="m/N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.stepPrediction.velocityCompliance.y" valueReference="82" description="Velocity at the end of the step per unit contact force held over it (auxiliary bearing A), y" causality="input" variability="continuous">
      <Real unit="s/kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.stepPrediction.horizon" valueReference="83" description="Step of the prediction of auxiliary bearing B (0: none; used only when it is the communication step)" causality="input" variability="continuous">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.stepPrediction.displacement.x" valueReference="84" description="Displacement at the end of the step with no contact force (auxiliary bearing B), x" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.stepPrediction.velocity.x" valueReference="85" description="Velocity at the end of the step with no contact force (auxiliary bearing B), x" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.stepPrediction.compliance.x" valueReference="86" description="Displacement at the end of the step per unit contact force held over it (auxiliary bearing B), x" causality="input" variability="continuous">
      <Real unit="m/N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.stepPrediction.velocityCompliance.x" valueReference="87" description="Velocity at the end of the step per unit contact force held over it (auxiliary bearing B), x" causality="input" variability="continuous">
      <Real unit="s/kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.stepPrediction.displacement.y" valueReference="88" description="Displacement at the end of the step with no contact force (auxiliary bearing B), y" causality="input" variability="continuous">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.stepPrediction.velocity.y" valueReference="89" description="Velocity at the end of the step with no contact force (auxiliary bearing B), y" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.stepPrediction.compliance.y" valueReference="90" description="Displacement at the end of the step per unit contact force held over it (auxiliary bearing B), y" causality="input" variability="continuous">
      <Real unit="m/N" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.stepPrediction.velocityCompliance.y" valueReference="91" description="Velocity at the end of the step per unit contact force held over it (auxiliary bearing B), y" causality="input" variability="continuous">
      <Real unit="s/kg" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.peakContactForce" valueReference="92" description="Largest magnitude of the force the rotor exerts on auxiliary bearing A within the last communication step, over its internal substeps (an impact shorter than the step is not missed)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.peakContactForce" valueReference="93" description="Largest magnitude of the force the rotor exerts on auxiliary bearing B within the last communication step, over its internal substeps (an impact shorter than the step is not missed)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="solver.maxSubstepsPerCall" valueReference="94" description="Most internal substeps one fmi3DoStep/fmi2DoStep takes (about 0.5 s of wall time at the default; at rest 1 s of simulated time at the default solver.maxStep, in contact about 0.1 s): a longer step returns early (FMI 3.0 with earlyReturnAllowed) or ends with fmi2Discard at fmi2LastSuccessfulTime (FMI 2.0), or else is refused with fmi3Discard" causality="parameter" variability="fixed">
      <Integer min="100" max="1000000000" start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="contact.yieldStrength" valueReference="95" description="σ_y: yield strength of the softer of collar and auxiliary-bearing race [Pa], for the  validity flag of the contact (`auxBearing*.elasticLimit`: the Hertz peak pressure over  the 1.79 σ_y of the onset of yield). Not in the paper, which gives E and ν only; 1 GPa:  a quenched-and-tempered alloy-steel collar (42CrMo4 / AISI 4140, 0.75 to 1.1 GPa); the  race&apos;s hardened bearing steel (100Cr6 / 52100) yields near 2 GPa. Used by no force." causality="parameter" variability="fixed">
      <Real unit="Pa" min="100000000" max="5000000000" start="1000000000"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.contactLawRange" valueReference="150" description="Largest normal contact force at auxiliary bearing A over the last communication step relative to the transition force f_t of eq. (3): above 1 the force is beyond the contact law&apos;s range (continued linearly there; warned of once per episode)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.contactLawRange" valueReference="151" description="Largest normal contact force at auxiliary bearing B over the last communication step relative to the transition force f_t of eq. (3): above 1 the force is beyond the contact law&apos;s range (continued linearly there; warned of once per episode)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.contactArc" valueReference="152" description="Angle the contact arc of eq. (4) subtends at the collar&apos;s axis (l/R) at the largest normal force at auxiliary bearing A over the last communication step: at 1 rad (a sixth of the circumference) and beyond the arc is comparable to the collar&apos;s circumference, past Hertz&apos;s small-contact theory (warned of once per episode)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.contactArc" valueReference="153" description="Angle the contact arc of eq. (4) subtends at the collar&apos;s axis (l/R) at the largest normal force at auxiliary bearing B over the last communication step: at 1 rad (a sixth of the circumference) and beyond the arc is comparable to the collar&apos;s circumference, past Hertz&apos;s small-contact theory (warned of once per episode)" causality="output" variability="continuous">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.elasticLimit" valueReference="154" description="Hertz peak contact pressure 4f/(pi l L) at the largest normal force at auxiliary bearing A over the last communication step, over the pressure of the onset of yield, 1.79 contact.yieldStrength (von Mises, line contact): at 1 and beyond the penetration is past what an elastic contact allows (warned of once per episode)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.elasticLimit" valueReference="155" description="Hertz peak contact pressure 4f/(pi l L) at the largest normal force at auxiliary bearing B over the last communication step, over the pressure of the onset of yield, 1.79 contact.yieldStrength (von Mises, line contact): at 1 and beyond the penetration is past what an elastic contact allows (warned of once per episode)" causality="output" variability="continuous">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.coordinate[1]" valueReference="100" description="Modal coordinate of mode 1 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.coordinate[2]" valueReference="101" description="Modal coordinate of mode 2 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.coordinate[3]" valueReference="102" description="Modal coordinate of mode 3 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.coordinate[4]" valueReference="103" description="Modal coordinate of mode 4 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.coordinate[5]" valueReference="104" description="Modal coordinate of mode 5 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.coordinate[6]" valueReference="105" description="Modal coordinate of mode 6 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.coordinate[7]" valueReference="106" description="Modal coordinate of mode 7 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.coordinate[8]" valueReference="107" description="Modal coordinate of mode 8 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.coordinate[9]" valueReference="108" description="Modal coordinate of mode 9 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.coordinate[10]" valueReference="109" description="Modal coordinate of mode 10 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.coordinate[1]" valueReference="110" description="Modal coordinate of mode 1 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.coordinate[2]" valueReference="111" description="Modal coordinate of mode 2 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.coordinate[3]" valueReference="112" description="Modal coordinate of mode 3 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.coordinate[4]" valueReference="113" description="Modal coordinate of mode 4 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.coordinate[5]" valueReference="114" description="Modal coordinate of mode 5 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.coordinate[6]" valueReference="115" description="Modal coordinate of mode 6 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.coordinate[7]" valueReference="116" description="Modal coordinate of mode 7 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.coordinate[8]" valueReference="117" description="Modal coordinate of mode 8 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.coordinate[9]" valueReference="118" description="Modal coordinate of mode 9 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.coordinate[10]" valueReference="119" description="Modal coordinate of mode 10 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)]" causality="local" variability="continuous">
      <Real nominal="0.0012785008308473882"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.velocity[1]" valueReference="120" description="Modal velocity of mode 1 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.velocity[2]" valueReference="121" description="Modal velocity of mode 2 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.velocity[3]" valueReference="122" description="Modal velocity of mode 3 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.velocity[4]" valueReference="123" description="Modal velocity of mode 4 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.velocity[5]" valueReference="124" description="Modal velocity of mode 5 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.velocity[6]" valueReference="125" description="Modal velocity of mode 6 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.velocity[7]" valueReference="126" description="Modal velocity of mode 7 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.velocity[8]" valueReference="127" description="Modal velocity of mode 8 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.velocity[9]" valueReference="128" description="Modal velocity of mode 9 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.x.velocity[10]" valueReference="129" description="Modal velocity of mode 10 in the x plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.velocity[1]" valueReference="130" description="Modal velocity of mode 1 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.velocity[2]" valueReference="131" description="Modal velocity of mode 2 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.velocity[3]" valueReference="132" description="Modal velocity of mode 3 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.velocity[4]" valueReference="133" description="Modal velocity of mode 4 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.velocity[5]" valueReference="134" description="Modal velocity of mode 5 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.velocity[6]" valueReference="135" description="Modal velocity of mode 6 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.velocity[7]" valueReference="136" description="Modal velocity of mode 7 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.velocity[8]" valueReference="137" description="Modal velocity of mode 8 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.velocity[9]" valueReference="138" description="Modal velocity of mode 9 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="modal.y.velocity[10]" valueReference="139" description="Modal velocity of mode 10 in the y plane (mass-normalised modes of the free-free, non-rotating rotor; 1 and 2 rigid) [m kg^(1/2)/s]" causality="local" variability="continuous">
      <Real nominal="0.2532161189416614"/>
    </ScalarVariable>
    <ScalarVariable name="ambA.integrator.x" valueReference="140" description="Integral of the sensed rotor displacement at AMB A, x (PID integrator state)" causality="local" variability="continuous">
      <Real unit="m.s" nominal="0.0032059201445938804"/>
    </ScalarVariable>
    <ScalarVariable name="ambA.integrator.y" valueReference="141" description="Integral of the sensed rotor displacement at AMB A, y (PID integrator state)" causality="local" variability="continuous">
      <Real unit="m.s" nominal="0.0032059201445938804"/>
    </ScalarVariable>
    <ScalarVariable name="ambB.integrator.x" valueReference="142" description="Integral of the sensed rotor displacement at AMB B, x (PID integrator state)" causality="local" variability="continuous">
      <Real unit="m.s" nominal="0.0032059201445938804"/>
    </ScalarVariable>
    <ScalarVariable name="ambB.integrator.y" valueReference="143" description="Integral of the sensed rotor displacement at AMB B, y (PID integrator state)" causality="local" variability="continuous">
      <Real unit="m.s" nominal="0.0032059201445938804"/>
    </ScalarVariable>
    <ScalarVariable name="ambA.command.x" valueReference="144" description="PID force command of AMB A along x after the roll-off filter, before saturation" causality="local" variability="continuous">
      <Real unit="N" nominal="32.059201445938804"/>
    </ScalarVariable>
    <ScalarVariable name="ambA.command.y" valueReference="145" description="PID force command of AMB A along y after the roll-off filter, before saturation" causality="local" variability="continuous">
      <Real unit="N" nominal="32.059201445938804"/>
    </ScalarVariable>
    <ScalarVariable name="ambB.command.x" valueReference="146" description="PID force command of AMB B along x after the roll-off filter, before saturation" causality="local" variability="continuous">
      <Real unit="N" nominal="32.059201445938804"/>
    </ScalarVariable>
    <ScalarVariable name="ambB.command.y" valueReference="147" description="PID force command of AMB B along y after the roll-off filter, before saturation" causality="local" variability="continuous">
      <Real unit="N" nominal="32.059201445938804"/>
    </ScalarVariable>
    <ScalarVariable name="spin.speed" valueReference="148" description="Spin speed Ω (slowed by the friction drag torque)" causality="local" variability="continuous">
      <Real unit="rad/s" nominal="500"/>
    </ScalarVariable>
    <ScalarVariable name="spin.angle" valueReference="149" description="Spin angle φ (phase of the unbalance)" causality="local" variability="continuous">
      <Real unit="rad" nominal="1"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.coordinate[1])" valueReference="2000" description="Time derivative of modal.x.coordinate[1]" causality="local" variability="continuous">
      <Real derivative="102"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.coordinate[2])" valueReference="2001" description="Time derivative of modal.x.coordinate[2]" causality="local" variability="continuous">
      <Real derivative="103"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.coordinate[3])" valueReference="2002" description="Time derivative of modal.x.coordinate[3]" causality="local" variability="continuous">
      <Real derivative="104"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.coordinate[4])" valueReference="2003" description="Time derivative of modal.x.coordinate[4]" causality="local" variability="continuous">
      <Real derivative="105"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.coordinate[5])" valueReference="2004" description="Time derivative of modal.x.coordinate[5]" causality="local" variability="continuous">
      <Real derivative="106"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.coordinate[6])" valueReference="2005" description="Time derivative of modal.x.coordinate[6]" causality="local" variability="continuous">
      <Real derivative="107"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.coordinate[7])" valueReference="2006" description="Time derivative of modal.x.coordinate[7]" causality="local" variability="continuous">
      <Real derivative="108"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.coordinate[8])" valueReference="2007" description="Time derivative of modal.x.coordinate[8]" causality="local" variability="continuous">
      <Real derivative="109"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.coordinate[9])" valueReference="2008" description="Time derivative of modal.x.coordinate[9]" causality="local" variability="continuous">
      <Real derivative="110"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.coordinate[10])" valueReference="2009" description="Time derivative of modal.x.coordinate[10]" causality="local" variability="continuous">
      <Real derivative="111"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.coordinate[1])" valueReference="2010" description="Time derivative of modal.y.coordinate[1]" causality="local" variability="continuous">
      <Real derivative="112"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.coordinate[2])" valueReference="2011" description="Time derivative of modal.y.coordinate[2]" causality="local" variability="continuous">
      <Real derivative="113"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.coordinate[3])" valueReference="2012" description="Time derivative of modal.y.coordinate[3]" causality="local" variability="continuous">
      <Real derivative="114"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.coordinate[4])" valueReference="2013" description="Time derivative of modal.y.coordinate[4]" causality="local" variability="continuous">
      <Real derivative="115"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.coordinate[5])" valueReference="2014" description="Time derivative of modal.y.coordinate[5]" causality="local" variability="continuous">
      <Real derivative="116"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.coordinate[6])" valueReference="2015" description="Time derivative of modal.y.coordinate[6]" causality="local" variability="continuous">
      <Real derivative="117"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.coordinate[7])" valueReference="2016" description="Time derivative of modal.y.coordinate[7]" causality="local" variability="continuous">
      <Real derivative="118"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.coordinate[8])" valueReference="2017" description="Time derivative of modal.y.coordinate[8]" causality="local" variability="continuous">
      <Real derivative="119"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.coordinate[9])" valueReference="2018" description="Time derivative of modal.y.coordinate[9]" causality="local" variability="continuous">
      <Real derivative="120"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.coordinate[10])" valueReference="2019" description="Time derivative of modal.y.coordinate[10]" causality="local" variability="continuous">
      <Real derivative="121"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.velocity[1])" valueReference="2020" description="Time derivative of modal.x.velocity[1]" causality="local" variability="continuous">
      <Real derivative="122"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.velocity[2])" valueReference="2021" description="Time derivative of modal.x.velocity[2]" causality="local" variability="continuous">
      <Real derivative="123"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.velocity[3])" valueReference="2022" description="Time derivative of modal.x.velocity[3]" causality="local" variability="continuous">
      <Real derivative="124"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.velocity[4])" valueReference="2023" description="Time derivative of modal.x.velocity[4]" causality="local" variability="continuous">
      <Real derivative="125"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.velocity[5])" valueReference="2024" description="Time derivative of modal.x.velocity[5]" causality="local" variability="continuous">
      <Real derivative="126"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.velocity[6])" valueReference="2025" description="Time derivative of modal.x.velocity[6]" causality="local" variability="continuous">
      <Real derivative="127"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.velocity[7])" valueReference="2026" description="Time derivative of modal.x.velocity[7]" causality="local" variability="continuous">
      <Real derivative="128"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.velocity[8])" valueReference="2027" description="Time derivative of modal.x.velocity[8]" causality="local" variability="continuous">
      <Real derivative="129"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.velocity[9])" valueReference="2028" description="Time derivative of modal.x.velocity[9]" causality="local" variability="continuous">
      <Real derivative="130"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.x.velocity[10])" valueReference="2029" description="Time derivative of modal.x.velocity[10]" causality="local" variability="continuous">
      <Real derivative="131"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.velocity[1])" valueReference="2030" description="Time derivative of modal.y.velocity[1]" causality="local" variability="continuous">
      <Real derivative="132"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.velocity[2])" valueReference="2031" description="Time derivative of modal.y.velocity[2]" causality="local" variability="continuous">
      <Real derivative="133"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.velocity[3])" valueReference="2032" description="Time derivative of modal.y.velocity[3]" causality="local" variability="continuous">
      <Real derivative="134"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.velocity[4])" valueReference="2033" description="Time derivative of modal.y.velocity[4]" causality="local" variability="continuous">
      <Real derivative="135"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.velocity[5])" valueReference="2034" description="Time derivative of modal.y.velocity[5]" causality="local" variability="continuous">
      <Real derivative="136"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.velocity[6])" valueReference="2035" description="Time derivative of modal.y.velocity[6]" causality="local" variability="continuous">
      <Real derivative="137"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.velocity[7])" valueReference="2036" description="Time derivative of modal.y.velocity[7]" causality="local" variability="continuous">
      <Real derivative="138"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.velocity[8])" valueReference="2037" description="Time derivative of modal.y.velocity[8]" causality="local" variability="continuous">
      <Real derivative="139"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.velocity[9])" valueReference="2038" description="Time derivative of modal.y.velocity[9]" causality="local" variability="continuous">
      <Real derivative="140"/>
    </ScalarVariable>
    <ScalarVariable name="der(modal.y.velocity[10])" valueReference="2039" description="Time derivative of modal.y.velocity[10]" causality="local" variability="continuous">
      <Real derivative="141"/>
    </ScalarVariable>
    <ScalarVariable name="der(ambA.integrator.x)" valueReference="2040" description="Time derivative of ambA.integrator.x" causality="local" variability="continuous">
      <Real derivative="142" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="der(ambA.integrator.y)" valueReference="2041" description="Time derivative of ambA.integrator.y" causality="local" variability="continuous">
      <Real derivative="143" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="der(ambB.integrator.x)" valueReference="2042" description="Time derivative of ambB.integrator.x" causality="local" variability="continuous">
      <Real derivative="144" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="der(ambB.integrator.y)" valueReference="2043" description="Time derivative of ambB.integrator.y" causality="local" variability="continuous">
      <Real derivative="145" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="der(ambA.command.x)" valueReference="2044" description="Time derivative of ambA.command.x" causality="local" variability="continuous">
      <Real derivative="146" unit="N/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(ambA.command.y)" valueReference="2045" description="Time derivative of ambA.command.y" causality="local" variability="continuous">
      <Real derivative="147" unit="N/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(ambB.command.x)" valueReference="2046" description="Time derivative of ambB.command.x" causality="local" variability="continuous">
      <Real derivative="148" unit="N/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(ambB.command.y)" valueReference="2047" description="Time derivative of ambB.command.y" causality="local" variability="continuous">
      <Real derivative="149" unit="N/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(spin.speed)" valueReference="2048" description="Time derivative of spin.speed" causality="local" variability="continuous">
      <Real derivative="150" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="der(spin.angle)" valueReference="2049" description="Time derivative of spin.angle" causality="local" variability="continuous">
      <Real derivative="151" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingA.gap" valueReference="3000" description="Clearance minus the radial excursion of the rotor relative to auxiliary bearing A: zero at contact onset" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="auxBearingB.gap" valueReference="3001" description="Clearance minus the radial excursion of the rotor relative to auxiliary bearing B: zero at contact onset" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="9" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150"/>
      <Unknown index="10" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150"/>
      <Unknown index="11" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150"/>
      <Unknown index="12" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150"/>
      <Unknown index="13" dependencies="102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="14" dependencies="112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="15" dependencies="102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="16" dependencies="112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="17" dependencies="122 123 124 125 126 127 128 129 130 131"/>
      <Unknown index="18" dependencies="132 133 134 135 136 137 138 139 140 141"/>
      <Unknown index="19" dependencies="122 123 124 125 126 127 128 129 130 131"/>
      <Unknown index="20" dependencies="132 133 134 135 136 137 138 139 140 141"/>
      <Unknown index="21" dependencies="102 103 104 105 106 107 108 109 110 111 146 147"/>
      <Unknown index="22" dependencies="112 113 114 115 116 117 118 119 120 121 146 147"/>
      <Unknown index="23" dependencies="102 103 104 105 106 107 108 109 110 111 148 149"/>
      <Unknown index="24" dependencies="112 113 114 115 116 117 118 119 120 121 148 149"/>
      <Unknown index="25" dependencies="102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="26" dependencies="112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="27" dependencies="102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="28" dependencies="112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="29" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141"/>
      <Unknown index="30" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141"/>
      <Unknown index="31" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150"/>
      <Unknown index="32" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150"/>
      <Unknown index="33" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="34" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="35" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="36" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="37" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150"/>
      <Unknown index="38" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150"/>
      <Unknown index="39" dependencies="102 103 104 105 106 107 108 109 110 111"/>
      <Unknown index="40" dependencies="112 113 114 115 116 117 118 119 120 121"/>
      <Unknown index="41" dependencies="150"/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="92" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150"/>
      <Unknown index="93" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150"/>
      <Unknown index="96" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141"/>
      <Unknown index="97" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141"/>
      <Unknown index="98" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141"/>
      <Unknown index="99" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141"/>
      <Unknown index="100" dependencies="1 2 3 4 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141"/>
      <Unknown index="101" dependencies="5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141"/>
    </Outputs>
    <Derivatives>
      <Unknown index="152" dependencies="122" dependenciesKind="discrete"/>
      <Unknown index="153" dependencies="123" dependenciesKind="discrete"/>
      <Unknown index="154" dependencies="124" dependenciesKind="discrete"/>
      <Unknown index="155" dependencies="125" dependenciesKind="discrete"/>
      <Unknown index="156" dependencies="126" dependenciesKind="discrete"/>
      <Unknown index="157" dependencies="127" dependenciesKind="discrete"/>
      <Unknown index="158" dependencies="128" dependenciesKind="discrete"/>
      <Unknown index="159" dependencies="129" dependenciesKind="discrete"/>
      <Unknown index="160" dependencies="130" dependenciesKind="discrete"/>
      <Unknown index="161" dependencies="131" dependenciesKind="discrete"/>
      <Unknown index="162" dependencies="132" dependenciesKind="discrete"/>
      <Unknown index="163" dependencies="133" dependenciesKind="discrete"/>
      <Unknown index="164" dependencies="134" dependenciesKind="discrete"/>
      <Unknown index="165" dependencies="135" dependenciesKind="discrete"/>
      <Unknown index="166" dependencies="136" dependenciesKind="discrete"/>
      <Unknown index="167" dependencies="137" dependenciesKind="discrete"/>
      <Unknown index="168" dependencies="138" dependenciesKind="discrete"/>
      <Unknown index="169" dependencies="139" dependenciesKind="discrete"/>
      <Unknown index="170" dependencies="140" dependenciesKind="discrete"/>
      <Unknown index="171" dependencies="141" dependenciesKind="discrete"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 146 147 148 149 150 151" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="192" dependencies="102 103 104 105 106 107 108 109 110 111" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="193" dependencies="112 113 114 115 116 117 118 119 120 121" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="194" dependencies="102 103 104 105 106 107 108 109 110 111" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="195" dependencies="112 113 114 115 116 117 118 119 120 121" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="196" dependencies="102 103 104 105 106 107 108 109 110 111 122 123 124 125 126 127 128 129 130 131 142 146" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="197" dependencies="112 113 114 115 116 117 118 119 120 121 132 133 134 135 136 137 138 139 140 141 143 147" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="198" dependencies="102 103 104 105 106 107 108 109 110 111 122 123 124 125 126 127 128 129 130 131 144 148" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="199" dependencies="112 113 114 115 116 117 118 119 120 121 132 133 134 135 136 137 138 139 140 141 145 149" dependenciesKind="discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete discrete"/>
      <Unknown index="200" dependencies="1 2 3 4 5 6 7 8 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134 135 136 137 138 139 140 141 150" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="201" dependencies="150" dependenciesKind="discrete"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
