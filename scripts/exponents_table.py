"""Workflow step: results/summary/exponents.csv (one row per condition and size)."""

from pathlib import Path

from analysis.summary import exponents_table

exponents_table(zip(snakemake.params.conditions, snakemake.input.ensembles, strict=True), snakemake.output[0])  # noqa: F821
Path(snakemake.log[0]).write_text(f"wrote {snakemake.output[0]}\n")  # noqa: F821
