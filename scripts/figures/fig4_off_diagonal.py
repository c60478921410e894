"""fig4: angle-averaged off-diagonal radial correlations."""
from pathlib import Path

from analysis.figures import fig4_off_diagonal

fig4_off_diagonal(snakemake.input.data, Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
