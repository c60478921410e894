# Spectra (per packing) and ensembles (per condition and size), via src/analysis.


rule spectrum:
    input:
        "results/packings/{condition}/N{n}/seed{seed}.nc",
    output:
        "results/spectra/{condition}/N{n}/seed{seed}.nc",
    params:
        n_max=ANALYSIS.get("n_max", 32),
        tolerance=ANALYSIS.get("tolerance", 1e-12),
    log:
        "results/logs/spectrum/{condition}/N{n}/seed{seed}.log",
    benchmark:
        "results/benchmarks/rules/spectrum/{condition}/N{n}/seed{seed}.tsv"
    conda:
        STUDY_ENV
    shell:
        "python -m analysis.spectrum_file {input} {output} --n-max {params.n_max} "
        "--tolerance {params.tolerance} > {log} 2>&1"


rule ensemble:
    input:
        lambda w: [spectrum_path(w.condition, w.n, seed) for seed in SEEDS],
    output:
        "results/ensembles/{condition}/N{n}.nc",
    params:
        nu_window=" ".join(map(str, ANALYSIS.get("nu_window", [0.1, 1.5]))),
        eta_window=" ".join(map(str, ANALYSIS.get("eta_window", [2.0, 8.0]))),
        radii=ANALYSIS.get("radii", 16),
        confidence=ANALYSIS.get("confidence", 0.95),
        resamples=ANALYSIS.get("resamples", 1000),
    log:
        "results/logs/ensemble/{condition}/N{n}.log",
    benchmark:
        "results/benchmarks/rules/ensemble/{condition}/N{n}.tsv"
    conda:
        STUDY_ENV
    shell:
        "python -m analysis.ensemble {input} --out {output} --nu-window {params.nu_window} "
        "--eta-window {params.eta_window} --n-radii {params.radii} --confidence {params.confidence} "
        "--resamples {params.resamples} > {log} 2>&1"
