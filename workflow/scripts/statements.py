"""Evaluate the paper's statements (config/statements.yaml) on the aggregates of one reading:
one row per statement with sftrail's value, its bootstrap interval and the verdict."""

import pandas as pd
import xarray as xr

from logs import logged
from sftrail.analysis import statements
from sftrail.config import load_config
from sftrail.factors import path_label
from sftrail.params import Model


def reading_model(model_file, overrides):
    """The model of a reading: the study's model with the reading's overrides."""
    return Model.from_config(load_config(model_file)).with_settings(
        *(f"{key}={path_label(key, value)}" for key, value in overrides.items()))


def evaluate(statements_file, aggregates, model, reading, stats):
    """The statements' results (sftrail.analysis.statements.Result) on ``aggregates`` (set name -> dataset)."""
    parsed = statements.load(statements_file)
    evaluator = statements.Evaluator(aggregates, model, parsed.words, stats["seed"], stats["resamples"],
                                     stats["confidence"])
    return [evaluator.evaluate(s, reading) for s in parsed.statements]


if __name__ == "__main__":
    with logged(snakemake) as log:
        aggregates = {}
        for name, path in zip(snakemake.params.sets, snakemake.input.aggregates):
            with xr.open_dataset(path) as ds:
                aggregates[name] = ds.load()
        reading = snakemake.wildcards.reading
        results = evaluate(snakemake.input.statements, aggregates,
                           lambda: reading_model(snakemake.input.model, snakemake.params.overrides), reading,
                           snakemake.params.statistics)
        table = pd.DataFrame(statements.rows(results), columns=statements.COLUMNS)
        print(table[["id", "value", "lower", "upper", "claim", "verdict"]].to_string(), file=log)
        table.to_csv(snakemake.output[0], index=False)
