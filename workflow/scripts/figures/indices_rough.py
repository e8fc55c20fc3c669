"""Ride comfort and running safety indices against speed in the rough sea, 25, 50, 100 m mooring spacing, with limits and bootstrap intervals.."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
