"""The blade rows' turned start of Newton (:mod:`rotormbs.mbs.predictor`).

Independent path: the same run with the blades started where Exudyn's generalised-alpha
starts them (``IntegratorSettings(turned_blade_start=False)``). A start of Newton's
iteration changes where the iteration begins, not the equations of the step: both runs
must give the same history to Newton's tolerance, the turned one in fewer iterations.
"""

from pathlib import Path

import numpy as np
import pytest

import rotormbs
from rotormbs.mbs.options import MultibodyOptions
from rotormbs.mbs.runup import IntegratorSettings, simulate_runup
from rotormbs.profiles import SpeedProfile

pytestmark = pytest.mark.exudyn

DATA = Path(__file__).parent / "data"
SPEED = 2000.0
STEP = 5e-5  # 0.1 rad per step


def _runs(turbo: str, **newton):
    """``tests/data/bladed_rotor.toml`` (one row of eight blade groups, with its unbalance)
    at a constant 2000 rad/s from t = 0 for 80 steps, blades on Lie-group nodes, with the
    turned start and with the solver's."""
    model = rotormbs.load_model(DATA / "bladed_rotor.toml")
    profile = SpeedProfile(kind="ramp", final_speed=SPEED, start_speed=SPEED, ramp_time=1e-9)
    options = MultibodyOptions(beam_nodes="lie_group", turbo=turbo)
    runs = []
    for turned in (True, False):
        settings = IntegratorSettings(step=STEP, turned_blade_start=turned, **newton)
        runs.append(simulate_runup(model, profile, 80 * STEP, settings, options=options,
                                   progress=False))
        assert runs[-1].complete
    return runs


@pytest.mark.parametrize("turbo", ["beam", pytest.param("ffrf", marks=pytest.mark.slow)])
def test_turned_blade_start_gives_the_same_run(turbo):
    """At Newton's relative tolerance 1e-10 (modified Newton, a Jacobian every step), the
    orbits of the two starts within 1e-6 of the peak orbit (measured 1.8e-7 with the beam
    turbo, 1.7e-7 with the FFRF one) and the blade-tip flap within 1e-3 of its peak
    (measured 1.2e-4 and 7e-8; at the default 1e-8, 6.4e-4 with the beam turbo: the
    tolerance's share of a small signal, far below the step's own error of the flap,
    1.6e-2 on the pump at 1/40 revolution, ``docs/notes/rotation_parametrisation.md``).
    The FFRF turbo's case takes 12 s (its numerically differentiated Jacobian): slow."""
    turned, plain = _runs(turbo, relative_tolerance=1e-10, jacobian_every_step=True)
    orbit = np.abs(turned.orbit_radius - plain.orbit_radius).max() / plain.orbit_radius.max()
    flap = (np.abs(turned.blade_tip_deflection - plain.blade_tip_deflection).max()
            / np.abs(plain.blade_tip_deflection).max())
    assert orbit < 1e-6
    assert flap < 1e-3


def test_turned_blade_start_takes_fewer_newton_iterations():
    """Newton stopped at the same absolute residual (1e-3, Exudyn's residual norm per
    coordinate; the relative tolerance out of reach): the turned start needs fewer
    iterations per step (measured 4.03 against 5.36, one Jacobian per step either way; on
    the pump at 36,000 rpm and 1/40 revolution per step 3.1 against 5.1 at the relative
    1e-8, ``docs/notes/runup_time_split.md``). A relative tolerance would not compare the
    two: the turned start's residual is smaller, so the same relative one asks more of it."""
    turned, plain = _runs("beam", relative_tolerance=1e-14, absolute_tolerance=1e-3,
                          jacobian_every_step=True)
    assert turned.newton_iterations_per_step < plain.newton_iterations_per_step - 0.5
