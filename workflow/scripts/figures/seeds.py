"""Median over the first n seeds against n with its bootstrap 95 % band."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(snakemake.scriptdir).parent))
import plots  # noqa: E402

plots.convergence(snakemake)
