# Accuracy against cost, speed against the peers, numerical stress tests:
# `./study.sh benchmarks` (settings: config/benchmarks.yaml).  Everything lands in
# results/benchmarks/; results/benchmarks/summary.md gathers the tables.

import yaml

with open(os.path.join(workflow.basedir, config["benchmarks_config"])) as handle:
    BENCH = yaml.safe_load(handle)
BENCH_DIR = "results/benchmarks"


# the study's engine settings for the benchmark condition (engine.yaml fills the rest)
BENCH_BASE_ENGINE = workflow_engine(config["engine"] | BENCH["condition"])


def paper_engine(overrides):
    """config/engine.yaml (the paper's protocol) for the benchmark condition, with ``overrides``;
    nothing of the study's engine section."""
    return workflow_engine(BENCH["condition"] | overrides)


def timestep_point(dt, checked=True):
    """A fixed timestep dt; the schedule is physical (per unit time), so nothing else changes."""
    point = {"timestep": dt, "adaptive_timestep": False, "max_timestep": max(dt, BENCH_BASE_ENGINE["max_timestep"])}
    if not checked:
        point["steps_per_collision"] = 1e-6
    return point


def sweep_points():
    """{sweep: {point: (engine overrides, seeds, N)}}; the first point of a sweep is its reference."""
    seeds, t, size = BENCH["seeds"], BENCH["timestep"], BENCH["size"]
    sweeps = {
        "timestep": {f"dt{dt:.1e}": (timestep_point(dt), seeds, size) for dt in sorted(t["values"])},
        "timestep_unchecked": {f"dt{dt:.1e}": (timestep_point(dt, checked=False), t["unchecked_seeds"], size)
                               for dt in sorted(t["unchecked_values"])},
        "schedule": {name: (p.get("engine", {}), p.get("seeds", seeds), size) for name, p in BENCH["schedule"].items()},
        "tolerance": {f"tol{tol:.0e}": ({"final_force_tolerance": tol}, seeds, size)
                      for tol in sorted(BENCH["tolerance"]["values"])},
        "extreme": {name: (engine, BENCH["extreme"]["seeds"], size)
                    for name, engine in BENCH["extreme"]["points"].items()},
    }
    rate = BENCH["rate"]
    sweeps["rate"] = {name: (paper_engine(point), rate["seeds"], rate["size"]) for name, point in rate["points"].items()}
    control = BENCH["timestep_control"]
    for n in control["sizes"]:
        fixed = {"adaptive_timestep": False, "timestep": control["fixed_timestep"]}
        sweeps[f"timestep_control_N{n}"] = {
            "fixed": (control["engine"] | fixed, control["seeds"], n),
            "adaptive": (control["engine"] | {"adaptive_timestep": True}, control["seeds"], n),
        }
    return sweeps


SWEEPS = sweep_points()
SWEEP_X = {  # what each sweep's points stand for on a plot
    **{sweep: [0, 1] for sweep in SWEEPS if sweep.startswith("timestep_control")},
    "timestep": sorted(BENCH["timestep"]["values"]),
    "timestep_unchecked": sorted(BENCH["timestep"]["unchecked_values"]),
    "schedule": list(range(len(BENCH["schedule"]))),
    "rate": list(range(len(BENCH["rate"]["points"]))),
    "tolerance": sorted(BENCH["tolerance"]["values"]),
    "extreme": list(range(len(BENCH["extreme"]["points"]))),
}
NO_REFERENCE = ("extreme",)  # sweeps whose points are other physics, not approximations


def point_engine(wildcards):
    return json.dumps(BENCH_BASE_ENGINE | SWEEPS[wildcards.sweep][wildcards.point][0], sort_keys=True)


def sweep_records(sweep):
    return [f"{BENCH_DIR}/runs/{sweep}/{point}/seed{seed}.json"
            for point, (_, seeds, _) in SWEEPS[sweep].items() for seed in range(1, seeds + 1)]


rule bench_run:
    output:
        f"{BENCH_DIR}/runs/{{sweep}}/{{point}}/seed{{seed}}.json",
    wildcard_constraints:
        sweep="|".join(SWEEPS),
        point=r"[A-Za-z0-9_.+-]+",
    params:
        engine=point_engine,
        n=lambda w: SWEEPS[w.sweep][w.point][2],
        n_max=ANALYSIS["n_max"],
        tolerance=ANALYSIS["tolerance"],
    log:
        f"{BENCH_DIR}/logs/runs/{{sweep}}/{{point}}/seed{{seed}}.log",
    conda:
        STUDY_ENV
    shell:
        "python benchmarks/run_point.py --engine-json '{params.engine}' --n {params.n} --seed {wildcards.seed} "
        "--n-max {params.n_max} --tolerance {params.tolerance} "
        "--spectrum {BENCH_DIR}/runs/{wildcards.sweep}/{wildcards.point}/seed{wildcards.seed}.spectrum.nc "
        "--out {output} > {log} 2>&1"


rule bench_sweep:
    input:
        records=lambda w: sweep_records(w.sweep),
        code="benchmarks/sweep_table.py",
    output:
        table=f"{BENCH_DIR}/{{sweep}}.csv",
        figure=multiext(f"{BENCH_DIR}/{{sweep}}", ".pdf", ".png"),
    wildcard_constraints:
        sweep="|".join(SWEEPS),
    params:
        points=lambda w: list(SWEEPS[w.sweep]),
        x=lambda w: SWEEP_X[w.sweep],
        low_k_shells=BENCH["low_k_shells"],
        nu_shells=ANALYSIS["nu_shells"],
        eta_window_fraction=ANALYSIS["eta_window_fraction"],
        radii=ANALYSIS["radii"],
        compare=lambda w: w.sweep not in NO_REFERENCE,
    conda:
        STUDY_ENV
    script:
        "../benchmarks/sweep_table.py"


rule bench_paper_scale_packing:
    output:
        f"{BENCH_DIR}/paper_scale/N{BENCH['paper_scale']['n']}_seed{BENCH['paper_scale']['seed']}.nc",
    params:
        engine=json.dumps(paper_engine(BENCH["paper_scale"]["engine"]), sort_keys=True),
        plugin=PLUGIN_DIGEST,
        n=BENCH["paper_scale"]["n"],
        seed=BENCH["paper_scale"]["seed"],
        ranks=BENCH["paper_scale"]["ranks"],
        checkpoint=f"{BENCH_DIR}/paper_scale/checkpoint",
    threads: BENCH["paper_scale"]["ranks"]
    log:
        f"{BENCH_DIR}/logs/paper_scale.log",
    conda:
        STUDY_ENV
    shell:
        "mpiexec -n {params.ranks} python -m engine.simulate --engine-json '{params.engine}' --n-particles {params.n} "
        "--seed {params.seed} --out {output} --checkpoint-dir {params.checkpoint} >> {log} 2>&1"


rule bench_paper_scale:
    input:
        packing=rules.bench_paper_scale_packing.output,
        code="benchmarks/paper_scale.py",
    output:
        f"{BENCH_DIR}/paper_scale.csv",
    params:
        ranks=BENCH["paper_scale"]["ranks"],
        goal=BENCH["paper_scale"]["goal_seconds"],
    conda:
        STUDY_ENV
    script:
        "../benchmarks/paper_scale.py"


rule bench_fast_path:
    output:
        table=f"{BENCH_DIR}/spectrum_fast_path.csv",
        figure=multiext(f"{BENCH_DIR}/spectrum_fast_path", ".pdf", ".png"),
    params:
        n=BENCH["fast_path"]["n"],
        n_max=BENCH["fast_path"]["n_max"],
    log:
        f"{BENCH_DIR}/logs/spectrum_fast_path.log",
    conda:
        STUDY_ENV
    shell:
        "python benchmarks/spectrum_fast_path.py --n {params.n} --n-max {params.n_max} --out {BENCH_DIR} > {log} 2>&1"


rule bench_throughput:
    output:
        serial=f"{BENCH_DIR}/throughput_1rank.csv",
        parallel=f"{BENCH_DIR}/throughput_{BENCH['throughput']['ranks']}ranks.csv",
    params:
        t=BENCH["throughput"],
    threads: workflow.cores
    log:
        f"{BENCH_DIR}/logs/throughput.log",
    conda:
        STUDY_ENV
    shell:
        "(python benchmarks/engine_throughput.py --n {params.t[n]} --steps {params.t[steps]} "
        "--repeats {params.t[repeats]} --out {output.serial} && "
        "mpiexec -n {params.t[ranks]} python benchmarks/engine_throughput.py --n {params.t[n]} "
        "--steps {params.t[steps]} --repeats {params.t[repeats]} --out {output.parallel}) > {log} 2>&1"


rule bench_large_n:
    output:
        f"{BENCH_DIR}/large_n.csv",
    params:
        sizes=BENCH["large_n"]["sizes"],
        steps=BENCH["large_n"]["steps"],
    threads: workflow.cores  # alone on the machine: its memory is what is measured
    log:
        f"{BENCH_DIR}/logs/large_n.log",
    conda:
        STUDY_ENV
    shell:
        "python benchmarks/large_n.py --sizes {params.sizes} --steps {params.steps} --out {output} > {log} 2>&1"


rule bench_samples:
    input:
        spectra=lambda w: [spectrum_path(role("frictional"), int(w.size), s) for s in SEEDS],
        code="benchmarks/samples_width.py",
    output:
        f"{BENCH_DIR}/samples_N{{size}}.csv",
    params:
        counts=BENCH["samples"]["counts"],
        subsets=BENCH["samples"]["subsets"],
        resamples=BENCH["samples"]["resamples"],
        nu_shells=ANALYSIS["nu_shells"],
        eta_window_fraction=ANALYSIS["eta_window_fraction"],
        radii=ANALYSIS["radii"],
    conda:
        STUDY_ENV
    script:
        "../benchmarks/samples_width.py"


rule bench_study_rules:
    input:
        rules.all.input,  # the whole default study, with its Snakemake benchmark files
        code="benchmarks/study_rules.py",
    output:
        table=f"{BENCH_DIR}/study_rules.csv",
        figure=multiext(f"{BENCH_DIR}/study_rules", ".pdf", ".png"),
    params:
        rules_dir=f"{BENCH_DIR}/rules",
        # this study's jobs only (the folder may hold files of earlier configurations)
        files=[f"{BENCH_DIR}/rules/packing/{c}/N{n}/seed{s}.tsv" for c in CONDITIONS for n in SIZES for s in SEEDS]
        + [f"{BENCH_DIR}/rules/spectrum/{c}/N{n}/seed{s}.tsv" for c in CONDITIONS for n in SIZES for s in SEEDS]
        + [f"{BENCH_DIR}/rules/ensemble/{c}/N{n}.tsv" for c in CONDITIONS for n in SIZES]
        + [f"{BENCH_DIR}/rules/tables/{t}.tsv" for t in ("packings_table", "exponents_table", "claims", "provenance")]
        + [f"{BENCH_DIR}/rules/figures/{f}.tsv" for f in FIGURE_INPUTS],
    conda:
        STUDY_ENV
    script:
        "../benchmarks/study_rules.py"


rule benchmarks:
    input:
        sweeps=expand(f"{BENCH_DIR}/{{sweep}}.csv", sweep=SWEEPS),
        fast_path=rules.bench_fast_path.output.table,
        paper_scale=rules.bench_paper_scale.output,
        throughput=rules.bench_throughput.output,
        large_n=rules.bench_large_n.output,
        samples=expand(f"{BENCH_DIR}/samples_N{{size}}.csv", size=SIZES),
        study=rules.bench_study_rules.output.table,
        code="benchmarks/summary.py",
    output:
        f"{BENCH_DIR}/summary.md",
    params:
        bench=BENCH,
    conda:
        STUDY_ENV
    script:
        "../benchmarks/summary.py"
