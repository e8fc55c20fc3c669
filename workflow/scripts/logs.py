"""Send a script's messages and any traceback to the job's log file."""

import sys
import traceback
from contextlib import contextmanager


@contextmanager
def logged(snakemake):
    with open(snakemake.log[0], "w") as log:
        sys.stderr = log
        try:
            yield log
        except BaseException:
            traceback.print_exc(file=log)
            raise
        finally:
            sys.stderr = sys.__stderr__
