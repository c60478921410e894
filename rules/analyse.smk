# Spectra (per packing) and ensembles (per condition and size), via src/analysis.


rule spectrum:
    """The Hardy stress spectrum of one packing, Eq. (hardy), and its balance residuals."""
    input:
        "results/packings/{condition}/N{n}/seed{seed}.nc",
    output:
        "results/spectra/{condition}/N{n}/seed{seed}.nc",
    params:
        n_max=ANALYSIS["n_max"],
        tolerance=ANALYSIS["tolerance"],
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
    """Correlation matrices, V_P(R), exponents and transforms of one condition and size."""
    input:
        lambda w: [spectrum_path(w.condition, w.n, seed) for seed in SEEDS],
    output:
        "results/ensembles/{condition}/N{n}.nc",
    params:
        nu_shells=" ".join(map(str, ANALYSIS["nu_shells"])),
        eta_window=" ".join(map(str, ANALYSIS["eta_window_fraction"])),
        radii=ANALYSIS["radii"],
        confidence=ANALYSIS["confidence"],
        resamples=ANALYSIS["resamples"],
    log:
        "results/logs/ensemble/{condition}/N{n}.log",
    benchmark:
        "results/benchmarks/rules/ensemble/{condition}/N{n}.tsv"
    conda:
        STUDY_ENV
    shell:
        "python -m analysis.ensemble {input} --out {output} --nu-shells {params.nu_shells} "
        "--eta-window-fraction {params.eta_window} --n-radii {params.radii} --confidence {params.confidence} "
        "--resamples {params.resamples} > {log} 2>&1"
