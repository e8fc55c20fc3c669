"""Maximum carbody acceleration against speed in the rough sea, with the 0.5 m/s2 comfort limit (paper Fig. 21)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.boxplot(snakemake)
