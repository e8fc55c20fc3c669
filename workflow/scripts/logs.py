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

    study = _study(model)
    _refuse([integrity.check(path, study) for path in paths], log, allow_foreign)
    return list(paths)


def loaded(paths, log, model=None, allow_foreign=False):
    """The datasets at ``paths``, each read once (sftrail.study.integrity.load) and yielded in
    turn, refused as ``checked`` refuses them: after the last file, so that every bad file is
    named at once and the caller, which writes only when the iteration ends, writes nothing."""
    from sftrail.study import integrity

    study, problems = _study(model), []
    for path in paths:
        ds, problem = integrity.load(path, study)
        problems.append(problem)
        if problem is None or (allow_foreign and problem.kind == "foreign"):
            yield ds
    _refuse(problems, log, allow_foreign)


def _study(model):
    from sftrail.config import resolve_mapping

    return resolve_mapping(model) if model is not None else None


def _refuse(problems, log, allow_foreign):
    problems = [p for p in problems if p is not None and not (allow_foreign and p.kind == "foreign")]
    if problems:
        for problem in problems:
            for stream in (log, sys.__stderr__):
                print(f"sftrail: error: {problem.line()}", file=stream, flush=True)
        sys.exit(1)
