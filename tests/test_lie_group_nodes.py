"""Beam rotors on Lie-group nodes (``MultibodyOptions(beam_nodes="lie_group")``:
``NodeRigidBodyRotVecLG`` with Bruls and Cardona's kinematic relations).

Sources (independent paths):
- the linear model's steady unbalance orbit (the multibody model's other half);
- conservation of the angular momentum about the axis of a rotor under no torque about it
  (:func:`rotormbs.mbs.drop.node_polar_inertias`);
- the steady centrifugal stretch of a uniform blade clamped at its root radius,
  :func:`rotormbs.mbs.blades.centrifugal_stretch`, approached at second order in the step.
"""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from start_checks import assert_blade_nodes_centripetal
from test_runup import orbit_vs_linear, short_rotor_on_cross_coupled_bearings

import rotormbs
from rotormbs.errors import AnalysisError
from rotormbs.mbs.options import MultibodyOptions
from rotormbs.profiles import SpeedProfile

pytestmark = pytest.mark.exudyn

DATA = Path(__file__).parent / "data"
LIE_GROUP = MultibodyOptions(beam_nodes="lie_group")


def test_unknown_node_type_is_a_clear_error():
    with pytest.raises(AnalysisError, match="^multibody options: beam_nodes must be one of "
                       "euler, lie_group, got 'quaternion'$"):
        MultibodyOptions(beam_nodes="quaternion")


def test_cross_coupled_rotor_on_lie_group_nodes_has_the_linear_steady_orbit():
    """The short rotor on orthotropic cross-coupled bearings of ``tests/test_runup.py`` at
    a constant 500 rad/s, its beam nodes Lie-group ones: the linear steady orbit within the
    EP test's 0.5 % (measured 0.09 % in x and 0.07 % in y; on EP nodes 0.10 % and
    0.08 %)."""
    model = short_rotor_on_cross_coupled_bearings()
    measured, linear = orbit_vs_linear(model, 500.0, 0.05, 0.3, 1e-4, LIE_GROUP)
    np.testing.assert_allclose(measured, linear, rtol=5e-3)


def test_free_rotor_on_lie_group_nodes_keeps_its_angular_momentum():
    """The drop test rotor (``tests/data/drop_rotor.toml``: beam shaft, disk, sleeves,
    races out of contact) spinning freely at 3770 rad/s for 10 ms without gravity,
    magnetic bearings and drive, at the run-ups' settings (spectral radius 0.5, 1/40
    revolution per step). Nothing acts about the axis, so its angular momentum is
    conserved: on Lie-group nodes to 1e-12 (measured 4e-16; the last node's spin to
    1e-10 rad/s), where on Euler-parameter nodes generalised-alpha damps the parameters'
    swing at half the spin and the rotor loses 6.7e-4 of it
    (``docs/notes/rotation_parametrisation.md``)."""
    from rotormbs.mbs.drop import AmbFailure, simulate_drop

    model = replace(rotormbs.load_model(DATA / "drop_rotor.toml"), gravity=(0.0, 0.0, 0.0))
    spin = 3770.0
    losses = {}
    for nodes in ("euler", "lie_group"):
        result = simulate_drop(model, spin, 0.01, AmbFailure(0.0), step=2 * np.pi / spin / 40,
                               options=MultibodyOptions(beam_nodes=nodes), progress=False,
                               spectral_radius=0.5, angular_momentum=True)
        assert result.runup.complete
        assert max(s.law["penetration_m"].max() for s in result.touchdown) < -0.9e-3
        momentum = result.angular_momentum
        losses[nodes] = np.max(np.abs(momentum / momentum[0] - 1.0))
        if nodes == "lie_group":
            assert result.speed[-1] == pytest.approx(spin, abs=1e-6)
    assert losses["lie_group"] < 1e-12
    assert losses["euler"] > 1e-4


def _blade_stretch(steps_per_revolution: int) -> float:
    """``tests/data/bladed_rotor.toml`` from rest to 1000 rad/s in 10 ms, then 5 ms at
    that speed, on Lie-group nodes: mean over the held part of the first group's
    (0 deg, an identity frame) tip stretch relative to the steady formula at the measured
    spin, less 1."""
    from rotormbs.mbs.blades import centrifugal_stretch
    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup

    model = rotormbs.load_model(DATA / "bladed_rotor.toml")
    row = model.blade_rows[0]
    speed, kept = 1000.0, {}
    profile = SpeedProfile(kind="ramp", final_speed=speed, ramp_time=0.01)
    result = simulate_runup(
        model, profile, 0.015, IntegratorSettings(step=2 * np.pi / speed / steps_per_revolution),
        options=LIE_GROUP, progress=False, setup=lambda rotor: kept.update(rotor=rotor))
    assert result.complete
    _, root, tip = kept["rotor"].blade_sensors[0]
    mbs = kept["rotor"].mbs
    # tip relative to root in the plane of the row (group 0 lies along x at t = 0)
    relative = (np.array([row.length, 0.0]) + mbs.GetSensorStoredData(tip)[:, 1:3]
                - mbs.GetSensorStoredData(root)[:, 1:3])
    stretch = np.hypot(*relative.T) - row.length
    held = result.time >= 0.0105
    steady = np.array([centrifugal_stretch(row, row.tip_radius, w)
                       for w in result.speed[held]])
    return float(np.mean(stretch[held] / steady) - 1.0)


def test_bladed_rotor_runs_from_rest_on_lie_group_nodes():
    """A rotor with a blade row whose first group has the identity frame (a Lie-group node
    at the zero rotation vector fails Newton's first step from rest: the blade nodes are
    turned by pi about their radial axis, :mod:`rotormbs.mbs.blades`) runs from rest to
    1000 rad/s, and its blades stretch as a uniform bar clamped at the root radius. The
    tip stretch exceeds the steady formula by about (Omega h)^2 / 4 (generalised-alpha's
    error in the centripetal acceleration; independent of the blade's elements, measured
    with 1, 2 and 4 per element): measured +6.8e-3 at 1/40 revolution per step and
    +1.76e-3 at 1/80 (ratio 3.9: second order), so the extrapolation to h = 0 must agree
    with the formula within 1e-3 (measured 7e-5)."""
    coarse, fine = _blade_stretch(40), _blade_stretch(80)
    assert 3.0 < coarse / fine < 5.0
    assert abs((4.0 * fine - coarse) / 3.0) < 1e-3


def test_bladed_rotor_at_rest_is_the_same_on_both_node_types():
    """Linearised at rest (``natural_frequencies_at_rest``), the bladed test rotor (beam
    shaft and turbo) on Lie-group nodes, its blade nodes turned by pi about their radial
    axis, has the natural frequencies it has on Euler-parameter nodes: every one up to
    3 kHz to 1e-7 (measured 4e-9). With an FFRF body in the rotor the two linearisations
    differ more (measured up to 4e-5 with an FFRF turbo, 8e-4 with an FFRF shaft, in the
    shaft-turbo modes; the blade modes agree to 1e-9), while a kicked transient of such a
    rotor has the same frequencies on both to 1e-7: the linearisation is off there, not
    asserted here (docs/notes/rotation_parametrisation.md, section 5)."""
    from rotormbs.mbs.system import natural_frequencies_at_rest

    model = rotormbs.load_model(DATA / "bladed_rotor.toml")
    euler, lie_group = (natural_frequencies_at_rest(model, MultibodyOptions(beam_nodes=nodes))
                        for nodes in ("euler", "lie_group"))
    assert len(euler) == len(lie_group)
    band = (euler > 2 * np.pi) & (euler < 2 * np.pi * 3000.0)
    assert np.count_nonzero(band) > 20
    np.testing.assert_allclose(lie_group[band], euler[band], rtol=1e-7)


def test_balanced_bladed_rotor_started_at_speed_stays_centred_on_lie_group_nodes():
    """``tests/data/bladed_rotor.toml`` without its unbalance, started at 2000 rad/s on
    Lie-group nodes: eight blade groups at exact angles add no unbalance, so the rotor must
    not whirl (:mod:`rotormbs.mbs.start`). Two independent checks:

    - the start accelerations of every blade node are the centripetal acceleration of the
      rigid rotation, -Omega^2 (x, y, 0), within 1e-3 of Omega^2 r (measured 1.1e-4 with 1,
      2 and 4 elements per blade element: the steady stretch of the bar formula, which
      leaves out the load of the stretch itself, is not quite the beams' steady state);
      Exudyn's own start on these nodes takes the constraints' quadratic velocity term
      along the rotation vector instead of the rotation;
    - over 200 steps of 100 us the largest orbit stays below 1e-6 of the linear steady
      unbalance orbit (measured 2.1e-7 of it; Euler-parameter nodes 8.5e-7; Exudyn's start
      on Lie-group nodes 4.4e-3, with rho_inf 0.5), Newton at a relative tolerance of
      1e-9 so that what is left is the start's: at the run-ups' 1e-7 Newton's own residual
      leaves 1.2e-5 of it (3.2e-11 m, flat over 1000 steps; ``newton_defaults``)."""
    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup
    from rotormbs.mbs.start import start_accelerations
    from rotormbs.mbs.system import build_multibody

    model = rotormbs.load_model(DATA / "bladed_rotor.toml")
    balanced = replace(model, unbalances=())
    speed = 2000.0
    rotor = build_multibody(balanced, (), LIE_GROUP, initial_speed=speed)
    rotor.mbs.Assemble()
    accelerations = start_accelerations(rotor, speed)
    assert_blade_nodes_centripetal(rotor, model, accelerations, speed)

    profile = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed, ramp_time=1e-9)
    result = simulate_runup(balanced, profile, 200 * 1e-4,
                            IntegratorSettings(step=1e-4, relative_tolerance=1e-9),
                            options=LIE_GROUP, progress=False)
    assert result.complete
    steady = rotormbs.unbalance_response(model, [speed], model.unbalances[0].position)
    assert np.max(result.orbit_radius) < 1e-6 * float(steady.major_semi_axis[0])


def test_bladed_rotors_default_to_lie_group_nodes_and_their_settings():
    """The per-model choice (``docs/notes/rotation_parametrisation.md``, section 5, and
    ``docs/notes/runup_time_split.md``, "Lie-group nodes for the beam rotors"): every rotor
    but a journal-bearing one on Lie-group nodes with spectral radius 0.9 (0.5 with an FFRF
    body, whose frame is an Euler-parameter node) and modified Newton with a Jacobian at
    the start of every step (at 1e-7 with blade rows, 1e-5 without); journal-bearing
    rotors on Euler parameters with 0.5 and full Newton at 1e-9; a given node type is
    kept. The step limit with 0.9 is 0.45 rad per step on all-beam Lie-group rotors (0.11
    otherwise)."""
    from rotormbs.mbs.settings import (
        IntegratorSettings,
        check_rotation_per_step,
        largest_rotation_per_step,
        newton_defaults,
        runup_spectral_radius,
    )

    models = Path(__file__).parent.parent / "models"
    pump = rotormbs.load_model(models / "mstmp.toml")
    friswell = rotormbs.load_model(models / "friswell_runup.toml")
    chosen = MultibodyOptions().for_model(pump)
    assert chosen.beam_nodes == "lie_group" and chosen.lie_group_beams
    journal = rotormbs.load_model(models / "journal_rotor.toml")
    assert MultibodyOptions().for_model(friswell).beam_nodes == "lie_group"
    assert MultibodyOptions().for_model(journal).beam_nodes == "euler"
    assert MultibodyOptions(beam_nodes="euler").for_model(pump).beam_nodes == "euler"
    assert runup_spectral_radius(chosen) == 0.9
    assert IntegratorSettings(step=4e-5).spectral_radius_for(chosen) == 0.9
    assert IntegratorSettings(step=4e-5, spectral_radius=0.5).spectral_radius_for(chosen) == 0.5
    assert runup_spectral_radius(MultibodyOptions(turbo="ffrf").for_model(pump)) == 0.5
    assert runup_spectral_radius(MultibodyOptions().for_model(friswell)) == 0.9
    assert runup_spectral_radius(MultibodyOptions().for_model(journal)) == 0.5
    assert runup_spectral_radius(MultibodyOptions(beam_nodes="euler").for_model(friswell)) == 0.5
    assert newton_defaults(pump, "lie_group") == (1e-7, True, True)
    assert newton_defaults(pump, "euler") == (1e-8, False, False)
    assert newton_defaults(friswell, "lie_group") == (1e-5, True, True)
    assert newton_defaults(friswell, "euler") == (1e-6, True, False)
    assert newton_defaults(journal, "euler") == (1e-9, False, False)
    assert largest_rotation_per_step(0.9, lie_group_beams=True) == 0.45
    assert largest_rotation_per_step(0.9) == 0.11
    check_rotation_per_step(3770.0, 4e-5, 0.9, lie_group_beams=True)
    with pytest.raises(AnalysisError, match="is stable up to 0.11 rad per step"):
        check_rotation_per_step(3770.0, 4e-5, 0.9)
