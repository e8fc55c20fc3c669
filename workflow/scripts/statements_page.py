"""The statements of the paper under the default reading: the table and its page."""

import shutil

import pandas as pd

from logs import logged
from sftrail.analysis import statements


def page(table: pd.DataFrame) -> str:
    """The Markdown page of a statements table (the columns of sftrail.analysis.statements.COLUMNS)."""
    results = [statements.Result(statements.Statement(row.id, str(row.section), row.figure, row.words, row.paper,
                                                      row.what, {}, {}, row.units),
                                 row.value, row.lower, row.upper, row.claim, row.verdict, row.reading)
               for row in table.itertuples()]
    return statements.markdown(results, "The paper's statements against sftrail")


if __name__ == "__main__":
    with logged(snakemake):
        shutil.copyfile(snakemake.input.table, snakemake.output.table)
        text = page(pd.read_csv(snakemake.input.table, keep_default_na=False, na_values=[""]))
        with open(snakemake.output.page, "w") as handle:
            handle.write(text)
