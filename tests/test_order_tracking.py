"""Order tracking of run-ups: a synthetic run-up with known 1x and 2x amplitudes and phases
(and a non-synchronous vibration at a fixed frequency) gives them back; a run of a few
revolutions still gives a curve; order_tracking.png has its units."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from rotormbs.order_tracking import order_track
from rotormbs.plot_runup import plot_order_tracking

#: omega = RATE t^2 (rad/s), angle RATE t^3 / 3: exact here, integrated by the code.
RATE = 400.0


def _run(duration=2.0, n=40000):
    time_s = np.linspace(0.0, duration, n)
    speed = RATE * time_s**2
    angle = RATE * time_s**3 / 3
    one = 3e-5 * (1 + time_s)           # 1x amplitude grows with time (m)
    two = 4e-6                          # 2x amplitude (m)
    free = 2e-6 * np.cos(2 * math.pi * 37.0 * time_s)   # a mode ringing at 37 Hz
    x = one * np.cos(angle + 0.3) + two * np.cos(2 * angle - 1.0) + free
    y = one * np.sin(angle + 0.3) + two * np.sin(2 * angle - 1.0)
    return SimpleNamespace(time=time_s, speed=speed, x=x[:, None], y=y[:, None],
                           stations=np.array([0.5]), model_name="synthetic"), one


def test_known_order_amplitudes_come_back():
    run, _ = _run()
    track = order_track(run.time, run.speed, run.x[:, 0], run.y[:, 0], orders=(1, 2))
    assert track.revolutions_per_block == 2 and len(track.time_s) > 200  # 170 revolutions
    at_speed = track.speed_rad_s > 200.0  # past the first revolutions, which last long
    expected = 3e-5 * (1 + track.time_s[at_speed])
    assert track.x_amplitude[at_speed, 0] == pytest.approx(expected, rel=0.03)
    assert track.y_amplitude[at_speed, 0] == pytest.approx(expected, rel=0.03)
    # x also carries the 37 Hz vibration (half the 2x amplitude), whose leakage into the
    # order bins of a block of two revolutions is up to a few tenths of it
    assert np.median(track.x_amplitude[at_speed, 1]) == pytest.approx(4e-6, rel=0.03)
    assert track.x_amplitude[at_speed, 1] == pytest.approx(4e-6, rel=0.15)
    assert track.y_amplitude[at_speed, 1] == pytest.approx(4e-6, rel=0.03)
    assert np.angle(track.y[at_speed, 0]) == pytest.approx(0.3 - math.pi / 2, abs=0.03)
    assert np.angle(track.y[at_speed, 1]) == pytest.approx(-1.0 - math.pi / 2, abs=0.03)


def test_a_run_of_a_few_revolutions_gives_a_curve():
    run, _ = _run(duration=0.4, n=4000)
    revolutions = RATE * 0.4**3 / 3 / (2 * math.pi)
    assert 1 < revolutions < 2
    track = order_track(run.time, run.speed, run.x[:, 0], run.y[:, 0])
    assert len(track.time_s) >= 4 * int(revolutions) - 3
    assert len(order_track(run.time[:100], run.speed[:100], run.x[:100, 0],
                           run.y[:100, 0]).time_s) == 0


def test_order_tracking_plot_has_units(tmp_path):
    run, _ = _run(n=8000)
    figure = plot_order_tracking(run, 0, tmp_path / "order_tracking.png")
    top, bottom = figure.axes
    assert top.get_ylabel() == "amplitude per order (m)"
    assert bottom.get_ylabel() == "phase of x (deg)"
    assert bottom.get_xlabel() == "rotor speed (rpm)"
    assert [t.get_text() for t in top.get_legend().get_texts()] == [
        "1x, x", "1x, y", "2x, x", "2x, y"]
    assert (tmp_path / "order_tracking.png").stat().st_size > 0
