"""Maximum carbody displacement and acceleration against tunnel depth; rough sea, 100 m spacing, 320 km/h (paper Fig. 24)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
