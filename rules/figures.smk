# The paper's figures, in its order; each needs only what it draws.  Each also takes
# its script and the library's plotting module as inputs, so that editing (or touching)
# them redraws the figures and nothing else.


def figure_code(name):
    return [os.path.join(workflow.basedir, "scripts", "figures", f"{name}.py"),
            os.path.join(workflow.basedir, "src", "analysis", "figures.py")]


rule fig1_fields:
    input:
        code=figure_code("fig1_fields"),
        data=spectrum_path(role("frictional"), LARGEST, 1),
    output:
        pdf="results/figures/fig1_fields.pdf",
        png=report("results/figures/fig1_fields.png", category="Figures", caption="../docs/report/fig1.rst"),
    params:
        cutoff=ANALYSIS["field_cutoff"],
    benchmark:
        "results/benchmarks/rules/figures/fig1_fields.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figures/fig1_fields.py"


rule fig2_cartesian_matrix:
    input:
        code=figure_code("fig2_cartesian_matrix"),
        data=ensemble_path(role("frictional"), LARGEST),
    output:
        pdf="results/figures/fig2_cartesian_matrix.pdf",
        png=report("results/figures/fig2_cartesian_matrix.png", category="Figures", caption="../docs/report/fig2.rst"),
    benchmark:
        "results/benchmarks/rules/figures/fig2_cartesian_matrix.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figures/fig2_cartesian_matrix.py"


rule fig3_radial_matrix:
    input:
        code=figure_code("fig3_radial_matrix"),
        data=ensemble_path(role("frictional"), LARGEST),
    output:
        pdf="results/figures/fig3_radial_matrix.pdf",
        png=report("results/figures/fig3_radial_matrix.png", category="Figures", caption="../docs/report/fig3.rst"),
    benchmark:
        "results/benchmarks/rules/figures/fig3_radial_matrix.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figures/fig3_radial_matrix.py"


rule fig4_off_diagonal:
    input:
        code=figure_code("fig4_off_diagonal"),
        data=ensemble_path(role("frictional"), LARGEST),
    output:
        pdf="results/figures/fig4_off_diagonal.pdf",
        png=report("results/figures/fig4_off_diagonal.png", category="Figures", caption="../docs/report/fig4.rst"),
    benchmark:
        "results/benchmarks/rules/figures/fig4_off_diagonal.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figures/fig4_off_diagonal.py"


rule fig5_pressure_torque:
    input:
        code=figure_code("fig5_pressure_torque"),
        frictional=ensemble_path(role("frictional"), LARGEST),
        frictional_B=ensemble_path(role("frictional_B"), LARGEST),
        frictionless=ensemble_path(role("frictionless"), LARGEST),
    output:
        pdf="results/figures/fig5_pressure_torque.pdf",
        png=report("results/figures/fig5_pressure_torque.png", category="Figures", caption="../docs/report/fig5.rst"),
    benchmark:
        "results/benchmarks/rules/figures/fig5_pressure_torque.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figures/fig5_pressure_torque.py"


rule fig6_variance_frictional:
    input:
        code=figure_code("fig6_variance_frictional"),
        data=ensemble_path(role("frictional"), LARGEST),
    output:
        pdf="results/figures/fig6_variance_frictional.pdf",
        png=report("results/figures/fig6_variance_frictional.png", category="Figures", caption="../docs/report/fig6.rst"),
    benchmark:
        "results/benchmarks/rules/figures/fig6_variance_frictional.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figures/fig6_variance_frictional.py"


rule fig7_variance_frictionless:
    input:
        code=figure_code("fig7_variance_frictionless"),
        data=ensemble_path(role("frictionless"), LARGEST),
    output:
        pdf="results/figures/fig7_variance_frictionless.pdf",
        png=report("results/figures/fig7_variance_frictionless.png", category="Figures", caption="../docs/report/fig7.rst"),
    benchmark:
        "results/benchmarks/rules/figures/fig7_variance_frictionless.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figures/fig7_variance_frictionless.py"


rule fig8_force_chains:
    input:
        code=figure_code("fig8_force_chains"),
        frictional=packing_path(role("frictional"), LARGEST, 1),
        frictionless=packing_path(role("frictionless"), LARGEST, 1),
    output:
        pdf="results/figures/fig8_force_chains.pdf",
        png=report("results/figures/fig8_force_chains.png", category="Figures", caption="../docs/report/fig8.rst"),
    benchmark:
        "results/benchmarks/rules/figures/fig8_force_chains.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figures/fig8_force_chains.py"


rule fig9_switch_protocol:
    input:
        code=figure_code("fig9_switch_protocol"),
        packing=packing_path(role("switch"), LARGEST, 1),
        ensemble=ensemble_path(role("switch"), LARGEST),
    output:
        pdf="results/figures/fig9_switch_protocol.pdf",
        png=report("results/figures/fig9_switch_protocol.png", category="Figures", caption="../docs/report/fig9.rst"),
    benchmark:
        "results/benchmarks/rules/figures/fig9_switch_protocol.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figures/fig9_switch_protocol.py"


rule protocol_trace:
    input:
        code=figure_code("protocol_trace"),
        **{name: packing_path(name, LARGEST, 1) for name in CONDITIONS},
    output:
        pdf="results/figures/protocol_trace.pdf",
        png=report("results/figures/protocol_trace.png", category="Figures",
                   caption="../docs/report/protocol_trace.rst"),
    benchmark:
        "results/benchmarks/rules/figures/protocol_trace.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figures/protocol_trace.py"
