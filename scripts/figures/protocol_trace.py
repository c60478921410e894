"""P(phi) and z(phi) along the jamming protocol of seed 1 of every condition."""
from pathlib import Path

from analysis.figures import protocol_trace

packings = {name: path for name, path in snakemake.input.items() if name != "code"}  # noqa: F821
protocol_trace(packings, Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
