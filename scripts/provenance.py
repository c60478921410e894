"""Workflow step: results/summary/provenance.md (versions, commit, configuration)."""

from analysis.summary import provenance_markdown

provenance_markdown(snakemake.params.config, snakemake.output[0])  # noqa: F821
