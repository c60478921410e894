"""fig3: radial stress autocorrelation matrix."""
from pathlib import Path

from analysis.figures import fig3_radial_matrix

fig3_radial_matrix(snakemake.input.data, Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
