"""Global sensitivity studies (`snakemake --cores 2 sensitivity`): for each study.sensitivity.<name>,
one job per sample point (time domain: the `simulate` rule's own run files, so enlarging a sample
runs only the new points) or per chunk of points (frequency domain: the tube alone), then the
indices with their intervals and the figures. Nothing here is part of the default target."""

SENSITIVITY_FIGURES = ("indices", "distribution")


rule sensitivity_frequency:
    input:
        model=rules.model_config.output[0],
        compiled=ancient(COMPILED),
    output:
        "results/sensitivity/{name}/frequency/{sea}/chunk{chunk}.nc",
    params:
        points=chunk_points,
        first=lambda w: int(w.chunk) * FREQUENCY_CHUNK,
        case=lambda w: dict(sensitivity_study(w.name).case),
        design=lambda w: sensitivity_design(w.name),
    conda:
        SFTRAIL_ENV
    log:
        "results/logs/sensitivity/{name}/frequency/{sea}/chunk{chunk}.log",
    benchmark:
        "results/benchmarks/sensitivity/{name}/frequency/{sea}/chunk{chunk}.tsv"
    wildcard_constraints:
        chunk=r"\d+",
    script:
        "../scripts/sensitivity_frequency.py"


rule sensitivity_analysis:
    input:
        model=rules.model_config.output[0],
        points=lambda w: sensitivity_jobs(w.name),
    output:
        report(
            "results/sensitivity/{name}.nc",
            caption="../report/sensitivity.rst",
            category="Sensitivity",
            labels={"study": "{name}", "file": "indices (NetCDF)"},
        ),
    params:
        spec=lambda w: STUDY["sensitivity"][w.name],
        points=lambda w: sensitivity_inputs(w.name),
        statistics=STUDY["statistics"],
        described=lambda w: sensitivity_study(w.name).describe(),
        model=RESOLVED,
    conda:
        SFTRAIL_ENV
    log:
        "results/logs/sensitivity/{name}.log",
    benchmark:
        "results/benchmarks/sensitivity/{name}.tsv"
    wildcard_constraints:
        name="|".join(SENSITIVITY_NAMES) or "no-sensitivity-study",
    script:
        "../scripts/sensitivity.py"


rule sensitivity_figure:
    input:
        data="results/sensitivity/{name}.nc",
        code=lambda w: kind_code(f"sensitivity_{w.kind}"),
    output:
        report(
            "results/sensitivity/{name}_{kind}.png",
            caption="../report/sensitivity_figure.rst",
            category="Sensitivity",
            labels={"study": "{name}", "file": "{kind}"},
        ),
    params:
        described=lambda w: sensitivity_study(w.name).describe(),
        method=lambda w: sensitivity_study(w.name).method,
    conda:
        SFTRAIL_ENV
    log:
        "results/logs/sensitivity/{name}_{kind}.log",
    benchmark:
        "results/benchmarks/sensitivity/{name}_{kind}.tsv"
    wildcard_constraints:
        name="|".join(SENSITIVITY_NAMES) or "no-sensitivity-study",
        kind="|".join(SENSITIVITY_FIGURES),
    script:
        "../scripts/figures/sensitivity_{wildcards.kind}.py"


rule sensitivity:
    input:
        expand("results/sensitivity/{name}.nc", name=SENSITIVITY_NAMES),
        expand("results/sensitivity/{name}_{kind}.png", name=SENSITIVITY_NAMES, kind=SENSITIVITY_FIGURES),
