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


def _frame(ds, variable, x, panels):
    """Long table of one variable: the x factor, the panel factor and the seed as columns."""
    da = ds[variable]
    keep = {x, panels, "seed"} - {"variable"}
    for dim in list(da.dims):
        if dim not in keep:
            if da.sizes[dim] != 1:
                raise ValueError(f"{variable}: dimension {dim} has {da.sizes[dim]} levels; select one in study.figures")
            da = da.squeeze(dim, drop=True)
    df = da.to_dataframe(name="value").reset_index()
    if panels == "variable":
        df["variable"] = variable
    return df


def _categories(df, factor):
    values = sorted(df[factor].unique(), key=lambda v: (isinstance(v, str), v != np.inf, v))
    names = {v: ("land" if v == np.inf else f"{v:g}") if not isinstance(v, str) else v for v in values}
    return df[factor].map(names), [names[v] for v in values]


def boxplot(snakemake):
    """Boxplots (whiskers at 1.5 IQR, paper Eq. 21) of a per-run maximum over seeds."""
    spec = snakemake.params.spec
    with logged(snakemake), xr.open_dataset(snakemake.input.data) as ds:
        ds = _select(ds.load(), spec.get("select"))
        variables = spec["variable"] if isinstance(spec["variable"], list) else [spec["variable"]]
        x, panels = spec["x"], spec["panels"]
        df = pd.concat([_frame(ds, v, x, panels) for v in variables], ignore_index=True)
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
            sns.boxplot(data=sub, x="xcat", y="value", order=order, whis=1.5, ax=ax, color="C0",
                        fliersize=2, linewidth=0.8)
            ax.set_xlabel(style.label(x))
            ax.set_ylabel(style.label(level if panels == "variable" else variables[0]))
            ax.set_title(style.level(panels, level))
            if x == "x":
                ax.tick_params(axis="x", labelrotation=90)
            limit = spec.get("limit")
            if limit is not None and "acceleration" in (level if panels == "variable" else variables[0]):
                ax.axhline(limit, color="C3", ls="--", lw=1, label=f"comfort limit {limit:g} m/s$^2$")
                ax.legend(loc="upper left")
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
