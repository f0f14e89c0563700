"""Campbell branches: along each tracked branch the MAC between the mode shapes at
neighbouring speeds stays above the threshold, or the branch is split there and the JSON
says so; no critical speed is interpolated across a split; the plot marks forward and
backward crossings differently and keeps its mode labels apart."""

import json
from pathlib import Path

import numpy as np
import pytest

import rotormbs
from rotormbs.linear.assembly import assemble
from rotormbs.linear.campbell import MAC_THRESHOLD, campbell, mac_matrix
from rotormbs.linear.modal import modal
from rotormbs.plot import LABEL_SPACING, plot_campbell, spread_labels

MODELS = Path(__file__).resolve().parents[1] / "models"

PUMP_SPEEDS = rotormbs.rpm_to_rad_s(np.linspace(0.0, 36000.0, 5))


@pytest.fixture(scope="module")
def pump():
    system = assemble(rotormbs.load_model(MODELS / "mstmp.toml"))
    return system, campbell(system, PUMP_SPEEDS, n_modes=8, orders=(1.0, 2.0))


def _shape_of(modes, eigenvalue):
    """The mode shape of the computed mode with this eigenvalue (1/s)."""
    k = int(np.argmin(np.abs(modes.eigenvalues - eigenvalue)))
    assert abs(modes.eigenvalues[k] - eigenvalue) <= 1e-6 * abs(eigenvalue)
    return modes.mode_shapes[:, k]


def test_pump_branches_keep_their_mode_or_are_split_and_reported(pump):
    system, result = pump
    data = json.loads(json.dumps(result.to_dict()))
    assert data["mac_threshold"] == MAC_THRESHOLD
    reported = {(s["mode"], s["speed_rad_s"]) for s in data["splits"]}
    # mode shapes recomputed at every speed, independently of the tracking
    modes = [modal(system, speed, n_modes=16) for speed in PUMP_SPEEDS]
    for k in range(result.eigenvalues.shape[1]):
        branch = data["modes"][k]["branch"]
        for i in range(1, len(PUMP_SPEEDS)):
            a = _shape_of(modes[i - 1], result.eigenvalues[i - 1, k])
            b = _shape_of(modes[i], result.eigenvalues[i, k])
            mac = float(mac_matrix(a[:, None], b[:, None])[0, 0])
            assert mac == pytest.approx(data["modes"][k]["mac"][i], abs=1e-6)
            split = (k, float(PUMP_SPEEDS[i])) in reported
            assert (mac >= MAC_THRESHOLD) != split, (k, i, mac)
            assert branch[i] == branch[i - 1] + int(split)
    # the three lowest pairs (rigid-body and first bending) keep their shapes; a split, if
    # any, is on the fast-rising forward blade-row branch that leaves the computed set
    assert all(s["mode"] >= 6 for s in data["splits"])


def test_no_critical_speed_across_a_split(pump):
    _, result = pump
    for split in result.splits:
        i = list(result.speeds_rad_s).index(split["speed_rad_s"])
        lo, hi = result.speeds_rad_s[i - 1], result.speeds_rad_s[i]
        assert not [c for c in result.critical_speeds
                    if c.mode == split["mode"] and lo < c.speed_rad_s < hi]
    assert {c.whirl for c in result.critical_speeds if c.order == 1.0} == {"forward",
                                                                           "backward"}


def test_crossings_filled_for_forward_hollow_for_backward_whirl(pump):
    _, result = pump
    figure = plot_campbell(result)
    legend = figure.legends[0]
    texts = [t.get_text().replace("\n", " ") for t in legend.get_texts()]
    handles = dict(zip(texts, legend.legend_handles, strict=True))
    forward = handles["1x, forward whirl: critical speed (unbalance excites it)"]
    backward = handles["1x, backward whirl (unbalance does not excite it on an isotropic "
                       "rotor)"]
    assert forward.get_markerfacecolor() == "k"
    assert backward.get_markerfacecolor() == "white"
    assert handles["1x speed"].get_linestyle() != handles["2x speed"].get_linestyle()
    assert forward.get_marker() != handles["2x, backward whirl"].get_marker()
    assert "branch split (MAC < 0.7)" in texts
    # the legend stands beside the axes, not over the curves
    figure.canvas.draw()
    box = legend.get_window_extent()
    assert box.x0 >= figure.axes[0].get_window_extent().x1


def test_spread_labels_keeps_them_apart_and_close():
    wanted = np.array([0.02, 0.03, 0.5, 0.51, 0.99])
    placed = spread_labels(wanted, LABEL_SPACING)
    assert np.all(np.diff(np.sort(placed)) >= LABEL_SPACING - 1e-12)
    assert placed.max() <= 1.0 and placed.min() >= 0.0
    assert np.argsort(placed).tolist() == np.argsort(wanted).tolist()
    assert placed[2] == pytest.approx(0.5)
    np.testing.assert_allclose(spread_labels([0.1, 0.6], 0.05), [0.1, 0.6])
