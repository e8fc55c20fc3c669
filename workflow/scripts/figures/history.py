"""Time histories and amplitude spectra of single runs (paper Figs. 8-10): one panel pair per
level of a factor (``panels``, a line per seed) or one pair with a line per level (``hue``)."""

import numpy as np
from scipy.signal import get_window

import style
import tables
from sftrail import factors


def record(ds, variable, point, car=1):
    """Time and values of a run's record; a tunnel record at the point nearest ``point`` (m); a
    vehicle record of car ``car`` (1 leads) and its leading wheelset."""
    da = ds[variable]
    if "x" in da.dims:
        da = da.sel(x=point, method="nearest")
    if "car" in da.dims:
        da = da.sel(car=car)
    if "wheelset" in da.dims:
        da = da.sel(wheelset=1)
    return ds.time.values, da.values.astype(float)


def amplitude_spectrum(t, y):
    """Single-sided amplitude spectrum (units of y) of a record, Hann window, mean removed."""
    n = y.size
    window = get_window("hann", n)
    spectrum = np.fft.rfft((y - y.mean()) * window)
    return np.fft.rfftfreq(n, t[1] - t[0]), 2 * np.abs(spectrum) / window.sum()


def draw(runs, spec, path, point):
    """``runs``: run datasets; their level of the figure's factor comes from their attributes."""
    factor = spec.get("hue") or spec["panels"]
    records = []
    for ds in runs:
        t, y = record(ds, spec["variable"], point, spec.get("car", 1))
        records.append((factors.level_value(factor, ds.attrs), int(ds.attrs["seed"]), t, y))
    levels = [tables.level(factor, v) for v in spec["levels"]]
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
        units = style.LABELS.get(spec["variable"], ("", ""))[1]
        ax_f.set(xlabel="Frequency (Hz)", ylabel=f"Amplitude ({units})" if units else "Amplitude", xlim=(0, 5),
                 title=title)
        ax_t.legend(loc="upper right")
        style.panel_letter(ax_t, 2 * r)
        style.panel_letter(ax_f, 2 * r + 1)
    style.save(fig, path)


if __name__ == "__main__":
    with tables.logged(snakemake):
        draw(tables.load_all(snakemake.params.runs), snakemake.params.spec, snakemake.output[0],
             snakemake.params.study["history_point"])
