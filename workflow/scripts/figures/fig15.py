"""Maximum tunnel displacement at the observation points, beam sea, 50 m and 150 m mooring spacing (paper Fig. 15)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
