"""A first-order lag for the master's Model Exchange tests, exported with pythonfmu3 with both
interfaces: x' = -k x + u, output x, input u. As Model Exchange its state is x; as
Co-Simulation a step holds u and advances x exactly (x <- u/k + (x - u/k) e^(-k h)), so a
chain A.x -> B.u has closed forms both ways: B integrated together with A (all Model Exchange)
gives x_B = t e^(-t) for k = 1, x_A(0) = 1, x_B(0) = 0; B fed by a Co-Simulation A holds
A's value over each step."""
import math

from pythonfmu3 import (CoSimulation, Fmi3Causality, Fmi3Initial, Fmi3SlaveBase, Fmi3Variability,
                        Float64, ModelExchange)


class PyDecay(Fmi3SlaveBase, ModelExchange, CoSimulation):
    author = "aab tests"
    description = "First-order lag x' = -k x + u (Model Exchange and Co-Simulation)"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.time = 0.0
        self.x = 1.0
        self.der_x = 0.0
        self.u = 0.0
        self.k = 1.0
        self.register_variable(Float64("time", causality=Fmi3Causality.independent,
                                       variability=Fmi3Variability.continuous))
        self.register_variable(Float64("x", causality=Fmi3Causality.output, start=1.0,
                                       variability=Fmi3Variability.continuous,
                                       initial=Fmi3Initial.exact))
        self.register_variable(Float64("der_x", causality=Fmi3Causality.local,
                                       variability=Fmi3Variability.continuous, derivative=1))
        self.register_variable(Float64("u", causality=Fmi3Causality.input, start=0.0,
                                       variability=Fmi3Variability.continuous))
        self.register_variable(Float64("k", causality=Fmi3Causality.parameter,
                                       variability=Fmi3Variability.fixed, start=1.0))

    def get_continuous_state_derivatives(self):
        self.der_x = -self.k * self.x + self.u
        return [self.der_x]

    def do_step(self, current_time, step_size):
        s = self.u / self.k
        self.x = s + (self.x - s) * math.exp(-self.k * step_size)
        self.time = current_time + step_size
        return True
