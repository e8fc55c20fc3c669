"""Per-passage maxima and the value exceeded once in 1000 passages (Gumbel fit over seeds, 95 % interval)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.extremes(snakemake)
