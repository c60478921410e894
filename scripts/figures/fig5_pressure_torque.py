"""Fig. 5: pressure and torque autocorrelations for mu = 1 (models A, B) and mu = 0."""
from pathlib import Path

from analysis.figures import fig5_pressure_torque

ensembles = {name: snakemake.input[name] for name in ("frictional", "frictional_B", "frictionless")}  # noqa: F821
fig5_pressure_torque(ensembles, Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
