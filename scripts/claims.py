"""Workflow step: results/summary/claims.md (the paper's claims beside the measurements)."""

from pathlib import Path

from analysis.summary import claims_markdown

roles = snakemake.params.roles  # noqa: F821
ensembles = {roles[name]: path for name, path in snakemake.input.items()}  # noqa: F821
claims_markdown(ensembles, roles, snakemake.output[0], snakemake.params.confidence)  # noqa: F821
Path(snakemake.log[0]).write_text(f"wrote {snakemake.output[0]}\n")  # noqa: F821
