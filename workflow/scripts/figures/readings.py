"""Statements x readings: the verdict of every statement under every reading of what the paper
leaves open, one column per reading, the count of reproduced statements on top."""

import pandas as pd

import style
import tables
from verdicts import verdict_grid


def draw(table, readings, path):
    """``table``: the long readings table (results/paper/readings.csv); ``readings``: their overrides."""
    names = list(readings)
    n_ids = table["id"].nunique()
    reproduced = [int(((table["reading"] == n) & (table["verdict"] == "reproduced")).sum()) for n in names]
    fig, (ax,) = style.figure(1, height=0.16 * n_ids + 2.0)
    verdict_grid(ax, table, "reading", names, [f"{n}\n({k} repr.)" for n, k in zip(names, reproduced)])
    ax.set_title("Verdicts of the paper's statements under each reading", loc="left")
    style.save(fig, path)


if __name__ == "__main__":
    with tables.logged(snakemake):
        draw(pd.read_csv(snakemake.input.table), snakemake.params.readings, snakemake.output[0])
