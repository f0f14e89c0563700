"""The Campbell overlay of a validation: every identified pole either matched to a linear
mode of the same whirl or listed in report.md and validation.json as unmatched, with its
damping and amplitude, and drawn with its own marker and legend entry (a synthetic
overlay on the Jeffcott rotor, whose only lateral modes are the pair near 179 rad/s)."""

import json
from pathlib import Path

import numpy as np

import rotormbs
from rotormbs.plot_validation import plot_overlay
from rotormbs.validate import (
    MATCH_TOLERANCE,
    IdentifiedPoint,
    campbell_diagram,
    match_identified,
    report_markdown,
    validation_dict,
)

MODEL = Path(__file__).resolve().parents[1] / "models" / "jeffcott.toml"
SPEED = 269.0  # rad/s, 2569 rpm


def _points():
    return [IdentifiedPoint(SPEED, 179.25, 0.01, 1e-5, 1.0),        # forward mode
            IdentifiedPoint(SPEED, -179.22, 0.01, 9e-6, 0.9),       # backward mode
            IdentifiedPoint(SPEED, 1.9, 0.4, 3e-8, 3e-3),           # 0.3 Hz: no mode
            IdentifiedPoint(SPEED, -179.3 * 1.05, 0.02, 2e-8, 2e-3),  # 5 % off
            IdentifiedPoint(SPEED, 5000.0, 0.0, 1e-8, 1e-3)]        # beyond the figure


def test_unmatched_points_are_listed_with_damping_and_amplitude(tmp_path):
    model = rotormbs.load_model(MODEL)
    rows = match_identified(model, _points(), max_frequency=1.3 * 179.4)
    assert len(rows) == 4  # the pole beyond the figure's range is not in the overlay
    matched = [r for r in rows if r["linear_mode"] is not None]
    assert [r["whirl"] for r in matched] == ["forward", "backward"]
    for row in matched:
        assert row["linear_mode"]["whirl"] == row["whirl"]
        assert row["linear_mode"]["relative_distance"] < MATCH_TOLERANCE
        assert abs(row["linear_mode"]["frequency_hz"] - 179.3 / (2 * np.pi)) < 0.05
    unmatched = [r for r in rows if r["linear_mode"] is None]
    assert [round(r["frequency_hz"], 3) for r in unmatched] == [
        round(1.9 / (2 * np.pi), 3), round(179.3 * 1.05 / (2 * np.pi), 3)]
    assert unmatched[0]["damping_ratio"] == 0.4 and unmatched[0]["amplitude_m"] == 3e-8
    assert unmatched[0]["speed_rpm"] == rotormbs.rad_s_to_rpm(SPEED)

    data = json.loads(json.dumps(validation_dict([], rows)))
    assert data["checks"] == [] and data["identified_points"] == rows
    text = report_markdown("Jeffcott rotor", [], [], identified=rows)
    assert "## Identified poles matched to no linear mode" in text
    assert "2 of the 4 poles in the Campbell overlay" in text
    assert "| 2569 | 0.3024 | forward | 0.4 | 3e-08 | 0.003 |" in text
    assert validation_dict([]) == {"checks": []}  # no overlay: the committed schema

    diagram = campbell_diagram(model, [0.0, SPEED], 2)
    figure = plot_overlay(diagram, rows, tmp_path / "campbell_overlay.png", "Jeffcott")
    legend = figure.axes[0].get_legend()
    labels = [t.get_text() for t in legend.get_texts()]
    assert labels == ["linear model", "multibody, identified forward",
                      "multibody, identified backward",
                      "multibody, forward, no linear mode within 3%",
                      "multibody, backward, no linear mode within 3%"]
    markers = [h.get_marker() for h in legend.legend_handles[1:]]
    assert markers == ["o", "o", "x", "x"]


def test_every_pole_matched_is_said():
    model = rotormbs.load_model(MODEL)
    rows = match_identified(model, _points()[:2], max_frequency=300.0)
    text = report_markdown("Jeffcott rotor", [], [], identified=rows)
    assert "Each of the 2 poles in the Campbell overlay lies within 3% of a linear mode" in text


def test_poles_the_transient_step_does_not_resolve_are_listed_apart():
    """A backward pole 3.8 % below the Jeffcott's backward conical mode (130.4 Hz at
    2569 rpm), identified at the validation's step of 0.584 ms, turns by
    (788 + 269) * 0.584e-3 = 0.62 rad per step in the spinning frame, beyond
    STEP_RESOLUTION_ANGLE: it is listed as beyond the step's resolution with that mode as
    its nearest, not as a pole the linear model lacks; a 0.3 Hz pole at the same step turns
    by 0.16 rad and stays unmatched."""
    from rotormbs.validate.checks import STEP_RESOLUTION_ANGLE

    model = rotormbs.load_model(MODEL)
    step = 0.584e-3
    points = [IdentifiedPoint(SPEED, 179.25, 0.01, 1e-5, 1.0, step),
              IdentifiedPoint(SPEED, 1.9, 0.4, 3e-8, 3e-3, step),
              IdentifiedPoint(SPEED, -788.0, 0.023, 2.4e-7, 0.07, step)]
    rows = match_identified(model, points, max_frequency=1000.0)
    slow, conical = rows[1], rows[2]
    assert slow["angle_per_step_rad"] == np.float64(269.0 - 1.9) * step
    assert slow["linear_mode"] is None and not slow["beyond_step_resolution"]
    assert conical["angle_per_step_rad"] == (788.0 + 269.0) * step > STEP_RESOLUTION_ANGLE
    assert conical["linear_mode"] is None and conical["beyond_step_resolution"]
    nearest = conical["nearest_linear_mode"]
    assert nearest["whirl"] == "backward"
    assert abs(nearest["frequency_hz"] - 130.4) < 0.2
    text = report_markdown("Jeffcott rotor", [], [], identified=rows)
    assert "1 of the 3 poles in the Campbell overlay (crosses there) lies farther" in text
    assert "## Identified poles beyond the transients' step resolution" in text
    assert "| 2569 | 125.4 | backward | 0.023 | 0.62 | 130.4 | -3.8% |" in text
