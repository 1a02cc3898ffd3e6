within;
package AabExamples "A Modelica rotor on the aab ActiveAuxiliaryBearing FMU (see docs/modelica.md)"
  extends Modelica.Icons.ExamplesPackage;

  model PointRotor
    "Rotor section at one auxiliary bearing: a point mass in the bearing plane, compression-only contact"
    import SI = Modelica.Units.SI;
    parameter SI.Mass m = 15 "Rotor mass carried by this auxiliary bearing";
    parameter SI.Length clearance = 0.4e-3 "Radial clearance between rotor and bearing";
    parameter SI.TranslationalSpringConstant k = 1e8 "Contact stiffness (linear)";
    parameter SI.TranslationalDampingConstant d = 2e3 "Contact damping, acting only in contact";
    parameter SI.Acceleration g = 9.81 "Gravity, along -y";
    parameter SI.Length eps = 1e-9 "Regularisation of the distance at the centre";
    Modelica.Blocks.Interfaces.RealInput bearingX(unit = "m")
      "Bearing displacement x (FMU output displacement.x)";
    Modelica.Blocks.Interfaces.RealInput bearingY(unit = "m")
      "Bearing displacement y (FMU output displacement.y)";
    Modelica.Blocks.Interfaces.RealInput bearingVx(unit = "m/s")
      "Bearing velocity x (FMU output velocity.x)";
    Modelica.Blocks.Interfaces.RealInput bearingVy(unit = "m/s")
      "Bearing velocity y (FMU output velocity.y)";
    Modelica.Blocks.Interfaces.RealOutput forceOnBearingX(unit = "N")
      "Force the rotor exerts on the bearing, x (FMU input contactForce.x)";
    Modelica.Blocks.Interfaces.RealOutput forceOnBearingY(unit = "N")
      "Force the rotor exerts on the bearing, y (FMU input contactForce.y)";
    SI.Position x(start = 0, fixed = true) "Rotor centre, x";
    SI.Position y(start = 0, fixed = true) "Rotor centre, y (up)";
    SI.Velocity vx(start = 0, fixed = true);
    SI.Velocity vy(start = 0, fixed = true);
    SI.Length r "Distance of the rotor centre from the bearing centre";
    SI.Length delta "Penetration beyond the clearance (negative: a gap)";
    SI.Velocity deltaDot "Rate of penetration";
    SI.Force fn "Normal contact force, compression only";
  equation
    der(x) = vx;
    der(y) = vy;
    r = sqrt((x - bearingX)^2 + (y - bearingY)^2 + eps^2);
    delta = r - clearance;
    deltaDot = ((x - bearingX)*(vx - bearingVx) + (y - bearingY)*(vy - bearingVy))/r;
    fn = if delta > 0 then max(0, k*delta + d*deltaDot) else 0;
    // The contact pushes the bearing outwards along the line of centres, the rotor inwards.
    forceOnBearingX = fn*(x - bearingX)/r;
    forceOnBearingY = fn*(y - bearingY)/r;
    m*der(vx) = -forceOnBearingX;
    m*der(vy) = -forceOnBearingY - m*g;
  end PointRotor;

  model DropOnRigidBearing "The rotor alone, dropping onto a fixed bearing (no FMU needed)"
    extends Modelica.Icons.Example;
    PointRotor rotor;
  equation
    rotor.bearingX = 0;
    rotor.bearingY = 0;
    rotor.bearingVx = 0;
    rotor.bearingVy = 0;
    annotation(experiment(StopTime = 0.1, Tolerance = 1e-8));
  end DropOnRigidBearing;

  model DropOnActiveBearing
    "The rotor dropping onto the ActiveAuxiliaryBearing FMU, imported as Model Exchange"
    extends Modelica.Icons.Example;
    PointRotor rotor;
    // The wrapper OpenModelica's importFMU generates: class <modelIdentifier>_me_FMU, every
    // "." of a variable name turned into "_" (docs/modelica.md).
    ActiveAuxiliaryBearing_me_FMU bearing(pid_enabled = true);
    Modelica.Blocks.Sources.Constant noDisturbance(k = 0)
      "No external force on the piezo stacks";
  equation
    connect(rotor.forceOnBearingX, bearing.contactForce_x);
    connect(rotor.forceOnBearingY, bearing.contactForce_y);
    connect(bearing.displacement_x, rotor.bearingX);
    connect(bearing.displacement_y, rotor.bearingY);
    connect(bearing.velocity_x, rotor.bearingVx);
    connect(bearing.velocity_y, rotor.bearingVy);
    connect(noDisturbance.y, bearing.actuatorDisturbance_xNeg);
    connect(noDisturbance.y, bearing.actuatorDisturbance_xPos);
    connect(noDisturbance.y, bearing.actuatorDisturbance_yNeg);
    connect(noDisturbance.y, bearing.actuatorDisturbance_yPos);
    annotation(experiment(StopTime = 0.1, Tolerance = 1e-8));
  end DropOnActiveBearing;
end AabExamples;
