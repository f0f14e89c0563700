"""The turbomolecular-pump rotor as a multibody system: turbo body, bolted joint, blade rows
as geometrically exact beams clamped to the turbo, AMBs with a filtered derivative."""

import json
from pathlib import Path

import numpy as np
import pytest

import rotormbs
from rotormbs.linear.joint import joint_stiffness_matrix
from rotormbs.mbs.connectors import joint_connector_stiffness
from rotormbs.profiles import SpeedProfile
from rotormbs.validate import conservative

PUMP = Path(__file__).resolve().parents[1] / "models" / "mstmp.toml"


@pytest.fixture(scope="module")
def pump():
    return rotormbs.load_model(PUMP)


def test_joint_axial_and_torsional_stiffness_from_the_contact_springs(pump):
    """The axial (k_f A) and torsional (k_q J) terms the multibody joint adds, against a
    polar quadrature of the energy of the same springs (uniform separation, unit twist);
    lateral and tilt terms are the linear model's k_p and k_c."""
    joint = pump.joints[0]
    nodes, weights = np.polynomial.legendre.leggauss(8)
    r_i, r_o = joint.inner_radius, joint.outer_radius
    radii = 0.5 * (r_o - r_i) * nodes + 0.5 * (r_o + r_i)
    area_weights = 0.5 * (r_o - r_i) * weights * radii * 2 * np.pi  # dA integrated in angle
    axial = joint.k_f * np.sum(area_weights)                 # u_z = 1 everywhere
    torsion = joint.k_q * np.sum(area_weights * radii**2)    # |u_t| = rho for a unit twist
    stiffness = joint_connector_stiffness(joint)  # x, y, z (axial), rx, ry, rz (torsion)
    k_eb = joint_stiffness_matrix(joint)
    np.testing.assert_allclose(np.diag(stiffness),
                               [k_eb[0, 0], k_eb[1, 1], axial, k_eb[2, 2], k_eb[3, 3], torsion],
                               rtol=1e-12)
    assert np.count_nonzero(stiffness - np.diag(np.diag(stiffness))) == 0


@pytest.mark.exudyn
def test_pump_standstill_frequencies_match_linear_model(pump):
    """Undamped frequencies at rest of the whole pump rotor (AMBs as their position
    stiffness): rigid-body pairs, first bending, the four blade-row coupled pairs, the
    thrust-disk pair and the turbo rocking on its joint (18 modes, 55 Hz to 1.64 kHz). The multibody
    model (Timoshenko shaft and turbo as geometrically exact beams, blade groups as
    geometrically exact beams clamped at the turbo, bolted joint as a 6x6 spring) matches
    the linear model (multi-blade coordinates, K_Eb) within 0.5 % (measured -0.003 to
    +0.17 %: the blades' two-node elements are slightly stiff)."""
    from rotormbs.mbs.system import natural_frequencies_at_rest

    linear = rotormbs.modal(conservative(pump), 0.0, 24).natural_frequency_rad_s
    linear = linear[linear < 2 * np.pi * 1700.0]
    multibody = natural_frequencies_at_rest(pump)
    nearest = np.array([multibody[np.argmin(np.abs(multibody - w))] for w in linear])
    assert len(linear) == 18
    np.testing.assert_allclose(nearest, linear, rtol=5e-3)


def test_joint_ring_of_point_springs_has_the_bed_stiffness(pump):
    """The multibody joint's ring of point springs (each with its normal and shear
    stiffness at its point p_k) has, for small relative rigid motions u + theta x p, the
    6x6 stiffness sum_k B_k^T K_k B_k with B_k = [I, -skew(p_k)]: exactly the contact
    bed's (joint_connector_stiffness), cross terms zero."""
    import math

    from rotormbs.mbs.connectors import JOINT_POINTS, joint_connector_stiffness, joint_ring

    joint = pump.joints[0]
    radius, normal, shear = joint_ring(joint)
    stiffness = np.zeros((6, 6))
    for k in range(JOINT_POINTS):
        angle = math.pi / 4 + 2 * math.pi * k / JOINT_POINTS
        x, y = radius * math.cos(angle), radius * math.sin(angle)
        cross = np.array([[0.0, 0.0, -y], [0.0, 0.0, x], [y, -x, 0.0]])  # theta -> theta x p
        b = np.hstack([np.eye(3), cross])  # d = u + theta x p
        stiffness += b.T @ np.diag([shear, shear, normal]) @ b
    np.testing.assert_allclose(stiffness, joint_connector_stiffness(joint), rtol=1e-12,
                               atol=1e-9 * np.max(stiffness))


#: Linear modes (0-based, of the 18 below 1.7 kHz) whose 3-D bodies are not beams: the
#: thrust disk rocking on its 18 mm stub (1256 Hz) and the turbo rocking on its joint and
#: the shaft's neck (1638 Hz).
THRUST_DISK, TURBO_ROCKING = [14, 15], [16, 17]


@pytest.mark.exudyn
@pytest.mark.parametrize("shaft, turbo, divisions", [
    ("ffrf", "beam", 12), ("beam", "ffrf", 8), ("ffrf", "ffrf", 12)])
def test_pump_standstill_with_ffrf_bodies(pump, shaft, turbo, divisions):
    """The pump rotor with its shaft, its turbo or both as FFRF bodies (revolved Hex8
    meshes of 8 or 12 cells around, HCB-reduced; blades still geometrically exact beams,
    clamped to the FFRF turbo's blade-row interfaces; the bolted joint a ring of point
    springs between the bodies): the 18 undamped frequencies at rest against the linear
    model within 1 %, but for the pairs where the 3-D body is not a beam.

    - The thrust disk sits on an 18 mm stub (length 30 mm) that steps up to the 50 mm
      shaft; a 3-D body has the flexibility of that step's root, which beam theory (plane
      sections up to the step) lacks. The FFRF shaft puts the pair 1.5-3.5 % below the
      linear model, moving away from it under refinement (measured -2.25 % with 8 cells,
      -2.84 % with 12, -2.88 % with 16, -3.10 % with 16 and a three times finer axial
      mesh): a property of the model, not a discretisation error. Timoshenko vs Rayleigh
      beam theory move it by 0.4 % only, so beam theory itself cannot decide it.
    - With both bodies FFRF, the turbo rocking on its joint comes out within 2 % (measured
      +1.05 % with 12 and 16 cells: converged) for the same reason at the joint's planes.
    """
    from rotormbs.mbs.options import MultibodyOptions
    from rotormbs.mbs.system import natural_frequencies_at_rest

    linear = rotormbs.modal(conservative(pump), 0.0, 24).natural_frequency_rad_s
    linear = linear[linear < 2 * np.pi * 1700.0]
    multibody = natural_frequencies_at_rest(pump, MultibodyOptions(
        shaft=shaft, turbo=turbo, ffrf_circumferential_divisions=divisions))
    nearest = np.array([multibody[np.argmin(np.abs(multibody - w))] for w in linear])
    local = (THRUST_DISK if shaft == "ffrf" else []) + (
        TURBO_ROCKING if shaft == turbo == "ffrf" else [])
    beams = [k for k in range(len(linear)) if k not in local]
    assert len(linear) == 18
    np.testing.assert_allclose(nearest[beams], linear[beams], rtol=1e-2)
    if shaft == "ffrf":
        thrust = linear[THRUST_DISK[0]]
        below = multibody[(multibody > 0.965 * thrust) & (multibody < 0.985 * thrust)]
        assert len(below) == 2, below / thrust
    if shaft == turbo == "ffrf":
        np.testing.assert_allclose(nearest[TURBO_ROCKING], linear[TURBO_ROCKING], rtol=2e-2)


@pytest.mark.exudyn
@pytest.mark.slow
@pytest.mark.parametrize("shaft, turbo", [
    ("beam", "beam"), ("ffrf", "beam"), ("beam", "ffrf"), ("ffrf", "ffrf")])
def test_pump_unbalance_orbit_at_speed_with_every_formulation(pump, shaft, turbo):
    """The pump with its G 2.5 unbalance spinning at a constant 18,000 rpm from t = 0 (the
    blades started stretched), every combination of shaft and turbo formulation (FFRF on
    12 cells around), the run-ups' integrator settings in 80 us steps (0.15 rad per step):
    after 0.1 s (six decay times of the AMB modes) the orbit at the turbo flange has the
    linear steady unbalance response's semi-axes within 2 % (measured, x and y, on the
    default Lie-group beam nodes: beam/beam -0.17 / -0.20 % (spectral radius 0.9), FFRF
    shaft and beam turbo +0.78 / -0.02 %, beam shaft and FFRF turbo +0.11 / -0.54 %, FFRF
    shaft and turbo -0.24 / +1.66 % (0.5); on Euler-parameter nodes, all with 0.5, +0.03 /
    +0.47, +0.56 / +1.01, -0.60 / +0.04 and -0.01 / +1.54 %). With a spectral radius of
    0.9 in the same steps the FFRF turbo grew (+15 % with a beam shaft, 150 times with an
    FFRF shaft; Euler-parameter nodes): the step limit of :mod:`rotormbs.mbs.settings`."""
    from rotormbs.mbs.options import MultibodyOptions
    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup

    speed, duration, station = rotormbs.rpm_to_rad_s(18000.0), 0.1, 0.41
    profile = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed, ramp_time=1e-9)
    result = simulate_runup(pump, profile, duration, IntegratorSettings(step=8e-5),
                            stations=(station,), progress=False,
                            options=MultibodyOptions(shaft=shaft, turbo=turbo,
                                                     ffrf_circumferential_divisions=12))
    assert result.complete, result.message
    k = int(np.argmin(np.abs(result.stations - station)))
    tail = result.time > duration - 2 * 2 * np.pi / speed
    measured = [0.5 * np.ptp(v[tail, k]) for v in (result.x, result.y)]
    linear = rotormbs.unbalance_response(pump, [speed], station)
    np.testing.assert_allclose(measured, [abs(linear.x[0]), abs(linear.y[0])], rtol=2e-2)


@pytest.mark.exudyn
def test_pump_runup_records_blade_tips_and_amb_forces(tmp_path, pump):
    """A short pump run-up through the CLI writes a blade tip deflection per row (summary,
    NPZ and CSV) and both AMB forces."""
    from rotormbs.cli import main

    out = tmp_path / "pump"
    code = main(["runup", str(PUMP), "--profile", "ramp", "--to-rpm", "3000",
                 "--duration", "0.004", "--step", "5e-5", "--quiet",
                 "--out", str(out)])
    assert code == 0
    summary = json.loads((out / "runup.json").read_text())
    assert [p["blade_row"] for p in summary["blade_tip_peaks"]] == [
        row.name for row in pump.blade_rows]
    data = np.load(out / "runup.npz")
    assert data["blade_tip_deflection_m"].shape == (len(data["time_s"]), 4)
    header = (out / "runup.csv").read_text().splitlines()[0].split(",")
    assert "tip_blade row 1_m" in header
    assert data["bearing_force_x_N"].shape[1] == 2


@pytest.mark.exudyn
def test_blade_groups_add_no_unbalance(pump):
    """The pump without its unbalances, started at the rated 36,000 rpm: 32 blade beams
    (eight groups per row at exact angles, started in their centrifugally stretched state)
    and the coaxial turbo must not whirl by themselves. Over 200 steps (4.8 revolutions)
    the largest orbit stays below 1e-3 of the orbit the model's
    G 2.5 unbalance gives in steady state at that speed (linear model, 1e-6 m); measured
    2.2e-13 m."""
    import dataclasses

    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup

    speed = rotormbs.rpm_to_rad_s(36000.0)
    balanced = dataclasses.replace(pump, unbalances=())
    profile = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed, ramp_time=1e-9)
    result = simulate_runup(balanced, profile, 200 * 4e-5, IntegratorSettings(step=4e-5),
                            progress=False)
    assert result.complete
    k = int(np.argmin(np.abs(result.stations - 0.41)))
    steady = rotormbs.unbalance_response(pump, [speed], 0.41)
    reference = max(abs(steady.x[0]), abs(steady.y[0]))
    assert np.max(result.orbit_radius[:, k]) < 1e-3 * reference
    assert np.max(result.orbit_radius) < 1e-3 * reference


@pytest.mark.exudyn
@pytest.mark.slow
def test_bending_and_blade_row_modes_at_rated_speed_match_linear(pump):
    """Centrifugal stiffening of the blades at 36,000 rpm, two ways: the linear model's
    K_c matrix (multi-blade coordinates) and the geometrically exact blade beams' own
    nonlinear strain. Every linear mode between 106 Hz and 1.8 kHz (backward and forward
    bending, the blade-row modes, the joint rocking) against the poles identified from a
    kicked 0.03 s transient of the multibody model: within 1 % (measured 0.004-0.2 %).
    Without K_c the linear model's five lowest backward modes would lie at 448-697 Hz
    instead of 572-1073 Hz, so the check sees the stiffening."""
    import math

    from rotormbs.validate import high_mode_checks

    speed = rotormbs.rpm_to_rad_s(36000.0)
    checks, _ = high_mode_checks(pump, speed, 2 * math.pi * 106.0, 3 * speed)
    assert len(checks) == 9
    assert all(c.passed for c in checks), [c for c in checks if not c.passed]


def _bladeless_orbit(pump, rotation_per_step, spectral_radius, turbo="beam"):
    """Largest orbit (m) at the turbo flange of the pump without blade rows, on
    Euler-parameter beam nodes, spinning at a constant 36,000 rpm from t = 0 for 0.02 s,
    over the first half and over the last quarter, and its linear steady orbit."""
    import dataclasses

    from rotormbs.mbs.options import MultibodyOptions
    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup

    model = dataclasses.replace(pump, blade_rows=())
    speed, station = rotormbs.rpm_to_rad_s(36000.0), 0.41
    profile = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed, ramp_time=1e-9)
    result = simulate_runup(
        model, profile, 0.02, IntegratorSettings(step=rotation_per_step / speed,
                                                 spectral_radius=spectral_radius),
        stations=(station,), progress=False,
        options=MultibodyOptions(turbo=turbo, ffrf_circumferential_divisions=12,
                                 beam_nodes="euler"))
    k = int(np.argmin(np.abs(result.stations - station)))
    linear = rotormbs.unbalance_response(model, [speed], station).major_semi_axis[0]
    radius = result.orbit_radius[:, k]
    return (float(radius[result.time <= 0.01].max()), float(radius[result.time >= 0.015].max()),
            float(linear))


@pytest.mark.exudyn
def test_runup_spectral_radius_is_stable_at_twice_the_default_rotation_per_step(pump):
    """Why the run-ups on Euler-parameter beam nodes (journal-bearing rotors, or any rotor
    asked for them; the pump without blade rows here) integrate with a spectral radius of
    0.5 (:mod:`rotormbs.mbs.settings`):
    at 0.30 rad per step (its stated limit, about twice the default step's 0.157 rad) the
    start-up transient of the pump's orbit (10 times the linear steady orbit of 1.06e-6 m
    in the first 10 ms) decays (measured over the last 5 ms: 4.7e-6 m), while with 0.9 it
    diverges at 0.19 rad per step (measured 2e-2 m). Beam shaft and turbo, no blade rows,
    36,000 rpm; the FFRF turbo's measurements are in the slow test above."""
    from rotormbs.mbs.settings import RUNUP_SPECTRAL_RADIUS, largest_rotation_per_step

    limit = largest_rotation_per_step(RUNUP_SPECTRAL_RADIUS)
    assert limit == pytest.approx(0.30)
    early, late, linear = _bladeless_orbit(pump, limit, RUNUP_SPECTRAL_RADIUS)
    assert late < min(early, 10.0 * linear)
    _, unstable, _ = _bladeless_orbit(pump, 0.19, 0.9)
    assert unstable > 1e3 * linear
