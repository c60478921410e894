# Accuracy against cost, speed against the peers, numerical stress tests:
# `./study.sh benchmarks` (settings: config/benchmarks.yaml).  Everything lands in
# {results}/benchmarks/ (results/benchmarks/ by default); its summary.md gathers the tables.

include: "benchmark_points.smk"


# `snakemake benchmarks --lint` notes BENCH_DIR in this rule's shell command; it stays:
# editing the command would rerun every finished point of every sweep (hours of packings).
rule bench_run:
    """One packing of a sweep point, with its spectrum and a JSON record (cost, state, residuals)."""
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


# a point's packing that a study already made with the same settings is read, not made again
ruleorder: bench_reuse > bench_run


rule bench_reuse:
    """The record of a sweep point from a study's packing of the same engine settings, N and
    seed (config rate.reuse; the engine settings are checked): its spectrum and record."""
    input:
        packing=lambda w: REUSABLE[w.key],
    output:
        f"{BENCH_DIR}/runs/{{key}}.json",
    wildcard_constraints:
        key="|".join(re.escape(key) for key in REUSABLE) or "(?!)",
    params:
        engine=lambda w: sweep_engine(*record_key(w.key)[:2]),
        n=lambda w: SWEEPS[record_key(w.key)[0]][record_key(w.key)[1]][2],
        seed=lambda w: record_key(w.key)[2],
        n_max=ANALYSIS["n_max"],
        tolerance=ANALYSIS["tolerance"],
        spectrum=lambda w, output: output[0].removesuffix(".json") + ".spectrum.nc",
    log:
        f"{BENCH_DIR}/logs/runs/{{key}}.log",
    conda:
        STUDY_ENV
    shell:
        "python benchmarks/run_point.py --engine-json '{params.engine}' --n {params.n} --seed {params.seed} "
        "--n-max {params.n_max} --tolerance {params.tolerance} --spectrum {params.spectrum} "
        "--packing {input.packing} --out {output} > {log} 2>&1"


rule bench_sweep:
    """A sweep's table and plot: every point against the sweep's reference point."""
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
        # the shells at the sweep's N (all its points share one), capped as the study's (nu_shells)
        nu_shells=lambda w: nu_shells(next(iter(SWEEPS[w.sweep].values()))[2]),
        eta_window_fraction=ANALYSIS["eta_window_fraction"],
        radii=ANALYSIS["radii"],
        confidence=ANALYSIS["confidence"],
        compare=lambda w: w.sweep not in NO_REFERENCE,
    log:
        f"{BENCH_DIR}/logs/sweeps/{{sweep}}.log",
    conda:
        STUDY_ENV
    script:
        "../benchmarks/sweep_table.py"


rule bench_equivalence:
    """A sweep's points against each other, against margins declared in config/benchmarks.yaml
    (timestep_control.equivalence): equivalent, beyond margin or inconclusive (TOST)."""
    input:
        records=lambda w: sweep_records(w.sweep),
        code="benchmarks/equivalence_table.py",
    output:
        f"{BENCH_DIR}/equivalence_{{sweep}}.csv",
    wildcard_constraints:
        sweep="|".join(EQUIVALENCE_SWEEPS) or "(?!)",
    params:
        points=lambda w: list(SWEEPS[w.sweep]),
        margins=EQUIVALENCE.get("margins", {}),
        alpha=EQUIVALENCE.get("alpha", 0.05),
        low_k_shells=BENCH["low_k_shells"],
        nu_shells=lambda w: nu_shells(next(iter(SWEEPS[w.sweep].values()))[2]),
        eta_window_fraction=ANALYSIS["eta_window_fraction"],
        radii=ANALYSIS["radii"],
        confidence=ANALYSIS["confidence"],
    log:
        f"{BENCH_DIR}/logs/sweeps/equivalence_{{sweep}}.log",
    conda:
        STUDY_ENV
    script:
        "../benchmarks/equivalence_table.py"


rule bench_paper_scale_packing:
    """One packing at the paper's scale (N = 16000) on MPI ranks, resumable from its checkpoint."""
    output:
        f"{BENCH_DIR}/paper_scale/N{BENCH['paper_scale']['n']}_seed{BENCH['paper_scale']['seed']}.nc",
    params:
        engine=engine_json(paper_engine(BENCH["paper_scale"]["engine"])),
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
        "--seed {params.seed} --out {output} --checkpoint-dir {params.checkpoint} --expect-ranks {params.ranks} >> {log} 2>&1"


rule bench_paper_scale:
    """The paper-scale packing's cost against the goal, MD steps by phase, state and residuals."""
    input:
        packing=rules.bench_paper_scale_packing.output,
        code="benchmarks/paper_scale.py",
    output:
        f"{BENCH_DIR}/paper_scale.csv",
    params:
        ranks=BENCH["paper_scale"]["ranks"],
        goal=BENCH["paper_scale"]["goal_seconds"],
    log:
        f"{BENCH_DIR}/logs/paper_scale_table.log",
    conda:
        STUDY_ENV
    script:
        "../benchmarks/paper_scale.py"


rule bench_fast_path:
    """The spectrum's NUFFT path against the direct sum: time and error against tolerance."""
    output:
        table=f"{BENCH_DIR}/spectrum_fast_path.csv",
        figure=multiext(f"{BENCH_DIR}/spectrum_fast_path", ".pdf", ".png"),
    params:
        n=BENCH["fast_path"]["n"],
        n_max=BENCH["fast_path"]["n_max"],
        out=lambda wildcards, output: os.path.dirname(output.table),
    log:
        f"{BENCH_DIR}/logs/spectrum_fast_path.log",
    conda:
        STUDY_ENV
    shell:
        "python benchmarks/spectrum_fast_path.py --n {params.n} --n-max {params.n_max} --out {params.out} > {log} 2>&1"


rule bench_interval_coverage:
    """How often the exponents' intervals hold the truth, on synthetic ensembles of known law."""
    input:
        code="benchmarks/interval_coverage.py",
    output:
        f"{BENCH_DIR}/interval_coverage.csv",
    params:
        ensembles=BENCH["interval_coverage"]["ensembles"],
        samples=BENCH["interval_coverage"]["samples"],
        resamples=BENCH["interval_coverage"]["resamples"],
    log:
        f"{BENCH_DIR}/logs/interval_coverage.log",
    conda:
        STUDY_ENV
    shell:
        "python benchmarks/interval_coverage.py --ensembles {params.ensembles} --samples {params.samples:q} "
        "--resamples {params.resamples} --out {output} > {log} 2>&1"


rule bench_throughput:
    """The plugin against stock gran/hertz/history: atom-steps per second on 1 and 2 ranks."""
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
    """Memory and speed of short runs at large N, and the largest N the machine would hold."""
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
    """Interval widths of nu and eta against the number of samples (the study's own spectra)."""
    input:
        spectra=lambda w: condition_spectra(role("frictional"), int(w.size)),
        code="benchmarks/samples_width.py",
    output:
        f"{BENCH_DIR}/samples_N{{size}}.csv",
    params:
        counts=BENCH["samples"]["counts"],
        subsets=BENCH["samples"]["subsets"],
        resamples=BENCH["samples"]["resamples"],
        confidence=ANALYSIS["confidence"],
        nu_shells=lambda w: nu_shells(w.size),  # capped at this N as the study's ensembles
        eta_window_fraction=ANALYSIS["eta_window_fraction"],
        radii=ANALYSIS["radii"],
    log:
        f"{BENCH_DIR}/logs/samples_N{{size}}.log",
    conda:
        STUDY_ENV
    script:
        "../benchmarks/samples_width.py"


rule bench_study_rules:
    """Where the default study spends its time, by rule (Snakemake's benchmark files)."""
    input:
        rules.all.input,  # the whole default study, with its Snakemake benchmark files
        code="benchmarks/study_rules.py",
    output:
        table=f"{BENCH_DIR}/study_rules.csv",
        figure=multiext(f"{BENCH_DIR}/study_rules", ".pdf", ".png"),
    params:
        rules_dir=f"{RESULTS}/benchmarks/rules",
        # this study's jobs only (the folder may hold files of earlier configurations)
        files=[f"{RESULTS}/benchmarks/rules/{job}/{c}/N{n}/seed{s}.tsv" for job in ("packing", "spectrum")
               for c, n in condition_runs() for s in condition_seeds(c, n)]
        + [f"{RESULTS}/benchmarks/rules/ensemble/{c}/N{n}.tsv" for c, n in condition_runs()]
        + [f"{RESULTS}/benchmarks/rules/structure/{c}/N{max(condition_sizes(c))}.tsv" for c in CONDITIONS]
        + [f"{RESULTS}/benchmarks/rules/tables/{t}.tsv" for t in ("packings_table", "exponents_table", "claims",
                                                                  "provenance")]
        + [f"{RESULTS}/benchmarks/rules/figures/{f}.tsv" for f in FIGURE_INPUTS],
    log:
        f"{BENCH_DIR}/logs/study_rules.log",
    conda:
        STUDY_ENV
    script:
        "../benchmarks/study_rules.py"


rule benchmarks:
    """Every benchmark, and results/benchmarks/summary.md gathering their tables."""
    input:
        sweeps=expand(f"{BENCH_DIR}/{{sweep}}.csv", sweep=SWEEPS),
        equivalence=expand(f"{BENCH_DIR}/equivalence_{{sweep}}.csv", sweep=EQUIVALENCE_SWEEPS),
        fast_path=rules.bench_fast_path.output.table,
        coverage=rules.bench_interval_coverage.output,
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
    log:
        f"{BENCH_DIR}/logs/summary.log",
    conda:
        STUDY_ENV
    script:
        "../benchmarks/summary.py"
