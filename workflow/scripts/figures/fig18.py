"""Standard deviation over seeds of the maximum carbody displacement against speed, land track and 100 m mooring spacing (paper Fig. 18)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.dispersion(snakemake)
