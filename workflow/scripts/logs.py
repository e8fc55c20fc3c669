"""Send a script's messages and any traceback to the job's log file; refuse damaged or foreign
input files in one line each (sftrail.study.integrity) before a script uses them."""

import sys
import traceback
from contextlib import contextmanager


@contextmanager
def logged(snakemake):
    with open(snakemake.log[0], "w") as log:
        sys.stderr = log
        try:
            yield log
        except SystemExit:
            raise
        except BaseException:
            traceback.print_exc(file=log)
            raise
        finally:
            sys.stderr = sys.__stderr__


def checked(paths, log, model=None, allow_foreign=False):
    """``paths`` after sftrail.study.integrity has read each one: a damaged file, or a run made by another
    sftrail version or (given ``model``, the study's model section) under another configuration,
    stops the job with one line per file (in the log and on Snakemake's console) naming it, what is
    wrong and the command that rebuilds it; nothing is written. ``allow_foreign``: foreign runs are
    used (the caller records which configuration each came from)."""
    from sftrail.study import integrity
    from sftrail.config import resolve_mapping

    study = resolve_mapping(model) if model is not None else None
    problems = [p for p in (integrity.check(path, study) for path in paths) if p is not None]
    if allow_foreign:
        problems = [p for p in problems if p.kind != "foreign"]
    if problems:
        for problem in problems:
            for stream in (log, sys.__stderr__):
                print(f"sftrail: error: {problem.line()}", file=stream, flush=True)
        sys.exit(1)
    return list(paths)
