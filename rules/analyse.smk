# Spectra (per packing) and ensembles (per condition and size), via src/analysis.  Each
# depends on the library code its module imports (analysis_code), so an edit of it remakes
# them (cheap beside the packings, which an edit of the engine's Python does not rerun).


rule spectrum:
    """The Hardy stress spectrum of one packing, Eq. (hardy), and its balance residuals."""
    input:
        packing=packing_path("{condition}", "{n}", "{seed}"),
        code=analysis_code("spectrum_file"),
    output:
        spectrum_path("{condition}", "{n}", "{seed}"),
    params:
        n_max=ANALYSIS["n_max"],
        tolerance=ANALYSIS["tolerance"],
    log:
        f"{RESULTS}/logs/spectrum/{{condition}}/N{{n}}/seed{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/rules/spectrum/{{condition}}/N{{n}}/seed{{seed}}.tsv"
    conda:
        STUDY_ENV
    shell:
        "python -m analysis.spectrum_file {input.packing} {output} --n-max {params.n_max} "
        "--tolerance {params.tolerance} > {log} 2>&1"


rule ensemble:
    """Correlation matrices, V_P(R), exponents and transforms of one condition and size."""
    input:
        spectra=lambda w: condition_spectra(w.condition, w.n),
        # the packings too, checked against the spectra's record of them: Snakemake does not
        # remake a removed packing whose spectrum is still there, so that spectrum would stand
        packings=lambda w: condition_packings(w.condition, w.n),
        code=analysis_code("ensemble"),
    output:
        ensemble_path("{condition}", "{n}"),
    params:
        nu_shells=lambda w: " ".join(map(str, nu_shells(w.n))),  # the same for every condition at this N
        eta_window=" ".join(map(str, ANALYSIS["eta_window_fraction"])),
        radii=ANALYSIS["radii"],
        confidence=ANALYSIS["confidence"],
        resamples=ANALYSIS["resamples"],
    log:
        f"{RESULTS}/logs/ensemble/{{condition}}/N{{n}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/rules/ensemble/{{condition}}/N{{n}}.tsv"
    conda:
        STUDY_ENV
    shell:
        "python -m analysis.ensemble {input.spectra} --out {output} --nu-shells {params.nu_shells} "
        "--eta-window-fraction {params.eta_window} --n-radii {params.radii} --confidence {params.confidence} "
        "--resamples {params.resamples} --packings {input.packings} > {log} 2>&1"


rule structure:
    """S(k) and the contact-number spectrum along the compression (analysis.structure):
    the states saved in the packing files' `structure` dimension, then the jammed packing."""
    input:
        lambda w: condition_packings(w.condition, w.n),
    output:
        structure_path("{condition}", "{n}"),
    params:
        n_shell=lambda w: structure_shells(w.n),
        gap=ANALYSIS["near_contact_gap"],
    log:
        f"{RESULTS}/logs/structure/{{condition}}/N{{n}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/rules/structure/{{condition}}/N{{n}}.tsv"
    conda:
        STUDY_ENV
    shell:
        "python -m analysis.structure {input} --out {output} --n-shell {params.n_shell} --gap {params.gap} > {log} 2>&1"
