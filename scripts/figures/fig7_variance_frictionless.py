"""fig7: pressure variance on circles without friction."""
from pathlib import Path

from analysis.figures import fig7_variance_frictionless

fig7_variance_frictionless(snakemake.input.data, Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
