"""Run-up plots: the amplitude axis starts at the response, not at the round-off of a start
from rest; the waterfall's order lines are visible in its legend."""

from types import SimpleNamespace

import numpy as np
import pytest
from matplotlib.colors import to_rgba

from rotormbs.plot_runup import (
    AMPLITUDE_DECADES,
    amplitude_axis_bottom,
    plot_amplitude_vs_speed,
    plot_waterfall,
)


def _run(n=4000, duration=2.0, top_speed=400.0):
    """A ramp from rest whose orbit grows with the speed squared, plus a start transient
    of 1e-15 m at the first samples."""
    time_s = np.linspace(0.0, duration, n)
    speed = top_speed * time_s / duration
    angle = np.cumsum(speed) * (time_s[1] - time_s[0])
    radius = 1e-5 * (speed / top_speed) ** 2
    radius[:5] = 1e-15
    x = (radius * np.cos(angle))[:, None]
    y = (radius * np.sin(angle))[:, None]
    return SimpleNamespace(time=time_s, speed=speed, x=x, y=y, stations=np.array([0.5]),
                           orbit_radius=np.hypot(x, y), model_name="ramp",
                           end_time=duration)


def test_amplitude_axis_starts_where_the_response_does():
    run = _run()
    figure = plot_amplitude_vs_speed(run)
    bottom = figure.axes[0].get_ylim()[0]
    # 5 % of the top speed: 1e-5 * 0.05^2 = 2.5e-8 m, whose decade is 1e-8 m
    assert bottom == pytest.approx(1e-8)
    assert bottom == amplitude_axis_bottom(run.speed, run.orbit_radius)


def test_amplitude_axis_shows_at_most_four_decades():
    run = _run()
    radius = run.orbit_radius.copy()
    radius[len(radius) // 2] = 1e-20  # a passage through zero at speed
    bottom = amplitude_axis_bottom(run.speed, radius)
    assert bottom == pytest.approx(10.0 ** (np.floor(np.log10(radius.max()))
                                            - AMPLITUDE_DECADES))
    assert amplitude_axis_bottom(run.speed, np.zeros_like(radius)) is None


def test_waterfall_order_line_is_visible_in_its_legend():
    run = _run()
    figure = plot_waterfall(run, 0, orders=(1.0, 2.0))
    legend = figure.axes[0].get_legend()
    background = to_rgba(legend.get_frame().get_facecolor())
    handles = legend.get_lines()
    assert [t.get_text() for t in legend.get_texts()] == ["1x speed", "2x speed"]
    for handle in handles:
        # a white line outlined in black: the outline contrasts with the white legend
        strokes = [e for e in handle.get_path_effects() if hasattr(e, "_gc")]
        outline = [to_rgba(e._gc.get("foreground")) for e in strokes if "foreground" in e._gc]
        colours = [to_rgba(handle.get_color())] + outline
        assert any(np.abs(np.subtract(c, background)[:3]).max() > 0.5 for c in colours)
    assert handles[0].get_linestyle() != handles[1].get_linestyle()
