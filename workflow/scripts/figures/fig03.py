"""Wave elevation record and its PSD against the JONSWAP target, operational and rough seas (paper Fig. 3)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.waves(snakemake)
