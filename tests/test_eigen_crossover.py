"""The automatic dense/sparse eigen-solver choice and the agreement of the two paths.

Cross-checks between independent paths: dense LAPACK ``geev`` and sparse ARPACK
shift-invert give the same frequencies (1e-8 relative), damping (1e-8 of |lambda|) and
whirl of a damped uniform shaft on either side of
:data:`rotormbs.linear.modal.DENSE_STATE_LIMIT`, and
``EigenSolver()`` picks the path that constant says.
"""

import numpy as np
import pytest

import rotormbs
from rotormbs.linear.assembly import assemble
from rotormbs.linear.campbell import TRACKING_MARGIN
from rotormbs.linear.modal import DENSE_STATE_LIMIT, EigenSolver, StateSpace
from rotormbs.model import Bearing, Disk, Material, RotorModel, ShaftSection

STEEL = Material(name="steel", E=211e9, G=81.2e9, rho=7810.0)
SPEEDS = rotormbs.rpm_to_rad_s(np.linspace(0.0, 4000.0, 9))


def damped_shaft(elements: int) -> RotorModel:
    section = ShaftSection(length=2.0, outer_diameter=0.05, material=STEEL, elements=elements)
    bearings = tuple(Bearing(position=z, kxx=1e7, kyy=1.5e7, cxx=2e3, cyy=3e3)
                     for z in (0.0, 2.0))
    return RotorModel(name=f"{elements}-element shaft", shaft=(section,),
                      disks=(Disk(position=1.0, mass=20.0, Ip=0.2, Id=0.1),),
                      bearings=bearings)


def n_states(elements: int) -> int:
    return StateSpace(assemble(damped_shaft(elements))).n_states


def test_the_two_sizes_lie_on_either_side_of_the_limit():
    assert n_states(12) <= DENSE_STATE_LIMIT < n_states(50)


def test_the_rule_picks_the_path_the_constant_says():
    auto = EigenSolver()
    assert auto.dense_limit == DENSE_STATE_LIMIT
    n_wanted = 6 + TRACKING_MARGIN
    assert auto.use_dense(DENSE_STATE_LIMIT, n_wanted)
    assert not auto.use_dense(DENSE_STATE_LIMIT + 1, n_wanted)
    assert auto.use_dense(n_states(12), n_wanted)
    assert not auto.use_dense(n_states(50), n_wanted)
    assert EigenSolver("dense").use_dense(10 * DENSE_STATE_LIMIT, n_wanted)
    assert not EigenSolver("sparse").use_dense(n_states(12), n_wanted)


@pytest.mark.parametrize("elements", [12, 50])
def test_dense_and_sparse_campbell_agree(elements):
    system = assemble(damped_shaft(elements))
    dense = rotormbs.campbell(system, SPEEDS, n_modes=6, solver=EigenSolver("dense"))
    sparse = rotormbs.campbell(system, SPEEDS, n_modes=6, solver=EigenSolver("sparse"))
    np.testing.assert_allclose(sparse.damped_frequency_rad_s, dense.damped_frequency_rad_s,
                               rtol=1e-8)
    np.testing.assert_allclose(sparse.natural_frequency_rad_s, dense.natural_frequency_rad_s,
                               rtol=1e-8)
    # Damping within 1e-8 of |lambda|: the damping ratios agree to 1e-8 absolute. Relative
    # to a damping ratio of 2e-4 they differ by up to 2e-6, the round-off of dense geev.
    error = np.abs(sparse.eigenvalues - dense.eigenvalues) / np.abs(dense.eigenvalues)
    assert np.max(error) < 1e-8
    zeta_dense = -dense.eigenvalues.real / np.abs(dense.eigenvalues)
    zeta_sparse = -sparse.eigenvalues.real / np.abs(sparse.eigenvalues)
    assert np.all(zeta_dense > 1e-4)
    np.testing.assert_allclose(zeta_sparse, zeta_dense, rtol=0, atol=1e-8)
    assert sparse.whirl == dense.whirl
