"""fig6: pressure variance on circles with friction."""
from pathlib import Path

from analysis.figures import fig6_variance_frictional

fig6_variance_frictional(snakemake.input.data, Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
