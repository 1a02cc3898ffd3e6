"""A third-party rotor for the master's tests, exported with pythonfmu3: a rigid rotor mass at
the node of auxiliary bearing A, under gravity (-y), touching the bearing through a penalty
contact (stiffness, damping) once its radial offset from the bearing exceeds the clearance.

It uses the contract's names (auxBearingA.*, rotorA.*), so it connects to an
ActiveAuxiliaryBearing exactly as RotorAMB does. At rest the force it exerts on the bearing
is its weight, m g, along -y."""
import math

from pythonfmu3 import Fmi3Causality, Fmi3Slave, Fmi3Variability, Float64
from pythonfmu3.unit import Unit


class PyRotor(Fmi3Slave):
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
        self.time = 0.0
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
        self.register_units([Unit("m", m=1), Unit("m/s", m=1, s=-1), Unit("N", kg=1, m=1, s=-2),
                             Unit("kg", kg=1), Unit("N/m", kg=1, s=-2), Unit("N.s/m", kg=1, s=-1),
                             Unit("m/s2", m=1, s=-2), Unit("s", s=1)])
        self.register_variable(Float64("time", causality=Fmi3Causality.independent,
                                       variability=Fmi3Variability.continuous, unit="s"))
        for name, unit in [("mass", "kg"), ("gravity", "m/s2"), ("clearance", "m"),
                           ("contactStiffness", "N/m"), ("contactDamping", "N.s/m"),
                           ("x0", "m"), ("y0", "m")]:
            self.register_variable(Float64(name, causality=Fmi3Causality.parameter,
                                           variability=Fmi3Variability.fixed, unit=unit))
        for attr, name, unit in [("bx", "auxBearingA.displacement.x", "m"),
                                 ("by", "auxBearingA.displacement.y", "m"),
                                 ("bvx", "auxBearingA.velocity.x", "m/s"),
                                 ("bvy", "auxBearingA.velocity.y", "m/s")]:
            self.register_variable(Float64(name, causality=Fmi3Causality.input, unit=unit,
                                           getter=self._getter(attr), setter=self._setter(attr)))
        for attr, name, unit in [("fx", "auxBearingA.contactForce.x", "N"),
                                 ("fy", "auxBearingA.contactForce.y", "N"),
                                 ("xr", "rotorA.x", "m"), ("yr", "rotorA.y", "m")]:
            self.register_variable(Float64(name, causality=Fmi3Causality.output, unit=unit,
                                           getter=self._getter(attr)))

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
        self.time = current_time + step_size
        return True
