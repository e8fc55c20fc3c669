"""NetCDF output: self-describing datasets, provenance attributes, atomic writes.

Every file carries the package version, the git commit of the source tree when there is one,
a SHA-256 of the resolved configuration and the configuration itself, every parameter of the
model (SI) and the seed. Files are written to a temporary name in the target directory and
renamed when complete, so a crash or a kill never leaves a partial file under the real name.
"""

from __future__ import annotations

import contextlib
import json
import os
import subprocess
import tempfile
from datetime import datetime, timezone
from pathlib import Path

import numpy as np
import xarray as xr

from . import __version__
from .config import config_hash
from .params import Model

TIME_SERIES_DTYPE = "float32"  # 7 significant digits: ample for mm-scale responses and plots


def git_commit() -> str:
    """Commit of the source tree the package runs from, or 'unknown'."""
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=here, capture_output=True, text=True, timeout=5)
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return out.stdout.strip() if out.returncode == 0 else "unknown"


def provenance(model: Model, command: str) -> dict:
    attrs = {
        "title": f"sftrail {command}",
        "source": f"sftrail {__version__}",
        "sftrail_version": __version__,
        "git_commit": git_commit(),
        "config_sha256": config_hash(model.config),
        "config_json": json.dumps(model.config, sort_keys=True, default=str),
        "seed": model.run.seed,
        "command": command,
        "created": datetime.now(timezone.utc).isoformat(timespec="seconds"),
        "Conventions": "CF-1.8",
        "references": "Song, Dai, Lau (2024), Ocean Engineering, doi:10.1016/j.oceaneng.2024.117760",
    }
    for key, value in model.as_attributes().items():
        attrs["param." + key] = value
    return attrs


def variable(dims, data, units: str, long_name: str, **attrs) -> xr.Variable:
    return xr.Variable(dims, np.asarray(data), attrs={"units": units, "long_name": long_name, **attrs})


def write(ds: xr.Dataset, path: str | Path, compression_level: int = 4) -> Path:
    """Write ``ds`` to ``path`` atomically (temporary file in the same directory, then rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    encoding = {}
    for name, var in ds.variables.items():
        enc = {"zlib": compression_level > 0, "complevel": compression_level} if var.ndim else {}
        if var.ndim and "time" in var.dims and name != "time" and np.issubdtype(var.dtype, np.floating):
            enc["dtype"] = TIME_SERIES_DTYPE
        encoding[name] = enc
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    os.close(fd)
    try:
        ds.to_netcdf(tmp, engine="netcdf4", encoding=encoding)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    return path
