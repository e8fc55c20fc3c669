"""The fast solver: the model of ``solver``, discretised for speed (docs/model.md, "The fast solver").

What it computes is the reference's model; how differs in four ways, each measured against
the reference in docs/performance.md:

1. The sea: the tube's steady response to each wave component (``frequency_response``), the
   limit the reference's time-domain pre-run is run to approach, with the same drag
   linearisation; sampled every ``wave_grid_step`` and interpolated by cubic Hermite in time.
2. The tube under the train: the same beam and moorings on a coarser mesh
   (``tunnel_element_length``), marched by Newmark at ``tube_time_step`` under the subgrade
   forces of the track, which by linearity add to the wave response. The force of a tube
   step is extrapolated from the two previous steps' averages (the tube answers the train
   on a time scale of seconds; the lag this hides is below 1e-5 of its displacement).
3. The track: a window that travels with the vehicle (``window``), relative to the tube.
4. The time step: ``time_step`` for the vehicle and the window, chosen by a convergence study.

Three modules: ``builders`` sets the passage up in Python and packs its state into named
tuples; ``kernel`` runs the step loop compiled (numba), one pass over the passage with no
Python in between (contact, Newton iteration and Eq. 20 are the reference's); ``cache`` keeps
the kernel's numba cache in step with the compiled parts it calls.
"""

from . import cache, kernel
from .builders import FastRun, no_train, passage, run

cache.refresh(kernel.CACHED)   # before the first call loads a cached kernel

__all__ = ["FastRun", "no_train", "passage", "run"]
