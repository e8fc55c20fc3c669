"""sftrail: a high-speed train through a submerged floating tunnel in random waves.

The vertical train-track-tunnel model of Song, Dai and Lau (Ocean Engineering, 2024), as a
solver package and a command line (``sftrail``).
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("sftrail")
except PackageNotFoundError:  # running from a source tree without installation
    __version__ = "0+unknown"
