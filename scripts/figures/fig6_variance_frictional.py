"""fig6: pressure variance on circles with friction."""
from pathlib import Path

from analysis.figures import fig6_variance_frictional

fig6_variance_frictional(snakemake.input[0], Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
