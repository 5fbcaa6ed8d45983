"""A DC motor as a pythonfmu Co-Simulation FMU (the users' side of the coupling).

Constant armature voltage, armature inductance neglected:
    tau = k_t * (V - k_e * w) / R      [N.m]
Inputs: the speed `flange.w` and angle `flange.phi` of the shaft it drives (GearStage's
flange_a). Output: `flange.tau`, the torque the motor applies to that shaft; it connects
straight to GearStage's `flange_a.tau` input (no sign change).
"""
from pythonfmu import Fmi2Causality, Fmi2Slave, Fmi2Variability, Real


class Flange:
    def __init__(self):
        self.w = 0.0
        self.phi = 0.0
        self.tau = 0.0


class DCMotor(Fmi2Slave):
    author = "gearfmu"
    description = "DC motor: tau = k_t*(V - k_e*w)/R"

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.V = 48.0  # V
        self.R = 0.5  # Ohm
        self.k_t = 0.5  # N.m/A
        self.k_e = 0.5  # V.s/rad
        self.flange = Flange()
        self.flange.tau = self.k_t * self.V / self.R
        for name in ("V", "R", "k_t", "k_e"):
            self.register_variable(Real(name, causality=Fmi2Causality.parameter, variability=Fmi2Variability.fixed))
        self.register_variable(Real("flange.w", causality=Fmi2Causality.input, start=0.0))
        self.register_variable(Real("flange.phi", causality=Fmi2Causality.input, start=0.0))
        self.register_variable(Real("flange.tau", causality=Fmi2Causality.output))

    def exit_initialization_mode(self):
        self.flange.tau = self.torque(self.flange.w)

    def torque(self, w):
        return self.k_t * (self.V - self.k_e * w) / self.R

    def do_step(self, current_time, step_size):
        # Output at the end of the step from the input given for it (as any FMU without
        # direct feedthrough would: the master's coupling scheme decides which speed that is).
        self.flange.tau = self.torque(self.flange.w)
        return True
