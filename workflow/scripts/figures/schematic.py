"""The modelled system drawn from the configuration: tunnel, moorings, track and vehicle."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.schematic(snakemake)
