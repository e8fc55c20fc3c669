"""Maximum tunnel displacement at the observation points at 240, 280 and 320 km/h, 100 m mooring spacing; operational sea (paper Fig. 19)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
