"""Workflow step: results/summary/provenance.md (versions, commit, configuration)."""

from pathlib import Path

from analysis.summary import provenance_markdown

provenance_markdown(snakemake.params.config, snakemake.output[0])  # noqa: F821
Path(snakemake.log[0]).write_text(f"wrote {snakemake.output[0]}\n")  # noqa: F821
