"""First three mode shapes of the tunnel, 150 m mooring spacing (paper Fig. 12)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.shapes(snakemake)
