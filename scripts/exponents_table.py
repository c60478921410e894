"""Workflow step: results/summary/exponents.csv (one row per condition and size)."""

from analysis.summary import exponents_table

exponents_table(zip(snakemake.params.conditions, snakemake.input, strict=True), snakemake.output[0])  # noqa: F821
