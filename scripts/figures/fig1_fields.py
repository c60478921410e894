"""Fig. 1: coarse-grained stress fields of one frictional packing."""
from pathlib import Path

from analysis.figures import fig1_fields

fig1_fields(snakemake.input.data, snakemake.params.cutoff, Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
