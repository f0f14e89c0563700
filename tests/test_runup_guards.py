"""Run-up checks before the run (rotormbs.runup_plan): the step rule, the step count, the
profile's reach, the table and the advice after a Newton failure, word for word. None of
these tests integrates: every refusal comes before Exudyn is started."""

from pathlib import Path

import pytest

import rotormbs
from rotormbs.cli import main
from rotormbs.profiles import SpeedProfile
from rotormbs.runup_plan import (
    ROTATION_PER_STEP,
    STEPS_PER_PERIOD,
    largest_step,
    plan_runup,
    profile_shortfall,
    retained_frequency,
)

MODELS = Path(__file__).resolve().parents[1] / "models"
FRISWELL_RUNUP = str(MODELS / "friswell_runup.toml")


def run(tmp_path, capsys, args):
    """Exit code and stderr of ``rotormbs runup`` (argparse's refusals exit instead)."""
    try:
        code = main(["runup", FRISWELL_RUNUP, "--out", str(tmp_path / "out"), "--quiet"]
                    + args)
    except SystemExit as done:
        code = done.code
    return code, capsys.readouterr().err


def test_retained_frequency_is_the_highest_mode_below_twice_the_top_speed():
    """Friswell's rotor at rest: 86.7, 274, 717 rad/s (and their pairs) up to 838 rad/s,
    twice 4000 rpm; the lowest mode alone below twice 100 rpm."""
    model = rotormbs.load_model(FRISWELL_RUNUP)
    modes = rotormbs.modal(model, 0.0, n_modes=12).natural_frequency_rad_s
    band = 2 * rotormbs.rpm_to_rad_s(4000)
    assert retained_frequency(model, rotormbs.rpm_to_rad_s(4000)) == pytest.approx(
        modes[modes <= band].max())
    assert retained_frequency(model, rotormbs.rpm_to_rad_s(100)) == pytest.approx(modes[0])


def test_largest_step_is_the_tighter_of_the_two_rules():
    # 4000 rpm: 0.3 rad per step is 7.16e-4 s; 10 steps per period of 100 Hz: 1e-3 s
    speed = rotormbs.rpm_to_rad_s(4000)
    assert largest_step(speed, 2 * 3.141592653589793 * 100) == pytest.approx(
        ROTATION_PER_STEP / speed)
    assert largest_step(0.0, 2 * 3.141592653589793 * 100) == pytest.approx(
        1 / (STEPS_PER_PERIOD * 100))


@pytest.mark.parametrize("args, message", [
    (["--to-rpm", "4000", "--duration", "3", "--step", "3"],
     "rotormbs runup: error: --step: expected a step shorter than --duration 3 s, got 3 s\n"),
    (["--to-rpm", "4000", "--duration", "3", "--step", "0.01"],
     "rotormbs runup: error: --step: expected at most 0.000716 s (0.3 rad per step at 4000 "
     "rpm, the integrator's stability limit, and 10 steps per period of the highest retained "
     "mode, 114.5 Hz), got 0.01 s\n"),
    (["--to-rpm", "1e6", "--duration", "3"],
     "rotormbs runup: error: --duration 3 s: 2,000,000 steps of 1.5e-06 s exceed 100,000; "
     "shorten --duration, lower the speed, or give --force\n"),
    (["--to-rpm", "1e9", "--duration", "3"],
     "rotormbs runup: error: --to-rpm: expected speeds up to 1e+07 rpm (faster than any "
     "machine rotor), got 1e+09 rpm\n"),
    (["--profile", "table", "--table", "{table}", "--to-rpm", "100", "--duration", "1"],
     "rotormbs runup: error: --to-rpm: the table profile takes its speeds and times from "
     "--table FILE; leave it out\n"),
    (["--profile", "table", "--table", "{table}", "--duration", "1"],
     "rotormbs runup: error: --table {table}: speeds must not be negative, got -100 rpm\n"),
    (["--to-rpm", "100", "--duration", "1", "--table", "{table}"],
     "rotormbs runup: error: --table: only --profile table reads a table, got --profile "
     "ramp\n"),
    (["--to-rpm", "100", "--duration", "1", "--station", "2.5"],
     "rotormbs runup: error: --station: position 2.5 m is off the shaft (0 to 1.5 m)\n"),
    (["--speed-rpm", "100", "--duration", "1"],
     "rotormbs runup: error: --speed-rpm: runup has no --speed-rpm; --to-rpm takes the "
     "final speed N of the run-up profile (rpm)\n"),
])
def test_runup_refusals(tmp_path, capsys, args, message):
    table = tmp_path / "negative.txt"
    table.write_text("# time_s speed_rpm\n0 0\n1 -100\n")
    code, err = run(tmp_path, capsys, [a.format(table=table) for a in args])
    assert code == 2
    assert err == message.format(table=table)


def test_table_that_is_not_utf8_is_one_line(tmp_path, capsys):
    table = tmp_path / "speeds.txt"
    table.write_bytes(b"0 0\n\xff 100\n")
    code, err = run(tmp_path, capsys, ["--profile", "table", "--table", str(table),
                                        "--duration", "1"])
    assert code == 2
    assert err == (f"rotormbs runup: error: --table {table}: expected a speed table in UTF-8 "
                   "text, got byte 0xff at offset 4 that is not UTF-8\n")


def test_default_step_and_step_count_are_stated():
    """The README's run-up: 8000 steps of 375 us, the default step (1/40 revolution)."""
    model = rotormbs.load_model(FRISWELL_RUNUP)
    profile = SpeedProfile("ramp", final_speed=rotormbs.rpm_to_rad_s(4000), ramp_time=3.0)
    plan = plan_runup(model, profile, 3.0, None, default_step=3.75e-4)
    assert plan.n_steps == 8000 and plan.step == 3.75e-4
    assert plan.summary() == (
        "8,000 steps of 0.000375 s (at most 0.000716 s: 0.3 rad per step at 4000 rpm, the "
        "integrator's stability limit, and 10 steps per period of the highest retained mode, "
        "114.5 Hz)")
    # a default step that breaks the rules is shortened to them, not refused
    shortened = plan_runup(model, profile, 3.0, None, default_step=1e-2)
    assert shortened.step == pytest.approx(shortened.largest_step)
    assert plan_runup(model, profile, 3.0, 1e-2 / 40, 1e-2, force=True).n_steps == 12000


def test_newton_failure_suggests_a_shorter_step():
    model = rotormbs.load_model(FRISWELL_RUNUP)
    profile = SpeedProfile("ramp", final_speed=rotormbs.rpm_to_rad_s(4000), ramp_time=3.0)
    plan = plan_runup(model, profile, 3.0, 4e-4, default_step=3.75e-4)
    assert plan.newton_hint() == ("a Newton failure usually means the step is too long for "
                                  "the stiffest connector; try --step 0.0001 (0.25 of "
                                  "0.0004 s)")


def test_profile_that_does_not_reach_the_final_speed_is_said():
    ramp = SpeedProfile("ramp", final_speed=rotormbs.rpm_to_rad_s(4000), ramp_time=5.0)
    assert profile_shortfall(ramp, 3.0, "--to-rpm") == (
        "--ramp-time 5 s is longer than --duration 3 s; the run ends at 2400 rpm, short of "
        "--to-rpm 4000")
    assert profile_shortfall(ramp, 5.0, "--to-rpm") == ""
    table = SpeedProfile("table", times=(0.0, 2.0), speeds=(0.0, rotormbs.rpm_to_rad_s(1000)))
    assert profile_shortfall(table, 1.0, "--to-rpm") == (
        "--duration 1 s ends before the table's last point at 2 s; the run ends at 500 rpm, "
        "not 1000 rpm")
