"""Numerical building blocks with no physics of their own: banded symmetric solvers, the
Newmark scheme, Euler-Bernoulli beam elements and their Hermite cubics, and the assembly of
springs between meshes. Imports nothing else of sftrail."""
