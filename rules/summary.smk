# Tables: packings.csv (needs only packings), exponents.csv and claims.md (need ensembles).


rule packings_table:
    input:
        [packing_path(c, n, s) for c in CONDITIONS for n in SIZES for s in SEEDS],
    output:
        "results/summary/packings.csv",
    params:
        spectra=[spectrum_path(c, n, s) for c in CONDITIONS for n in SIZES for s in SEEDS],
    benchmark:
        "results/benchmarks/rules/tables/packings_table.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/packings_table.py"


rule exponents_table:
    input:
        [ensemble_path(c, n) for c in CONDITIONS for n in SIZES],
    output:
        "results/summary/exponents.csv",
    params:
        conditions=[c for c in CONDITIONS for n in SIZES],
    benchmark:
        "results/benchmarks/rules/tables/exponents_table.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/exponents_table.py"


rule claims:
    input:
        frictional=ensemble_path(role("frictional"), LARGEST),
        frictional_B=ensemble_path(role("frictional_B"), LARGEST),
        frictionless=ensemble_path(role("frictionless"), LARGEST),
        switch=ensemble_path(role("switch"), LARGEST),
    output:
        report("results/summary/claims.md", category="Tables", caption="../docs/report/claims.rst"),
    params:
        confidence=ANALYSIS["confidence"],
        roles={name: role(name) for name in ("frictional", "frictional_B", "frictionless", "switch")},
    benchmark:
        "results/benchmarks/rules/tables/claims.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/claims.py"


rule provenance:
    output:
        report("results/summary/provenance.md", category="Tables", caption="../docs/report/provenance.rst"),
    params:
        config=config,
    benchmark:
        "results/benchmarks/rules/tables/provenance.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/provenance.py"
