"""The FFRF shaft of the multibody rotor (``build_multibody(..., shaft="ffrf")``) against
the linear beam model: standstill frequencies, mass distribution, steady unbalance orbit,
and the ``rotormbs runup --shaft`` option.

The references are the linear Timoshenko model (rotormbs.modal, rotormbs.unbalance_response),
an independent path that never touches Exudyn or the 3-D mesh.
"""

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

import rotormbs
from rotormbs.errors import AnalysisError
from rotormbs.model import Bearing
from rotormbs.plot_animation import animation_suffix
from rotormbs.profiles import SpeedProfile

pytestmark = pytest.mark.exudyn
MODELS = Path(__file__).resolve().parents[1] / "models"
#: The coarse mesh of the fast tests: N = 8 cells around, shaft length / 60 axially.
COARSE = {"ffrf_circumferential_divisions": 8, "ffrf_axial_element_size": 1.5 / 60}


def _ffrf_rotor(model, **options):
    from rotormbs.mbs.options import MultibodyOptions
    from rotormbs.mbs.system import build_multibody

    return build_multibody(model, options=MultibodyOptions(shaft="ffrf", **options))


def _standstill_rad_s(rotor):
    rotor.mbs.Assemble()
    values, _ = rotor.mbs.ComputeODE2Eigenvalues(computeComplexEigenvalues=False,
                                                 useAbsoluteValues=True)
    return np.sqrt(np.abs(values))


def _nearest(values, targets):
    return np.array([values[np.argmin(np.abs(values - t))] for t in targets])


@pytest.fixture(scope="module")
def friswell():
    return rotormbs.load_model(MODELS / "friswell_5_9_1.toml")


@pytest.fixture(scope="module")
def friswell_coarse(friswell):
    return _ffrf_rotor(friswell, **COARSE)


def test_standstill_frequencies_match_linear_model(friswell, friswell_coarse):
    """Friswell et al. (2010) Example 5.9.1 at rest, first three lateral pairs (86.7, 274.3,
    716.8 rad/s, the modes below the speeds of interest): FFRF rotor on the coarse mesh vs
    the linear Timoshenko model within 1 % (measured +0.66, +0.48, +0.50 %; from above, as
    a Ritz basis of a stiff Hex8 mesh should be)."""
    linear = rotormbs.modal(friswell, 0.0, 6).natural_frequency_rad_s
    ffrf = _nearest(_standstill_rad_s(friswell_coarse), linear)
    np.testing.assert_allclose(ffrf, linear, rtol=1e-2)
    assert np.all(ffrf > linear)


@pytest.mark.slow
def test_standstill_frequencies_converge_with_the_default_mesh(friswell):
    """The default mesh (N = 16, length / 120) brings the three pairs to +0.23, +0.19,
    +0.14 % (within 0.4 %), below the coarse mesh's errors: convergence, not tuning."""
    linear = rotormbs.modal(friswell, 0.0, 6).natural_frequency_rad_s
    fine = _nearest(_standstill_rad_s(_ffrf_rotor(friswell)), linear)
    coarse = _nearest(_standstill_rad_s(_ffrf_rotor(friswell, **COARSE)), linear)
    np.testing.assert_allclose(fine, linear, rtol=4e-3)
    assert np.all(np.abs(fine - linear) < np.abs(coarse - linear))


def test_mass_distribution_of_the_reduced_body(friswell, friswell_coarse):
    """The FFRF body (mesh + the disks' point masses) has the rotor's mass to round-off
    and its centre of mass on the axis to round-off (a mesh symmetric by construction:
    no spurious unbalance); its polar inertia exceeds the circular shaft's by the octagon's
    known excess 2.3e-3 of the shaft's share (solid.py), which carries 0.6 % of it here:
    within 1e-4 overall."""
    from rotormbs.mbs.bodies import rotor_mass, rotor_polar_inertia

    fem = friswell_coarse.bodies["shaft"].flexible.reduced.fem
    mass_matrix = fem.massMatrix
    positions = fem.nodes["Position"]
    n = len(positions)
    ones = [np.kron(np.ones(n), np.eye(3)[k]) for k in range(3)]
    total = ones[0] @ mass_matrix @ ones[0]
    centre = np.array([ones[k] @ mass_matrix @ positions.ravel() for k in range(3)]) / total
    assert total == pytest.approx(rotor_mass(friswell), rel=1e-12)
    assert np.all(np.abs(centre[:2]) < 1e-15 * friswell.length)
    # Isotropic nodal mass blocks: sum_ij m_ij (x_i x_j + y_i y_j) is the polar inertia.
    in_plane = positions.copy()
    in_plane[:, 2] = 0.0
    polar = in_plane.ravel() @ mass_matrix @ in_plane.ravel()
    assert polar == pytest.approx(rotor_polar_inertia(friswell), rel=1e-4)


def test_constant_speed_unbalance_matches_linear_response():
    """Jeffcott rotor with a damper at the disk (zeta about 5 %) spinning at a constant
    150 rad/s (0.84 of the first critical speed) from t = 0, default FFRF mesh: after the
    start transient the orbit at the disk equals the linear steady unbalance response
    within 2 % (the issue's target; measured -1.3 % in x, -1.4 % in y, the amplitude
    magnifying the +0.26 % standstill frequency error by 2 / (1 - r^2) = 6.7)."""
    from rotormbs.mbs.options import MultibodyOptions
    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup

    model = rotormbs.load_model(MODELS / "jeffcott.toml")
    damped = dataclasses.replace(
        model, bearings=model.bearings + (Bearing(position=0.3, cxx=200.0, cyy=200.0),))
    speed = 150.0
    profile = SpeedProfile(kind="ramp", final_speed=speed, ramp_time=1e-6, start_speed=speed)
    result = simulate_runup(damped, profile, 0.6, IntegratorSettings(step=3e-4),
                            options=MultibodyOptions(shaft="ffrf"), progress=False)
    assert result.complete and result.shaft == "ffrf"
    k = int(np.argmin(np.abs(result.stations - 0.3)))
    tail = result.time > 0.6 - 2 * 2 * np.pi / speed
    x_amp = 0.5 * (result.x[tail, k].max() - result.x[tail, k].min())
    y_amp = 0.5 * (result.y[tail, k].max() - result.y[tail, k].min())
    linear = rotormbs.unbalance_response(damped, [speed], 0.3)
    assert x_amp == pytest.approx(abs(linear.x[0]), rel=0.02)
    assert y_amp == pytest.approx(abs(linear.y[0]), rel=0.02)
    assert result.speed[-1] == pytest.approx(speed, rel=1e-3)


def test_runup_cli_with_ffrf_shaft(tmp_path):
    """``rotormbs runup --shaft ffrf`` writes every output; the summary and the replay
    script name the formulation, so the replay rebuilds the same system. Without beams the
    rotor has no Lie-group node, so modified Newton keeps its Jacobian over steps (the
    FFRF Jacobian is the expensive one) instead of the beam rotors' one every step."""
    from rotormbs.cli import main

    out = tmp_path / "run"
    code = main(["runup", str(MODELS / "jeffcott.toml"), "--shaft", "ffrf", "--profile",
                 "smooth", "--to-rpm", "600", "--duration", "0.1", "--quiet", "--out", str(out)])
    assert code == 0
    for name in ("runup.npz", "runup.csv", "runup.json", "amplitude_vs_speed.png",
                 "waterfall.png", "replay.py", "solution.sol", f"animation{animation_suffix()}"):
        assert (out / name).stat().st_size > 0, name
    summary = json.loads((out / "runup.json").read_text())
    assert summary["complete"] is True and summary["shaft"] == "ffrf"
    assert summary["jacobians_per_step"] < 0.5
    replay = " ".join((out / "replay.py").read_text().split())
    assert "MultibodyOptions(shaft='ffrf', turbo='beam', beam_nodes='lie_group')" in replay
    data = np.load(out / "runup.npz")
    assert data["x_m"].shape == (len(data["time_s"]), len(data["station_z_m"]))


def test_unknown_shaft_formulation_is_a_clear_error():
    from rotormbs.mbs.options import MultibodyOptions

    with pytest.raises(AnalysisError) as info:
        MultibodyOptions(shaft="solid")
    assert str(info.value) == ("multibody options: shaft must be one of ffrf, beam, got "
                               "'solid'")
