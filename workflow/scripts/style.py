"""The one figure style of the project: fonts, sizes, colours, labels and units."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import seaborn as sns  # noqa: E402

WIDTH = 7.0  # in, full text width
DPI = 150
PALETTE = "colorblind"

LABELS = {
    "max_carbody_displacement": ("Max. carbody displacement", "m"),
    "max_carbody_acceleration": ("Max. carbody acceleration", "m/s$^2$"),
    "max_sft_displacement": ("Max. SFT displacement", "m"),
    "carbody_displacement": ("Carbody displacement", "m"),
    "sperling_index": ("Sperling index $W_z$", ""),
    "weighted_rms_acceleration": ("ISO 2631 $a_w$ (Wk)", "m/s$^2$"),
    "max_wheel_load_reduction": ("Wheel-load reduction $\\Delta P/P$", ""),
    "max_dynamic_load_ratio": ("Dynamic load ratio $P_{max}/P$", ""),
    "displacement_std": ("SFT displacement std.", "m"),
    "peak_period": ("Peak period $T_p$", "s"),
    "seeds": ("Number of seeds", ""),
    "sft_displacement": ("SFT displacement", "m"),
    "mooring_spacing": ("Mooring spacing $L_m$", "m"),
    "speed": ("Train speed", "km/h"),
    "heading": ("Wave heading $\\theta$", "deg"),
    "depth": ("SFT depth", "m"),
    "x": ("Position along the SFT", "m"),
}


def apply():
    sns.set_theme(context="paper", style="whitegrid", palette=PALETTE)
    plt.rcParams.update({"figure.dpi": DPI, "savefig.dpi": DPI, "axes.titlesize": 9, "axes.labelsize": 9,
                         "legend.fontsize": 8, "xtick.labelsize": 8, "ytick.labelsize": 8})


def label(name):
    text, units = LABELS.get(name, (name, ""))
    return f"{text} ({units})" if units else text


def level(factor, value):
    """How a factor level reads in a legend or a panel title."""
    if factor == "mooring_spacing":
        return "no SFT (land)" if value == float("inf") else f"$L_m$ = {value:g} m"
    if factor == "heading":
        return f"$\\theta$ = {value:g}°"
    if factor == "speed":
        return f"v = {value:g} km/h"
    if factor == "depth":
        return f"depth {value:g} m"
    if factor == "variable":
        return LABELS.get(value, (value,))[0]
    return str(value)


def figure(n_panels, height=2.6, columns=None):
    columns = columns or n_panels
    rows = -(-n_panels // columns)
    fig, axes = plt.subplots(rows, columns, figsize=(WIDTH, height * rows), squeeze=False)
    for ax in axes.ravel()[n_panels:]:
        ax.set_visible(False)
    return fig, axes.ravel()[:n_panels]


def panel_letter(ax, i):
    """Move the panel's title to the left, after its letter, as in the paper."""
    title = ax.get_title()
    ax.set_title("")
    ax.set_title(f"({chr(97 + i)}) {title}", loc="left")


def panel_grid(n_panels):
    """Columns for n panels: one row up to three, two per row from four on."""
    return n_panels if n_panels <= 3 else 2


def save(fig, path):
    if fig.get_layout_engine() is None:
        fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
