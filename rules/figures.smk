# The paper's figures (and the protocol trace): one rule; each figure needs only what it
# draws (FIGURE_INPUTS) and takes its own module of analysis.figures as input, so that
# editing one figure's code redraws that figure and nothing else.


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
        missing = sorted({r for r, _ in inputs.values() if ROLES[r] not in CONDITIONS})
        if missing:
            print(f"skipping {figure}: no condition plays {', '.join(missing)} (config figures:)", file=sys.stderr)
            continue
        available[figure] = {name: path(ROLES[r]) for name, (r, path) in inputs.items()}
    available["protocol_trace"] = {name: packing_path(name, largest, 1) for name in CONDITIONS}
    return available


FIGURE_INPUTS = figure_inputs()
FIGURE_PARAMS = {"fig1_fields": {"cutoff": ANALYSIS["field_cutoff"]}}


def figure_code(figure):
    folder = os.path.join(workflow.basedir, "src", "analysis", "figures")
    return [os.path.join(folder, f"{figure}.py"), os.path.join(folder, "common.py")]


rule figure:
    """One of the paper's figures, results/figures/{figure}.pdf and .png."""
    input:
        unpack(lambda w: {"code": figure_code(w.figure), **FIGURE_INPUTS[w.figure]}),
    output:
        pdf="results/figures/{figure}.pdf",
        png=report("results/figures/{figure}.png", category="Figures", caption="../docs/report/figure.rst"),
    params:
        settings=lambda w: FIGURE_PARAMS.get(w.figure, {}),
    log:
        "results/logs/figures/{figure}.log",
    benchmark:
        "results/benchmarks/rules/figures/{figure}.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figure.py"
