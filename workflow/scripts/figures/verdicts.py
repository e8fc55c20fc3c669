"""What the statement figures share: the claim's region and a value's interval against the
claim's threshold, and the grid of verdicts."""

import numpy as np
from matplotlib.colors import ListedColormap

import style

RANGE = (1e-2, 1e2)    # of value / threshold shown; beyond it the marker sits at the edge
ORDER = ("not reproduced", "inconclusive", "reproduced")


def claim_region(claim):
    """(reference, region) of a claim's text ('above 1.5', 'within [0.8, 1.25]', ...): the value it
    is measured against and the region of value/reference where the claim holds."""
    kind, _, rest = claim.partition(" ")
    if rest.startswith("["):
        a, b = (float(v) for v in rest.strip("[]").split(","))
        ref = np.sqrt(a * b) if a > 0 else b
        return ref, [(a / ref, b / ref)] if kind == "within" else [(RANGE[0], a / ref), (b / ref, RANGE[1])]
    v = float(rest)
    return v, {"above": [(1.0, RANGE[1])], "below": [(RANGE[0], 1.0)], "contains": [(1.0, 1.0)]}[kind]


def shade_claim(ax, claim, y, half=0.4):
    """Shade where ``claim`` holds on the row at ``y`` (value / reference); return the reference."""
    good = style.VERDICT_COLOURS["reproduced"]
    ref, regions = claim_region(claim)
    for lo, hi in regions:
        if lo == hi:
            ax.plot([lo, lo], [y - half, y + half], color=good, lw=1.5)
        else:
            ax.fill_betweenx([y - half, y + half], lo, hi, color=good, alpha=0.12, lw=0)
    return ref


def interval(ax, row, y, ref, ms=4.0):
    """A row's value and bootstrap interval relative to ``ref``, coloured by its verdict."""
    value, lower, upper = (np.clip(v / ref if ref else np.nan, *RANGE) for v in (row.value, row.lower, row.upper))
    colour = style.VERDICT_COLOURS.get(row.verdict, "k")
    ax.plot([lower, upper], [y, y], color=colour, lw=1.4)
    ax.plot([value], [y], "o", color=colour, ms=ms)


def value_axis(ax, ratios=()):
    """The log axis of value / threshold: the whole RANGE, or the span of ``ratios`` (values and
    interval ends over their thresholds) widened to at least a factor 2 each side of 1."""
    ax.set_xscale("log")
    finite = np.asarray([r for r in ratios if np.isfinite(r) and r > 0])
    if finite.size:
        lo, hi = min(finite.min() / 1.2, 0.5), max(finite.max() * 1.2, 2.0)
        ax.set_xlim(max(lo, RANGE[0]), min(hi, RANGE[1]))
    else:
        ax.set_xlim(*RANGE)
    ax.axvline(1.0, color="0.3", lw=0.6, ls=":")


def verdict_grid(ax, table, column, columns, labels, rotation=30, legend=True):
    """Statements (rows, in the table's order) against the values of ``column`` (``columns``, drawn
    as ``labels`` turned by ``rotation`` degrees), each cell coloured by the verdict; the legend
    to the right unless ``legend`` is False (a figure that has its own)."""
    ids = list(dict.fromkeys(table["id"]))
    code = {v: i for i, v in enumerate(ORDER)}
    grid = np.full((len(ids), len(columns)), np.nan)
    for row in table.itertuples():
        grid[ids.index(row.id), columns.index(getattr(row, column))] = code[row.verdict]
    cmap = ListedColormap([style.VERDICT_COLOURS[v] for v in ORDER])
    ax.imshow(grid, aspect="auto", cmap=cmap, vmin=-0.5, vmax=len(ORDER) - 0.5, interpolation="none")
    ax.set_yticks(range(len(ids)), ids, fontsize=6)
    ax.set_xticks(range(len(columns)), labels, fontsize=6, rotation=rotation, ha="right")
    ax.set_xticks(np.arange(len(columns)) - 0.5, minor=True)
    ax.set_yticks(np.arange(len(ids)) - 0.5, minor=True)
    ax.grid(which="minor", color="w", lw=0.5)
    ax.grid(which="major", visible=False)
    ax.tick_params(which="minor", length=0)
    if legend:
        for v in ORDER:
            ax.plot([], [], "s", color=style.VERDICT_COLOURS[v], label=v)
        ax.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=7)
