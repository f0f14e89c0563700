"""Rotor drop on touchdown bearings against closed forms (tests/data/drop_rotor.toml: a
stiff rotor of 6.8 kg on two touchdown bearings at its ends, horizontal, clearance 1 mm,
Hertzian point contact 5e8 N/m^1.5 with Hunt-Crossley damping; the magnetic bearings
switched off at t = 0 and the drive released).

Sources:
- free fall: first contact at t = sqrt(2 c / g); tolerance 1 %;
- Hunt & Crossley, "Coefficient of restitution interpreted as damping in vibroimpact",
  J. Appl. Mech. 42 (1975) 440-445: restitution of k delta^n (1 + chi delta_dot) from
  chi v0 - ln(1 + chi v0) = -chi e v0 - ln(1 - chi e v0)
  (:func:`rotormbs.mbs.touchdown.restitution`); the closed form leaves out gravity during
  the contact (weight / peak contact force = 1/22 here), so tolerance 2.5 %;
- static rest: penetration (F / k)^(1/n) under half the weight; tolerance 1 %;
- energy: potential energy lost from release to the apex of the first rebound = work of
  contact damping + friction + housing damping; tolerance 1 %;
- step convergence: peak contact force and rebound velocity with the step halved, 0.5 %.
"""

from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

import rotormbs
from rotormbs.mbs.drop import AmbFailure, drop_step, simulate_drop
from rotormbs.mbs.touchdown import restitution

pytestmark = pytest.mark.exudyn

MODEL = rotormbs.load_model(Path(__file__).parent / "data" / "drop_rotor.toml")
G = 9.81


def with_touchdown(**changes):
    return replace(MODEL, touchdown_bearings=tuple(replace(t, **changes)
                                                   for t in MODEL.touchdown_bearings))


def crossings(t, values):
    """Times where ``values`` change sign, and the sample before each."""
    index = np.nonzero(np.diff(np.sign(values)))[0]
    return [(t[i] - values[i] * (t[i + 1] - t[i]) / (values[i + 1] - values[i]), i)
            for i in index]


def rate_at(result, series, crossing):
    time, i = crossing
    return float(np.interp(time, result.time[i:i + 2],
                           series.law["penetration_rate_m_s"][i:i + 2]))


@pytest.fixture(scope="module")
def drops():
    model = with_touchdown(contact_damping=2.0, friction_coefficient=0.0)
    return {step: simulate_drop(model, 0.0, 0.035, AmbFailure(0.0), step=step, progress=False)
            for step in (2e-5, 1e-5)}


def test_free_fall_first_contact(drops):
    result = drops[1e-5]
    expected = np.sqrt(2 * MODEL.touchdown_bearings[0].radial_clearance / G)
    for series in result.touchdown:
        first = crossings(result.time, series.law["penetration_m"])[0][0]
        assert first == pytest.approx(expected, rel=0.01)


def test_bounce_restitution_against_hunt_crossley(drops):
    result = drops[1e-5]
    series = result.touchdown[0]
    entry, exit_ = crossings(result.time, series.law["penetration_m"])[:2]
    v_in, v_out = rate_at(result, series, entry), rate_at(result, series, exit_)
    assert v_in == pytest.approx(np.sqrt(2 * G * 1e-3), rel=0.01)
    assert -v_out / v_in == pytest.approx(restitution(2.0, v_in), rel=0.025)


def test_energy_balance_to_the_first_apex(drops):
    result = drops[1e-5]
    t = result.time
    y = np.mean([s.journal_xy[:, 1] for s in result.touchdown], axis=0)
    exit_ = crossings(t, result.touchdown[0].law["penetration_m"])[1][1]
    apex = exit_ + int(np.argmax(y[exit_:]))
    assert apex < len(t) - 1
    lost = -result.rotor_mass * G * y[apex]
    work = 0.0
    for s in result.touchdown:
        part = slice(0, apex + 1)
        work += np.trapezoid(s.law["damping_power_W"][part] + s.law["friction_power_W"][part],
                             t[part])
        race_rate = np.gradient(s.race_xy, t, axis=0)[part]
        work += np.trapezoid(s.item.housing_damping * np.sum(race_rate**2, axis=1), t[part])
    assert work == pytest.approx(lost, rel=0.01)


def test_step_convergence(drops):
    coarse, fine = drops[2e-5], drops[1e-5]
    for a, b in zip(coarse.touchdown, fine.touchdown, strict=True):
        assert a.law["normal_force_N"].max() == pytest.approx(b.law["normal_force_N"].max(),
                                                              rel=0.005)
        rebound = [rate_at(r, s, crossings(r.time, s.law["penetration_m"])[1])
                   for r, s in ((coarse, a), (fine, b))]
        assert rebound[0] == pytest.approx(rebound[1], rel=0.005)


def test_static_rest_penetration():
    model = with_touchdown(contact_damping=50.0, friction_coefficient=0.0,
                           radial_clearance=1e-4)
    result = simulate_drop(model, 0.0, 0.06, step=2e-5, progress=False)
    load = result.rotor_mass * G / 2
    for series in result.touchdown:
        tail = series.law["penetration_m"][-200:]
        assert np.ptp(tail) < 1e-3 * tail.mean()
        assert tail.mean() == pytest.approx(series.item.static_penetration(load), rel=0.01)


def test_step_rule_resolves_the_contact():
    """1/20 of the contact period at the penetration of ten times the weight share."""
    from rotormbs.mbs.bodies import rotor_mass

    share = rotor_mass(MODEL) / 2
    penetration = (10 * share * G / 5e8) ** (1 / 1.5)
    period = 2 * np.pi * np.sqrt(share / (1.5 * 5e8 * penetration**0.5))
    assert drop_step(MODEL, 0.0) == pytest.approx(period / 20, rel=1e-9)
