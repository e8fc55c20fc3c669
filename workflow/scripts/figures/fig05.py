"""Vertical particle velocity at the tube axis along the tunnel over time, beam sea and 30 deg heading (paper Fig. 5)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.velocity(snakemake)
