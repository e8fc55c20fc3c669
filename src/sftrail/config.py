"""Reading, overriding and checking the model configuration.

The defaults are the package's own file, ``sftrail/data/defaults.yaml`` (the paper's Table 1
and the choices of docs/model.md); a study's ``config/config.yaml`` is the workflow's, never
read here. A user file given with ``--config`` is merged over them key by
key, then ``--set section.key=value`` overrides single values. Every key must already exist in
the defaults, so a typo is an error, not a silently ignored setting.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
from importlib import resources
from collections.abc import Iterable
from pathlib import Path
from typing import Any

import yaml

from .errors import ConfigError  # noqa: F401  (raised here; sftrail.config.ConfigError as before)

STUDY_SECTION = "study"


# libyaml's parser where PyYAML was built with it (ten times faster on the defaults, the same
# values: the resolver and constructor are PyYAML's own in both)
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


def parse_yaml(text: str) -> Any:
    """``yaml.safe_load`` of ``text``, by libyaml when available."""
    return yaml.load(text, Loader=_LOADER)


def default_config() -> dict:
    """The packaged defaults (the paper's Table 1 and the notes' choices), as a fresh dict."""
    text = resources.files("sftrail").joinpath("data/defaults.yaml").read_text()
    return parse_yaml(text)


def _merge(base: dict, override: dict, prefix: str = "") -> dict:
    out = copy.deepcopy(base)
    for key, value in override.items():
        name = f"{prefix}{key}"
        if key not in base:
            raise ConfigError(name, value, "unknown key; allowed: " + ", ".join(sorted(base)))
        if isinstance(base[key], dict) and isinstance(value, dict) and _is_free_map(name):
            out[key].update(copy.deepcopy(value))  # new entries added, a named one replaced whole
        elif isinstance(base[key], dict) and isinstance(value, dict):
            out[key] = _merge(base[key], value, name + ".")
        else:
            out[key] = copy.deepcopy(value)
    return out


def _is_free_map(name: str) -> bool:
    # Maps whose entries the user may extend (new named sea states or spectra).
    return name in ("sea.states", "irregularity.spectra")


def resolve_mapping(user: dict) -> dict:
    """The defaults merged with a configuration given as a mapping (the workflow's model sections)."""
    user = dict(user)
    user.pop(STUDY_SECTION, None)
    return _merge(default_config(), user)


def load_config(path: str | Path | None = None, overrides: list[str] | None = None) -> dict:
    """Defaults, merged with the file at ``path`` and the ``section.key=value`` overrides."""
    cfg = default_config()
    if path is not None:
        try:
            user = parse_yaml(Path(path).read_text()) or {}
        except OSError as exc:
            raise ConfigError("--config", str(path), f"cannot be read ({exc.strerror})") from None
        except yaml.YAMLError as exc:
            raise ConfigError("--config", str(path), f"is not valid YAML ({exc})") from None
        if not isinstance(user, dict):
            raise ConfigError("--config", str(path), "must hold a mapping of sections")
        user.pop(STUDY_SECTION, None)
        cfg = _merge(cfg, user)
    for item in overrides or []:
        set_value(cfg, item)
    return cfg


def set_value(cfg: dict, assignment: str) -> None:
    """Apply one ``dotted.key=value`` override in place; the value is parsed as YAML."""
    if "=" not in assignment:
        raise ConfigError("--set", assignment, "must look like section.key=value")
    key, raw = assignment.split("=", 1)
    parts = key.strip().split(".")
    node = cfg
    for depth, part in enumerate(parts):
        name = ".".join(parts[: depth + 1])
        if not isinstance(node, dict) or part not in node:
            allowed = ", ".join(sorted(node)) if isinstance(node, dict) else "no sub-keys"
            raise ConfigError("--set " + name, raw, "unknown key; allowed here: " + allowed)
        if depth == len(parts) - 1:
            try:
                value = parse_yaml(raw)
            except yaml.YAMLError:
                raise ConfigError("--set " + key, raw, "is not a valid value") from None
            if isinstance(node[part], dict) and not isinstance(value, dict):
                raise ConfigError("--set " + key, raw, "is a section; set one of its keys")
            node[part] = value
        else:
            node = node[part]


def config_hash(cfg: dict) -> str:
    """SHA-256 of the resolved configuration (canonical JSON), for provenance."""
    text = json.dumps(cfg, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode()).hexdigest()


# --- typed access with clear errors -------------------------------------------------------

def as_number(value: object) -> float | None:
    """The number ``value`` reads as: an int, a float or a string of one (``"2.5e-4"``, ``"inf"``)
    as a float; ``None`` for anything else, flags included. The one parser of numbers in text
    (configuration values, command-line options, levels in run paths)."""
    if isinstance(value, bool):
        return None
    if isinstance(value, (int, float)):
        return float(value)
    if isinstance(value, str):
        try:
            return float(value)
        except ValueError:
            return None
    return None


def numbers(raw: str, option: str, allowed: str) -> list[float]:
    """A comma-separated list of finite numbers (``"25,50,100"``); ConfigError naming ``option``."""
    values = [as_number(part) for part in raw.split(",") if part.strip()]
    if any(v is None or not math.isfinite(v) for v in values):
        raise ConfigError(option, raw, allowed)
    return values  # type: ignore[return-value]


def number(cfg: dict, key: str, *, minimum: float | None = None, maximum: float | None = None,
           positive: bool = False, integer: bool = False, allow_none: bool = False) -> Any:
    """The value at dotted ``key`` as float (or int), checked against the given bounds."""
    value = lookup(cfg, key)
    if value is None and allow_none:
        return None
    read = as_number(value)
    if read is None:
        raise ConfigError(key, value, "must be a number")
    if not isinstance(value, int):
        value = read
    if not math.isfinite(read):
        raise ConfigError(key, value, "must be a finite number")
    if integer:
        if float(value) != int(value):
            raise ConfigError(key, value, "must be a whole number")
        value = int(value)
    else:
        value = float(value)
    if positive and value <= 0:
        raise ConfigError(key, value, "must be > 0")
    if minimum is not None and value < minimum:
        raise ConfigError(key, value, f"must be >= {minimum:g}")
    if maximum is not None and value > maximum:
        raise ConfigError(key, value, f"must be <= {maximum:g}")
    return value


def choice(cfg: dict, key: str, allowed: Iterable[Any]) -> Any:
    value = lookup(cfg, key)
    allowed = list(allowed)
    if value not in allowed:
        raise ConfigError(key, value, "must be one of " + ", ".join(map(str, allowed)))
    return value


def flag(cfg: dict, key: str) -> bool:
    value = lookup(cfg, key)
    if not isinstance(value, bool):
        raise ConfigError(key, value, "must be true or false")
    return value


def lookup(cfg: dict, key: str) -> Any:
    node = cfg
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            raise ConfigError(key, None, "is missing from the configuration")
        node = node[part]
    return node
