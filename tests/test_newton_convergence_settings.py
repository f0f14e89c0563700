"""Modified Newton's convergence controls of ``IntegratorSettings`` (contractivity, iterations
per Jacobian, the initial residual's adaptation, the step reduction): off by default, and
when set they reach Exudyn's solver through ``simulate_runup``."""

from __future__ import annotations

import math

import pytest

import rotormbs
from rotormbs.mbs.options import MultibodyOptions
from rotormbs.mbs.runup import IntegratorSettings, simulate_runup
from rotormbs.mbs.settings import simulation_settings
from rotormbs.profiles import SpeedProfile

pytestmark = pytest.mark.exudyn


def test_defaults_keep_exudyns_values_and_each_field_sets_its_flag():
    import exudyn as exu

    exudyn_default = exu.SimulationSettings().timeIntegration
    default = simulation_settings(0.01, 1e-4).timeIntegration
    assert default.newton.modifiedNewtonContractivity == \
        exudyn_default.newton.modifiedNewtonContractivity == 0.5
    assert default.newton.maxModifiedNewtonIterations == \
        exudyn_default.newton.maxModifiedNewtonIterations == 8
    assert default.newton.adaptInitialResidual and exudyn_default.newton.adaptInitialResidual
    assert default.adaptiveStep and exudyn_default.adaptiveStep
    settings = IntegratorSettings(step=1e-4)
    assert (settings.newton_contractivity, settings.max_modified_newton_iterations,
            settings.adapt_initial_residual, settings.adaptive_step) == (None, None, True, True)
    changed = simulation_settings(0.01, 1e-4, newton_contractivity=0.2,
                                  max_modified_newton_iterations=4,
                                  adapt_initial_residual=False,
                                  adaptive_step=False).timeIntegration
    assert changed.newton.modifiedNewtonContractivity == 0.2
    assert changed.newton.maxModifiedNewtonIterations == 4
    assert not changed.newton.adaptInitialResidual
    assert not changed.adaptiveStep


def test_a_stricter_contractivity_updates_the_jacobian_more_often(models_dir):
    """The Jeffcott rotor on Euler-parameter nodes (where modified Newton keeps its Jacobian
    over steps), 100 steps of 1/40 revolution from rest towards 3000 rpm at the
    run-ups' default Newton there (modified, 1e-6). Exudyn updates the Jacobian when an iteration
    (from the third on) cuts the residual by less than the contractivity, so 0.1 asks for
    more Jacobians than the default 0.5 and fewer iterations (benchmarks/bench_newton.py
    over 0.1 s: 1.63 against 0.77 Jacobians, 5.78 against 7.74 iterations per step)."""
    model = rotormbs.load_model(models_dir / "jeffcott.toml")
    top = rotormbs.rpm_to_rad_s(3000.0)
    step = 2.0 * math.pi / top / 40.0
    profile = SpeedProfile(kind="ramp", final_speed=top, ramp_time=2.0)

    def run(**fields):
        return simulate_runup(model, profile, 100 * step, IntegratorSettings(step=step, **fields),
                              progress=False, options=MultibodyOptions(beam_nodes="euler"))

    default, strict = run(), run(newton_contractivity=0.1)
    assert strict.jacobians_per_step > 1.3 * default.jacobians_per_step
    assert strict.newton_iterations_per_step < default.newton_iterations_per_step
    # Both stop at the same tolerance, so the orbits agree to the tolerance's share
    # (bench_newton.py: peaks within 3e-5 relative over 0.1 s).
    assert strict.orbit_radius.max() == pytest.approx(default.orbit_radius.max(), rel=1e-3)


def test_numerical_jacobian_reaches_the_solver_and_changes_no_result(models_dir):
    """``IntegratorSettings.numerical_jacobian`` (off by default, Exudyn's default too): the
    Friswell run-up rotor on Euler-parameter nodes at a constant 10 rad/s, 40 steps of 375 us,
    full Newton, converges
    to the same orbit (within Newton's tolerance) in fewer iterations with the ODE2
    Jacobian by finite differences than with the items' analytic Jacobians
    (benchmarks/bench_jacobian_consistency.py over 0.1 s: 2.01 against 3.01 per step)."""
    import exudyn as exu

    assert not exu.SimulationSettings().timeIntegration.newton.numericalDifferentiation.forODE2
    assert not IntegratorSettings(step=1e-4).numerical_jacobian
    assert simulation_settings(0.01, 1e-4, numerical_jacobian=True
                               ).timeIntegration.newton.numericalDifferentiation.forODE2
    model = rotormbs.load_model(models_dir / "friswell_runup.toml")
    profile = SpeedProfile(kind="ramp", start_speed=10.0, final_speed=10.0, ramp_time=1e-9)

    def run(numerical):
        return simulate_runup(model, profile, 40 * 0.000375,
                              IntegratorSettings(step=0.000375, modified_newton=False,
                                                 numerical_jacobian=numerical),
                              progress=False, options=MultibodyOptions(beam_nodes="euler"))

    analytic, numerical = run(False), run(True)
    assert numerical.newton_iterations_per_step < analytic.newton_iterations_per_step
    assert numerical.orbit_radius.max() == pytest.approx(analytic.orbit_radius.max(), rel=1e-4)
