"""Start accelerations of rotors with an FFRF body started at speed
(:func:`rotormbs.mbs.start.start_accelerations`) against Exudyn's own initial accelerations.

Cross-checks between independent paths: the Euler-parameter twin's accelerations carried
into the rotor, against the equations of motion of the rotor itself where Exudyn solves
them right (no Lie-group node), and against a rotor built on Euler-parameter nodes
throughout. Each build reduces the FFRF body anew, and the eigen-solver returns the
degenerate bending pairs turned and the modes' signs differently from one reduction to the
next, so the modal coordinates of two builds differ while the deflection field they
describe is the same: the checks hold the field, or the rotor's own coordinates, never
another build's.
"""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from start_checks import assert_blade_nodes_centripetal

import rotormbs
from rotormbs.mbs.options import MultibodyOptions
from rotormbs.model import Unbalance

pytestmark = pytest.mark.exudyn
ROOT = Path(__file__).resolve().parents[1]


def _coarse_ffrf_shaft(model, beam_nodes: str) -> MultibodyOptions:
    return MultibodyOptions(shaft="ffrf", beam_nodes=beam_nodes,
                            ffrf_circumferential_divisions=8,
                            ffrf_axial_element_size=model.length / 40)


def _own_start(rotor) -> np.ndarray:
    """Exudyn's ``computeInitialAccelerations`` of the assembled ``rotor``."""
    import exudyn as exu

    from rotormbs.mbs.settings import simulation_settings

    solver = exu.MainSolverImplicitSecondOrder()
    solver.InitializeSolver(rotor.mbs, simulation_settings(1.0, 1.0))
    return np.array(rotor.mbs.systemData.GetODE2Coordinates_tt(exu.ConfigurationType.Current))


def _modal_slice(rotor) -> slice:
    """The FFRF shaft's modal coordinates among the rotor's ODE2 coordinates."""
    flexible = rotor.bodies["shaft"].flexible
    first = rotor.mbs.GetNodeODE2Index(flexible.modal_node)
    return slice(first, first + np.asarray(flexible.reduced.fem.modeBasis["matrix"]).shape[1])


def _modal_field(rotor, accelerations) -> np.ndarray:
    """The FFRF shaft's acceleration field in its frame (m/s^2 at every mesh node)."""
    basis = np.asarray(rotor.bodies["shaft"].flexible.reduced.fem.modeBasis["matrix"])
    return basis @ accelerations[_modal_slice(rotor)]


def test_ffrf_rotor_without_beams_starts_as_exudyn_starts_it():
    """``models/amb_rotor.toml`` with an FFRF shaft (no beam, so no Lie-group node: Exudyn's
    own start is right there), an unbalance of 1e-4 kg m at the impeller and the current
    of AMB A saturating at 0.6 A (its law a generic ODE2 force on points joined to the
    shaft), started at 300 rad/s: the twin's accelerations equal Exudyn's own within 1e-9
    of the largest, on every coordinate (measured 7e-14) and on the modal coordinates
    alone (1.4e-11 of their largest; copied without the transfer onto the rotor's modes
    they were off by 2.7e-3 to 3.2e-2 of it in three builds, in the eigenmodes that the
    two reductions return turned)."""
    from rotormbs.mbs.start import start_accelerations
    from rotormbs.mbs.system import build_multibody

    model = rotormbs.load_model(ROOT / "models" / "amb_rotor.toml")
    first = model.bearings[0]
    bearings = (replace(first, amb=replace(first.amb, saturation_current=0.6)),
                *model.bearings[1:])
    model = replace(model, bearings=bearings,
                    unbalances=(Unbalance(position=0.35, mass_eccentricity=1e-4),))
    speed = 300.0
    rotor = build_multibody(model, (), _coarse_ffrf_shaft(model, "lie_group"),
                            initial_speed=speed)
    rotor.mbs.Assemble()
    assert not rotor.has_lie_group_nodes
    accelerations = start_accelerations(rotor, speed)
    own = _own_start(rotor)
    assert np.max(np.abs(_modal_field(rotor, own))) > 1.0  # the unbalance bends the shaft
    np.testing.assert_allclose(accelerations, own, rtol=0, atol=1e-9 * np.max(np.abs(own)))
    modal = _modal_slice(rotor)
    np.testing.assert_allclose(accelerations[modal], own[modal], rtol=0,
                               atol=1e-9 * np.max(np.abs(own[modal])))


def test_bladed_rotor_with_ffrf_shaft_on_lie_group_nodes_starts_as_on_euler_parameters():
    """``tests/data/bladed_rotor.toml`` with an FFRF shaft (beam turbo and blade rows on
    Lie-group nodes, the case that takes the twin's start), started at 2000 rad/s: the
    shaft's acceleration field equals that of the rotor built on Euler-parameter nodes
    throughout with Exudyn's own start, within 1e-9 of its largest value (measured 4e-14
    to 1.5e-13 in three builds; without the modal transfer 1.9e-2 to 0.27), and every
    blade node starts with the centripetal acceleration -Omega^2 (x, y, 0) within 1e-3 of
    Omega^2 r, as on a beam shaft (``tests/test_lie_group_nodes.py``). Not asserted here:
    over 200 steps of 100 us (rho_inf 0.5, Newton at 1e-9) the unbalanced rotor's orbit
    after the first step lies 1.6e-6 of its peak from the Euler-parameter rotor's
    (without the transfer 1.9e-3, with Exudyn's own start on these nodes 6.0e-5), and
    the balanced rotor's largest orbit is 2.6e-15 m (Euler parameters 1.7e-12 m,
    Exudyn's own start on these nodes 1.1e-8 m)."""
    from rotormbs.mbs.start import start_accelerations
    from rotormbs.mbs.system import build_multibody

    model = rotormbs.load_model(ROOT / "tests" / "data" / "bladed_rotor.toml")
    speed = 2000.0
    rotor = build_multibody(model, (), _coarse_ffrf_shaft(model, "lie_group"),
                            initial_speed=speed)
    rotor.mbs.Assemble()
    assert rotor.has_lie_group_nodes
    accelerations = start_accelerations(rotor, speed)
    euler = build_multibody(model, (), _coarse_ffrf_shaft(model, "euler"), initial_speed=speed)
    euler.mbs.Assemble()
    reference = _modal_field(euler, _own_start(euler))
    np.testing.assert_allclose(_modal_field(rotor, accelerations), reference, rtol=0,
                               atol=1e-9 * np.max(np.abs(reference)))
    assert_blade_nodes_centripetal(rotor, model, accelerations, speed)
