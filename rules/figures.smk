# The paper's figures (and the protocol trace): one rule; each figure needs only what it
# draws (FIGURE_INPUTS, rules/common.smk) and takes as input its own module of
# analysis.figures and every module of analysis and formats it imports (figure_code), so
# that editing one redraws the figures that use it and nothing else.


rule figure:
    """One of the paper's figures, {results}/figures/{figure}.pdf and .png."""
    input:
        unpack(lambda w: {"code": figure_code(w.figure), **FIGURE_INPUTS[w.figure]}),
    output:
        pdf=figure_path("{figure}", "pdf"),
        png=report(figure_path("{figure}", "png"), category="Figures", caption="../docs/report/figure.rst"),
    params:
        settings=lambda w: FIGURE_PARAMS.get(w.figure, {}),
    log:
        f"{RESULTS}/logs/figures/{{figure}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/rules/figures/{{figure}}.tsv"
    conda:
        STUDY_ENV
    script:
        "../scripts/figure.py"
