"""The paper, statement by statement (`snakemake --cores 2 paper`): every statement of
config/statements.yaml evaluated on the study's aggregates, under the default model and under
every other reading of what the paper leaves open (study.readings). Nothing here is part of
the default target."""

PAPER = STUDY["paper"]
READINGS = STUDY["readings"]
EVALUATED = PAPER["readings"]
STATEMENTS_FILE = str(Path(workflow.basedir) / PAPER["statements"])
STATEMENT_SETS = list(CHECKED.statement_sets)
SEED_COUNTS = seed_counts(PAPER.get("seed_counts", []), STUDY["seeds"])


rule aggregate_reading:
    input:
        lambda w: batched(runs(STUDY["sets"][w.name], overrides=READINGS[w.reading])),
    output:
        "results/paper/readings/{reading}/aggregate/{name}.nc",
    params:
        runs=lambda w: runs(STUDY["sets"][w.name], overrides=READINGS[w.reading]),
        statistics=STUDY["statistics"],
        factors=lambda w: extra_factors(STUDY["sets"][w.name]),
        overrides=lambda w: READINGS[w.reading],
        title=lambda w: f"sftrail aggregate {w.name}, reading {w.reading}",
        model=RESOLVED,
        allow_foreign=STUDY["allow_foreign_runs"],
    conda:
        SFTRAIL_ENV
    log:
        "results/logs/paper/{reading}/aggregate_{name}.log",
    benchmark:
        "results/benchmarks/paper/{reading}/aggregate_{name}.tsv"
    wildcard_constraints:
        reading="|".join(r for r in READINGS if r != "default") or "no-reading",
    script:
        "../scripts/aggregate.py"


rule statements:
    input:
        statements=STATEMENTS_FILE,
        model=rules.model_config.output[0],
        aggregates=lambda w: [reading_aggregate(w.reading, name) for name in STATEMENT_SETS],
    output:
        "results/paper/readings/{reading}/statements.csv",
    params:
        sets=STATEMENT_SETS,
        overrides=lambda w: READINGS[w.reading],
        statistics=STUDY["statistics"],
    conda:
        SFTRAIL_ENV
    log:
        "results/logs/paper/{reading}/statements.log",
    benchmark:
        "results/benchmarks/paper/{reading}/statements.tsv"
    wildcard_constraints:
        reading="|".join(READINGS),
    script:
        "../scripts/statements.py"


rule statements_seeds:
    input:
        statements=STATEMENTS_FILE,
        model=rules.model_config.output[0],
        aggregates=[reading_aggregate("default", name) for name in STATEMENT_SETS],
    output:
        report(
            "results/paper/statements_seeds.csv",
            caption="../report/statements_seeds.rst",
            category="The paper, statement by statement",
        ),
    params:
        sets=STATEMENT_SETS,
        counts=SEED_COUNTS,
        statistics=STUDY["statistics"],
    conda:
        SFTRAIL_ENV
    log:
        "results/logs/paper/statements_seeds.log",
    benchmark:
        "results/benchmarks/paper/statements_seeds.tsv"
    script:
        "../scripts/statements_by_seeds.py"


rule paper_page:
    input:
        table="results/paper/readings/default/statements.csv",
    output:
        table=report(
            "results/paper/statements.csv",
            caption="../report/statements.rst",
            category="The paper, statement by statement",
        ),
        page=report(
            "results/paper/statements.md",
            caption="../report/statements.rst",
            category="The paper, statement by statement",
        ),
    conda:
        SFTRAIL_ENV
    log:
        "results/logs/paper/page.log",
    benchmark:
        "results/benchmarks/paper/page.tsv"
    script:
        "../scripts/statements_page.py"


rule readings_matrix:
    input:
        tables=expand("results/paper/readings/{reading}/statements.csv", reading=EVALUATED),
    output:
        report(
            "results/paper/readings.csv",
            caption="../report/readings.rst",
            category="The paper, statement by statement",
        ),
    params:
        readings={r: READINGS[r] for r in EVALUATED},
    conda:
        SFTRAIL_ENV
    log:
        "results/logs/paper/readings.log",
    benchmark:
        "results/benchmarks/paper/readings.tsv"
    script:
        "../scripts/readings.py"


rule paper_figure:
    input:
        table=lambda w: {
            "statements": "results/paper/statements.csv",
            "readings": "results/paper/readings.csv",
            "statements_seeds": "results/paper/statements_seeds.csv",
        }[w.kind],
        code=lambda w: kind_code(w.kind),
    output:
        report(
            "results/paper/{kind}.png",
            caption="../report/paper_figure.rst",
            category="The paper, statement by statement",
            labels={"figure": "{kind}"},
        ),
    params:
        readings={r: READINGS[r] for r in EVALUATED},
    conda:
        SFTRAIL_ENV
    log:
        "results/logs/paper/figure_{kind}.log",
    benchmark:
        "results/benchmarks/paper/figure_{kind}.tsv"
    wildcard_constraints:
        kind="statements|readings|statements_seeds",
    script:
        "../scripts/figures/{wildcards.kind}.py"


rule paper:
    input:
        "results/paper/statements.csv",
        "results/paper/statements.md",
        "results/paper/statements.png",
        "results/paper/readings.csv",
        "results/paper/readings.png",
        "results/paper/statements_seeds.csv",
        "results/paper/statements_seeds.png",
