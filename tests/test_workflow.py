"""The Snakemake workflow: DAGs of the shipped configs, SLURM profile, the ci study end to
end, nothing to redo on a second run, figures alone after a figure script changes, and
bad configs refused before any job runs."""

from __future__ import annotations

import csv
import json
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from engine.code_digest import engine_code_digest

ROOT = Path(__file__).resolve().parents[1]
WORKFLOW_FILES = ("Snakefile", "rules", "scripts", "config", "docs", "profiles", "envs", "benchmarks")
OUTPUTS = [
    "results/summary/packings.csv", "results/summary/exponents.csv", "results/summary/claims.md",
    "results/summary/provenance.md",
    *[f"results/figures/{name}.{ext}" for name in (
        "fig1_fields", "fig2_cartesian_matrix", "fig3_radial_matrix", "fig4_off_diagonal", "fig5_pressure_torque",
        "fig6_variance_frictional", "fig7_variance_frictionless", "fig8_force_chains", "fig9_switch_protocol",
        "protocol_trace", "structure_compression", "protocol_tests")
      for ext in ("pdf", "png")],
]


def snakemake(workdir: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    env = dict(os.environ, PATH=f"{Path(sys.prefix) / 'bin'}{os.pathsep}{os.environ.get('PATH', '')}")
    result = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "2", *args], cwd=workdir, env=env,
                            capture_output=True, text=True, timeout=1800)
    if check and result.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{result.stdout[-4000:]}\n{result.stderr[-4000:]}")
    return result


@pytest.fixture(scope="module")
def project(tmp_path_factory) -> Path:
    """A copy of the workflow (the library is the installed one)."""
    target = tmp_path_factory.mktemp("study")
    for name in WORKFLOW_FILES:
        source = ROOT / name
        (shutil.copytree if source.is_dir() else shutil.copy2)(source, target / name)
    for package in ("analysis", "formats"):  # the code the figure and table rules depend on (the DAG only)
        shutil.copytree(ROOT / "src" / package, target / "src" / package,
                        ignore=shutil.ignore_patterns("__pycache__"))
    return target


@pytest.mark.parametrize("config", ["config/config.yaml", "config/ci.yaml", "config/paper.yaml",
                                    "config/reference.yaml"])
def test_dag_of_every_shipped_config_builds(project, config):
    """Every shipped config builds its DAG; one with several sizes draws the finite-size
    figure, one with a single size says it skips it; outputs go to the config's folder."""
    import yaml

    study = yaml.safe_load((project / config).read_text())
    result = snakemake(project, "-n", "--configfile", config)
    assert "packing" in result.stdout and "fig9_switch_protocol" in result.stdout
    assert f"{study.get('results', 'results')}/figures/structure_compression.pdf" in result.stdout
    if len(study["sizes"]) > 1:
        assert "finite_size.pdf" in result.stdout
    else:
        assert "skipping finite_size" in result.stderr


def test_the_k_cap_gives_every_condition_of_one_n_the_same_shells(project):
    """config/reference.yaml's nu_k_max = 1: shells 1-4 at N = 1024, 1-6 at N = 2048 and 1-16
    at N = 16000 (on the estimated cell side), the same for every condition, whose cells
    differ by ~3 %."""
    result = snakemake(project, "-n", "-p", "--configfile", "config/reference.yaml")
    shells = {}
    for match in re.finditer(r"--out \S+/ensembles/(\w+)/N(\d+)\.nc --nu-shells (\d+) (\d+) ", result.stdout):
        condition, n, lo, hi = match.groups()
        shells.setdefault(int(n), set()).add((int(lo), int(hi)))
    assert shells == {1024: {(1, 4)}, 2048: {(1, 6)}, 16000: {(1, 16)}}


def test_the_committed_reference_packings_are_not_made_again(project):
    """results/reference/packings as committed: a dry run of config/reference.yaml lists a
    packing job for each packing not yet committed and for none of the others (once the
    run is complete, none), so redrawing the reference never reruns a simulation."""
    committed = sorted((ROOT / "results" / "reference" / "packings").glob("*/N*/seed*.nc"))
    study = yaml.safe_load((project / "config" / "reference.yaml").read_text())
    samples = study["samples"] if isinstance(study["samples"], list) else [study["samples"]] * len(study["sizes"])
    at_size = dict(zip(study["sizes"], samples, strict=True))
    planned = sum(c.get("samples", at_size[n]) for c in study["conditions"] for n in c.get("sizes", study["sizes"]))
    reference = project / "results" / "reference"
    reference.mkdir(parents=True)
    (reference / "packings").symlink_to(ROOT / "results" / "reference" / "packings")
    try:
        result = snakemake(project, "-n", "--configfile", "config/reference.yaml")
    finally:
        shutil.rmtree(reference)  # the link only, not the committed files
        if not any((project / "results").iterdir()):  # later tests check that a refused run leaves no results/
            (project / "results").rmdir()
    jobs = re.search(r"^packing +(\d+)$", result.stdout, re.MULTILINE)
    assert (int(jobs.group(1)) if jobs else 0) == planned - len(committed), result.stdout[-2000:]


def test_a_spectrum_without_its_packing_stops_the_workflow(project):
    """A packing removed to be made again, its spectrum left: refused before any job, the
    file named (Snakemake itself would keep the spectrum and never remake the packing)."""
    orphan = project / "results" / "orphan" / "spectra" / "frictional_A" / "N64" / "seed2.nc"
    orphan.parent.mkdir(parents=True)
    orphan.write_bytes(b"an old spectrum")
    result = snakemake(project, "-n", "--configfile", "config/ci.yaml", "--config", "results=results/orphan",
                       check=False)
    assert result.returncode != 0 and "1 spectrum file(s) without their packing" in result.stderr + result.stdout
    assert "results/orphan/spectra/frictional_A/N64/seed2.nc" in result.stderr + result.stdout
    shutil.rmtree(project / "results" / "orphan")
    if not any((project / "results").iterdir()):  # later tests check that a refused run leaves no results/
        (project / "results").rmdir()


def test_dag_of_the_benchmark_target_builds(project):
    result = snakemake(project, "-n", "benchmarks")
    for rule in ("bench_run", "bench_sweep", "bench_fast_path", "bench_throughput", "bench_large_n", "bench_samples",
                 "bench_study_rules", "bench_paper_scale_packing", "packing"):
        assert rule in result.stdout, rule


def packing_engine(result: subprocess.CompletedProcess) -> dict:
    """The engine parameters of the first packing command of a dry run (-p)."""
    import json
    import re

    match = re.search(r"--engine-json '([^']*)'", result.stdout)
    assert match, result.stdout[-2000:]
    return json.loads(match.group(1))


def test_a_configfile_is_a_complete_overlay_of_engine_yaml(project):
    """--configfile config/paper.yaml: the packing commands carry the paper's schedule from
    config/engine.yaml, overridden only by paper.yaml's engine section; nothing of
    config/config.yaml (the default study) leaks in."""
    import yaml

    defaults = yaml.safe_load((project / "config" / "engine.yaml").read_text())
    result = snakemake(project, "-n", "-p", "results/packings/frictional_A/N16000/seed1.nc",
                       "--configfile", "config/paper.yaml")
    engine = packing_engine(result)
    assert engine["relaxation"] == "fixed"  # paper.yaml
    for key in ("strain_rate", "stage_strain", "relaxation_time", "global_damping", "initial_packing_fraction",
                "rest_speed_fraction", "check_interval", "max_relaxation_time", "relaxed_force_tolerance"):
        assert engine[key] == pytest.approx(float(defaults[key])), key
    assert engine["strain_rate"] == pytest.approx(5e-4) and engine["stage_strain"] == pytest.approx(5e-3)
    assert engine["relaxation_time"] == pytest.approx(50.0) and engine["initial_packing_fraction"] == 0.3
    assert engine["mu"] == 1.0 and engine["model"] == "A" and engine["protocol"] == "standard"


def assert_refused_before_any_job(project: Path, section: str, value: str, message: str) -> None:
    """The ci config with ``section`` replaced by ``value`` (YAML) stops the dry run naming it."""
    import yaml

    study = yaml.safe_load((project / "config" / "ci.yaml").read_text())
    study[section] = yaml.safe_load(value)
    (project / "bad_section.yaml").write_text(yaml.safe_dump(study))
    result = snakemake(project, "-n", "--configfile", "bad_section.yaml", check=False)
    assert result.returncode != 0
    assert message in result.stdout + result.stderr
    assert not (project / "results").exists()


@pytest.mark.parametrize("engine,message", [
    ("{mu: 0.5}", "engine.mu: set per condition"),
    ("{protocol: standard}", "engine.protocol: set per condition"),
    ("{strain_rate: fast}", "engine.strain_rate = 'fast': expected a number"),
    ("{compression_steps: 100}", "engine.compression_steps is no longer a parameter"),
    ("{stiffness: 3}", "engine.stiffness: unknown engine parameter"),
])
def test_bad_engine_section_fails_before_any_job(project, engine, message):
    assert_refused_before_any_job(project, "engine", engine, message)


@pytest.mark.parametrize("analysis,message", [
    ("{nu_shells: [4, 2]}", "analysis.nu_shells = [4, 2]"),
    ("{n_max: 8, nu_shells: [1, 12]}", "exceeds n_max = 8"),
    ("{eta_window_fraction: [0.2, 0.1]}", "analysis.eta_window_fraction = [0.2, 0.1]"),
    ("{nu_k_max: 0.1}", "analysis.nu_k_max = 0.1: leaves shells 1..0"),
])
def test_bad_fit_windows_fail_before_any_job(project, analysis, message):
    assert_refused_before_any_job(project, "analysis", analysis, message)


def test_jobs_run_without_the_venv_on_the_path(project):
    """`.venv/bin/snakemake` alone (not through ./study.sh): the jobs' bare `python` is the
    interpreter running Snakemake."""
    target = "results/packings/frictional_A/N64/seed1.nc"
    env = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/tmp")}
    result = subprocess.run([sys.executable, "-m", "snakemake", "--cores", "1", target, "--configfile",
                             "config/ci.yaml"], cwd=project, env=env, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    assert (project / target).exists()
    shutil.rmtree(project / "results")


def test_the_conda_env_holds_the_projects_dependencies():
    """envs/study.yaml cannot install the project by path (Snakemake builds it from a copy):
    it lists pyproject.toml's dependencies, exactly, and its post-deploy script installs
    the project from the project's real folder, wherever Snakemake was started."""
    import tomllib

    import yaml

    env = yaml.safe_load((ROOT / "envs" / "study.yaml").read_text())
    pip = next(item["pip"] for item in env["dependencies"] if isinstance(item, dict))
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    assert sorted(pip) == sorted(d.split("#")[0].strip() for d in project["dependencies"])
    assert not any(item.startswith("-e") or ".." in item for item in pip)
    post_deploy = ROOT / "envs" / "study.post-deploy.sh"
    assert os.access(post_deploy, os.X_OK)


def test_the_post_deploy_script_installs_the_project_from_its_real_path(tmp_path):
    """Snakemake (deployment/conda.py) copies envs/study.post-deploy.sh into its conda prefix
    and runs the copy (`<shebang interpreter> <copy>`) inside the env, from the folder it was
    started in, with the environment of the Snakefile (which exports STUDY_PROJECT_DIR).
    Run a copy the same way from another folder, with a `python` that records its arguments."""
    fake = tmp_path / "bin"
    fake.mkdir()
    record = tmp_path / "python_args"
    (fake / "python").write_text(f'#!/bin/sh\necho "$@" > {record}\n')
    (fake / "python").chmod(0o755)
    elsewhere = tmp_path / "run_folder"
    elsewhere.mkdir()
    deploy = (ROOT / "envs" / "study.yaml").with_suffix(".post-deploy.sh")
    copy = tmp_path / "conda" / "0123abcd.post-deploy.sh"
    copy.parent.mkdir()
    shutil.copy(deploy, copy)
    interpreter = deploy.read_text().splitlines()[0][2:].strip().split()
    env = {**os.environ, "PATH": f"{fake}{os.pathsep}{os.environ['PATH']}", "STUDY_PROJECT_DIR": str(ROOT)}
    subprocess.run([*interpreter, str(copy)], cwd=elsewhere, check=True, env=env)
    assert record.read_text().split() == ["-m", "pip", "install", "--no-deps", "-e", str(ROOT)]
    assert "os.environ.update(STUDY_PROJECT_DIR=workflow.basedir)" in (ROOT / "Snakefile").read_text()
    # by hand, without the variable: the folder above the script
    env.pop("STUDY_PROJECT_DIR")
    subprocess.run([*interpreter, str(deploy)], cwd=elsewhere, check=True, env=env)
    assert record.read_text().split()[-1] == str(ROOT)


def test_lint_is_clean(project):
    result = snakemake(project, "--lint")
    assert "Congratulations, your workflow is in a good condition" in result.stdout + result.stderr


def test_a_one_condition_sweep_skips_what_it_cannot_draw(project):
    import yaml

    study = yaml.safe_load((project / "config" / "ci.yaml").read_text())
    study["conditions"] = [c for c in study["conditions"] if c["name"] == "frictional_A"]
    (project / "one_condition.yaml").write_text(yaml.safe_dump(study))
    result = snakemake(project, "-n", "--configfile", "one_condition.yaml")
    output = result.stdout + result.stderr
    assert "skipping fig5_pressure_torque" in output and "skipping claims.md" in output
    assert "localrules directive specifies rules that are not present" not in output
    assert "results/figures/fig6_variance_frictional.pdf" in output  # what it can draw it draws


def test_slurm_profile_is_accepted(project):
    """The SLURM profile alone (no local profile mixed in): MPI ranks as tasks launched by
    srun, one CPU each, the profile's own latency wait."""
    result = snakemake(project, "-n", "-p", "--configfile", "config/ci.yaml", "--config", "mpi_ranks=4",
                       "--profile", "profiles/slurm")
    assert "fig1_fields" in result.stdout
    assert "srun -n 4 python -m engine.simulate" in result.stdout
    assert "--expect-ranks 4" in result.stdout  # the packing refuses a launch that is not one 4-rank world
    packing = result.stdout[result.stdout.index("rule packing:"):]
    packing = packing[:packing.index("Shell command")]
    assert "tasks=4" in packing and "mpi=srun" in packing and "threads:" not in packing  # 1 thread, 4 tasks
    # Snakemake loads profiles/default as the workflow profile, which would win key by key
    # over the named profile (e.g. its latency wait): there is none
    assert not (project / "profiles" / "default").exists()
    assert yaml.safe_load((project / "profiles" / "slurm" / "config.yaml").read_text())["latency-wait"] >= 60


def test_one_figure_needs_only_its_inputs(project):
    result = snakemake(project, "-n", "results/figures/fig8_force_chains.pdf", "--configfile", "config/ci.yaml")
    assert "packing" in result.stdout
    assert "spectrum" not in result.stdout and "ensemble" not in result.stdout


@pytest.mark.parametrize("change,key", [
    ("samples: 1", "samples"),
    ("conditions: [{name: x, mu: -1, model: A, protocol: standard}]", "mu"),
    ("conditions: [{name: x, mu: 1, model: C, protocol: standard}]", "model"),
    ("sizes: [63]", "sizes"),
    ("sizes: [64, 64]", "sizes"),  # one size twice: a finite-size fit of one size
    ("results: results/../../etc", "results"),  # outputs outside results/
    ("colour: red", "colour"),
    ("conditions: [{name: x, mu: 1, model: A, protocol: standard, about: ''}]", "about"),
])
def test_bad_config_fails_before_any_job(project, change, key):
    bad = project / "bad.yaml"
    bad.write_text((project / "config" / "ci.yaml").read_text() + f"\n{change}\n")
    result = snakemake(project, "-n", "--configfile", "bad.yaml", check=False)
    assert result.returncode != 0
    output = result.stdout + result.stderr
    assert key in output and "validat" in output.lower()
    assert not (project / "results").exists()


@pytest.mark.parametrize("change,message", [
    ("conditions: [{name: x, mu: 1, model: A, protocol: standard}, {name: x, mu: 0, model: A, protocol: standard}]",
     "config conditions: the name 'x' is given to more than one condition"),
    ("figures: {frictional: frictionalA}", "config figures.frictional = 'frictionalA' is not one of the conditions"),
    ("samples: [2, 3]", "config samples: 2 numbers for 1 sizes [64] (one per size"),
    # 'about' words the choice of a test of the protocol; on any other condition it would be lost
    ("conditions: [{name: x, mu: 1, model: A, protocol: standard, about: a choice}]",
     "config conditions ['x']: 'about' names the choice of a test of the protocol"),
])
def test_a_config_the_schema_cannot_judge_fails_before_any_job_naming_the_key(project, change, message):
    bad = project / "bad.yaml"
    bad.write_text((project / "config" / "ci.yaml").read_text() + f"\n{change}\n")
    result = snakemake(project, "-n", "--configfile", "bad.yaml", check=False)
    assert result.returncode != 0 and message in result.stdout + result.stderr
    assert not (project / "results").exists()


def test_a_reduced_sensitivity_condition_runs_its_own_sizes_and_seeds(project):
    """A condition with its own rolling convention, sizes and samples: its packings are
    those (seeds 1..2 at N = 64 only, with rolling radius_weighted), and the claims compare
    it with the frictional role at that N (it differs from it in the rolling law alone)."""
    study = yaml.safe_load((project / "config" / "ci.yaml").read_text())
    study["sizes"] = [32, 64]
    study["conditions"].append({"name": "rolled", "mu": 1.0, "model": "A", "protocol": "standard",
                                "rolling": "radius_weighted", "sizes": [64], "samples": 2})
    # differs from every role in more than the rolling law: no sensitivity row
    study["conditions"].append({"name": "other", "mu": 0.5, "model": "A", "protocol": "standard",
                                "rolling": "radius_weighted", "sizes": [64], "samples": 2})
    (project / "sensitivity.yaml").write_text(yaml.safe_dump(study))
    result = snakemake(project, "-n", "-p", "--configfile", "sensitivity.yaml")
    out = result.stdout
    rolled = sorted(set(re.findall(r"results/packings/rolled/N\d+/seed\d+\.nc", out)))
    assert rolled == ["results/packings/rolled/N64/seed1.nc", "results/packings/rolled/N64/seed2.nc"]
    command = out[out.index("--out results/packings/rolled/N64/seed1.nc") - 3000:
                  out.index("--out results/packings/rolled/N64/seed1.nc")]
    assert '"rolling": "radius_weighted"' in command.split("--engine-json")[-1]
    claims = out[out.index("rule claims:"):]
    claims = claims[:claims.index("output:")]
    assert "results/ensembles/rolled/N64.nc" in claims and "results/ensembles/frictional_A/N64.nc" in claims
    assert "results/ensembles/other/N64.nc" not in claims
    reference = out[:out.index("--out results/packings/frictional_A/N64/seed1.nc")].split("--engine-json")[-1]
    assert '"rolling": "paper"' in reference  # the role's packings keep config/engine.yaml's law
    assert "results/packings/frictional_A/N32/seed3.nc" in out  # the others keep the study's sizes and samples


def test_a_condition_with_engine_values_of_its_own_runs_them_alone(project):
    """A protocol test: a condition's `engine:` values reach its packings (over the study's
    engine section), and no other condition's; the claims compare it with the role whose
    other parameters it shares (frictional_A); one that differs from every role beyond its
    section is no test."""
    study = yaml.safe_load((project / "config" / "ci.yaml").read_text())
    study["engine"] = {"global_damping": 2.0}
    study["conditions"].append({"name": "literal", "mu": 1.0, "model": "A", "protocol": "standard",
                                "engine": {"final_state": "as_relaxed", "spin_drag": False, "relaxation": "fixed"},
                                "samples": 2})
    study["conditions"].append({"name": "other", "mu": 0.5, "model": "A", "protocol": "standard",
                                "engine": {"spin_drag": False}, "samples": 2})
    (project / "own_engine.yaml").write_text(yaml.safe_dump(study))
    result = snakemake(project, "-n", "-p", "--configfile", "own_engine.yaml")
    out = result.stdout

    def engine_of(path):
        return json.loads(re.search(r"--engine-json '([^']*)'[^\n]*--out " + re.escape(path), out).group(1))

    literal = engine_of("results/packings/literal/N64/seed1.nc")
    assert literal["final_state"] == "as_relaxed" and literal["spin_drag"] is False
    assert literal["relaxation"] == "fixed" and literal["global_damping"] == 2.0  # the study's section still applies
    standard = engine_of("results/packings/frictional_A/N64/seed1.nc")
    # at their neutral values the later keys are left out: packings made before them stand
    assert "final_state" not in standard and "spin_drag" not in standard
    assert standard["relaxation"] == "adaptive" and standard["global_damping"] == 2.0
    claims = out[out.index("rule claims:"):]
    claims = claims[:claims.index("output:")]
    assert "results/ensembles/literal/N64.nc" in claims and "results/ensembles/frictional_A/N64.nc" in claims
    assert "results/ensembles/other/N64.nc" not in claims


@pytest.mark.parametrize("engine,message", [
    ({"mu": 0.5}, "config conditions: own.engine.mu: a key of the condition itself"),
    ({"rolling": "paper"}, "config conditions: own.engine.rolling: a key of the condition itself"),
    ({"final_state": "moving"}, "engine.final_state = 'moving': expected one of balanced, as_relaxed"),
    ({"spin_drag": "no"}, "engine.spin_drag = 'no': expected true or false"),
])
def test_a_bad_engine_value_of_a_condition_is_refused_before_any_job(project, engine, message):
    study = yaml.safe_load((project / "config" / "ci.yaml").read_text())
    study["conditions"].append({"name": "own", "mu": 1.0, "model": "A", "protocol": "standard", "engine": engine})
    (project / "bad.yaml").write_text(yaml.safe_dump(study))
    result = snakemake(project, "-n", "--configfile", "bad.yaml", check=False)
    assert result.returncode != 0 and message in result.stdout + result.stderr
    assert not (project / "results").exists()


def test_claims_at_one_size_of_a_study_in_progress_take_the_complete_roles(project):
    """claims_N64.md with only frictional_A's and frictionless's packings there (files
    standing for them): its claims read those two ensembles and their structure, its
    packings table their packings alone; without frictional_A's it is refused, naming why;
    once the protocol test's packings are there too, it is compared as in claims.md."""
    made = [project / "results" / "packings" / c / "N64" / f"seed{s}.nc"
            for c in ("frictional_A", "frictionless") for s in (1, 2, 3)]
    try:
        for path in made[3:]:  # frictionless's packings, not frictional_A's
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(b"stands for a packing")
        refused = snakemake(project, "-n", "results/summary/claims_N64.md", "--configfile", "config/ci.yaml",
                            check=False)
        assert refused.returncode != 0
        assert "the frictional role (frictional_A) has not every packing at N = 64" in refused.stdout + refused.stderr
        for path in made[:3]:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(b"stands for a packing")
        out = snakemake(project, "-n", "results/summary/claims_N64.md", "--configfile", "config/ci.yaml").stdout
        claims = out[out.index("rule claims_at_size:"):]
        claims = claims[:claims.index("output:")]
        assert "results/ensembles/frictional_A/N64.nc" in claims and "results/ensembles/frictionless/N64.nc" in claims
        assert "frictional_B" not in claims and "switch" not in claims and "results/summary/packings_N64.csv" in claims
        assert "results/structure/frictionless/N64.nc" in claims
        assert "test_literal_schedule" not in claims  # its packings are not made yet
        assert not re.search(r"^packing +\d+$", out, re.MULTILINE)  # nothing is simulated for it
        tested = [project / "results" / "packings" / "test_literal_schedule" / "N64" / f"seed{s}.nc" for s in (1, 2)]
        made += tested
        tested[0].parent.mkdir(parents=True, exist_ok=True)
        tested[0].write_bytes(b"stands for a packing")  # one of its two packings: not yet compared
        out = snakemake(project, "-n", "results/summary/claims_N64.md", "--configfile", "config/ci.yaml").stdout
        assert "test_literal_schedule" not in out[out.index("rule claims_at_size:"):]
        tested[1].write_bytes(b"stands for a packing")  # complete: compared with its reference as in claims.md
        out = snakemake(project, "-n", "results/summary/claims_N64.md", "--configfile", "config/ci.yaml").stdout
        claims = out[out.index("rule claims_at_size:"):]
        assert "results/ensembles/test_literal_schedule/N64.nc" in claims[:claims.index("output:")]
        table = out[out.index("rule packings_table_at_size:"):]
        assert "results/packings/test_literal_schedule/N64/seed2.nc" in table[:table.index("output:")]
        assert not re.search(r"^packing +\d+$", out, re.MULTILINE)
    finally:  # only what this test made: later tests check that a refused run leaves no results/
        for path in made:
            path.unlink(missing_ok=True)
        for folder in sorted({p.parent for p in made} | {p.parent.parent for p in made}, reverse=True):
            if folder.exists() and not any(folder.iterdir()):
                folder.rmdir()
        for folder in (project / "results" / "packings", project / "results"):
            if folder.exists() and not any(folder.iterdir()):
                folder.rmdir()


@pytest.mark.parametrize("condition,message", [
    ({"name": "x", "mu": 1.0, "model": "A", "protocol": "standard", "sizes": [128]},
     "config conditions: x.sizes holds N = 128, not one of the study's sizes [32, 64]"),
    ({"name": "frictional_A", "mu": 1.0, "model": "A", "protocol": "standard", "sizes": [64]},
     "config conditions: frictional_A.sizes: frictional_A plays a role of the paper's figures"),
])
def test_a_condition_of_other_sizes_is_refused_before_any_job(project, condition, message):
    study = yaml.safe_load((project / "config" / "ci.yaml").read_text())
    study["sizes"] = [32, 64]
    study["conditions"] = [c for c in study["conditions"] if c["name"] != condition["name"]] + [condition]
    (project / "bad_condition.yaml").write_text(yaml.safe_dump(study))
    result = snakemake(project, "-n", "--configfile", "bad_condition.yaml", check=False)
    assert result.returncode != 0 and message in result.stdout + result.stderr
    assert not (project / "results").exists()


def test_sizes_on_the_command_line_are_read_as_integers(project):
    """Snakemake hands `--config sizes=[64,128]` over as strings; the workflow reads them as N."""
    result = snakemake(project, "-n", "--configfile", "config/ci.yaml", "--config", "sizes=[64,128]")
    assert "results/packings/frictional_A/N128/seed1.nc" in result.stdout


def test_samples_may_be_given_per_size(project):
    """`samples: [3, 2]` beside `sizes: [32, 64]`: seeds 1-3 at N = 32 and 1-2 at N = 64 for
    every condition without samples of its own (given on the command line, as strings)."""
    result = snakemake(project, "-n", "--configfile", "config/ci.yaml", "--config", "sizes=[32,64]",
                       "samples=[3,2]")
    packings = set(re.findall(r"results/packings/frictional_A/N(\d+)/seed(\d+)\.nc", result.stdout))
    assert packings == {("32", "1"), ("32", "2"), ("32", "3"), ("64", "1"), ("64", "2")}


def dry_run_with_edit(project: Path, path: Path, edit) -> subprocess.CompletedProcess:
    """A dry run of the ci study with ``path`` rewritten by ``edit`` (text -> text), the
    file restored afterwards whatever happens."""
    original = path.read_text()
    path.write_text(edit(original))
    try:
        return snakemake(project, "-n", "--configfile", "config/ci.yaml")
    finally:
        path.write_text(original)


@pytest.mark.slow  # end to end: every job of a tiny study
def test_ci_study_end_to_end(project):
    snakemake(project, "--configfile", "config/ci.yaml")
    for path in OUTPUTS:
        assert (project / path).stat().st_size > 0, path
    # the four roles' 3 seeds and the protocol test's 2, whose packings are taken as relaxed
    assert len(list((project / "results" / "packings").rglob("*.nc"))) == 14
    claims = (project / "results" / "summary" / "claims.md").read_text()
    assert claims.count("| **") >= 13 and "The paper's anomaly" in claims
    assert "14 of 14 packings pass." in claims  # analysis.packing_checks, on every packing
    assert "## What could make ν ≈ 1" in claims and "test_literal_schedule against frictional_A" in claims
    # the test's row names its choice in words (config: about) before its engine values
    assert "the paper's schedule read literally (relaxation: \"fixed\", " in claims
    with open(project / "results" / "summary" / "packings.csv") as handle:
        rows = list(csv.DictReader(handle))
    assert {row["checks"] for row in rows} == {"ok"}
    assert {row["final_state"] for row in rows if "test_literal_schedule" in row["path"]} == {"as_relaxed"}
    assert {row["engine_code"] for row in rows} == {engine_code_digest()}  # one engine made them all: this one
    # nothing to do a second time
    again = snakemake(project, "-n", "--configfile", "config/ci.yaml")
    assert "Nothing to be done" in again.stdout + again.stderr
    # editing one figure's module redraws that figure only (Snakemake compares checksums:
    # touching alone is no edit)
    figures = project / "src" / "analysis" / "figures"
    for edited, redrawn in (("fig4_off_diagonal", {"fig4_off_diagonal"}),
                            # a helper module: the figures that import it, and only those
                            ("matrices", {"fig2_cartesian_matrix", "fig3_radial_matrix"})):
        touched = dry_run_with_edit(project, figures / f"{edited}.py", lambda text: text + "# edited\n")
        assert set(re.findall(r"output: results/figures/(\w+)\.pdf", touched.stdout)) == redrawn, touched.stdout[-2000:]
        assert re.search(rf"^figure +{len(redrawn)}$", touched.stdout, re.MULTILINE), touched.stdout[-2000:]
        for rule in ("packing", "spectrum", "ensemble", "claims"):
            assert f"rule {rule}:" not in touched.stdout and f"\n{rule} " not in touched.stdout
    # editing the verdict rules remakes the tables (their scripts import analysis.summary,
    # which imports analysis.verdicts), and no packing, spectrum, ensemble or figure
    touched = dry_run_with_edit(project, project / "src" / "analysis" / "verdicts.py", lambda text: text + "# edited\n")
    for rule in ("claims", "exponents_table", "packings_table"):
        assert re.search(rf"^{rule} +1$", touched.stdout, re.MULTILINE), touched.stdout[-2000:]
    for rule in ("packing", "spectrum", "ensemble", "figure"):
        assert f"rule {rule}:" not in touched.stdout, rule
    # editing the ensembles' library code remakes the 5 ensembles (and what reads them), no
    # spectrum and no packing; editing the spectra's remakes the 14 spectra, no packing
    for edited, rule, count in (("diagnostics", "ensemble", 5), ("balance", "spectrum", 14)):
        touched = dry_run_with_edit(project, project / "src" / "analysis" / f"{edited}.py",
                                    lambda text: text + "# edited\n")
        assert re.search(rf"^{rule} +{count}$", touched.stdout, re.MULTILINE), touched.stdout[-2000:]
        assert "rule packing:" not in touched.stdout
    assert "rule spectrum:" not in dry_run_with_edit(project, project / "src" / "analysis" / "diagnostics.py",
                                                     lambda text: text + "# edited\n").stdout
    # the report
    snakemake(project, "--configfile", "config/ci.yaml", "--report", "results/report.html")
    assert (project / "results" / "report.html").stat().st_size > 10000
    # an edit of config/engine.yaml reruns every packing (and only what follows from them)
    edited = dry_run_with_edit(project, project / "config" / "engine.yaml",
                               lambda text: text.replace("target_pressure: 10.0", "target_pressure: 20.0"))
    assert re.search(r"^packing +14$", edited.stdout, re.MULTILINE), edited.stdout[-3000:]
    restored = snakemake(project, "-n", "--configfile", "config/ci.yaml").stdout
    assert not re.search(r"^packing +\d+$", restored, re.MULTILINE)  # restored: the packings stand
    # a changed plugin digest (any edit of the C++ sources changes it: test_code_digest)
    # reruns every packing through the rule's ``plugin`` parameter
    edited = dry_run_with_edit(project, project / "rules" / "common.smk",
                               lambda text: text.replace("PLUGIN_DIGEST = plugin_digest()",
                                                         'PLUGIN_DIGEST = plugin_digest() + "-edited"'))
    assert re.search(r"^packing +14$", edited.stdout, re.MULTILINE), edited.stdout[-3000:]
    assert "Params have changed" in edited.stdout + edited.stderr


@pytest.mark.slow  # end to end: every job of a tiny study
def test_tiny_benchmark_target_end_to_end(project):
    """Every benchmark table of config/benchmarks_ci.yaml, after the ci study (its packings are reused)."""
    snakemake(project, "benchmarks", "--configfile", "config/ci.yaml", "--config",
              "benchmarks_config=config/benchmarks_ci.yaml")
    bench = project / "results" / "benchmarks"
    tables = {path.stem: read_table(path) for path in bench.glob("*.csv")}
    assert set(tables) == {"timestep", "timestep_unchecked", "schedule", "tolerance", "spectrum_fast_path",
                           "throughput_1rank", "throughput_2ranks", "large_n", "samples_N64", "study_rules", "extreme",
                           "timestep_control_N32", "equivalence_timestep_control_N32", "paper_scale", "rate", "rate_N64",
                           "interval_coverage"}
    # the N = 64 rate point is the ci study's frictional_A schedule: read from its packings, not run again
    for seed in (1, 2):
        record = json.loads((bench / "runs" / "rate_N64" / "ci_study" / f"seed{seed}.json").read_text())
        assert record["reused"] == f"results/packings/frictional_A/N64/seed{seed}.nc" and record["status"] == "ok"
    assert not list((bench / "runs" / "rate_N64").rglob(".*checkpoint"))
    coverage = tables["interval_coverage"]  # 2 grids x 2 nu x 2 estimators x 2 intervals, 1 sample count
    assert len(coverage) == 16 and all(0.0 <= float(row["coverage"]) <= 1.0 for row in coverage)
    assert {row["interval"] for row in coverage} == {"plain percentile", "expanded percentile"}
    (paper,) = tables["paper_scale"]
    assert int(paper["n_particles"]) == 64 and int(paper["ranks"]) == 2 and float(paper["wall_s"]) > 0
    assert float(paper["max_force_residual"]) <= 1e-8 and float(paper["phi_J"]) > 0.5
    fixed, adaptive = tables["timestep_control_N32"]
    assert int(adaptive["ok"]) == int(adaptive["runs"]) == 3 and fixed["pairing"] == "paired"
    assert "phi_J" in adaptive and float(adaptive["phi_J"]) > 0
    # each seed's low-k power against its own seed of the reference: the reference is 0 exactly
    assert float(fixed["rel_d_C11_paired"]) == 0.0 and math.isfinite(float(adaptive["rel_d_C11_paired"]))
    for sweep in ("timestep", "schedule", "tolerance"):
        assert (bench / f"{sweep}.pdf").stat().st_size > 0
        reference = tables[sweep][0]
        assert float(reference["d_phi"]) == 0.0 and int(reference["ok"]) == int(reference["runs"]) > 0
    # the unchecked point blows up, and the record says why instead of failing the target
    unchecked = tables["timestep_unchecked"][-1]
    assert int(unchecked["ok"]) == 0 and any(
        cause in unchecked["failures"] for cause in ("runaway overlap", "non-finite", "Lost atoms"))
    assert int(tables["extreme"][0]["ok"]) == 1  # mu = 10, model B: a valid packing
    stock, plugin_a, plugin_b = tables["throughput_1rank"]
    assert float(stock["ratio_to_stock"]) == 1.0 and float(plugin_a["atom_steps_per_second"]) > 0
    rules = {row["rule"]: row for row in tables["study_rules"]}
    assert int(rules["packing"]["jobs"]) == 14 and float(rules["packing"]["wall_total_s"]) > 0
    assert int(rules["figures"]["jobs"]) == 12 and int(rules["tables"]["jobs"]) == 4
    summary = (bench / "summary.md").read_text()
    assert "## Timestep" in summary and "gran/hertz/history" in summary
    # adaptive against fixed, seed-paired and as ensembles, each with a verdict against its margin
    equivalence = tables["equivalence_timestep_control_N32"]
    assert {(row["point"], row["against"]) for row in equivalence} == {("adaptive", "fixed")}
    assert {row["quantity"] for row in equivalence} == {"phi_J", "phi", "z", "P", "low_k_power", "C11_low_k"}
    assert {row["verdict"] for row in equivalence} <= {"equivalent", "beyond margin", "inconclusive"}
    assert "equivalence_timestep_control_N32.csv" in summary


def test_bad_equivalence_margins_are_refused_before_any_job(project):
    bad = project / "config" / "benchmarks_bad_margins.yaml"
    text = (project / "config" / "benchmarks_ci.yaml").read_text()
    bad.write_text(text.replace("low_k_power: 0.25", "low_k_powr: 0.25"))
    result = snakemake(project, "-n", "benchmarks", "--configfile", "config/ci.yaml", "--config",
                       "benchmarks_config=config/benchmarks_bad_margins.yaml", check=False)
    assert result.returncode != 0
    assert "unknown quantity 'low_k_powr'" in result.stdout + result.stderr


def read_table(path: Path) -> list[dict]:
    with open(path, newline="") as handle:
        return list(csv.DictReader(handle))
