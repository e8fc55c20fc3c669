"""Tunnel displacement at the history point, time histories and spectra of several seeds, 100 m and 150 m mooring spacing (paper Fig. 10)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.history(snakemake)
