"""A third-party rotor for the master's FMI 2.0 tests, exported with pythonfmu (FMI 2.0
Co-Simulation): the model of pyrotor.py (pythonfmu3), line for line the same arithmetic, so
that a system with this FMU gives the pythonfmu3 rotor's numbers exactly. A rigid rotor mass at
the node of auxiliary bearing A, under gravity (-y), touching the bearing through a penalty
contact once its radial offset from the bearing exceeds the clearance.

Besides Reals it has an Integer output (steps that ended in contact), a Boolean output (in
contact) and a String parameter, so that every FMI 2.0 type crosses the importer. `maxStep` > 0
makes do_step refuse (fmi2Discard) any step longer than it. Every quantity the step changes is
a registered variable: pythonfmu's fmi2GetFMUstate saves exactly those."""
import math

from pythonfmu import Boolean, Fmi2Causality, Fmi2Slave, Fmi2Variability, Integer, Real, String


class PyRotor2(Fmi2Slave):
    author = "aab tests"
    description = "Rigid rotor mass on one auxiliary bearing, penalty contact, gravity along -y"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.mass = 10.0
        self.gravity = 9.81
        self.clearance = 0.5e-3
        self.contactStiffness = 2.0e7
        self.contactDamping = 2.0e4
        self.x0 = 0.0
        self.y0 = -0.5e-3
        self.maxStep = 0.0
        self.label = "pyrotor2"
        self.xr = 0.0
        self.yr = 0.0
        self.vx = 0.0
        self.vy = 0.0
        self.bx = 0.0
        self.by = 0.0
        self.bvx = 0.0
        self.bvy = 0.0
        self.fx = 0.0
        self.fy = 0.0
        self.contactSteps = 0
        self.inContact = False
        for name in ["mass", "gravity", "clearance", "contactStiffness", "contactDamping",
                     "x0", "y0", "maxStep"]:
            self.register_variable(Real(name, causality=Fmi2Causality.parameter,
                                        variability=Fmi2Variability.fixed))
        self.register_variable(String("label", causality=Fmi2Causality.parameter,
                                      variability=Fmi2Variability.fixed))
        for attr, name in [("bx", "auxBearingA.displacement.x"),
                           ("by", "auxBearingA.displacement.y"),
                           ("bvx", "auxBearingA.velocity.x"),
                           ("bvy", "auxBearingA.velocity.y")]:
            self.register_variable(Real(name, causality=Fmi2Causality.input,
                                        getter=self._getter(attr), setter=self._setter(attr)))
        for attr, name in [("fx", "auxBearingA.contactForce.x"),
                           ("fy", "auxBearingA.contactForce.y"),
                           ("xr", "rotorA.x"), ("yr", "rotorA.y")]:
            self.register_variable(Real(name, causality=Fmi2Causality.output,
                                        getter=self._getter(attr), setter=self._setter(attr)))
        # FMI 2.0's default variability is continuous, which only a Real may have.
        self.register_variable(Integer("contactSteps", causality=Fmi2Causality.output,
                                       variability=Fmi2Variability.discrete))
        self.register_variable(Boolean("inContact", causality=Fmi2Causality.output,
                                       variability=Fmi2Variability.discrete))
        for attr in ["vx", "vy"]:
            self.register_variable(Real(attr, causality=Fmi2Causality.local))

    def _getter(self, attr):
        return lambda: getattr(self, attr)

    def _setter(self, attr):
        return lambda v: setattr(self, attr, v)

    def exit_initialization_mode(self):
        self.xr, self.yr = self.x0, self.y0
        self.vx = self.vy = 0.0
        self._contact()

    def _contact(self):
        ex, ey = self.xr - self.bx, self.yr - self.by
        r = math.hypot(ex, ey)
        pen = r - self.clearance
        if pen <= 0.0 or r == 0.0:
            self.fx = self.fy = 0.0
            return
        nx, ny = ex / r, ey / r
        rate = (self.vx - self.bvx) * nx + (self.vy - self.bvy) * ny
        fn = max(0.0, self.contactStiffness * pen + self.contactDamping * rate)
        self.fx, self.fy = fn * nx, fn * ny

    def do_step(self, current_time, step_size):
        if self.maxStep > 0.0 and step_size > self.maxStep:
            return False
        n = max(1, math.ceil(step_size / 1e-6 - 1e-9))
        dt = step_size / n
        for _ in range(n):
            self._contact()
            self.vx += dt * (-self.fx) / self.mass
            self.vy += dt * (-self.fy / self.mass - self.gravity)
            self.xr += dt * self.vx
            self.yr += dt * self.vy
            # the bearing moves at its last known velocity within the step
            self.bx += dt * self.bvx
            self.by += dt * self.bvy
        self._contact()
        self.inContact = self.fx != 0.0 or self.fy != 0.0
        if self.inContact:
            self.contactSteps += 1
        return True
