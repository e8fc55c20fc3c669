"""Data of a figure as tables: select levels, lay a variable out by factor, order the levels.

Every figure kind reads its datasets through these few functions, so that any factor (the
paper's five, the seed, or any model key a study set varies) can be a figure's x, hue or
panels. Nothing here computes physics or statistics: those come with the data.
"""

import math
import sys
from contextlib import contextmanager
from pathlib import Path

import numpy as np

sys.path.append(str(Path(__file__).resolve().parents[1]))  # workflow/scripts: logs
import logs  # noqa: E402
import style  # noqa: E402
from sftrail import factors  # noqa: E402


@contextmanager
def logged(snakemake):
    """The job's log receives messages and tracebacks; the figure style is applied."""
    with logs.logged(snakemake):
        style.apply()
        yield


def load_all(paths):
    """The datasets at ``paths``, loaded into memory (the files are closed), each read once and
    checked (logs.loaded: a damaged file, or one of another sftrail version, stops the figure)."""
    return list(logs.loaded(paths, sys.stderr))


def level(name, value):
    """A level as written in study.figures, as the datasets hold it (sftrail.factors.level_of)."""
    return factors.level_of(name, value)


def listify(value):
    return value if isinstance(value, list) else [value]


def select(ds, spec_select):
    """Keep the levels of ``study.figures.<name>.select``."""
    for name, levels in (spec_select or {}).items():
        ds = ds.sel({name: [level(name, v) for v in listify(levels)]})
    return ds


def order(values):
    """Levels in figure order: the land track first, then increasing; names after numbers."""
    def key(v):
        if isinstance(v, str):
            return (1, 0, v)
        return (0, 0 if (isinstance(v, float) and math.isinf(v)) else 1, float(v))
    return sorted(dict.fromkeys(values), key=key)


def tick(name, value):
    """A level as an x tick label: 'land', '100', 'german-high'."""
    if isinstance(value, str):
        return value
    if name == "mooring_spacing" and factors.is_land(value):
        return "land"
    return f"{float(value):g}"


def frame(ds, variable, *names):
    """Long table of one variable: the given factors (and the seed, quantile) as columns; every
    other dimension must have one level (select it in study.figures)."""
    da = ds[variable]
    keep = (set(names) | {"seed", "quantile"}) - {"variable", None}
    for dim in list(da.dims):
        if dim not in keep:
            if da.sizes[dim] != 1:
                raise ValueError(f"{variable}: dimension {dim} has {da.sizes[dim]} levels; select one in study.figures")
            da = da.squeeze(dim, drop=True)
    df = da.to_dataframe(name="value").reset_index()
    if "variable" in names:
        df["variable"] = variable
    return df


def intervals(ds, variable, *names):
    """Bootstrap intervals of the quantiles over seeds (from the aggregate) as a table, or None."""
    if f"{variable}_quantile_lower" not in ds:
        return None
    lower = frame(ds, f"{variable}_quantile_lower", *names)
    upper = frame(ds, f"{variable}_quantile_upper", *names)
    lower["upper"] = upper["value"].values
    if "variable" in names:
        lower["variable"] = variable
    return lower.rename(columns={"value": "lower"})


def categories(df, name):
    """Tick labels of a factor's column and their order."""
    values = order(df[name].unique())
    names = {v: tick(name, v) for v in values}
    return df[name].map(names), [names[v] for v in values]


def hue(df, name):
    """Legend names of the hue factor in a column 'huecat', and their order; None without hue."""
    if not name:
        return None
    df["huecat"] = [style.level(name, v) for v in df[name]]
    return [style.level(name, v) for v in order(df[name].unique())]


def panel_levels(df, panels, spec):
    """The panels' levels: in the order of ``select`` when it names them, else figure order."""
    if panels == "variable":
        return list(dict.fromkeys(df[panels]))
    levels = order(df[panels].unique())
    wanted = (spec.get("select") or {}).get(panels)
    if wanted is not None:
        levels = [v for v in (level(panels, w) for w in listify(wanted)) if v in levels]
    return levels


def variables(spec):
    return listify(spec["variable"])


def case_of(ds, names, fixed):
    """The one level of each factor in ``names``: ``fixed`` where given, else the dataset's only one."""
    out = {}
    for name in names:
        if name in fixed:
            out[name] = fixed[name]
            continue
        values = np.atleast_1d(ds[name].values)
        if values.size != 1:
            raise ValueError(f"{name} has {values.size} levels in this figure; select one in study.figures")
        out[name] = values[0].item() if hasattr(values[0], "item") else values[0]
    return out
