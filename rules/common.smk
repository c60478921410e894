# Shared helpers: conditions, wildcard constraints, paths.

import json

# conda environment for --sdm conda (the README's set-up uses .venv instead)
STUDY_ENV = "../envs/study.yaml"

CONDITIONS = {c["name"]: c for c in config["conditions"]}
SIZES = [int(n) for n in config["sizes"]]
SEEDS = list(range(1, int(config["samples"]) + 1))
ANALYSIS = config.get("analysis", {})
ROLES = config.get("figures", {})
LARGEST = max(SIZES)

FIGURES = [
    "fig1_fields", "fig2_cartesian_matrix", "fig3_radial_matrix", "fig4_off_diagonal",
    "fig5_pressure_torque", "fig6_variance_frictional", "fig7_variance_frictionless",
    "fig8_force_chains", "fig9_switch_protocol",
]

wildcard_constraints:
    condition="|".join(CONDITIONS) or "NONE",
    n=r"\d+",
    seed=r"\d+",
    figure="|".join(FIGURES),


def role(name):
    """The condition that plays a role of the paper's figures (config `figures:`)."""
    condition = ROLES.get(name, {"frictional": "frictional_A", "frictional_B": "frictional_B",
                                 "frictionless": "frictionless", "switch": "switch"}[name])
    if condition not in CONDITIONS:
        raise ValueError(f"config figures.{name} = {condition!r} is not one of the conditions {sorted(CONDITIONS)}")
    return condition


def packing_path(condition, n, seed):
    return f"results/packings/{condition}/N{n}/seed{seed}.nc"


def spectrum_path(condition, n, seed):
    return f"results/spectra/{condition}/N{n}/seed{seed}.nc"


def ensemble_path(condition, n):
    return f"results/ensembles/{condition}/N{n}.nc"


def engine_settings(wildcards):
    """Engine overrides of the study plus the condition's mu, model and protocol, as JSON
    (a params value: changing any of them reruns exactly the packings they affect)."""
    c = CONDITIONS[wildcards.condition]
    settings = dict(config.get("engine", {}))
    settings.update(mu=c["mu"], model=c["model"], protocol=c["protocol"])
    return json.dumps(settings, sort_keys=True)
