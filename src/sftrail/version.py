"""The installed sftrail's version, the one every output records."""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("sftrail")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0+unknown"
