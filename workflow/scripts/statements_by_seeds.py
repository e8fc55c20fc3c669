"""The paper's statements against the number of seeds: every statement evaluated on the first n
seeds of every case of the default reading's aggregates, for each n of study.paper.seed_counts
the study has (sftrail.analysis.statements.by_seed_count)."""

import pandas as pd

from logs import logged
from sftrail.analysis import statements as claims
from statements import read_aggregates, reading_model

if __name__ == "__main__":
    with logged(snakemake) as log:
        aggregates = read_aggregates(snakemake.params.sets, snakemake.input.aggregates)
        counted = claims.by_seed_count(claims.load(snakemake.input.statements), aggregates,
                                       lambda: reading_model(snakemake.input.model, {}), snakemake.params.statistics,
                                       snakemake.params.counts)
        table = pd.DataFrame(claims.seed_rows(counted), columns=claims.SEED_COLUMNS)
        print(table.pivot(index="id", columns="seeds", values="verdict").to_string(), file=log)
        table.to_csv(snakemake.output[0], index=False)
