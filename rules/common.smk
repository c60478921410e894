# Shared helpers: conditions, wildcard constraints, paths.

import json
import math
import os
import re
import sys
from pathlib import Path

from analysis.figures import FIGURES

# conda environment for --sdm conda (the README's set-up uses .venv instead)
STUDY_ENV = "../envs/study.yaml"

CONDITIONS = {c["name"]: c for c in config["conditions"]}
SIZES = [int(n) for n in config["sizes"]]
ANALYSIS = config["analysis"]  # validated: the schema filled every default
RESULTS = config["results"]  # the folder of every output (config `results`)
ROLES = config["figures"]
LARGEST = max(SIZES)


wildcard_constraints:
    condition="|".join(CONDITIONS) or "NONE",
    n=r"\d+",
    seed=r"\d+",
    figure="|".join(FIGURES),


def condition_sizes(condition):
    """The sizes N of a condition: its own `sizes` (some of the study's), else the study's."""
    return sorted(int(n) for n in CONDITIONS[condition].get("sizes", SIZES))


def study_samples(n):
    """The study's packings per condition at N: `samples`, one number for every size or one
    per entry of `sizes` (a large N afforded fewer samples)."""
    samples = config["samples"]
    return int(samples[SIZES.index(int(n))] if isinstance(samples, list) else samples)


def condition_seeds(condition, n):
    """The seeds of a condition's packings at N: 1..samples (its own `samples`, else the
    study's at N); conditions that share a seed share its start state."""
    return list(range(1, int(CONDITIONS[condition].get("samples", study_samples(n))) + 1))


def condition_runs():
    """Every (condition, N) ensemble of the study."""
    return [(c, n) for c in CONDITIONS for n in condition_sizes(c)]


def condition_packings(condition, n):
    return [packing_path(condition, n, seed) for seed in condition_seeds(condition, n)]


def condition_spectra(condition, n):
    return [spectrum_path(condition, n, seed) for seed in condition_seeds(condition, n)]


def missing_roles(names):
    """The roles among ``names`` that no condition of the study plays (config `figures:`)."""
    return sorted({name for name in names if ROLES[name] not in CONDITIONS})


def role(name):
    """The condition that plays a role of the paper's figures (config `figures:`)."""
    condition = ROLES[name]
    if condition not in CONDITIONS:
        raise ValueError(f"config figures.{name} = {condition!r} is not one of the conditions {sorted(CONDITIONS)}")
    return condition


def packing_path(condition, n, seed):
    return f"{RESULTS}/packings/{condition}/N{n}/seed{seed}.nc"


def spectrum_path(condition, n, seed):
    return f"{RESULTS}/spectra/{condition}/N{n}/seed{seed}.nc"


def ensemble_path(condition, n):
    return f"{RESULTS}/ensembles/{condition}/N{n}.nc"


def structure_path(condition, n):
    return f"{RESULTS}/structure/{condition}/N{n}.nc"


def summary_path(name):
    """A table of the study: packings.csv, exponents.csv, claims.md, provenance.md."""
    return f"{RESULTS}/summary/{name}"


def figure_path(figure, ext):
    """A figure of the study (``figure`` a name of analysis.figures.FIGURES or a wildcard)."""
    return f"{RESULTS}/figures/{figure}.{ext}"


def structure_shells(n):
    """Shells of S(k) along the compression: k = 2 pi n / L up to analysis.structure_k_max,
    L the cell side of N disks at the target (at least the nu window's last shell)."""
    return max(int(ANALYSIS["structure_k_max"] * box_length_estimate(n) / (2 * math.pi)), ANALYSIS["nu_shells"][1])


def nu_shells(n):
    """The nu window's shells at N (analysis.nu_shells, the last capped at analysis.nu_k_max
    on the estimated cell side): fixed per N before any packing, so that every condition
    at one N is fitted over the same shells (their cells differ by a few per cent)."""
    return list(fit_windows().nu_shells_at(box_length_estimate(n)))


def box_length_estimate(n):
    """The cell side of N disks at the target, estimated before any packing (analysis.windows)."""
    from analysis.windows import estimated_box_length

    engine = next(iter(ENGINE.values()))
    return estimated_box_length(int(n), engine["radius_small"], engine["radius_large"])


def workflow_engine(settings):
    """Every engine parameter: this workflow's own config/engine.yaml (whichever copy of the
    engine is installed) updated by ``settings``, validated; a bad key or value stops the
    workflow here, before any job, naming it."""
    from engine.params import ConfigError, engine_parameters

    try:
        return engine_parameters(settings, defaults_file=Path(workflow.basedir) / "config" / "engine.yaml").as_dict()
    except ConfigError as error:
        raise ValueError(f"config: {error}") from None


CONDITION_KEYS = ("mu", "model", "protocol", "rolling")  # engine keys a condition sets as its own keys


def condition_engine(condition):
    """A condition's engine parameters: the study's `engine:` overrides, then the
    condition's own `engine:` values, then its mu, model and protocol, and its rolling
    convention where it gives one."""
    c = CONDITIONS[condition]
    own = {key: c[key] for key in CONDITION_KEYS if key in c}
    return workflow_engine(config["engine"] | c.get("engine", {}) | own)


def check_conditions_and_roles():
    """Condition names are unique, and a figure role the config sets names a condition
    (a role left at its default may miss: that figure is skipped, with a message)."""
    names = [c["name"] for c in config["conditions"]]
    repeated = sorted({name for name in names if names.count(name) > 1})
    if repeated:
        raise ValueError(f"config conditions: the name {repeated[0]!r} is given to more than one condition")
    for role_name, condition in USER_FIGURE_ROLES.items():
        if condition not in CONDITIONS:
            raise ValueError(f"config figures.{role_name} = {condition!r} is not one of the conditions "
                             f"{sorted(CONDITIONS)}")
    if isinstance(config["samples"], list) and len(config["samples"]) != len(SIZES):
        raise ValueError(f"config samples: {len(config['samples'])} numbers for {len(SIZES)} sizes {SIZES} "
                         "(one per size, in the order of sizes, or a single number)")
    for name, c in CONDITIONS.items():
        foreign = sorted(set(condition_sizes(name)) - set(SIZES))
        if foreign:
            raise ValueError(f"config conditions: {name}.sizes holds N = {foreign[0]}, not one of the study's "
                             f"sizes {SIZES}")
        if condition_sizes(name) != sorted(SIZES) and name in ROLES.values():
            raise ValueError(f"config conditions: {name}.sizes: {name} plays a role of the paper's figures and "
                             f"claims (config figures:), which need every size of the study")


def check_engine_section():
    per_condition = sorted(set(config["engine"]) & {"mu", "model", "protocol"})
    if per_condition:
        raise ValueError(f"config engine.{per_condition[0]}: set per condition (conditions: mu, model, "
                         "protocol), not in the engine section")
    for c in config["conditions"]:
        own = sorted(set(c.get("engine", {})) & set(CONDITION_KEYS))
        if own:
            raise ValueError(f"config conditions: {c['name']}.engine.{own[0]}: a key of the condition itself "
                             f"({c['name']}.{own[0]}), not of its engine section")


def fit_windows():
    """The analysis section's fit windows (analysis.windows.FitWindows)."""
    from analysis.windows import FitWindows

    return FitWindows(tuple(ANALYSIS["nu_shells"]), tuple(ANALYSIS["eta_window_fraction"]), ANALYSIS["radii"],
                      ANALYSIS["nu_k_max"])


def check_fit_windows():
    """Bad or empty fit windows stop the workflow here, naming the key (analysis.windows)."""
    from analysis.windows import window_problems

    windows = fit_windows()
    for n in SIZES:
        problems = window_problems(windows, ANALYSIS["n_max"], box_length_estimate(n))
        if problems:
            raise ValueError(f"config (N = {n}): " + "; ".join(problems))


def check_no_orphan_spectra():
    """A spectrum whose packing is gone (removed to be made again) stops the workflow here,
    naming it: Snakemake does not remake a missing intermediate file whose consumers'
    inputs exist, so the spectrum would stand for a packing that no longer exists."""
    orphans = [spectrum_path(c, n, s) for c, n in condition_runs() for s in condition_seeds(c, n)
               if os.path.exists(spectrum_path(c, n, s)) and not os.path.exists(packing_path(c, n, s))]
    if orphans:
        raise ValueError(f"{len(orphans)} spectrum file(s) without their packing, e.g. {orphans[0]}: delete them "
                         "(their packings are to be made again), then run again")


check_conditions_and_roles()
check_engine_section()
check_no_orphan_spectra()
ENGINE = {name: condition_engine(name) for name in CONDITIONS}


def rolling_sensitivity():
    """{condition: (role condition, N)} for each condition outside the roles whose engine
    parameters differ from a role's condition's in the rolling convention alone (a
    sensitivity test, claims.md), at the largest N of the condition; a condition whose
    parameters equal a role condition's is the same packings under another name (said)."""
    def without_rolling(engine):
        return {key: value for key, value in engine.items() if key != "rolling"}

    roles = {name: without_rolling(ENGINE[name]) for name in ROLES.values() if name in ENGINE}
    found = {}
    for name, engine in ENGINE.items():
        if name in roles:
            continue
        for reference, rest in roles.items():
            if engine == ENGINE[reference]:
                print(f"note: condition {name} has the engine parameters of {reference}: the same packings "
                      "under another name", file=sys.stderr)
            elif without_rolling(engine) == rest:
                found[name] = (reference, max(condition_sizes(name)))
    return found


ROLLING_SENSITIVITY = rolling_sensitivity()


def protocol_tests():
    """{condition: (role condition, N, choice)} for each condition outside the roles with an
    `engine:` section of its own whose other engine parameters are a role's condition's: a
    test of the protocol choices that section sets ("key: value, ...", after the condition's
    `about`, the choice in words, where it gives one), against that role at the condition's
    largest N ("What could make nu ~ 1" in claims.md)."""
    from engine.params import COST_BOUNDS

    found = {}
    for c in config["conditions"]:
        name, own = c["name"], c.get("engine", {})
        chosen = {key: value for key, value in own.items() if key not in COST_BOUNDS}  # a bound on cost is no choice
        if not chosen or name in ROLES.values():
            continue
        rest = {key: value for key, value in ENGINE[name].items() if key not in own}
        for reference in ROLES.values():
            if reference in ENGINE and rest == {k: v for k, v in ENGINE[reference].items() if k not in own}:
                choice = ", ".join(f"{key}: {json.dumps(value)}" for key, value in chosen.items())  # YAML's spelling
                if c.get("about"):
                    choice = f"{c['about']} ({choice})"
                found[name] = (reference, max(condition_sizes(name)), choice)
                break
    misplaced = [c["name"] for c in config["conditions"] if c.get("about") and c["name"] not in found]
    if misplaced:
        raise ValueError(f"config conditions {misplaced}: 'about' names the choice of a test of the protocol, a "
                         "condition that is no role's, with engine values of its own (besides cost bounds such as "
                         "max_cycles) and otherwise a role's condition's engine values")
    return found


PROTOCOL_TESTS = protocol_tests()


def plugin_digest():
    from engine.build_plugin import source_digest

    return source_digest()


PLUGIN_DIGEST = plugin_digest()
check_fit_windows()


def engine_json(settings):
    """Engine parameters as the JSON a packing job gets (a params value: a change of
    config/engine.yaml, of a study's engine section or of a condition reruns exactly the
    packings it affects).  A parameter added since packings were made, at the value that
    does what the engine did before it, is left out (the engine fills it in): a packing or
    benchmark record made before it existed keeps its record and stands."""
    from engine.params import without_neutral_later

    return json.dumps(without_neutral_later(settings), sort_keys=True)


def engine_settings(wildcards):
    """All engine parameters of the packing's condition, as JSON (engine_json)."""
    return engine_json(ENGINE[wildcards.condition])


def figure_inputs():
    """{figure: {input name: path}} for the figures whose roles the study has; a figure
    whose condition is missing is skipped with a message (a one-condition sweep)."""
    largest = LARGEST
    table = {
        "fig1_fields": {"spectrum": ("frictional", lambda c: spectrum_path(c, largest, 1))},
        "fig2_cartesian_matrix": {"ensemble": ("frictional", lambda c: ensemble_path(c, largest))},
        "fig3_radial_matrix": {"ensemble": ("frictional", lambda c: ensemble_path(c, largest))},
        "fig4_off_diagonal": {"ensemble": ("frictional", lambda c: ensemble_path(c, largest))},
        "fig5_pressure_torque": {role: (role, lambda c: ensemble_path(c, largest))
                                 for role in ("frictional", "frictional_B", "frictionless")},
        "fig6_variance_frictional": {"ensemble": ("frictional", lambda c: ensemble_path(c, largest))},
        "fig7_variance_frictionless": {"ensemble": ("frictionless", lambda c: ensemble_path(c, largest))},
        "fig8_force_chains": {role: (role, lambda c: packing_path(c, largest, 1))
                              for role in ("frictional", "frictionless")},
        "fig9_switch_protocol": {"packing": ("switch", lambda c: packing_path(c, largest, 1)),
                                 "ensemble": ("switch", lambda c: ensemble_path(c, largest))},
    }
    available = {}
    for figure, inputs in table.items():
        missing = missing_roles(r for r, _ in inputs.values())
        if missing:
            print(f"skipping {figure}: no condition plays {', '.join(missing)} (config figures:)", file=sys.stderr)
            continue
        available[figure] = {name: path(ROLES[r]) for name, (r, path) in inputs.items()}
    available["protocol_trace"] = {name: packing_path(name, max(condition_sizes(name)), 1) for name in CONDITIONS}
    available["structure_compression"] = {name: structure_path(name, max(condition_sizes(name)))
                                          for name in CONDITIONS}
    if PROTOCOL_TESTS:
        available["protocol_tests"] = {
            **{f"test_{c}": ensemble_path(c, n) for c, (_, n, _) in PROTOCOL_TESTS.items()},
            **{f"reference_{c}": ensemble_path(r, n) for c, (r, n, _) in PROTOCOL_TESTS.items()}}
    if len(SIZES) >= 2:
        available["finite_size"] = {"exponents": summary_path("exponents.csv")}
        available["low_k_sizes"] = {f"{c}_N{n}": ensemble_path(c, n) for c in dict.fromkeys(ROLES.values())
                                    if c in CONDITIONS for n in condition_sizes(c)}
    else:
        print("skipping finite_size and low_k_sizes: the study has one size (config sizes:)", file=sys.stderr)
    return available


FIGURE_INPUTS = figure_inputs()
FIGURE_PARAMS = {"fig1_fields": {"cutoff": ANALYSIS["field_cutoff"]},
                 "structure_compression": {"low_shells": nu_shells(max(SIZES))}}


def figure_code(figure):
    """The figure's module and every module of src/analysis and src/formats it imports:
    editing any of them redraws the figure, and only the figures that use it."""
    return imported_code(Path(workflow.basedir) / "src" / "analysis" / "figures" / f"{figure}.py")


def analysis_code(module):
    """src/analysis/{module}.py and every module of src/analysis and src/formats it imports:
    editing any of them remakes the spectra or ensembles that module writes."""
    return imported_code(Path(workflow.basedir) / "src" / "analysis" / f"{module}.py")


def table_code(script):
    """scripts/{script}.py's modules of src/analysis and src/formats (a table's contents and
    verdicts): editing analysis.verdicts remakes claims.md, and only the tables that use it."""
    return imported_code(Path(workflow.basedir) / "scripts" / f"{script}.py")


def imported_code(entry):
    """``entry`` and every module of src/analysis and src/formats it imports, directly or
    through another (relative or absolute imports, packages' __init__ too)."""
    src = Path(workflow.basedir) / "src"
    todo, modules = [entry], set()
    while todo:
        source = todo.pop()
        if source in modules or not source.is_file():
            continue
        modules.add(source)
        if source.name != "__init__.py":
            todo.append(source.parent / "__init__.py")
        text = source.read_text()
        imported = [(source.parent.parents[len(dots) - 2] if len(dots) > 1 else source.parent) / name
                    for dots, name in re.findall(r"^\s*from (\.+)(\w*) import", text, re.MULTILINE)]
        imported += [src / package / name for package, name in
                     re.findall(r"^\s*from (analysis|formats)\.(\w+) import", text, re.MULTILINE)]
        for target in imported:
            todo += [target.with_suffix(".py"), target / "__init__.py"]
    return sorted(str(m) for m in modules)


def asks_for_a_benchmark(arguments):
    """Whether the command line names the target `benchmarks`, a file of {results}/benchmarks/
    other than the study's own rule timings (benchmarks/rules/), or (a job a cluster
    executor started: --target-jobs / --allowed-rules) a benchmark rule."""
    folder, own = f"{RESULTS}/benchmarks/", f"{RESULTS}/benchmarks/rules/"
    for argument in (a for a in arguments if not a.startswith("-")):
        path = os.path.normpath(argument)
        if (argument == "benchmarks" or argument.split(":")[0].startswith("bench_")
                or (f"{path}/".startswith(folder) and not f"{path}/".startswith(own))):
            return True
    return False


def complete_at(condition, n):
    """Whether N is a size of the condition and every one of its packings there is on disk."""
    return n in condition_sizes(condition) and all(os.path.exists(path) for path in condition_packings(condition, n))


def complete_roles(n):
    """The roles whose condition has every packing at N on disk, for the claims of a study
    in progress at one N (the reference's N = 16000, made condition by condition); the
    frictional role must be among them."""
    n = int(n)
    complete = {name: role(name) for name in ("frictional", "frictional_B", "frictionless", "switch")
                if complete_at(role(name), n)}
    if "frictional" not in complete:
        raise ValueError(f"claims_N{n}.md: the frictional role ({role('frictional')}) has not every packing "
                         f"at N = {n} yet")
    return complete


def complete_comparisons_at(n):
    """The rolling-sensitivity conditions ({condition: reference}) and the tests of a protocol
    choice ({condition: [reference, choice]}) compared at N whose packings there, and their
    reference role's, are all on disk: claims_N{n}.md shows them as claims.md does."""
    n = int(n)
    references = set(complete_roles(n).values())
    rolling = {c: r for c, (r, size) in ROLLING_SENSITIVITY.items()
               if size == n and r in references and complete_at(c, n)}
    tests = {c: [r, choice] for c, (r, size, choice) in PROTOCOL_TESTS.items()
             if size == n and r in references and complete_at(c, n)}
    return rolling, tests


def comparisons_not_yet_run_at(n):
    """{condition: what it varies} for the rolling-sensitivity conditions and protocol tests
    compared at N that complete_comparisons_at leaves out: claims_N{n}.md lists them."""
    n = int(n)
    rolling, tests = complete_comparisons_at(n)
    pending = {c: f"the rolling convention, against {r}" for c, (r, size) in ROLLING_SENSITIVITY.items()
               if size == n and c not in rolling}
    pending.update({c: f"{choice}, against {r}" for c, (r, size, choice) in PROTOCOL_TESTS.items()
                    if size == n and c not in tests})
    return pending


def conditions_at(n):
    """The conditions that claims_N{n}.md reads at N: the complete roles', then the complete
    comparisons' (complete_comparisons_at)."""
    rolling, tests = complete_comparisons_at(n)
    return list(complete_roles(n).values()) + list(rolling) + list(tests)


def claims_inputs_at(n):
    """The inputs of claims_N{n}.md: the complete roles' ensembles and structure at N, the
    complete comparisons' ensembles with their references', and their packings table."""
    roles = complete_roles(n)
    rolling, tests = complete_comparisons_at(n)
    n = int(n)
    return {**{name: ensemble_path(c, n) for name, c in roles.items()},
            **{f"structure_{name}": structure_path(roles[name], n)
               for name in ("frictional", "frictionless") if name in roles},
            **{f"rolling_{c}": ensemble_path(c, n) for c in rolling},
            **{f"rolling_reference_{c}": ensemble_path(r, n) for c, r in rolling.items()},
            **{f"test_{c}": ensemble_path(c, n) for c in tests},
            **{f"test_reference_{c}": ensemble_path(r, n) for c, (r, _) in tests.items()},
            **smaller_ensembles(roles.values(), n, complete_only=True),
            "packings": summary_path(f"packings_N{n}.csv"), "code": table_code("claims")}


def smaller_ensembles(conditions, n, complete_only=False):
    """{smaller_{condition}_N{m}: ensemble} of each condition at its sizes m below N (only
    those whose packings are all on disk, for a study in progress): the claims' section on
    where the low-k excess sits across sizes."""
    return {f"smaller_{c}_N{m}": ensemble_path(c, m) for c in dict.fromkeys(conditions)
            for m in condition_sizes(c) if m < int(n) and (not complete_only or complete_at(c, m))}
