"""Workflow step: results/summary/packings.csv (one row per packing)."""

from analysis.summary import packings_table

packings_table(zip(snakemake.input, snakemake.params.spectra, strict=True), snakemake.output[0])  # noqa: F821
