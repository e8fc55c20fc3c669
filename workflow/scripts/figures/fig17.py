"""Maximum carbody acceleration against speed, with the 0.5 m/s2 comfort limit; operational beam sea (paper Fig. 17)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
