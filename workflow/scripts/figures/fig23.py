"""Maximum tunnel displacement at the observation points at 50 m and 40 m depth; rough sea, 100 m spacing, 320 km/h (paper Fig. 23)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
