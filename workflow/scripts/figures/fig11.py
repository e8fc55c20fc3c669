"""Natural frequencies of the tunnel-track structure against mooring spacing, dry and with added mass (paper Fig. 11)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.frequencies(snakemake)
