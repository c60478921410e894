"""Workflow step: one figure (rule `figure`): analysis.figures.make (the module's read, then draw)."""
from pathlib import Path

from analysis.figures import make

inputs = {name: Path(path) for name, path in snakemake.input.items() if name != "code"}  # noqa: F821
make(snakemake.wildcards.figure, inputs, dict(snakemake.params.settings),  # noqa: F821
     Path(snakemake.output.pdf).with_suffix(""))  # noqa: F821
Path(snakemake.log[0]).write_text(f"wrote {snakemake.output.pdf} and .png\n")  # noqa: F821
