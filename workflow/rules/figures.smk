"""One target per figure, results/figures/<name>.png, drawn by the script of its kind,
workflow/scripts/figures/<kind>.py, from its entry in study.figures. Every file of code the
kind runs (its script, the shared tables and style, the sftrail modules they import) is an
input of the figure: editing any of them reruns exactly the figures that run it."""


rule figure:
    input:
        unpack(lambda w: figure_inputs(w.figure)),
        code=lambda w: figure_code(w.figure),
    output:
        report(
            "results/figures/{figure}.png",
            caption="../report/figure.rst",
            category="Figures",
            labels={"figure": "{figure}"},
        ),
    params:
        kind=lambda w: figure_kind(w.figure),
        spec=lambda w: STUDY["figures"][w.figure],
        runs=lambda w: figure_run_files(w.figure),
        study={key: STUDY[key] for key in ("history_point", "modes", "statistics")},
        indices=RESOLVED["indices"],
    conda:
        SFTRAIL_ENV
    log:
        "results/logs/figures/{figure}.log",
    benchmark:
        "results/benchmarks/figures/{figure}.tsv"
    wildcard_constraints:
        figure="|".join(FIGURES),
    script:
        "../scripts/figures/{params.kind}.py"
