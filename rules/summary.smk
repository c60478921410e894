# Tables: packings.csv (needs only packings), exponents.csv and claims.md (need ensembles); each
# also on the library code its script imports (table_code), so an edit of it remakes the table.


rule packings_table:
    """One row per packing: condition, N, seed, P, phi, phi_J, residuals, cost, spectrum path."""
    input:
        packings=[path for c, n in condition_runs() for path in condition_packings(c, n)],
        code=table_code("packings_table"),
    output:
        summary_path("packings.csv"),
    params:
        spectra=[path for c, n in condition_runs() for path in condition_spectra(c, n)],
    log:
        f"{RESULTS}/logs/tables/packings_table.log",
    benchmark:
        f"{RESULTS}/benchmarks/rules/tables/packings_table.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/packings_table.py"


rule exponents_table:
    """One row per condition and size: nu, eta (log slope and grid model), alpha, with intervals."""
    input:
        ensembles=[ensemble_path(c, n) for c, n in condition_runs()],
        code=table_code("exponents_table"),
    output:
        summary_path("exponents.csv"),
    params:
        conditions=[c for c, n in condition_runs()],
    log:
        f"{RESULTS}/logs/tables/exponents_table.log",
    benchmark:
        f"{RESULTS}/benchmarks/rules/tables/exponents_table.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/exponents_table.py"


# the claims need every role of the paper's comparisons (config `figures:`)
MISSING_ROLES = missing_roles(ROLES)
if MISSING_ROLES:
    print(f"skipping claims.md: no condition plays {', '.join(MISSING_ROLES)} (config figures:)", file=sys.stderr)
else:

    rule claims:
        """The paper's claims with verdicts (docs/verdicts.md), at the largest N."""
        input:
            frictional=ensemble_path(role("frictional"), LARGEST),
            frictional_B=ensemble_path(role("frictional_B"), LARGEST),
            frictionless=ensemble_path(role("frictionless"), LARGEST),
            switch=ensemble_path(role("switch"), LARGEST),
            structure_frictional=structure_path(role("frictional"), LARGEST),
            structure_frictionless=structure_path(role("frictionless"), LARGEST),
            # the roles' conditions at the smaller sizes: where the low-k excess sits across N
            **smaller_ensembles(ROLES.values(), LARGEST),
            packings=rules.packings_table.output[0],
            # the rolling-convention sensitivity: each such condition and the role condition it varies, at its N
            **{f"rolling_{c}": ensemble_path(c, n) for c, (_, n) in ROLLING_SENSITIVITY.items()},
            **{f"rolling_reference_{c}": ensemble_path(r, n) for c, (r, n) in ROLLING_SENSITIVITY.items()},
            # the tests of a protocol choice: each and the role condition it varies, at its N
            **{f"test_{c}": ensemble_path(c, n) for c, (_, n, _) in PROTOCOL_TESTS.items()},
            **{f"test_reference_{c}": ensemble_path(r, n) for c, (r, n, _) in PROTOCOL_TESTS.items()},
            code=table_code("claims"),
        output:
            report(summary_path("claims.md"), category="Tables", caption="../docs/report/claims.rst"),
        params:
            confidence=ANALYSIS["confidence"],
            resamples=ANALYSIS["resamples"],
            low_shells=nu_shells(max(SIZES)),
            roles={name: role(name) for name in ("frictional", "frictional_B", "frictionless", "switch")},
            rolling_sensitivity={c: r for c, (r, _) in ROLLING_SENSITIVITY.items()},
            protocol_tests={c: [r, choice] for c, (r, _, choice) in PROTOCOL_TESTS.items()},
            not_yet_run={},
        log:
            f"{RESULTS}/logs/tables/claims.log",
        benchmark:
            f"{RESULTS}/benchmarks/rules/tables/claims.tsv"
        conda:
            STUDY_ENV
        script:
            "../scripts/claims.py"

    rule packings_table_at_size:
        """packings.csv of the conditions claims_N{n}.md reads at N (conditions_at)."""
        input:
            packings=lambda w: [p for c in conditions_at(w.n) for p in condition_packings(c, int(w.n))],
            code=table_code("packings_table"),
        output:
            summary_path("packings_N{n}.csv"),
        wildcard_constraints:
            n=r"\d+",
        params:
            spectra=lambda w: [p for c in conditions_at(w.n) for p in condition_spectra(c, int(w.n))],
        log:
            f"{RESULTS}/logs/tables/packings_table_N{{n}}.log",
        conda:
            STUDY_ENV
        script:
            "../scripts/packings_table.py"

    rule claims_at_size:
        """The paper's claims at one N of a study in progress, from the roles whose packings
        there are all made, with the rolling sensitivity and the protocol tests complete
        there; the claims of the other roles are "not yet run"
        (./study.sh results/reference/summary/claims_N16000.md --configfile config/reference.yaml)."""
        input:
            unpack(lambda w: claims_inputs_at(w.n)),
        output:
            summary_path("claims_N{n}.md"),
        wildcard_constraints:
            n=r"\d+",
        params:
            confidence=ANALYSIS["confidence"],
            resamples=ANALYSIS["resamples"],
            low_shells=lambda w: nu_shells(int(w.n)),
            roles=lambda w: complete_roles(w.n),
            rolling_sensitivity=lambda w: complete_comparisons_at(w.n)[0],
            protocol_tests=lambda w: complete_comparisons_at(w.n)[1],
            not_yet_run=lambda w: comparisons_not_yet_run_at(w.n),
        log:
            f"{RESULTS}/logs/tables/claims_N{{n}}.log",
        conda:
            STUDY_ENV
        script:
            "../scripts/claims.py"


rule provenance:
    """Software versions, workflow commit and the configuration of this run."""
    output:
        report(summary_path("provenance.md"), category="Tables", caption="../docs/report/provenance.rst"),
    params:
        config=config,
    log:
        f"{RESULTS}/logs/tables/provenance.log",
    benchmark:
        f"{RESULTS}/benchmarks/rules/tables/provenance.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/provenance.py"
