"""NetCDF output: self-describing datasets, provenance attributes, atomic writes.

Every file carries the package version, the git commit of the source tree when there is one,
a SHA-256 of the resolved configuration and the configuration itself, every parameter of the
model (SI) and the seed. Files are written to a temporary name in the target directory and
renamed when complete, so a crash or a kill never leaves a partial file under the real name.

Datasets are written with the netCDF4 library directly: a run is a few dozen variables, and
importing xarray (with pandas) would cost a run more than its whole passage; readers open the
files with xarray as usual.
"""

from __future__ import annotations

import contextlib
import errno
import functools
import json
import os
import subprocess
import tempfile
from datetime import datetime, timezone
from pathlib import Path

from dataclasses import dataclass, field

import numpy as np

from .version import __version__
from .config import config_hash
from .params import Model

TIME_SERIES_DTYPE = "float32"  # 7 significant digits: ample for mm-scale responses and plots


@functools.lru_cache(maxsize=1)
def git_commit() -> str:
    """Commit of the source tree the package runs from, or 'unknown' (asked once a process: a
    batch of runs is made by one commit)."""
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


@dataclass
class Variable:
    dims: tuple
    data: np.ndarray
    attrs: dict


@dataclass
class Dataset:
    """Variables and coordinates (name -> Variable) and global attributes, as written to NetCDF."""

    data_vars: dict
    coords: dict
    attrs: dict = field(default_factory=dict)

    @property
    def variables(self) -> dict:
        return {**self.coords, **self.data_vars}

    def to_xarray(self):
        """The same variables, coordinates and attributes as an xarray.Dataset, as a reader of the
        written file sees them (xarray is imported here, not by the solvers)."""
        import xarray as xr

        as_xr = lambda group: {k: xr.Variable(v.dims, v.data, v.attrs) for k, v in group.items()}  # noqa: E731
        return xr.Dataset(as_xr(self.data_vars), coords=as_xr(self.coords),
                          attrs={k: _attribute(v) for k, v in self.attrs.items()})


def variable(dims, data, units: str, long_name: str, **attrs) -> Variable:
    return Variable(tuple(dims), np.asarray(data), {"units": units, "long_name": long_name, **attrs})


def _attribute(value):
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, (list, tuple)):
        return np.asarray(value)
    return value


def write(ds, path: str | Path, compression_level: int = 4) -> Path:
    """Write ``ds`` (an ``io.Dataset``, or an xarray Dataset such as an aggregate) to ``path``
    atomically: a temporary file in the same directory, renamed when complete.

    Time series are stored as float32 (7 significant digits: ample for mm-scale responses and
    plots), everything else at full precision; arrays are zlib-compressed.
    """
    path = Path(path)
    with atomic_file(path) as tmp:
        try:
            if isinstance(ds, Dataset):
                _write_netcdf4(ds, tmp, compression_level)
            else:
                _write_xarray(ds, tmp, compression_level)
        except RuntimeError as exc:  # the netCDF library reports the HDF5 layer's failures so
            raise _write_error(path, exc) from exc
    return path


FULL_BELOW = 1 << 20   # bytes free on the target's file system that count as full after a failed write


def _write_error(path: Path, exc: Exception) -> OSError:
    """What a failed netCDF write means for the user: a full disk (the usual cause), else an I/O error."""
    try:
        stats = os.statvfs(path.parent)
        full = stats.f_bavail * stats.f_frsize < FULL_BELOW
    except OSError:
        full = False
    code = errno.ENOSPC if full else errno.EIO
    return OSError(code, f"{os.strerror(code)} (the netCDF library: {exc})", str(path))


def replaceable(path: str | Path) -> bool:
    """True when ``path`` is absent or a regular file: what a rename onto it may replace (not a
    directory, not a device such as /dev/null)."""
    path = Path(path)
    return not path.exists() or path.is_file()


@contextlib.contextmanager
def atomic_file(path: str | Path):
    """A temporary file's name beside ``path``, renamed to ``path`` when the block ends without
    an exception and removed when it raises: no partial file ever has the real name."""
    path = Path(path)
    if not replaceable(path):
        raise IsADirectoryError(f"{path} exists and is not a regular file") if path.is_dir() else \
            FileExistsError(f"{path} exists and is not a regular file")
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".part", dir=path.parent)
    os.close(fd)
    try:
        yield tmp
        # mkstemp's file is private (0600): give it what open() would have, before it is visible
        os.chmod(tmp, new_file_mode())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


NEVER_WRITABLE_BY_OTHERS = 0o002


def process_umask() -> int:
    """The process's umask, read without changing it (Linux reports it in /proc; elsewhere it
    is set and restored at once)."""
    try:
        with open("/proc/self/status") as status:
            for line in status:
                if line.startswith("Umask:"):
                    return int(line.split()[1], 8)
    except OSError:
        pass
    umask = os.umask(0o022)
    os.umask(umask)
    return umask


def new_file_mode() -> int:
    """The mode open() gives a new file under the umask (0666 less the umask), never writable
    by others: the study's files are as readable as the user's own, and no more writable."""
    return 0o666 & ~process_umask() & ~NEVER_WRITABLE_BY_OTHERS


def _is_series(name: str, dims, dtype) -> bool:
    return "time" in dims and name != "time" and np.issubdtype(dtype, np.floating)


def _write_xarray(ds, tmp: str, compression_level: int) -> None:
    encoding = {}
    for name, var in ds.variables.items():
        enc: dict[str, object] = {"zlib": compression_level > 0, "complevel": compression_level} if var.ndim else {}
        if var.ndim and _is_series(name, var.dims, var.dtype):
            enc["dtype"] = TIME_SERIES_DTYPE
        encoding[name] = enc
    ds.to_netcdf(tmp, engine="netcdf4", encoding=encoding)


def _write_netcdf4(ds: Dataset, tmp: str, compression_level: int) -> None:
    import netCDF4

    with netCDF4.Dataset(tmp, "w", format="NETCDF4") as nc:
        sizes: dict[str, int] = {}
        for var in ds.variables.values():
            for dim, n in zip(var.dims, var.data.shape):
                if sizes.setdefault(dim, n) != n:
                    raise ValueError(f"dimension {dim} has sizes {sizes[dim]} and {n}")
        for dim, n in sizes.items():
            nc.createDimension(dim, n)
        for name, var in ds.variables.items():
            data = var.data
            if data.dtype == bool:
                data = data.astype(np.int8)
            if np.issubdtype(data.dtype, np.floating):
                dtype = TIME_SERIES_DTYPE if _is_series(name, var.dims, data.dtype) else "f8"
            elif np.issubdtype(data.dtype, np.integer):
                dtype = "i8"
            else:
                raise TypeError(f"variable {name} has unsupported dtype {data.dtype}")
            compress = bool(var.dims) and compression_level > 0
            out = nc.createVariable(name, dtype, var.dims, zlib=compress,  # type: ignore[call-overload]
                                    complevel=compression_level if compress else 4)  # (the stubs want a literal level)
            attrs = dict(var.attrs)
            # non-dimension coordinates (e.g. element_x) are named by the CF attribute
            aux = [c for c, cv in ds.coords.items() if c not in cv.dims and name in ds.data_vars
                   and set(cv.dims) <= set(var.dims)]
            if aux:
                attrs["coordinates"] = " ".join(aux)
            out.setncatts({k: _attribute(v) for k, v in attrs.items()})
            out[...] = data
        nc.setncatts({k: _attribute(v) for k, v in ds.attrs.items()})
