"""Run files combined into datasets with the study factors and the seed as dimensions."""


rule aggregate:
    input:
        lambda w: set_runs(w.name) if w.name != "factorial" else runs(STUDY["factorial"]),
    output:
        "results/aggregate/{name}.nc",
    params:
        statistics=STUDY["statistics"],
    log:
        "results/logs/aggregate/{name}.log",
    benchmark:
        "results/benchmarks/aggregate/{name}.tsv"
    script:
        "../scripts/aggregate.py"


rule factorial:
    input:
        "results/aggregate/factorial.nc",
