"""Ride comfort (Sperling Wz, ISO 2631-1 weighted RMS) and running safety (wheel-load reduction, dynamic load ratio) against speed, land track and 25, 50, 100 m mooring spacing."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
