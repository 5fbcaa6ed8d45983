"""A fan-law load as a pythonfmu Co-Simulation FMU: tau = -c*w*|w| [N.m].

Input `flange.w` (GearStage's flange_b.w); output `flange.tau`, the torque the fan applies
to the wheel shaft (connects straight to GearStage's `flange_b.tau`)."""
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class Flange:
    def __init__(self):
        self.w = 0.0
        self.tau = 0.0


class FanLoad(Fmi2Slave):
    author = "gearfmu"
    description = "Fan law: tau = -c*w*|w|"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.c = 0.05  # N.m.s2/rad2
        self.flange = Flange()
        self.register_variable(Real("c", causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))
        self.register_variable(Real("flange.w", causality=Fmi2Causality.input, start=0.0))
        self.register_variable(Real("flange.tau", causality=Fmi2Causality.output))

    def exit_initialization_mode(self):
        self.flange.tau = -self.c * self.flange.w * abs(self.flange.w)

    def do_step(self, current_time, step_size):
        self.flange.tau = -self.c * self.flange.w * abs(self.flange.w)
        return True
