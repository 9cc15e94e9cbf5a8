"""Test FMU for the seedsim host (built with pythonfmu): y = k*u + p, x = integral of u.

Outputs are computed in do_step from the input held over the step, so after a step from t to
t + h, y is k*u(t) + p and x has grown by u(t)*h.
"""
from pythonfmu import Fmi2Causality, Fmi2Variability, Fmi2Slave, Real


class Gain(Fmi2Slave):
    author = "seedsim tests"
    description = "y = k*u + p; x integrates u"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.u = 0.0
        self.k = 2.0
        self.p = 0.0
        self.y = 0.0
        self.x = 0.0
        self.register_variable(Real("u", causality=Fmi2Causality.input, description="input"))
        self.register_variable(Real("k", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable, description="gain"))
        self.register_variable(Real("p", causality=Fmi2Causality.parameter, variability=Fmi2Variability.tunable, description="offset"))
        self.register_variable(Real("y", causality=Fmi2Causality.output, description="k*u + p"))
        self.register_variable(Real("x", causality=Fmi2Causality.output, description="integral of u"))

    def do_step(self, current_time, step_size):
        self.x += self.u * step_size
        self.y = self.k * self.u + self.p
        return True
