"""API report (rotormbs.report): amplification factor, separation margins, unbalance and
Wachel formulas, critical speed map limits, level-1 stability; the ``report`` command.

Sources: API Standard 617, 8th ed. (2014) and API RP 684, 2nd ed. (2005), in the forms
stated in rotormbs/report/api684.py (the standards' clauses were not checked); Jeffcott
(1919) for the single-mode rotor. Every physics check is held against an independent
path: a closed form, a unit conversion, or another analysis of the package.
"""

import json
import math
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import brentq

import rotormbs
from rotormbs.cli import main
from rotormbs.errors import ModelError
from rotormbs.linear.elements import shear_coefficient
from rotormbs.model import Bearing, Disk, Material, RotorModel, ShaftSection, Unbalance
from rotormbs.model.stability import StabilityInputs, Stage, stability_from_dict
from rotormbs.report import api684
from rotormbs.report.stability import level1_sweep
from rotormbs.report.ucs import critical_speed_map
from rotormbs.report.unbalance import check_peak, journal_static_loads_kg, unbalance_cases

MODELS = Path(__file__).resolve().parents[1] / "models"
FRISWELL_DAMPED = MODELS / "friswell_runup.toml"
STEEL = Material(name="steel", E=211e9, G=81.2e9, rho=7810.0)


def jeffcott(damping_ratio):
    """Mid-span disk (10 kg) on a nearly massless pinned-pinned shaft, a viscous damper at
    the disk: one mode per plane, k = 1/(L^3/48EI + L/(4 kappa G A))."""
    light = Material(name="light steel", E=211e9, G=81.2e9, rho=7810.0 * 1e-6)
    length, mass = 0.8, 10.0
    section = ShaftSection(length=length, outer_diameter=0.02, material=light, elements=2)
    k = 1.0 / (length**3 / (48 * light.E * section.second_moment)
               + length / (4 * shear_coefficient(section) * light.G * section.area))
    c = 2 * damping_ratio * math.sqrt(k * mass)
    model = RotorModel(
        name="Jeffcott", shaft=(section,),
        disks=(Disk(position=0.4, mass=mass, Ip=0.0, Id=0.0),),
        bearings=(Bearing(position=0.0, type="rigid"), Bearing(position=length, type="rigid"),
                  Bearing(position=0.4, cxx=c, cyy=c)))
    return model, k, mass, c


def closed_form_af(zeta):
    """AF of |r| = s^2 / sqrt((1 - s^2)^2 + (2 zeta s)^2) with the 0.707 points, by root
    finding on the closed form."""
    def curve(s):
        return s**2 / math.sqrt((1 - s**2) ** 2 + (2 * zeta * s) ** 2)
    peak_s = 1 / math.sqrt(1 - 2 * zeta**2)
    level = 0.707 * curve(peak_s)
    lower = brentq(lambda s: curve(s) - level, 0.5, peak_s)
    upper = brentq(lambda s: curve(s) - level, peak_s, 2.0)
    return peak_s / (upper - lower)


# ------------------------------------------------------------- amplification factor
def test_jeffcott_amplification_factor_is_one_over_two_zeta():
    """Single-mode Jeffcott rotor, zeta = 0.01 (from the eigenvalues): the report's AF at
    the disk equals the closed-form curve's half-power AF to 1e-8 (measured 2e-11: the peak
    and the 0.707 points are found on the continuous response, so the 400-point grid does
    not limit it) and 1/(2 zeta) to 1e-3: the 0.707 threshold (not 1/sqrt 2) widens the
    band by 3e-4 and the s^2 forcing adds 4 zeta^2; the closed form gives
    AF 2 zeta - 1 = -7.0e-4."""
    model, k, mass, _ = jeffcott(0.01)
    zeta = float(rotormbs.modal(model, 0.0, n_modes=1).damping_ratio[0])
    assert zeta == pytest.approx(0.01, rel=1e-4)
    critical_rpm = rotormbs.rad_s_to_rpm(math.sqrt(k / mass))
    cases = unbalance_cases(model, (0.5 * critical_rpm, 0.6 * critical_rpm), n_modes=1,
                            probes=[0.4], max_rpm=2 * critical_rpm)
    (case,) = cases
    assert [u.position for u in case.unbalances] == [0.4]
    (check,) = case.stations[0].peaks
    af = check.peak.amplification_factor
    assert af == pytest.approx(closed_form_af(zeta), rel=1e-8)
    assert af == pytest.approx(1 / (2 * zeta), rel=1e-3)


def test_resonance_peaks_on_a_coarse_grid_match_the_closed_form():
    """The peak finder on the Jeffcott closed form: a 40-point grid gives the same AF as
    root finding on the curve itself (1e-8)."""
    zeta = 0.03

    def curve(s):
        return s**2 / np.sqrt((1 - s**2) ** 2 + (2 * zeta * s) ** 2)

    (peak,) = api684.resonance_peaks(curve, np.linspace(0.05, 2.0, 40))
    assert peak.amplification_factor == pytest.approx(closed_form_af(zeta), rel=1e-8)


# ------------------------------------------------------------- separation margins
def test_separation_margin_at_its_kinks():
    """min(16, 17(1 - 1/(AF - 1.5))) below, min(26, 10 + 17(1 - 1/(AF - 1.5))) above, none
    for AF < 2.5: zero just below 2.5, (0, 10) at 2.5, the caps reached at AF = 18.5."""
    assert api684.required_separation_margin(2.5 - 1e-9) == (0.0, 0.0)
    below, above = api684.required_separation_margin(2.5)
    assert below == pytest.approx(0.0, abs=1e-12)
    assert above == pytest.approx(10.0)
    assert api684.required_separation_margin(3.55) == pytest.approx(
        (17 * (1 - 1 / 2.05), 10 + 17 * (1 - 1 / 2.05)))
    assert api684.required_separation_margin(18.5) == pytest.approx((16.0, 26.0))
    assert api684.required_separation_margin(18.5 - 1e-6)[0] < 16.0
    assert api684.required_separation_margin(1e6) == (16.0, 26.0)


def test_peak_verdicts_against_the_operating_range():
    """A critical inside the range with AF >= 2.5 fails; with AF < 2.5 it needs no margin;
    below and above the range the actual margin is taken from the nearer edge."""
    def peak(speed, af):
        return api684.ResonancePeak(speed, 1.0, speed * (1 - 0.5 / af), speed * (1 + 0.5 / af))

    assert check_peak(peak(3500, 10), 3000, 4000).verdict == "fail"
    assert check_peak(peak(3500, 2.0), 3000, 4000).verdict == "pass"
    below = check_peak(peak(2500, 10), 3000, 4000)
    assert below.actual_margin_percent == pytest.approx(100 * 500 / 3000)
    assert below.verdict == "pass"  # 16.7 % >= 15.0 %
    above = check_peak(peak(4800, 10), 3000, 4000)
    assert above.actual_margin_percent == pytest.approx(20.0)
    assert above.verdict == "fail"  # 20 % < 25 %
    missing = api684.ResonancePeak(3500, 1.0, None, 3600)
    assert check_peak(missing, 3000, 4000).verdict == "undetermined"


# ------------------------------------------------------------- unbalance, limits, Wachel
def test_test_unbalance_si_form_is_the_us_form():
    """6350 W/N g mm (W kg) is 4 W/N oz in (W lb): 4 x 28.349523 g x 25.4 mm / 0.45359237 kg
    = 6350.0 (0.01 %)."""
    us_to_si = 4 * 28.349523125 * 25.4 / 0.45359237
    assert us_to_si == pytest.approx(api684.UNBALANCE_CONSTANT_G_MM_RPM_PER_KG, rel=1e-4)
    assert api684.standard_unbalance_kg_m(100.0, 5000.0) == pytest.approx(127e-6)


def test_vibration_limit_and_its_cap():
    assert api684.vibration_limit_um_pp(12000) == pytest.approx(25.4)
    assert api684.vibration_limit_um_pp(48000) == pytest.approx(12.7)
    assert api684.vibration_limit_um_pp(3000) == 25.4


def test_wachel_si_form_equals_the_us_form():
    """q_A = B C P (rho_d/rho_s)/(D H N): base SI (C = 60/2 pi, W, m, rpm, N/m) against
    the US form (C = 63, hp, in, rpm, klbf/in) converted; 63 rounds 63.025 (4e-4)."""
    power, diameter, height, speed, ratio = 2.5e6, 0.45, 0.025, 9000.0, 1.4
    si = api684.stage_cross_coupling_n_m("compressor", power, diameter, height, speed, ratio)
    horsepower = power / 745.69987
    us_klbf_in = 63.0 * horsepower * 3.0 * ratio / ((diameter / 0.0254) * (height / 0.0254)
                                                   * speed)
    assert si == pytest.approx(us_klbf_in * 4448.2216 / 0.0254, rel=5e-4)
    # the torque reading: q = B T (rho_d/rho_s)/(D H), T = P/Omega
    torque = power / rotormbs.rpm_to_rad_s(speed)
    assert si == pytest.approx(3.0 * torque * ratio / (diameter * height), rel=1e-12)


def test_journal_loads_by_statics():
    """Friswell 5.9.1: shaft rho A L plus the two disks (hollow cylinders), split by the
    lever rule about the centre of mass (1e-9)."""
    model = rotormbs.load_model(FRISWELL_DAMPED)
    shaft = 7810 * math.pi / 4 * 0.05**2 * 1.5
    disks = [7810 * math.pi / 4 * (d**2 - 0.05**2) * 0.07 for d in (0.28, 0.35)]
    total = shaft + sum(disks)
    centre = (shaft * 0.75 + disks[0] * 0.5 + disks[1] * 1.0) / total
    journals, loads = journal_static_loads_kg(model)
    assert journals == (0.0, 1.5)
    np.testing.assert_allclose(loads, [total * (1.5 - centre) / 1.5, total * centre / 1.5],
                               rtol=1e-9)


def test_second_mode_test_unbalance_is_out_of_phase():
    """Friswell with damped bearings: the first mode's unbalance is one plane with the sum
    of the journal loads, the second mode's two planes 180 deg apart, each with its
    nearest journal's load."""
    model = rotormbs.load_model(FRISWELL_DAMPED)
    first, second = unbalance_cases(model, (1200.0, 1800.0), n_modes=2, n_speeds=150)
    _, loads = journal_static_loads_kg(model)
    assert len(first.unbalances) == 1
    assert first.static_loads_kg == pytest.approx((sum(loads),))
    assert [u.phase_deg for u in second.unbalances] in ([0.0, 180.0], [180.0, 0.0])
    assert second.static_loads_kg == pytest.approx(loads)


# ------------------------------------------------------------- critical speed map
def uniform_shaft(elements=20, length=1.0, diameter=0.02):
    section = ShaftSection(length=length, outer_diameter=diameter, material=STEEL,
                           elements=elements)
    return RotorModel(name="uniform shaft", shaft=(section,),
                      bearings=(Bearing(position=0.0, kxx=1e6, kyy=1e6),
                                Bearing(position=length, kxx=1e6, kyy=1e6))), section


def test_critical_speed_map_stiff_limit_is_pinned_pinned():
    """Supports of 1e13 N/m: the map's first two critical speeds equal the same shaft on
    rigid (pinned) supports (1e-6) and the Euler-Bernoulli (n pi/L)^2 sqrt(EI/rho A)
    within 3e-3 (shear and rotary inertia at L/D = 50 lower them by about 5e-4 and 2e-3)."""
    model, section = uniform_shaft()
    ucs = critical_speed_map(model, 3000.0, n_modes=2, stiffness_range_n_m=(1e11, 1e13),
                             n_stiffness=3)
    stiff = rotormbs.rpm_to_rad_s(ucs.critical_speeds_rpm[-1])
    pinned = RotorModel(name="pinned", shaft=model.shaft,
                        bearings=(Bearing(position=0.0, type="rigid"),
                                  Bearing(position=1.0, type="rigid")))
    rigid = rotormbs.modal(pinned, 0.0, n_modes=4).natural_frequency_rad_s[::2]
    np.testing.assert_allclose(stiff, rigid, rtol=1e-6)
    euler = [(n * math.pi) ** 2 * math.sqrt(STEEL.E * section.second_moment
                                            / (STEEL.rho * section.area)) for n in (1, 2)]
    np.testing.assert_allclose(stiff, euler, rtol=3e-3)
    assert np.all(stiff < euler)


def test_critical_speed_map_soft_limit_is_rigid_body_modes():
    """Supports of 10 N/m (1e-4 of the shaft's 48EI/L^3): bounce sqrt(2k/m) and rock
    sqrt(k L^2/2 / J), J = m L^2/12 + rho I L (the sections' rotary inertia), within
    2e-4 (the shaft's own compliance in series)."""
    model, section = uniform_shaft()
    k = 10.0
    ucs = critical_speed_map(model, 3000.0, n_modes=2, stiffness_range_n_m=(k, 1e3 * k),
                             n_stiffness=2)
    soft = rotormbs.rpm_to_rad_s(ucs.critical_speeds_rpm[0])
    mass = STEEL.rho * section.area * 1.0
    inertia = mass / 12 + STEEL.rho * section.second_moment
    np.testing.assert_allclose(soft, [math.sqrt(2 * k / mass), math.sqrt(k / 2 / inertia)],
                               rtol=2e-4)


def test_bearing_curves_follow_the_model_bearings():
    model = rotormbs.load_model(FRISWELL_DAMPED)
    ucs = critical_speed_map(model, 3000.0, n_modes=2, n_stiffness=3)
    assert [c.position_m for c in ucs.bearings] == [0.0, 1.5]
    assert np.all(ucs.bearings[0].kxx_n_m == 1e6)
    # default range: three decades either side of 1e6 N/m
    assert ucs.support_stiffness_n_m[[0, -1]] == pytest.approx([1e3, 1e9])


# ------------------------------------------------------------- level-1 stability
def _stages_for(q_target, position, speed_rpm):
    """One compressor stage whose Wachel cross-coupling is q_target (N/m)."""
    diameter, height, ratio = 0.3, 0.02, 1.5
    power = q_target * diameter * height * speed_rpm / (3.0 * api684.WACHEL_C_SI * ratio)
    return StabilityInputs("compressor", (Stage(
        power=power, diameter=diameter, height=height, suction_density=10.0,
        discharge_density=15.0, position=position),), speed_rpm=speed_rpm)


def test_level1_threshold_of_a_jeffcott_rotor_is_c_omega():
    """Isotropic single-mode rotor with cross-coupling q at the disk: m z'' + c z' + k z =
    i q z (z = x + i y) loses stability at q_0 = c omega_n exactly. Q_A set to q_0/4 so
    Q_0/Q_A = 4 (1e-6)."""
    model, k, mass, c = jeffcott(0.02)
    q0 = c * math.sqrt(k / mass)
    result = level1_sweep(model, _stages_for(q0 / 4, 0.4, 3000.0), 3000.0)
    assert result.anticipated_n_m == pytest.approx(q0 / 4, rel=1e-12)
    assert result.q0_n_m == pytest.approx(q0, rel=1e-6)
    assert result.q0_over_qa == pytest.approx(4.0, rel=1e-6)
    # the first forward mode's log decrement falls linearly in q: delta = 2 pi (c w - q)/
    # (2 m w^2) to first order, so at Q_A it is 3/4 of its value at Q = 0 (second-order
    # terms of order zeta^2 = 4e-4)
    assert result.log_decrement_at_qa == pytest.approx(0.75 * result.log_decrement[0],
                                                       rel=5e-4)
    assert result.passed == (result.log_decrement_at_qa >= 0.1)


def test_level1_log_decrement_without_cross_coupling_is_the_campbell_one():
    """At Q = 0 the sweep's mode is the Campbell diagram's first forward mode at the
    maximum continuous speed (1e-9); with cross-coupling at mid-span it falls."""
    model = rotormbs.load_model(FRISWELL_DAMPED)
    mcs = 3000.0
    result = level1_sweep(model, _stages_for(2e4, None, mcs), mcs)
    diagram = rotormbs.campbell(model, rotormbs.rpm_to_rad_s(np.array([0.0, mcs])), n_modes=6)
    forward = [k for k in range(6) if diagram.whirl[-1][k] == "forward"]
    first = min(forward, key=lambda k: diagram.damped_frequency_rad_s[-1, k])
    assert result.log_decrement[0] == pytest.approx(diagram.log_decrement[-1, first],
                                                    rel=1e-9)
    assert result.stations_m == (0.75,)
    assert np.all(np.diff(result.log_decrement[:3]) < 0)


# ------------------------------------------------------------- stability table, command
def test_stability_table_errors_name_the_item_and_field():
    document = {"stability": {"machine": "compressor", "stage": [
        {"power": 1e6, "diameter": 0.3, "height": -0.02}]}}
    with pytest.raises(ModelError, match=r"^m\.toml: \[stability\] stage 1: height must be "
                                         r"positive, got -0\.02 m$"):
        stability_from_dict(document, "m.toml")
    document = {"stability": {"machine": "pump", "stage": [
        {"power": 1e6, "diameter": 0.3, "height": 0.02}]}}
    with pytest.raises(ModelError, match=r"machine must be one of compressor, turbine, "
                                         r"got 'pump'"):
        stability_from_dict(document, "m.toml")
    assert stability_from_dict({}, "m.toml") is None


STABILITY_TABLE = """
[stability]
machine = "compressor"
speed_rpm = 1800
[[stability.stage]]
power = 5e4
diameter = 0.3
height = 0.02
suction_density = 10.0
discharge_density = 15.0
"""


def test_report_command_passes_writes_and_states_peak_to_peak(tmp_path):
    """Friswell with damped bearings run at 1200-1800 rpm, between its criticals (830 rpm,
    AF 57; 2760 rpm, AF 11): every margin and limit holds, exit code 0."""
    out = tmp_path / "out"
    assert main(["report", str(FRISWELL_DAMPED), "--operating-rpm", "1200:1800",
                 "--clearance", "0.75:1e-3", "--out", str(out)]) == 0
    data = json.loads((out / "report.json").read_text())
    assert data["passed"] is True and data["failures"] == []
    assert data["level1_stability"] is None
    station = data["unbalance_response"][0]["stations"][0]
    assert {"amplitude_um_pp", "limit_um_pp", "largest_in_range_um_pp"} <= set(station)
    assert set(station["peaks"][0]) >= {"speed_rpm", "amplification_factor",
                                        "half_power_lower_rpm", "actual_margin_percent"}
    assert [s["kind"] for s in data["unbalance_response"][0]["stations"]] == [
        "probe", "probe", "clearance"]
    text = (out / "report.md").read_text()
    assert "peak-to-peak" in text and "all criteria pass" in text
    for name in ("unbalance_mode1.png", "unbalance_mode2.png", "ucs_map.png"):
        assert (out / name).read_bytes()[:4] == b"\x89PNG"


def test_report_command_fails_level1_with_exit_code_1(tmp_path, capsys):
    """Bearing damping of 500 N s/m leaves the first forward mode a log decrement of 0.056
    at 1800 rpm: level 1 fails (< 0.1) and the command ends with exit code 1."""
    model = tmp_path / "friswell_stability.toml"
    model.write_text(FRISWELL_DAMPED.read_text() + STABILITY_TABLE)
    out = tmp_path / "out"
    assert main(["report", str(model), "--operating-rpm", "1200:1800", "--out",
                 str(out)]) == 1
    data = json.loads((out / "report.json").read_text())
    assert data["level1_stability"]["passed"] is False
    assert data["level1_stability"]["log_decrement_at_qa"] < 0.1
    assert (out / "level1_stability.png").exists()
    assert "criteria failed" in capsys.readouterr().err


def test_report_command_bad_input_is_one_line_and_exit_code_2(tmp_path, capsys):
    assert main(["report", str(FRISWELL_DAMPED), "--operating-rpm", "1800:1200", "--out",
                 str(tmp_path)]) == 2
    assert capsys.readouterr().err.strip() == (
        "rotormbs report: error: --operating-rpm: expected MIN:MAX in rpm with 0 < MIN <= "
        "MAX (e.g. 3000:4000), got '1800:1200'")
    model = tmp_path / "bad.toml"
    model.write_text(FRISWELL_DAMPED.read_text()
                     + STABILITY_TABLE.replace("height = 0.02", "height = 'wide'"))
    assert main(["report", str(model), "--operating-rpm", "1200:1800", "--out",
                 str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == (f"rotormbs report: error: {model}: [stability] stage 1: height must be a "
                   "number (in m), got 'wide'")


def test_report_run_refuses_unbalances_without_two_journals():
    model = RotorModel(name="one bearing", shaft=(ShaftSection(
        length=1.0, outer_diameter=0.05, material=STEEL),),
        bearings=(Bearing(position=0.0, kxx=1e6, kyy=1e6),),
        unbalances=(Unbalance(position=0.5, mass_eccentricity=1e-4),))
    with pytest.raises(rotormbs.AnalysisError, match="exactly two load-carrying bearings, "
                                                     "the model has 1"):
        journal_static_loads_kg(model)
