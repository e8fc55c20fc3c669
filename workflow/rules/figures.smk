"""One target per figure, results/figures/<name>.png, each drawn by its own script
workflow/scripts/figures/<name>.py from its entry in study.figures."""


rule figure:
    input:
        unpack(lambda w: figure_inputs(w.figure)),
    output:
        report("results/figures/{figure}.png", caption="../report/figure.rst", category="Figures",
               labels={"figure": "{figure}"}),
    params:
        spec=lambda w: STUDY["figures"][w.figure],
        study={key: STUDY[key] for key in ("history_point", "modes", "statistics")},
        indices=config["indices"],
    log:
        "results/logs/figures/{figure}.log",
    benchmark:
        "results/benchmarks/figures/{figure}.tsv"
    wildcard_constraints:
        figure="|".join(FIGURES),
    script:
        "../scripts/figures/{wildcards.figure}.py"
