"""Workflow step: results/summary/claims.md, or claims_N{n}.md at one size of a study in
progress (the paper's claims beside the measurements)."""

from pathlib import Path

from analysis.summary import claims_markdown

roles = snakemake.params.roles  # noqa: F821
inputs = dict(snakemake.input.items())  # noqa: F821
# the comparisons named in the params are exactly those whose ensembles are inputs
for kind, named in (("rolling", snakemake.params.rolling_sensitivity), ("test", snakemake.params.protocol_tests)):  # noqa: F821
    given = {key[len(kind) + 1:] for key in inputs
             if key.startswith(f"{kind}_") and not key.startswith(f"{kind}_reference_")}
    if given != set(named):
        raise ValueError(f"claims: {kind} comparisons {sorted(named)} in the params, {sorted(given)} among the inputs")
ensembles = {roles[name]: inputs[name] for name in roles}
structures = {name: inputs[f"structure_{name}"] for name in ("frictional", "frictionless")
              if f"structure_{name}" in inputs}
sensitivity = {c: (inputs[f"rolling_{c}"], inputs[f"rolling_reference_{c}"], reference)
               for c, reference in snakemake.params.rolling_sensitivity.items()}  # noqa: F821
# a role's condition at the sizes below the largest: inputs smaller_{condition}_N{n}
smaller = {}
for key, path in inputs.items():
    if key.startswith("smaller_"):
        condition, n = key[len("smaller_"):].rsplit("_N", 1)
        smaller.setdefault(condition, {})[int(n)] = path
tests = {c: (inputs[f"test_{c}"], inputs[f"test_reference_{c}"], reference, choice)
         for c, (reference, choice) in snakemake.params.protocol_tests.items()}  # noqa: F821
claims_markdown(ensembles, roles, snakemake.output[0], snakemake.params.confidence, structures,  # noqa: F821
                tuple(snakemake.params.low_shells), snakemake.params.resamples,  # noqa: F821
                inputs["packings"], sensitivity, tests, dict(snakemake.params.not_yet_run), smaller)  # noqa: F821
Path(snakemake.log[0]).write_text(f"wrote {snakemake.output[0]}\n")  # noqa: F821
