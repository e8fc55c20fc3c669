"""Carbody displacement time histories and spectra of several seeds, 100 m and 150 m mooring spacing; beam sea, 200 km/h (paper Fig. 9)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.history(snakemake)
