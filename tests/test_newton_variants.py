"""Newton's variants of a run-up (``IntegratorSettings``): modified Newton with a Jacobian
every step (``jacobian_every_step``) reaches Exudyn's solver and does what it says."""

from __future__ import annotations

import math

import pytest

import rotormbs
from rotormbs.mbs.runup import IntegratorSettings, simulate_runup
from rotormbs.mbs.settings import newton_defaults, simulation_settings
from rotormbs.profiles import SpeedProfile

pytestmark = pytest.mark.exudyn

STEPS = 50


def _tiny_runup(models_dir, every_step: bool):
    """The Jeffcott rotor, 50 steps of 1/40 revolution at 3000 rpm, modified Newton at a
    relative tolerance of 1e-10 (at its default 1e-6 the two variants' peaks differ by
    1.8e-4, the tolerance's share)."""
    model = rotormbs.load_model(models_dir / "jeffcott.toml")
    top = rotormbs.rpm_to_rad_s(3000.0)
    step = 2.0 * math.pi / top / 40.0
    profile = SpeedProfile(kind="ramp", final_speed=top, ramp_time=0.1)
    settings = IntegratorSettings(step=step, modified_newton=True, relative_tolerance=1e-10,
                                  jacobian_every_step=every_step)
    return simulate_runup(model, profile, STEPS * step, settings, progress=False)


def test_jacobian_every_step_defaults_to_the_models_and_sets_exudyns_flag(models_dir):
    assert IntegratorSettings(step=1e-4).jacobian_every_step is None
    jeffcott = rotormbs.load_model(models_dir / "jeffcott.toml")
    assert newton_defaults(jeffcott)[2] is False
    assert not simulation_settings(0.01, 1e-4).timeIntegration.newton \
        .modifiedNewtonJacUpdatePerStep
    assert simulation_settings(0.01, 1e-4, jacobian_every_step=True).timeIntegration.newton \
        .modifiedNewtonJacUpdatePerStep


def test_jacobian_every_step_computes_at_least_one_jacobian_per_step(models_dir):
    kept = _tiny_runup(models_dir, every_step=False)
    fresh = _tiny_runup(models_dir, every_step=True)
    # Plain modified Newton keeps its Jacobian over steps while it converges (measured 0.44
    # per step); with the flag every step starts with one (measured 1.0).
    assert kept.jacobians_per_step < 0.75
    assert fresh.jacobians_per_step >= 1.0
    # Both converge to the same orbit: measured 4.8e-7 apart at 1e-10, against 1.8e-4 at
    # Newton's default 1e-6 (the tolerance, not the Jacobian's age, sets the difference).
    assert fresh.orbit_radius.max() == pytest.approx(kept.orbit_radius.max(), rel=1e-5)


def test_a_runs_newton_settings_are_the_models_unless_given(models_dir):
    """``IntegratorSettings.newton_for``: each of tolerance, modified Newton and a Jacobian
    every step is the one given, else :func:`newton_defaults`' for the model and nodes."""
    pump = rotormbs.load_model(models_dir / "mstmp.toml")
    assert IntegratorSettings(step=4e-5).newton_for(pump, "lie_group") == \
        newton_defaults(pump, "lie_group") == (1e-7, True, True)
    given = IntegratorSettings(step=4e-5, relative_tolerance=1e-9, modified_newton=False,
                               jacobian_every_step=False)
    assert given.newton_for(pump, "lie_group") == (1e-9, False, False)
