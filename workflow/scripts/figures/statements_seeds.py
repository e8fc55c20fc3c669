"""The paper's statements against the number of seeds: (a) every statement's verdict at each
number of seeds, (b) the value and bootstrap interval of the statements whose verdict moves
with the seeds or stays inconclusive, (c) each interval's width relative to the value, with
the n^-1/2 a bootstrap interval of independent seeds shrinks as."""

import numpy as np
import pandas as pd

import style
import tables
from verdicts import interval, shade_claim, value_axis, verdict_grid


def unsettled(table):
    """Ids, in the table's order, whose verdict differs between the numbers of seeds or is
    inconclusive at the largest."""
    last = table[table["seeds"] == table["seeds"].max()].set_index("id")["verdict"]
    moving = table.groupby("id", sort=False)["verdict"].nunique() > 1
    return [i for i in dict.fromkeys(table["id"]) if moving[i] or last[i] == "inconclusive"]


def relative_width(table):
    """(upper - lower) / |value| as a seeds x statements frame, statements with a bootstrap only."""
    width = (table["upper"] - table["lower"]) / table["value"].abs()
    frame = table.assign(width=width).pivot(index="seeds", columns="id", values="width")
    return frame.loc[:, (frame > 0).all() & np.isfinite(frame).all()]


def draw(table, path):
    """``table``: the seed-convergence table (results/paper/statements_seeds.csv)."""
    counts = sorted(table["seeds"].unique())
    ids = unsettled(table)
    fig = style.plt.figure(figsize=(style.WIDTH, max(0.14 * table["id"].nunique() + 1.6, 5.0)))
    grid = fig.add_gridspec(2, 2, width_ratios=(1.0, 1.25), height_ratios=(2.2, 1.0))
    ax_a, ax_b, ax_c = fig.add_subplot(grid[:, 0]), fig.add_subplot(grid[0, 1]), fig.add_subplot(grid[1, 1])

    tallies = [table[table["seeds"] == n]["verdict"].value_counts() for n in counts]
    verdict_grid(ax_a, table, "seeds", counts,
                 [f"{n}: {t.get('reproduced', 0)}/{t.get('inconclusive', 0)}/{t.get('not reproduced', 0)}"
                  for n, t in zip(counts, tallies)], rotation=90, legend=False)
    ax_a.set_xlabel("seeds per case\n(reproduced / inconclusive / not)", fontsize=7)
    ax_a.set_title("Verdict", loc="left")

    step = 0.8 / len(counts)
    ratios = []
    for k, statement in enumerate(ids):
        y0 = len(ids) - 1 - k
        rows = table[table["id"] == statement].sort_values("seeds")
        ref = shade_claim(ax_b, rows["claim"].iloc[-1], y0, half=0.45)
        for j, row in enumerate(rows.itertuples()):
            interval(ax_b, row, y0 + 0.4 - step / 2 - j * step, ref, ms=2.5)
            ratios += [v / ref for v in (row.value, row.lower, row.upper)] if ref else []
    value_axis(ax_b, ratios)
    ax_b.set_ylim(-0.6, len(ids) - 0.4)
    ax_b.set_yticks(range(len(ids)), ids[::-1], fontsize=6)
    shown = f"n = {counts[0]}–{counts[-1]} downwards" if len(counts) > 1 else f"n = {counts[0]}"
    ax_b.set_xlabel(f"value / threshold ({shown})", fontsize=7, loc="right")
    ax_b.set_title("Verdict moves or stays inconclusive", loc="left")
    handles = [ax_b.plot([], [], "-o", color=c, ms=2.5, label=v)[0] for v, c in style.VERDICT_COLOURS.items()]

    width = relative_width(table)
    n = np.asarray(counts, dtype=float)
    ax_c.plot(n, width.values, color="0.75", lw=0.6, marker=".", ms=2)
    median = width.median(axis=1).values
    ax_c.plot(n, median, color="k", lw=1.6, marker="o", ms=3, label=f"median of {width.shape[1]} statements")
    ax_c.plot(n, median[0] * np.sqrt(n[0] / n), color="k", lw=1.0, ls="--", label="$\\propto n^{-1/2}$")
    ax_c.set_xscale("log")
    ax_c.set_yscale("log")
    ax_c.set_xticks(counts, [str(c) for c in counts])
    ax_c.minorticks_off()
    ax_c.set_xlabel("seeds per case n")
    ax_c.set_ylabel("interval width / |value|")
    ax_c.legend(fontsize=6, loc="lower left")
    for i, ax in enumerate((ax_a, ax_b, ax_c)):
        style.panel_letter(ax, i)
    fig.set_layout_engine("tight", rect=(0, 0, 1, 0.97))
    fig.legend(handles=handles, loc="upper center", ncol=3, fontsize=7, frameon=False)
    style.save(fig, path)


if __name__ == "__main__":
    with tables.logged(snakemake):
        draw(pd.read_csv(snakemake.input.table), snakemake.output[0])
