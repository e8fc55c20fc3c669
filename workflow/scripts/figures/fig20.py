"""Maximum carbody displacement against speed in the rough sea, 25, 50 and 100 m mooring spacing (paper Fig. 20)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
