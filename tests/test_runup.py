"""Multibody (Exudyn) rotor: standstill frequencies and steady unbalance response against
the linear model, run-up outputs, interruption, bad input."""

import dataclasses
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import rotormbs
from rotormbs.model import Bearing
from rotormbs.plot_animation import animation_suffix
from rotormbs.profiles import SpeedProfile

pytestmark = pytest.mark.exudyn
MODELS = Path(__file__).resolve().parents[1] / "models"


def _standstill_frequencies(model, subdivisions):
    from rotormbs.mbs.options import MultibodyOptions
    from rotormbs.mbs.system import natural_frequencies_at_rest

    return natural_frequencies_at_rest(model, MultibodyOptions(beam_subdivisions=subdivisions))


def _nearest(values, targets):
    return np.array([values[np.argmin(np.abs(values - t))] for t in targets])


def test_standstill_frequencies_match_linear_model():
    """Geometrically exact beams (4 per linear element) vs the linear Timoshenko model,
    Friswell 5.9.1 at rest, first three lateral pairs: within 0.5 % (measured 0.06-0.15 %);
    refining to 8 per element brings them within 0.05 % (convergence, not tuning)."""
    model = rotormbs.load_model(MODELS / "friswell_5_9_1.toml")
    linear = rotormbs.modal(model, 0.0, 6).natural_frequency_rad_s
    coarse = _nearest(_standstill_frequencies(model, 4), linear)
    fine = _nearest(_standstill_frequencies(model, 8), linear)
    np.testing.assert_allclose(coarse, linear, rtol=5e-3)
    np.testing.assert_allclose(fine, linear, rtol=5e-4)
    assert np.all(np.abs(fine - linear) <= np.abs(coarse - linear) + 1e-9)


def test_constant_speed_unbalance_matches_linear_response():
    """Jeffcott rotor with a damper at the disk (zeta about 5 %) spinning at a constant
    150 rad/s from t = 0: after the start transient decays, the orbit at the disk equals
    the linear steady unbalance response within 2 % (the issue's target)."""
    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup

    model = rotormbs.load_model(MODELS / "jeffcott.toml")
    damped = dataclasses.replace(
        model, bearings=model.bearings + (Bearing(position=0.3, cxx=200.0, cyy=200.0),))
    speed = 150.0
    profile = SpeedProfile(kind="ramp", final_speed=speed, ramp_time=1e-6, start_speed=speed)
    result = simulate_runup(damped, profile, 0.6, IntegratorSettings(step=3e-4),
                            progress=False)
    assert result.complete
    k = int(np.argmin(np.abs(result.stations - 0.3)))
    tail = result.time > 0.6 - 2 * 2 * np.pi / speed
    x_amp = 0.5 * (result.x[tail, k].max() - result.x[tail, k].min())
    y_amp = 0.5 * (result.y[tail, k].max() - result.y[tail, k].min())
    linear = rotormbs.unbalance_response(damped, [speed], 0.3)
    assert x_amp == pytest.approx(abs(linear.x[0]), rel=0.02)
    assert y_amp == pytest.approx(abs(linear.y[0]), rel=0.02)


def test_runup_cli_writes_every_output(tmp_path):
    from rotormbs.cli import main

    out = tmp_path / "run"
    code = main(["runup", str(MODELS / "jeffcott.toml"), "--profile", "smooth", "--to-rpm",
                 "600", "--duration", "0.3", "--quiet", "--out", str(out)])
    assert code == 0
    for name in ("runup.npz", "runup.csv", "runup.json", "amplitude_vs_speed.png",
                 "waterfall.png", "order_tracking.png", "replay.py", "solution.sol",
                 f"animation{animation_suffix()}", "runup.pvd", "vtk/runup_00000.vtp"):
        assert (out / name).stat().st_size > 0, name
    summary = json.loads((out / "runup.json").read_text())
    assert summary["complete"] is True and summary["steps"] > 0
    data = np.load(out / "runup.npz")
    assert data["x_m"].shape == (len(data["time_s"]), len(data["station_z_m"]))
    assert data["node_x_m"].shape[1] == len(data["node_z_m"]) > 2
    assert str(data["model_path"]) == str((MODELS / "jeffcott.toml").resolve())
    # The smooth law reaches its final speed at the end of the ramp.
    assert data["speed_rad_s"][-1] == pytest.approx(rotormbs.rpm_to_rad_s(600.0), rel=1e-2)
    assert not list(out.glob(".*"))  # no temporary files left
    # the solution file (positions only) loads as the replay script loads it
    import exudyn.utilities as ut

    solution = ut.LoadSolutionFile(str(out / "solution.sol"), safeMode=True, verbose=False)
    assert solution["data"].shape[0] > 100
    assert solution["data"][-1, 0] == pytest.approx(0.3, abs=1e-3)
    exported = solution["columnsExported"]  # ODE2, velocities, accelerations, ...
    assert exported[0] > 0 and exported[1] == exported[2] == 0


def test_interrupted_run_leaves_complete_files(tmp_path):
    """Ctrl-C during a run: exit code 1, a clear message, and every file complete for the
    time computed (runup.json says so)."""
    out = tmp_path / "run"
    process = subprocess.Popen(
        [sys.executable, "-m", "rotormbs", "runup", str(MODELS / "jeffcott.toml"),
         "--to-rpm", "3000", "--duration", "200", "--force", "--quiet", "--out", str(out)],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.time() + 60
    while not (out / ".").exists() or not list(out.glob(".solution.*")):
        if time.time() > deadline or process.poll() is not None:
            break
        time.sleep(0.2)
    time.sleep(3.0)
    process.send_signal(signal.SIGINT)
    stdout, stderr = process.communicate(timeout=120)
    assert process.returncode == 1, stderr
    assert "interrupted by the user" in stderr
    assert stderr.count("\n") == 1
    summary = json.loads((out / "runup.json").read_text())
    assert summary["complete"] is False and 0 < summary["end_time_s"] < 200
    assert np.load(out / "runup.npz")["time_s"][-1] == pytest.approx(summary["end_time_s"])
    assert (out / "solution.sol").exists() and not list(out.glob(".*"))
    # Ctrl-C asks to stop: the slow animation and ParaView series are left out
    assert not list(out.glob("animation.*")) and not (out / "runup.pvd").exists()


def coarse_ffrf(model):
    """FFRF options of the fast tests: N = 8 cells around, length / 40 axially."""
    from rotormbs.mbs.options import MultibodyOptions

    return MultibodyOptions(shaft="ffrf", ffrf_circumferential_divisions=8,
                            ffrf_axial_element_size=model.length / 40)


def formulation_options(shaft, model):
    """Multibody options of a test run with the ``shaft`` formulation."""
    return coarse_ffrf(model) if shaft == "ffrf" else None


def orbit_vs_linear(model, speed, station, duration, step, options=None):
    """Steady orbit semi-axes (x, y) at a constant speed, multibody and linear (m)."""
    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup

    profile = SpeedProfile(kind="ramp", final_speed=speed, ramp_time=1e-6, start_speed=speed)
    result = simulate_runup(model, profile, duration, IntegratorSettings(step=step),
                            stations=(station,), progress=False, options=options)
    assert result.complete
    k = int(np.argmin(np.abs(result.stations - station)))
    tail = result.time > duration - 2 * 2 * np.pi / speed
    measured = [0.5 * (v[tail, k].max() - v[tail, k].min()) for v in (result.x, result.y)]
    linear = rotormbs.unbalance_response(model, [speed], station)
    return np.array(measured), np.array([abs(linear.x[0]), abs(linear.y[0])])


def test_cross_coupled_bearing_matches_linear_response():
    """Jeffcott rotor, damped at the disk, on orthotropic bearings (kyy = 3 kxx) with
    cross-coupled stiffness kxy = -kyx = 0.5 kxx (fluid-film-like) and cross damping,
    stable at 150 rad/s (checked): the multibody orbit at that constant speed equals the
    linear steady response within 0.5 % (measured 0.05 %). The orbit is elliptic, and the
    transposed cross terms would give orbits 3-4 % smaller, so the sign convention of the
    off-diagonal terms is tested."""
    model = rotormbs.load_model(MODELS / "jeffcott.toml")
    bearings = tuple(dataclasses.replace(b, kyy=3.0 * b.kxx, kxy=0.5 * b.kxx,
                                         kyx=-0.5 * b.kxx, cxy=300.0, cyx=-100.0)
                     for b in model.bearings)
    coupled = dataclasses.replace(model, bearings=bearings + (
        Bearing(position=0.3, cxx=400.0, cyy=400.0),))
    assert np.all(rotormbs.modal(coupled, 150.0, 6).damping_ratio > 0)
    measured, linear = orbit_vs_linear(coupled, 150.0, 0.3, 0.6, 3e-4)
    transposed = rotormbs.unbalance_response(dataclasses.replace(coupled, bearings=tuple(
        dataclasses.replace(b, kxy=b.kyx, kyx=b.kxy, cxy=b.cyx, cyx=b.cxy)
        for b in coupled.bearings)), [150.0], 0.3)
    assert abs(linear[0] / linear[1] - 1) > 0.05  # elliptic: x and y differ
    assert abs(transposed.x[0]) / linear[0] < 0.98
    np.testing.assert_allclose(measured, linear, rtol=5e-3)


def short_rotor_on_cross_coupled_bearings():
    """A short, thick steel rotor (0.2 m x 80 mm, first bending far above its rigid-body
    modes at 757 and 1206-1236 rad/s) on two orthotropic, cross-coupled, damped bearings,
    unbalanced off mid-span so that both rigid-body modes respond."""
    from rotormbs.model import RotorModel, ShaftSection, Unbalance

    steel = rotormbs.load_model(MODELS / "amb_rotor.toml").shaft[0].material
    k = 2e6
    bearings = tuple(Bearing(position=z, kxx=k, kyy=3 * k, kxy=0.5 * k, kyx=-0.5 * k,
                             cxx=800.0, cyy=800.0, cxy=300.0, cyx=-100.0) for z in (0.0, 0.2))
    return RotorModel(name="short rotor", materials=(steel,), bearings=bearings,
                      shaft=(ShaftSection(length=0.2, outer_diameter=0.08, material=steel,
                                          elements=4),),
                      unbalances=(Unbalance(position=0.05, mass_eccentricity=2e-4),))


@pytest.mark.parametrize("shaft", ["beam", "ffrf"])
def test_cross_coupled_bearings_on_both_shaft_formulations(shaft):
    """The cross-coupled bearing connector on either shaft body: the short rotor at a
    constant 500 rad/s (between its rigid-body modes, all damped) has the linear steady
    orbit within 0.5 % (measured 0.09 % beam, 0.10 % coarse FFRF). Transposing the cross
    terms would shrink the y orbit by 22 %, so their sign convention is seen."""
    model = short_rotor_on_cross_coupled_bearings()
    assert np.all(rotormbs.modal(model, 500.0, 4).damping_ratio > 0)
    transposed = dataclasses.replace(model, bearings=tuple(
        dataclasses.replace(b, kxy=b.kyx, kyx=b.kxy, cxy=b.cyx, cyx=b.cxy)
        for b in model.bearings))
    measured, linear = orbit_vs_linear(model, 500.0, 0.05, 0.3, 1e-4,
                                       formulation_options(shaft, model))
    assert abs(rotormbs.unbalance_response(transposed, [500.0], 0.05).y[0]) < 0.8 * linear[1]
    np.testing.assert_allclose(measured, linear, rtol=5e-3)


@pytest.mark.parametrize("shaft, tolerance", [("beam", 5e-3), ("ffrf", 2e-2)])
def test_amb_derivative_filter_matches_linear_response(shaft, tolerance):
    """AMB rotor with PD control whose derivative rolls off at tau = 0.1 ms (a Maxwell
    branch in the multibody model, the filter state in the linear one), unbalance at the
    impeller, constant 400 rad/s: orbit within 0.5 % of the linear steady response with
    the beam shaft (measured 0.08 / 0.14 %), 2 % with the coarse FFRF shaft."""
    from rotormbs.model import Unbalance

    model = rotormbs.load_model(MODELS / "amb_rotor.toml")
    unbalanced = dataclasses.replace(model, unbalances=(
        Unbalance(position=0.35, mass_eccentricity=1e-4),))
    measured, linear = orbit_vs_linear(unbalanced, 400.0, 0.35, 0.3, 2e-4,
                                       formulation_options(shaft, unbalanced))
    np.testing.assert_allclose(measured, linear, rtol=tolerance)


@pytest.mark.parametrize("args, message", [
    (["--duration", "-1", "--to-rpm", "100"],
     "rotormbs runup: error: --duration: expected a positive number, got '-1'\n"),
    (["--duration", "1"],
     "rotormbs runup: error: --to-rpm: the ramp profile needs a final speed\n"),
    (["--duration", "1", "--profile", "table"],
     "rotormbs runup: error: --table: a table profile needs --table FILE (time_s, "
     "speed_rpm)\n"),
    (["--duration", "1", "--to-rpm", "100", "--station", "abc"],
     "rotormbs runup: error: --station: expected a shaft position in m (e.g. 0.5), got "
     "'abc'\n"),
    (["--duration", "1", "--to-rpm", "100", "--station", "0.2", "--station", "turbo@0.3"],
     "rotormbs runup: error: --station: expected a shaft position in m (e.g. 0.5), got "
     "'turbo@0.3'\n"),
    (["--duration", "1", "--to-rpm", "100", "--step", "0"],
     "rotormbs runup: error: --step: expected a positive number, got '0'\n"),
])
def test_runup_bad_arguments(tmp_path, capsys, args, message):
    from rotormbs.cli import main

    code = main(["runup", str(MODELS / "jeffcott.toml"), "--out", str(tmp_path)] + args)
    assert code == 2
    assert capsys.readouterr().err == message


def test_runup_shaft_option_lists_the_formulations(tmp_path, capsys):
    """``--shaft`` takes the two shaft formulations of the multibody model (runs with
    ``--shaft ffrf`` are in tests/test_mbs_ffrf.py; the runs above use the default beam)."""
    from rotormbs.cli import main

    with pytest.raises(SystemExit) as info:  # argparse's own choice check
        main(["runup", str(MODELS / "jeffcott.toml"), "--out", str(tmp_path), "--duration",
              "1", "--to-rpm", "100", "--shaft", "solid"])
    assert info.value.code == 2
    assert capsys.readouterr().err == (
        "rotormbs runup: error: argument --shaft: invalid choice: 'solid' (choose from "
        "'ffrf', 'beam')\n")


def test_torque_drive_lags_a_ramp_by_acceleration_over_bandwidth():
    """Motor torque from a proportional speed controller, T = J_p 2 pi f_c (W_ref - W):
    on a ramp of acceleration a the rigid spin lags by a / (2 pi f_c) once the start
    transient (time constant 1 / (2 pi f_c)) has died out; measured lag within 5 %."""
    from rotormbs.mbs.options import MultibodyOptions
    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup

    model = rotormbs.load_model(MODELS / "jeffcott.toml")
    acceleration, bandwidth = 100.0, 5.0
    profile = SpeedProfile(kind="ramp", final_speed=acceleration * 1.0, ramp_time=1.0)
    result = simulate_runup(model, profile, 0.8, IntegratorSettings(step=5e-4),
                            progress=False,
                            options=MultibodyOptions(drive="torque", shaft="beam",
                                                     speed_controller_bandwidth_hz=bandwidth))
    late = result.time > 0.4
    lag = np.mean([profile.speed(t) for t in result.time[late]] - result.speed[late])
    assert lag == pytest.approx(acceleration / (2 * np.pi * bandwidth), rel=0.05)


def levitated_rigid_rotor(limit):
    """A short, thick steel shaft (first bending far above the AMB modes) on two equal
    filtered AMBs at its ends with a saturation limit, unbalanced at mid-span: in the
    cylindrical mode it is a point mass on twice one bearing's law."""
    from rotormbs.model import MagneticBearingLaw, RotorModel, ShaftSection, Unbalance

    amb = rotormbs.load_model(MODELS / "amb_rotor.toml")
    law = amb.bearings[0].amb
    law = MagneticBearingLaw(gap=law.gap, bias_current=law.bias_current,
                             pole_area=law.pole_area, turns=law.turns, kp=law.kp, kd=law.kd,
                             pole_angle_deg=law.pole_angle_deg,
                             derivative_filter_time_constant=law.derivative_filter_time_constant,
                             saturation_current=limit)
    steel = amb.shaft[0].material
    shaft = (ShaftSection(length=0.2, outer_diameter=0.08, material=steel, elements=4),)
    return RotorModel(name="levitated", shaft=shaft, materials=(steel,),
                      bearings=(Bearing(position=0.0, type="amb", amb=law),
                                Bearing(position=0.2, type="amb", amb=law)),
                      unbalances=(Unbalance(position=0.1, mass_eccentricity=2e-4),))


def point_mass_orbit(model, speed, times):
    """x(t) of the point-mass equivalent of :func:`_levitated_rigid_rotor` (scipy LSODA)."""
    from scipy.integrate import solve_ivp

    law, section = model.bearings[0].amb, model.shaft[0]
    unbalance = model.unbalances[0]
    mass = (section.material.rho * section.area * section.length
            + unbalance.mass_eccentricity / (section.outer_diameter / 2))
    tau, limit = law.derivative_filter_time_constant, law.saturation_current

    def bearings(x, u):
        current = law.kp * x + law.kd * (x - u) / tau
        return 2.0 * (-law.position_stiffness * x
                      - law.current_gain * min(max(current, -limit), limit))

    def rhs(t, s):
        x, y, vx, vy, ux, uy = s
        push = unbalance.mass_eccentricity * speed**2
        return [vx, vy, (bearings(x, ux) + push * np.cos(speed * t)) / mass,
                (bearings(y, uy) + push * np.sin(speed * t)) / mass,
                (x - ux) / tau, (y - uy) / tau]

    solution = solve_ivp(rhs, (0.0, times[-1]), [0.0] * 6, t_eval=times, method="LSODA",
                         rtol=1e-10, atol=1e-14, max_step=1e-5)
    return solution.y[0]


@pytest.mark.parametrize("shaft, same_law", [("beam", 1e-6), ("ffrf", 1e-5)])
def test_amb_current_saturation_matches_point_mass_reference(shaft, same_law):
    """Current saturation: a levitated rigid rotor at its cylindrical resonance
    (388 rad/s), whose unsaturated current command peaks at 0.72 A, limited to 0.6 A.
    The multibody x(t) at a bearing over 0.08 s matches an independent point-mass
    integration of the same law (scipy LSODA, tolerance 1e-10) within 2 % rms of the
    peak (measured 0.65 %; the kink of the saturation makes the error first order in the
    step: 12 / 10.6 / 5.2 % for 2000 / 4000 / 8000 steps at a 0.5 A limit), five times
    closer than the unsaturated response is. With a limit far above the current the law
    equals the Maxwell-branch implementation to 1e-6 of the peak with the beam shaft; with
    the FFRF shaft (coarse mesh: the rotor is rigid in these modes) to 1e-5 (measured
    4e-6 at Newton's default tolerance, 1.7e-6 at 1e-8 and 1e-10: the law's point joined
    to the body by a constraint is not the Maxwell branch's direct attachment)."""
    from rotormbs.mbs.runup import IntegratorSettings, simulate_runup

    speed, duration = 388.0, 0.08
    times = np.linspace(0.0, duration, 2001)
    profile = SpeedProfile(kind="ramp", final_speed=speed, ramp_time=1e-6, start_speed=speed)
    runs = {}
    for limit in (0.6, None):
        model = levitated_rigid_rotor(limit)
        result = simulate_runup(model, profile, duration,
                                IntegratorSettings(step=duration / 2000), progress=False,
                                options=formulation_options(shaft, model))
        assert result.complete
        k = int(np.argmin(np.abs(result.stations)))
        runs[limit] = np.interp(times, result.time, result.x[:, k])
    reference = point_mass_orbit(levitated_rigid_rotor(0.6), speed, times)
    linear = point_mass_orbit(levitated_rigid_rotor(1e3), speed, times)
    scale = np.max(np.abs(reference))
    error = np.sqrt(np.mean((runs[0.6] - reference) ** 2)) / scale
    effect = np.sqrt(np.mean((linear - reference) ** 2)) / scale
    assert error < 0.02
    assert effect > 5 * error
    assert np.sqrt(np.mean((runs[None] - linear) ** 2)) / scale < 0.02
    high = simulate_runup(levitated_rigid_rotor(1e3), profile, duration,
                          IntegratorSettings(step=duration / 2000), progress=False,
                          options=formulation_options(shaft, model))
    k = int(np.argmin(np.abs(high.stations)))
    np.testing.assert_allclose(np.interp(times, high.time, high.x[:, k]), runs[None],
                               rtol=0, atol=same_law * scale)
