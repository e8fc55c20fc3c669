"""Plotting functions shared by the figure scripts; each takes the ``snakemake`` object.

Figure layouts follow the paper's figures; what is plotted comes from the figure's entry in
``study.figures`` (``snakemake.params.spec``) and the input paths from the workflow.
"""

from __future__ import annotations

from contextlib import contextmanager

import numpy as np
import pandas as pd
import seaborn as sns
import xarray as xr
import yaml
from scipy.signal import get_window

import logs
import style
from sftrail import peaks, statistics

TWO_PI = 2 * np.pi


@contextmanager
def logged(snakemake):
    with logs.logged(snakemake):
        style.apply()
        yield


def _select(ds, select):
    for factor, levels in (select or {}).items():
        levels = [np.inf if str(v).lower() == "none" else v for v in (levels if isinstance(levels, list) else [levels])]
        ds = ds.sel({factor: levels})
    return ds


def _frame(ds, variable, *factors):
    """Long table of one variable: the given factors (and the seed, quantile) as columns."""
    da = ds[variable]
    keep = (set(factors) | {"seed", "quantile"}) - {"variable", None}
    for dim in list(da.dims):
        if dim not in keep:
            if da.sizes[dim] != 1:
                raise ValueError(f"{variable}: dimension {dim} has {da.sizes[dim]} levels; select one in study.figures")
            da = da.squeeze(dim, drop=True)
    df = da.to_dataframe(name="value").reset_index()
    if "variable" in factors:
        df["variable"] = variable
    return df


def _intervals(ds, variable, *factors):
    """Bootstrap intervals of the quantiles over seeds (from the aggregate), or None."""
    if f"{variable}_quantile_lower" not in ds:
        return None
    lower = _frame(ds, f"{variable}_quantile_lower", *factors)
    upper = _frame(ds, f"{variable}_quantile_upper", *factors)
    lower["upper"] = upper["value"].values
    if "variable" in factors:
        lower["variable"] = variable
    return lower.rename(columns={"value": "lower"})


INDEX_LIMITS = {"sperling_index": "sperling_limits", "weighted_rms_acceleration": "weighted_rms_limits",
                "max_wheel_load_reduction": "wheel_load_reduction_limits"}


def limit_lines(ax, variable, spec, indices):
    """The comfort or safety limits of a variable as dashed lines, from study.figures or indices."""
    limits = []
    if spec.get("limit") is not None and "acceleration" in variable and variable != "weighted_rms_acceleration":
        limits = [spec["limit"]]
    elif variable in INDEX_LIMITS:
        limits = indices[INDEX_LIMITS[variable]]
    for j, value in enumerate(limits):
        ax.axhline(value, color="C3", ls="--" if j == len(limits) - 1 else ":", lw=1,
                   label=("limits " if len(limits) > 1 else "limit ") + ", ".join(f"{v:g}" for v in limits)
                   if j == 0 else None)
    return bool(limits)


def _categories(df, factor):
    values = sorted(df[factor].unique(), key=lambda v: (isinstance(v, str), v != np.inf, v))
    names = {v: ("land" if v == np.inf else f"{v:g}") if not isinstance(v, str) else v for v in values}
    return df[factor].map(names), [names[v] for v in values]


def _hue(df, hue):
    """Legend names of the hue factor in a column 'huecat', and their order (land first)."""
    if not hue:
        return None
    df["huecat"] = [style.level(hue, v) for v in df[hue]]
    return [style.level(hue, v) for v in sorted(df[hue].unique(), key=lambda v: (v != np.inf, v))]


def _case_level(ds, factor, panels, level):
    """The one level of a factor in a panel: the panel's own, or the only one selected."""
    if factor == panels:
        return level
    values = np.atleast_1d(ds[factor].values)
    if values.size != 1:
        raise ValueError(f"{factor} has {values.size} levels in this figure; select one in study.figures")
    return values[0]


def spectral_overlay(ax, snakemake, ds, panels, level, order):
    """Frequency-domain median and quartiles of the largest tube displacement of a passage
    (stationary sea, Vanmarcke's law over the passage duration), on the boxplot's positions."""
    case = {f: _case_level(ds, f, panels, level) for f in ("sea", "heading", "mooring_spacing", "depth")}
    for path in snakemake.input.spectral:
        with xr.open_dataset(path) as sp:
            if (sp.attrs["factor_sea"] == case["sea"] and np.isclose(sp.attrs["factor_heading_deg"], case["heading"])
                    and np.isclose(sp.attrs["factor_mooring_spacing_m"], case["mooring_spacing"])
                    and np.isclose(sp.attrs["factor_depth_m"], case["depth"])):
                sp = sp.load()
                break
    else:
        raise ValueError(f"no frequency-domain file for {case} among the figure's inputs")
    duration = ds.passage_duration
    if panels in duration.dims:
        duration = duration.sel({panels: level})
    duration = float(duration.median())
    crossings = sp.upcrossing_rate.values * duration
    q = {p: peaks.maximum_quantile(sp.displacement_std.values, crossings, sp.bandwidth.values, p)
         for p in (0.25, 0.5, 0.75)}
    names = [f"{v:g}" for v in sp.x.values]
    pos = [order.index(n) for n in names if n in order]
    keep = [i for i, n in enumerate(names) if n in order]
    ax.fill_between(pos, q[0.25][keep], q[0.75][keep], color="C3", alpha=0.18, lw=0,
                    label="frequency domain: quartiles of the max.")
    ax.plot(pos, q[0.5][keep], color="C3", lw=1.2, label="frequency domain: median of the max.")
    ax.plot(pos, sp.displacement_std.values[keep], color="C3", ls=":", lw=1, label="frequency domain: std.")


def _draw_intervals(ax, table, order, hue, hue_order):
    """Bootstrap intervals of Q1, median, Q3 over each box: black at the median, grey at the quartiles."""
    width = 0.8 / (len(hue_order) if hue else 1)
    for _, row in table.iterrows():
        if row["xcat"] not in order:
            continue
        centre = order.index(row["xcat"])
        if hue:
            centre += -0.4 + (hue_order.index(row["huecat"]) + 0.5) * width
        q = row["quantile"]
        dx = 0.0 if q == 0.5 else (-0.22 if q < 0.5 else 0.22) * width
        ax.plot([centre + dx] * 2, [row["lower"], row["upper"]], color="k" if q == 0.5 else "0.45",
                lw=1.6 if q == 0.5 else 1.0, solid_capstyle="butt", zorder=5)


def boxplot(snakemake):
    """Boxplots (whiskers at 1.5 IQR, paper Eq. 21) of a per-run maximum over seeds, with the
    bootstrap intervals of the median and quartiles and, for the tunnel, the frequency domain."""
    spec = snakemake.params.spec
    with logged(snakemake), xr.open_dataset(snakemake.input.data) as ds:
        ds = _select(ds.load(), spec.get("select"))
        variables = spec["variable"] if isinstance(spec["variable"], list) else [spec["variable"]]
        x, panels, hue = spec["x"], spec["panels"], spec.get("hue")
        df = pd.concat([_frame(ds, v, x, panels, hue) for v in variables], ignore_index=True)
        parts = [_intervals(ds, v, x, panels, hue) for v in variables]
        ci = pd.concat(parts, ignore_index=True) if all(p is not None for p in parts) else None
        # land track (inf) first, as the paper's panels (a)
        panel_levels = (list(dict.fromkeys(df[panels])) if panels == "variable"
                        else sorted(df[panels].unique(), key=lambda v: (v != np.inf, v)))
        if panels != "variable" and "select" in spec and panels in spec["select"]:
            wanted = [np.inf if str(v).lower() == "none" else v for v in spec["select"][panels]]
            panel_levels = [v for v in wanted if v in panel_levels]
        fig, axes = style.figure(len(panel_levels), columns=style.panel_grid(len(panel_levels)) if x != "x" else 1)
        for i, (ax, level) in enumerate(zip(axes, panel_levels)):
            sub = df[df[panels] == level].copy()
            sub["xcat"], order = _categories(sub, x)
            hue_order = _hue(sub, hue)
            sns.boxplot(data=sub, x="xcat", y="value", order=order, hue="huecat" if hue else None,
                        hue_order=hue_order, whis=1.5, ax=ax, color=None if hue else "C0", fliersize=2,
                        linewidth=0.8)
            if ci is not None:
                table = ci[ci[panels] == level].copy()
                table["xcat"], _ = _categories(table, x)
                _hue(table, hue)
                _draw_intervals(ax, table, order, hue, hue_order)
            variable = level if panels == "variable" else variables[0]
            ax.set_xlabel(style.label(x))
            ax.set_ylabel(style.label(variable))
            ax.set_title(style.level(panels, level))
            if x == "x":
                ax.tick_params(axis="x", labelrotation=90)
            if x == "x" and "spectral" in snakemake.input.keys():
                spectral_overlay(ax, snakemake, ds, panels, level, order)
            limit_lines(ax, variable, spec, snakemake.params.indices)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(loc="best", fontsize=7)
            style.panel_letter(ax, i)
        style.save(fig, snakemake.output[0])


def dispersion(snakemake):
    """Standard deviation over seeds of a per-run maximum (paper Fig. 18)."""
    spec = snakemake.params.spec
    with logged(snakemake), xr.open_dataset(snakemake.input.data) as ds:
        ds = _select(ds.load(), spec.get("select"))
        df = _frame(ds, spec["variable"], spec["x"], spec["hue"])
        table = df.groupby([spec["hue"], spec["x"]])["value"].std(ddof=1).reset_index()
        table["hue"] = [style.level(spec["hue"], v) for v in table[spec["hue"]]]
        table["xcat"], order = _categories(table, spec["x"])
        fig, (ax,) = style.figure(1, height=3.0)
        sns.barplot(data=table, x="xcat", y="value", hue="hue", order=order, ax=ax)
        ax.set_xlabel(style.label(spec["x"]))
        ax.set_ylabel("Std. of " + style.label(spec["variable"]).lower())
        ax.legend(title=None)
        style.save(fig, snakemake.output[0])


def _record(ds, variable, point):
    da = ds[variable]
    if "x" in da.dims:
        da = da.sel(x=point, method="nearest")
    return ds.time.values, da.values.astype(float)


def amplitude_spectrum(t, y):
    """Single-sided amplitude spectrum (units of y) of a record, Hann window, mean removed."""
    n = y.size
    window = get_window("hann", n)
    spectrum = np.fft.rfft((y - y.mean()) * window)
    return np.fft.rfftfreq(n, t[1] - t[0]), 2 * np.abs(spectrum) / window.sum()


def history(snakemake):
    """Time histories and spectra of single runs (paper Figs. 8-10)."""
    spec = snakemake.params.spec
    point = snakemake.params.study["history_point"]
    factor = spec.get("hue") or spec["panels"]
    with logged(snakemake):
        records = []
        for path in snakemake.input.runs:
            with xr.open_dataset(path) as ds:
                level = ds.attrs[f"factor_{factor}_m" if factor == "mooring_spacing" else f"factor_{factor}"]
                t, y = _record(ds, spec["variable"], point)
                records.append((level, int(ds.attrs["seed"]), t, y))
        levels = [np.inf if str(v).lower() == "none" else float(v) for v in spec["levels"]]
        rows = 1 if spec.get("hue") else len(levels)
        fig, axes = style.figure(2 * rows, columns=2)
        for r in range(rows):
            ax_t, ax_f = axes[2 * r], axes[2 * r + 1]
            for level, seed, t, y in records:
                if not spec.get("hue") and level != levels[r]:
                    continue
                name = style.level(factor, level) if spec.get("hue") else f"seed {seed}"
                ax_t.plot(t, y, lw=0.8, label=name)
                f, amp = amplitude_spectrum(t, y)
                ax_f.semilogy(f, np.maximum(amp, 1e-12), lw=0.8, label=name)
            title = "" if spec.get("hue") else style.level(factor, levels[r])
            ax_t.set(xlabel="Time (s)", ylabel=style.label(spec["variable"]), title=title)
            ax_f.set(xlabel="Frequency (Hz)", ylabel="Amplitude (m)", xlim=(0, 5), title=title)
            ax_t.legend(loc="upper right")
            style.panel_letter(ax_t, 2 * r)
            style.panel_letter(ax_f, 2 * r + 1)
        style.save(fig, snakemake.output[0])


def waves(snakemake):
    """Wave elevation PSD against the target and a time history, per sea state (paper Fig. 3)."""
    with logged(snakemake):
        fig, axes = style.figure(2 * len(snakemake.input.waves), columns=2)
        for i, path in enumerate(snakemake.input.waves):
            with xr.open_dataset(path) as ds:
                name = ds.attrs["param.sea.name"]
                omega = TWO_PI * ds.frequency.values
                ax = axes[2 * i]
                ax.plot(omega, ds.psd.values / TWO_PI, label="recovered", lw=1)
                ax.plot(omega, ds.psd_target.values / TWO_PI, "--", label="JONSWAP target", lw=1)
                ax.set(xlim=(0, 3), xlabel="$\\omega$ (rad/s)", ylabel="S($\\omega$) (m$^2$ s/rad)",
                       title=f"{name}: Hs {ds.attrs['param.sea.height']:g} m, Tp {ds.attrs['param.sea.period']:g} s")
                ax.legend()
                ax = axes[2 * i + 1]
                ax.plot(ds.time.values, ds.elevation.values, lw=0.6)
                ax.set(xlabel="Time (s)", ylabel="Wave elevation (m)", title=name)
            style.panel_letter(axes[2 * i], 2 * i)
            style.panel_letter(axes[2 * i + 1], 2 * i + 1)
        style.save(fig, snakemake.output[0])


def velocity(snakemake):
    """Vertical particle velocity along the tunnel over time (paper Fig. 5)."""
    with logged(snakemake):
        fig, axes = style.figure(len(snakemake.input.velocity), height=3.0)
        for i, path in enumerate(snakemake.input.velocity):
            with xr.open_dataset(path) as ds:
                heading = np.degrees(ds.attrs["param.sea.heading"])
                mesh = axes[i].pcolormesh(ds.x.values, ds.time.values, ds.velocity.values, shading="auto",
                                          cmap="RdBu_r")
                fig.colorbar(mesh, ax=axes[i], label="u (m/s)")
                axes[i].set(xlabel=style.label("x"), ylabel="Time (s)", title=style.level("heading", heading))
            style.panel_letter(axes[i], i)
        style.save(fig, snakemake.output[0])


def frequencies(snakemake):
    """Natural frequencies against mooring spacing, dry and wet (paper Fig. 11)."""
    with logged(snakemake):
        rows = []
        for path in snakemake.input.modes:
            with xr.open_dataset(path) as ds:
                spacing = ds.attrs["param.tunnel.mooring_spacing"]
                state = "wet" if ds.attrs["wet"] else "dry"
                for mode, f in zip(ds.mode.values, ds.frequency.values):
                    rows.append({"mooring_spacing": spacing, "state": state, "mode": int(mode), "f": f})
        df = pd.DataFrame(rows)
        fig, axes = style.figure(2, height=3.0)
        for i, state in enumerate(("dry", "wet")):
            sub = df[(df.state == state) & (df["mode"] <= 5)]
            sns.lineplot(data=sub, x="mooring_spacing", y="f", hue="mode", marker="o", ax=axes[i], palette="viridis")
            axes[i].axhline(0.2, color="C3", ls=":", lw=1, label="0.2 Hz")
            axes[i].set(xlabel=style.label("mooring_spacing"), ylabel="Natural frequency (Hz)",
                        title="structure and track" + (" + added mass" if state == "wet" else ""))
            style.panel_letter(axes[i], i)
        style.save(fig, snakemake.output[0])


def shapes(snakemake):
    """The first mode shapes of the tunnel (paper Fig. 12)."""
    spec = snakemake.params.spec
    with logged(snakemake), xr.open_dataset(snakemake.input.modes) as ds:
        count = int(spec.get("count", 3))
        fig, axes = style.figure(count, height=1.8, columns=1)
        for i in range(count):
            axes[i].plot(ds.x.values, ds.shape.isel(mode=i).values, lw=1)
            axes[i].set(ylabel="Shape (-)", title=f"mode {i + 1}: {float(ds.frequency[i]):.4f} Hz")
            style.panel_letter(axes[i], i)
        axes[-1].set_xlabel(style.label("x"))
        style.save(fig, snakemake.output[0])


def schematic(snakemake):
    """The modelled system, drawn to the configuration: tube, moorings, seabed, track, vehicle."""
    from matplotlib import patches

    with logged(snakemake):
        cfg = yaml.safe_load(open(snakemake.input.model))
        t, v = cfg["tunnel"], cfg["vehicle"]
        spacing = t["mooring_spacing"]
        fig, axes = style.figure(2, height=2.4, columns=1)
        ax = axes[0]
        length, depth, clearance, radius = t["length"], t["depth"], t["seabed_clearance"], t["outer_diameter"] / 2
        ax.axhline(0, color="C0", lw=1)
        ax.axhline(-(depth + clearance), color="0.4", lw=2)
        ax.add_patch(patches.Rectangle((0, -depth - radius), length, 2 * radius, color="0.75"))
        if spacing is not None and str(spacing).lower() != "none":
            for xm in np.arange(spacing, length - 1e-9, spacing):
                ax.plot([xm, xm], [-depth - radius, -(depth + clearance)], color="C1", lw=0.8)
        ax.set(xlim=(-0.02 * length, 1.02 * length), ylim=(-(depth + clearance) * 1.1, 10), xlabel="x (m)",
               ylabel="z (m)", title=f"tube {length:g} m at {depth:g} m depth, moorings every {spacing} m")
        ax = axes[1]
        lc, lb, r = v["bogie_semi_distance"], v["wheelset_semi_distance"], v["wheel_radius"]
        ax.add_patch(patches.Rectangle((-lc - 3, 2.0), 2 * lc + 6, 1.6, color="C0", alpha=0.6))
        for xb in (-lc, lc):
            ax.add_patch(patches.Rectangle((xb - lb - 0.6, 1.0), 2 * lb + 1.2, 0.45, color="C2", alpha=0.8))
            ax.plot([xb, xb], [1.45, 2.0], color="k", lw=1)
            for xw in (xb - lb, xb + lb):
                ax.add_patch(patches.Circle((xw, r), r, color="0.3"))
                ax.plot([xw, xw], [r, 1.0], color="k", lw=1)
        sleepers = np.arange(-lc - 6, lc + 6, cfg["track"]["sleeper_spacing"])
        ax.plot([sleepers[0], sleepers[-1]], [0, 0], color="k", lw=2)
        ax.scatter(sleepers, np.full_like(sleepers, -0.25), marker="s", s=6, color="C5")
        ax.scatter(sleepers, np.full_like(sleepers, -0.6), marker="o", s=4, color="C7")
        ax.axhline(-0.9, color="0.6", lw=3)
        ax.set(aspect="equal", xlim=(sleepers[0], sleepers[-1]), ylim=(-1.2, 4), xlabel="x (m)",
               title="vehicle (carbody, bogies, wheelsets), rail, sleepers, ballast, subgrade on the tube")
        ax.set_yticks([])
        style.save(fig, snakemake.output[0])


def _variables(spec):
    return spec["variable"] if isinstance(spec["variable"], list) else [spec["variable"]]


def convergence(snakemake):
    """Median and quartiles over the first n seeds against n, with bootstrap 95 % bands: how many
    seeds a conclusion needs."""
    spec, stats = snakemake.params.spec, snakemake.params.study["statistics"]
    with logged(snakemake), xr.open_dataset(snakemake.input.data) as ds:
        ds = _select(ds.load(), spec.get("select"))
        variables, hue = _variables(spec), spec["hue"]
        fig, axes = style.figure(len(variables), columns=style.panel_grid(len(variables)))
        for i, (ax, variable) in enumerate(zip(axes, variables)):
            da = ds[[variable]]
            if "x" in da[variable].dims:
                da = da.sel(x=[snakemake.params.study["history_point"]], method="nearest")
            df = _frame(da, variable, hue)
            levels = sorted(df[hue].unique(), key=lambda v: (v != np.inf, v))
            rng = np.random.Generator(np.random.PCG64(np.random.SeedSequence(stats["seed"], spawn_key=(i,))))
            for j, value in enumerate(levels):
                samples = df[df[hue] == value].sort_values("seed")["value"].to_numpy()
                counts = np.arange(2, samples.size + 1)
                rows = [statistics.bootstrap_quantiles(samples[:n], [0.5], stats["resamples"], stats["confidence"], rng)
                        for n in counts]
                est, lower, upper = (np.array([r[k][0] for r in rows]) for k in range(3))
                ax.plot(counts, est, color=f"C{j}", marker="o", ms=2.5, lw=1, label=style.level(hue, value))
                ax.fill_between(counts, lower, upper, color=f"C{j}", alpha=0.15, lw=0)
            ax.set(xlabel="Number of seeds", ylabel=style.label(variable), title="median over the first n seeds")
            ax.legend(loc="upper right", fontsize=7)
            style.panel_letter(ax, i)
        style.save(fig, snakemake.output[0])


def extremes(snakemake):
    """Per-run maxima over seeds, their median and the Gumbel value exceeded once in N passages
    with its 95 % interval, against a factor."""
    spec = snakemake.params.spec
    with logged(snakemake), xr.open_dataset(snakemake.input.data) as ds:
        ds = _select(ds.load(), spec.get("select"))
        variables, x, hue = _variables(spec), spec["x"], spec["hue"]
        fig, axes = style.figure(len(variables), columns=style.panel_grid(len(variables)))
        for i, (ax, variable) in enumerate(zip(axes, variables)):
            samples = _frame(ds, variable, x, hue)
            level = _frame(ds, f"{variable}_return_level", x, hue)
            lower = _frame(ds, f"{variable}_return_level_lower", x, hue)["value"].to_numpy()
            upper = _frame(ds, f"{variable}_return_level_upper", x, hue)["value"].to_numpy()
            passages = ds[f"{variable}_return_level"].attrs["return_passages"]
            samples["xcat"], order = _categories(samples, x)
            level["xcat"], _ = _categories(level, x)
            hue_order = _hue(samples, hue)
            _hue(level, hue)
            width = 0.8 / len(hue_order)
            sns.stripplot(data=samples, x="xcat", y="value", hue="huecat", order=order, hue_order=hue_order,
                          dodge=True, size=2.5, alpha=0.6, ax=ax, legend=False)
            for k, row in level.reset_index(drop=True).iterrows():
                j = hue_order.index(row["huecat"])
                centre = order.index(row["xcat"]) - 0.4 + (j + 0.5) * width
                ax.errorbar([centre], [row["value"]], yerr=[[row["value"] - lower[k]], [upper[k] - row["value"]]],
                            fmt="D", ms=4, color=f"C{j}", capsize=2, lw=1)
            for j, name in enumerate(hue_order):
                ax.plot([], [], "D", ms=4, color=f"C{j}", label=name)
            ax.plot([], [], "D", ms=4, color="0.5", mfc="none", label=f"once in {passages:g} passages (95 %)")
            ax.set(xlabel=style.label(x), ylabel=style.label(variable))
            limit_lines(ax, variable, spec, snakemake.params.indices)
            ax.legend(loc="best", fontsize=7)
            style.panel_letter(ax, i)
        style.save(fig, snakemake.output[0])


def design(snakemake):
    """Design charts, one panel per depth: largest tube displacement std over mooring spacing and
    peak period, the first wet mode, the limit and the largest safe spacing."""
    from matplotlib.colors import LogNorm

    with logged(snakemake):
        charts = []
        for path in snakemake.input.design:
            with xr.open_dataset(path) as ds:
                charts.append(ds.load())
        top = max(float(ds.displacement_std.max()) for ds in charts)
        norm = LogNorm(vmin=top * 1e-4, vmax=top)
        fig, axes = style.figure(len(charts), height=3.4, columns=min(len(charts), 3))
        fig.set_layout_engine("constrained")
        for i, (ax, ds) in enumerate(zip(axes, charts)):
            spacing, period = ds.mooring_spacing.values, ds.peak_period.values
            sigma = ds.displacement_std.values.T
            limit = ds.attrs["displacement_std_limit_m"]
            mesh = ax.pcolormesh(spacing, period, np.maximum(sigma, norm.vmin), norm=norm, shading="nearest",
                                 cmap="viridis")
            if np.nanmin(sigma) < limit < np.nanmax(sigma):
                ax.contour(spacing, period, sigma, levels=[limit], colors="w", linewidths=1.2)
            ax.plot([], [], color="w", lw=1.2, label=f"std = {limit:g} m")
            resonance = 1.0 / ds.first_wet_frequency.values
            inside = (resonance >= period.min()) & (resonance <= period.max())
            ax.plot(spacing[inside], resonance[inside], color="C3", ls="--", lw=1.2, label="$T_p$ = 1/first wet mode")
            ax.step(ds.largest_safe_spacing.values, period, where="mid", color="k", lw=1.4,
                    label="largest safe spacing")
            own = ds.attrs["sea_state_peak_period_s"]
            ax.axhline(own, color="0.85", lw=0.8, ls=":")
            ax.set(xlabel=style.label("mooring_spacing"), ylabel=style.label("peak_period"),
                   xlim=(spacing.min(), spacing.max()), ylim=(period.min(), period.max()),
                   title=f"depth {ds.attrs['factor_depth_m']:g} m")
            ax.text(0.03, 0.03, f"safe to {ds.attrs['largest_safe_spacing_at_sea_peak_period_m']:g} m\n"
                    f"at $T_p$ = {own:g} s", transform=ax.transAxes, fontsize=7, color="w", va="bottom")
            if i == 0:
                ax.legend(loc="upper right", fontsize=6, facecolor="0.4", framealpha=0.6, labelcolor="w")
            style.panel_letter(ax, i)
        first = charts[0].attrs
        fig.suptitle(f"{first['factor_sea']} sea, Hs {first['significant_wave_height_m']:g} m, "
                     f"heading {first['factor_heading_deg']:g}°", fontsize=9)
        fig.colorbar(mesh, ax=list(axes), label=style.label("displacement_std"), shrink=0.9)
        style.save(fig, snakemake.output[0])
