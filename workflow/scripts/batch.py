"""A batch of runs in one process (sftrail.batch): each run's file as `sftrail simulate`
writes it, the runs already made under the same configuration kept, and the batch's manifest."""

import sys
from pathlib import Path

from sftrail.batch import Run, run_batch

sys.path.insert(0, str(Path(snakemake.scriptdir)))
from logs import logged  # noqa: E402

with logged(snakemake) as log:
    runs = [Run(output, tuple(options)) for output, *options in snakemake.params.runs]
    code = run_batch(runs, snakemake.output[0], log=lambda line: print(line, file=log, flush=True))
if code:
    print(f"sftrail: error: batch {snakemake.output[0]} stopped (exit code {code}); see {snakemake.log[0]}",
          file=sys.stderr)
    sys.exit(code)
