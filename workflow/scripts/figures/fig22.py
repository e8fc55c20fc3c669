"""Maximum tunnel displacement at the observation points in the rough sea, 100 m mooring spacing, 240-320 km/h (paper Fig. 22)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
