"""Workflow step: results/summary/claims.md (the paper's claims beside the measurements)."""

from pathlib import Path

from analysis.summary import claims_markdown

roles = snakemake.params.roles  # noqa: F821
ensembles = {roles[name]: snakemake.input[name] for name in roles}  # noqa: F821
structures = {name: snakemake.input[f"structure_{name}"] for name in ("frictional", "frictionless")}  # noqa: F821
sensitivity = {c: (snakemake.input[f"rolling_{c}"], snakemake.input[f"rolling_reference_{c}"], reference)  # noqa: F821
               for c, reference in snakemake.params.rolling_sensitivity.items()}  # noqa: F821
tests = {c: (snakemake.input[f"test_{c}"], snakemake.input[f"test_reference_{c}"], reference, choice)  # noqa: F821
         for c, (reference, choice) in snakemake.params.protocol_tests.items()}  # noqa: F821
claims_markdown(ensembles, roles, snakemake.output[0], snakemake.params.confidence, structures,  # noqa: F821
                tuple(snakemake.params.low_shells), snakemake.params.resamples,  # noqa: F821
                snakemake.input.packings, sensitivity, tests)  # noqa: F821
Path(snakemake.log[0]).write_text(f"wrote {snakemake.output[0]}\n")  # noqa: F821
