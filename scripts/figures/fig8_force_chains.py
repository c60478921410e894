"""Fig. 8: force chains with and without friction."""
from pathlib import Path

from analysis.figures import fig8_force_chains

fig8_force_chains(snakemake.input.frictional, snakemake.input.frictionless,  # noqa: F821
                  Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
