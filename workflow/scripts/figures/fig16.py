"""Maximum carbody displacement against speed: land track and 25, 50, 100 m mooring spacing; operational beam sea (paper Fig. 16)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
