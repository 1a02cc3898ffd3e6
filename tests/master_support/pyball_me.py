"""A bouncing ball for the master's Model Exchange tests, exported with pythonfmu3 as an FMI 3.0
Model Exchange FMU: height h and velocity v are continuous states (h' = v, v' = -g), h is the
event indicator, and at an impact (h <= 0 falling) the event update reverses the velocity with
the coefficient of restitution e (v <- -e v). Between impacts the motion is a parabola, so the
impact times are known in closed form: t1 = sqrt(2 h0 / g), then flights of 2 e^k v1 / g."""
from pythonfmu3 import (Fmi3Causality, Fmi3Initial, Fmi3SlaveBase, Fmi3Variability, Float64,
                        ModelExchange, Fmi3UpdateDiscreteStatesResult)


class PyBallMe(Fmi3SlaveBase, ModelExchange):
    author = "aab tests"
    description = "Bouncing ball (Model Exchange): states h, v; indicator h; v <- -e v at impact"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.time = 0.0
        self.h = 1.0
        self.v = 0.0
        self.der_h = 0.0
        self.der_v = 0.0
        self.g = 9.81
        self.e = 0.7
        self.register_variable(Float64("time", causality=Fmi3Causality.independent,
                                       variability=Fmi3Variability.continuous))
        self.register_variable(Float64("h", causality=Fmi3Causality.output, start=1.0,
                                       variability=Fmi3Variability.continuous,
                                       initial=Fmi3Initial.exact), has_event_indicator=True)
        self.register_variable(Float64("der_h", causality=Fmi3Causality.local,
                                       variability=Fmi3Variability.continuous, derivative=1))
        self.register_variable(Float64("v", causality=Fmi3Causality.output, start=0.0,
                                       variability=Fmi3Variability.continuous,
                                       initial=Fmi3Initial.exact))
        self.register_variable(Float64("der_v", causality=Fmi3Causality.local,
                                       variability=Fmi3Variability.continuous, derivative=3))
        self.register_variable(Float64("g", causality=Fmi3Causality.parameter,
                                       variability=Fmi3Variability.fixed, start=9.81))
        self.register_variable(Float64("e", causality=Fmi3Causality.parameter,
                                       variability=Fmi3Variability.fixed, start=0.7))

    def get_continuous_state_derivatives(self):
        self.der_h = self.v
        self.der_v = -self.g
        return [self.der_h, self.der_v]

    def get_event_indicators(self):
        return [self.h]

    def update_discrete_states(self):
        r = Fmi3UpdateDiscreteStatesResult()
        if self.h <= 0.0 and self.v < 0.0:
            self.h = 0.0
            self.v = -self.e * self.v
            r.valuesOfContinuousStatesChanged = True
        return r
