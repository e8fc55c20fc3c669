"""The paper's statements at a glance: sftrail's value of each statement's quantity with its
bootstrap interval, relative to the claim's threshold (log scale), the claim's region shaded,
coloured by verdict."""

import pandas as pd
from matplotlib.patches import Patch

import style
import tables
from verdicts import interval, shade_claim, value_axis


def draw(table, path):
    """``table``: a statements table (results/paper/statements.csv)."""
    n = len(table)
    good = style.VERDICT_COLOURS["reproduced"]
    fig, (ax,) = style.figure(1, height=0.17 * n + 1.2)
    for i, row in enumerate(table.itertuples()):
        y = n - 1 - i
        interval(ax, row, y, shade_claim(ax, row.claim, y))
    value_axis(ax)
    ax.set_ylim(-0.7, n - 0.3)
    ax.set_yticks(range(n), [f"{row.id} ({row.figure})" for row in table.itertuples()][::-1], fontsize=6)
    ax.set_xlabel("sftrail's value / the claim's threshold (95 % bootstrap interval)")
    counts = table["verdict"].value_counts()
    ax.legend(handles=[Patch(color=good, alpha=0.25, label="where the claim holds")]
              + [Patch(color=c, label=f"{v} ({counts.get(v, 0)})") for v, c in style.VERDICT_COLOURS.items()],
              loc="lower left", bbox_to_anchor=(0.0, 1.0), ncol=4, fontsize=7, frameon=False)
    fig.suptitle(f"The paper's {n} statements against sftrail", x=0.02, ha="left", fontsize=9)
    style.save(fig, path)


if __name__ == "__main__":
    with tables.logged(snakemake):
        draw(pd.read_csv(snakemake.input.table), snakemake.output[0])
