"""The physical model of the paper: the sea and its loads on the tube (waves, hydrodynamics),
the tube and its moorings (tunnel), the track (track, window, structure), the vehicle and train
(vehicle), wheel-rail contact (contact), the track irregularity (irregularity) and the seeded
random inputs of a run (randomness, excitation). Builds on ``sftrail.numerics`` and the
parameters of ``sftrail.params``."""
