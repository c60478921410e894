"""fig2: Cartesian stress autocorrelation matrix."""
from pathlib import Path

from analysis.figures import fig2_cartesian_matrix

fig2_cartesian_matrix(snakemake.input.data, Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
