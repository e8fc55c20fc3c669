"""Carbody displacement time history and spectrum on land and in the tunnel with 25 m and 100 m mooring spacing; beam sea, 200 km/h (paper Fig. 8)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.history(snakemake)
