"""Runs a scenario with fmpy.simulate_fmu and writes the outputs as CSV (used by the Rust
master test to compare the two masters): run_scenario.py <scenario> <out.csv> <names...>"""
import sys

import numpy as np
from conftest import GEARSTAGE, read_scenario, simulate

name, out, names = sys.argv[1], sys.argv[2], sys.argv[3:]
stop, step, sv = read_scenario(name)
r = simulate(GEARSTAGE, stop, step, sv, names)
np.savetxt(out, np.column_stack([r[n] for n in ["time"] + names]), delimiter=",", fmt="%.17g")
