"""Euler-Bernoulli elements against the textbook simply supported beam."""

import numpy as np
import pytest
import scipy.sparse.linalg as spla

from sftrail.numerics import beam


def simply_supported(n_el, length, ei):
    l = length / n_el
    size = 2 * (n_el + 1)
    k = beam.assemble(beam.stiffness(ei, l), 1.0, beam.element_dofs(n_el), size).tolil()
    free = np.setdiff1d(np.arange(size), [0, 2 * n_el])
    return k.tocsr()[free][:, free], free, l, size


def test_midspan_point_load():
    length, ei, p = 30.0, 2.0e8, 1.0e4
    k, free, l, size = simply_supported(10, length, ei)
    f = np.zeros(size)
    f[10] = -p  # node 5 = midspan, w DOF
    u = np.zeros(size)
    u[free] = spla.spsolve(k.tocsc(), f[free])
    assert u[10] == pytest.approx(-p * length**3 / (48 * ei), rel=1e-12)


def test_uniform_load():
    length, ei, q = 30.0, 2.0e8, 500.0
    n = 8
    k, free, l, size = simply_supported(n, length, ei)
    # consistent load of a uniform q: int N^T q dx = q [l/2, l^2/12, l/2, -l^2/12]
    fe = -q * np.array([l / 2, l**2 / 12, l / 2, -(l**2) / 12])
    f = np.zeros(size)
    for dofs in beam.element_dofs(n):
        f[dofs] += fe
    u = np.zeros(size)
    u[free] = spla.spsolve(k.tocsc(), f[free])
    assert u[n] == pytest.approx(-5 * q * length**4 / (384 * ei), rel=1e-12)


def test_consistent_mass_sums_to_element_mass():
    m = beam.consistent_mass(60.0, 0.5)
    rigid = np.array([1.0, 0.0, 1.0, 0.0])
    assert rigid @ m @ rigid == pytest.approx(30.0)


def test_shape_functions_interpolate_cubic_exactly():
    l = 2.0
    w = lambda x: 0.3 - 0.2 * x + 0.05 * x**2 + 0.01 * x**3  # noqa: E731
    dw = lambda x: -0.2 + 0.1 * x + 0.03 * x**2  # noqa: E731
    nodal = np.array([w(0), dw(0), w(l), dw(l)])
    xi = np.linspace(0, 1, 7)
    np.testing.assert_allclose(beam.shape_functions(xi, l) @ nodal, w(xi * l), rtol=1e-13)


def test_banded_solver_matches_lapack_and_dense():
    import scipy.sparse as sp

    from sftrail.numerics.banded import BandedCholesky

    rng = np.random.default_rng(0)
    n, kd = 300, 7
    a = sp.diags([rng.uniform(-1, 1, n - k) for k in range(1, kd + 1)], list(range(1, kd + 1)), shape=(n, n))
    a = (a + a.T + sp.identity(n) * (2 * kd + 2)).tocsr()  # diagonally dominant: SPD
    b = rng.normal(size=(n, 5))
    chol = BandedCholesky(a)
    x = chol.solve(b)
    np.testing.assert_allclose(x, np.linalg.solve(a.toarray(), b), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(x, chol.solve_lapack(b), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(chol.solve(b[:, 0]), x[:, 0], rtol=1e-14)
