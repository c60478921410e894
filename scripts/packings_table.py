"""Workflow step: results/summary/packings.csv (one row per packing)."""

from pathlib import Path

from analysis.summary import packings_table

packings_table(zip(snakemake.input.packings, snakemake.params.spectra, strict=True), snakemake.output[0])  # noqa: F821
Path(snakemake.log[0]).write_text(f"wrote {snakemake.output[0]}\n")  # noqa: F821
