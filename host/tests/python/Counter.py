"""Test FMU for the seedsim host (built with pythonfmu): n counts the steps taken.

After the k-th step n = k. `fail_at` > 0 makes the step that would reach it fail (do_step
returns False, an fmi2Error), to test partial results.
"""
from pythonfmu import Fmi2Causality, Fmi2Variability, Fmi2Slave, Real
from pythonfmu.enums import Fmi2Status


class Counter(Fmi2Slave):
    author = "seedsim tests"
    description = "n = number of steps taken"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.n = 0.0
        self.fail_at = 0.0
        self.register_variable(Real("n", causality=Fmi2Causality.output, description="steps taken"))
        self.register_variable(Real("fail_at", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed, description="fail the step reaching this count (0: never)"))

    def do_step(self, current_time, step_size):
        if self.fail_at > 0 and self.n + 1 >= self.fail_at:
            self.log("step %d refused on purpose" % (self.n + 1), Fmi2Status.error)
            return False
        self.n += 1
        return True
