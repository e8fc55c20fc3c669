"""Evaluate the paper's statements (config/statements.yaml) on the aggregates of one reading:
one row per statement with sftrail's value, its bootstrap interval and the verdict."""

import sys

import pandas as pd

from logs import loaded, logged
from sftrail.analysis import statements
from sftrail.config import load_config
from sftrail.factors import path_label
from sftrail.params import Model


def reading_model(model_file, overrides):
    """The model of a reading: the study's model with the reading's overrides."""
    return Model.from_config(load_config(model_file)).with_settings(
        *(f"{key}={path_label(key, value)}" for key, value in overrides.items()))


def read_aggregates(sets, paths):
    """Set name -> aggregate, each file read once and checked (logs.loaded)."""
    return dict(zip(sets, list(loaded(paths, sys.stderr))))


if __name__ == "__main__":
    with logged(snakemake) as log:
        aggregates = read_aggregates(snakemake.params.sets, snakemake.input.aggregates)
        reading = snakemake.wildcards.reading
        results = statements.evaluate_all(statements.load(snakemake.input.statements), aggregates,
                                          lambda: reading_model(snakemake.input.model, snakemake.params.overrides),
                                          snakemake.params.statistics, reading)
        table = pd.DataFrame(statements.rows(results), columns=statements.COLUMNS)
        print(table[["id", "value", "lower", "upper", "claim", "verdict"]].to_string(), file=log)
        table.to_csv(snakemake.output[0], index=False)
