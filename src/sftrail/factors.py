"""The study factors: one registry that run files, paths, aggregates and figures all read.

A factor is what a study set varies. The paper's five (sea state, heading, speed, mooring
spacing, depth) have their own short path labels and run-file attributes; any other model
key (a dotted name such as ``hydrodynamics.drag_coefficient``) can be a factor too: its
runs land under ``<case>/<key>=<level>/seed<n>.nc`` and its level is read back from the
resolved configuration the run file carries. Levels are in the configuration's units
(km/h, degrees at the edges, SI otherwise).
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass

from . import keys
from .config import ConfigError, as_number, lookup

PAPER = ("sea", "heading", "speed", "mooring_spacing", "depth")
LAND = "none"  # the mooring-spacing level of the land track (no tunnel)

# characters a level of an extra factor may have: it becomes part of a directory name
LEVEL_TEXT = re.compile(r"^[A-Za-z0-9_.+-]+$")
KEY_TEXT = re.compile(r"^[a-z][a-z0-9_]*(\.[A-Za-z0-9_-]+)+$")


@dataclass(frozen=True)
class Factor:
    name: str            # key of a study set and dimension of its aggregate
    key: str             # model configuration key the factor sets
    attribute: str       # run-file attribute holding the level ('' : read the run's configuration)
    units: str           # CF units of the level, in the configuration's units
    long_name: str
    symbol: str          # short name in legends and panel titles
    prefix: str          # before the level in run paths ('' for extra factors: key=level)


_PAPER_FACTORS = {
    "sea": Factor("sea", "sea.state", "factor_sea", "1", "sea state", "sea", ""),
    "heading": Factor("heading", "sea.heading", "factor_heading_deg", "deg", "wave heading to tunnel axis",
                      "$\\theta$", "h"),
    "speed": Factor("speed", "run.speed", "factor_speed_kmh", "km h-1", "train speed", "v", "v"),
    "mooring_spacing": Factor("mooring_spacing", "tunnel.mooring_spacing", "factor_mooring_spacing_m", "m",
                              "mooring spacing (inf: land track, no tunnel)", "$L_m$", "m"),
    "depth": Factor("depth", "tunnel.depth", "factor_depth_m", "m", "tube axis below still water", "depth", "d"),
}
SEED = Factor("seed", "run.seed", "seed", "1", "random seed", "seed", "seed")

# units as figure labels write them
DISPLAY_UNITS = {"km h-1": "km/h", "m s-2": "m/s$^2$", "m s-1": "m/s", "N m-1": "N/m", "N s m-1": "N s/m",
                 "kg m-1": "kg/m", "kg m-3": "kg/m$^3$", "N m-2": "N/m$^2$", "kg m2": "kg m$^2$", "m4": "m$^4$"}


def is_extra(name: str) -> bool:
    """True for a factor over a model key (dotted name), False for the paper's five and the seed."""
    return "." in name


def factor(name: str) -> Factor:
    """The factor of a study set key: one of the paper's five, the seed, or any described model key."""
    if name in _PAPER_FACTORS:
        return _PAPER_FACTORS[name]
    if name == "seed":
        return SEED
    if is_extra(name):
        try:
            units, long_name, symbol = keys.describe(name)
        except KeyError:
            raise ConfigError(name, None, "is not a model configuration key") from None
        return Factor(name, name, "", units, long_name, symbol, "")
    raise ConfigError(name, None, "is not a factor; allowed: " + ", ".join(PAPER)
                      + ", or a model key such as hydrodynamics.drag_coefficient")


def paper_key(key: str) -> str | None:
    """The paper factor that owns a model key (``sea.heading`` -> ``heading``), or None."""
    for f in (*_PAPER_FACTORS.values(), SEED):
        if f.key == key:
            return f.name
    return None


# ---- levels as path labels and back --------------------------------------------------------

def is_land(value) -> bool:
    return value is None or (isinstance(value, float) and math.isinf(value)) or str(value).lower() == LAND


def path_label(name: str, value) -> str:
    """How a level reads in a run path: 'none' for the land track, numbers without trailing zeros
    (6 significant digits for the paper's factors, as they always had; 12 for any other key)."""
    if name == "mooring_spacing" and is_land(value):
        return LAND
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str) and as_number(value) is None:
        return value
    return f"{float(value):{'.12g' if is_extra(name) else 'g'}}"


def level_of(name: str, written):
    """A level as a user writes it (study sets and figures, statements) as run files and aggregates
    hold it: the land track's 'none' is inf, numbers are floats, names and flags stay as they are."""
    if name == "mooring_spacing" and is_land(written):
        return math.inf
    if isinstance(written, bool):
        return written
    if isinstance(written, str) and as_number(written) is None:
        return written
    return float(written)


def variant(overrides: dict) -> str:
    """The path part of a run's extra factors: '' or '/key=level/key=level' (keys sorted)."""
    return "".join(f"/{key}={path_label(key, overrides[key])}" for key in sorted(overrides))


def parse_variant(text: str) -> list[tuple[str, str]]:
    """(key, level label) pairs of a variant path part, in path order."""
    return [(key, label) for key, _, label in (part.partition("=") for part in text.split("/") if part)]


VARIANT_PATTERN = r"(/[a-z][a-z0-9_]*(\.[A-Za-z0-9_-]+)+=[A-Za-z0-9_.+-]+)*"


def check_level(cfg: dict, key: str, value, where: str) -> None:
    """A level of an extra factor: an existing, described model key of a scalar kind, the value of
    the kind of the key's default (number, text, true/false), readable in a path."""
    owner = paper_key(key)
    if owner is not None:
        raise ConfigError(f"{where}.{key}", value, f"is the paper factor {owner!r}: vary it under that name")
    if not KEY_TEXT.match(key):
        raise ConfigError(f"{where}.{key}", value, "is not a dotted model key such as tunnel.damping_ratio")
    try:
        default = lookup(cfg, key)
    except ConfigError:
        raise ConfigError(f"{where}.{key}", value, "is not a model configuration key") from None
    if isinstance(default, (dict, list)):
        raise ConfigError(f"{where}.{key}", value, "is a section or a list, not one value: vary one of its keys")
    factor(key)  # described, so that aggregates and figures can name it
    kind = _kind(default)
    if kind == "number" and (isinstance(value, bool) or not _is_number(value)):
        raise ConfigError(f"{where}.{key}", value, "must be a number (the key's default is one)")
    if kind == "flag" and not isinstance(value, bool):
        raise ConfigError(f"{where}.{key}", value, "must be true or false")
    if kind == "text" and not isinstance(value, str):
        raise ConfigError(f"{where}.{key}", value, "must be a name (the key's default is one)")
    if not LEVEL_TEXT.match(path_label(key, value)):
        raise ConfigError(f"{where}.{key}", value, "must be a level readable in a path: letters, digits, . _ + -")


def _is_number(value) -> bool:
    number = as_number(value)
    return number is not None and math.isfinite(number)


def _kind(default) -> str:
    if isinstance(default, bool):
        return "flag"
    if default is None or _is_number(default):
        return "number"
    return "text"


def level_value(name: str, attrs: dict):
    """A factor's level in a run file, from the file's own attributes (not its name): numbers as
    float (land track: mooring_spacing inf), names as text."""
    f = factor(name)
    if f.attribute:
        return attrs[f.attribute]
    value = lookup(json.loads(attrs["config_json"]), f.key)
    if isinstance(value, bool):
        return value
    return float(value) if _is_number(value) else value


# ---- labels -------------------------------------------------------------------------------

def display_units(units: str) -> str:
    return "" if units == "1" else DISPLAY_UNITS.get(units, units)


def axis_label(name: str) -> str:
    """Axis label of a factor: 'Train speed (km/h)'."""
    f = factor(name)
    text = {"mooring_spacing": "Mooring spacing $L_m$", "heading": "Wave heading $\\theta$", "depth": "SFT depth",
            "sea": "Sea state"}.get(name, f.long_name[0].upper() + f.long_name[1:])
    units = display_units(f.units)
    return f"{text} ({units})" if units else text


def legend(name: str, value) -> str:
    """How a level reads in a legend or a panel title."""
    if name == "mooring_spacing":
        return "no SFT (land)" if is_land(value) else f"$L_m$ = {float(value):g} m"
    if name == "heading":
        return f"$\\theta$ = {float(value):g}°"
    if name == "speed":
        return f"v = {float(value):g} km/h"
    if name == "depth":
        return f"depth {float(value):g} m"
    if name == "sea" or not is_extra(name):
        return str(value)
    f = factor(name)
    units = display_units(f.units)
    text = f"{float(value):g}" if _is_number(value) and not isinstance(value, bool) else str(value)
    return f"{f.symbol} = {text}" + (f" {units}" if units else "")
