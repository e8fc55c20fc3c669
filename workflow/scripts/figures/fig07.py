"""Maximum carbody displacement against mooring spacing, one panel per wave heading; operational sea, 200 km/h (paper Fig. 7)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
