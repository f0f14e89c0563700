"""Campbell diagram: modes over a speed range, tracked by MAC, with critical speeds.

Each tracked mode is a column; it is followed from speed to speed by the modal assurance
criterion (MAC) of its mode shape with the shapes at the next speed, frequency breaking
near-ties. Where the MAC along a track falls below :data:`MAC_THRESHOLD` the track has
lost its mode (to a mode outside the computed set, or at a coarse speed step): the track
is split there into a new branch, the JSON lists the split, the plot does not join the
two branches and no critical speed is interpolated across it.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..errors import AnalysisError, guard_numerics
from ..model import RotorModel
from .assembly import LinearSystem
from .modal import (
    UNSTABLE_LOG_DECREMENT,
    EigenSolver,
    ModalResult,
    StateSpace,
    _check_n_modes,
    instability_text,
    system_of,
)

#: Extra modes computed at every speed so that a tracked mode that drops below another
#: one can still be found.
TRACKING_MARGIN = 4

#: MAC between neighbouring speeds below which a tracked mode is taken to have become
#: another mode: its branch is split there.
MAC_THRESHOLD = 0.7


def mac_matrix(shapes_a: np.ndarray, shapes_b: np.ndarray) -> np.ndarray:
    """Modal assurance criterion between the columns of two complex shape matrices."""
    cross = np.abs(shapes_a.conj().T @ shapes_b) ** 2
    norm_a = np.sum(np.abs(shapes_a) ** 2, axis=0)
    norm_b = np.sum(np.abs(shapes_b) ** 2, axis=0)
    return cross / np.outer(norm_a, norm_b)


@dataclass(frozen=True)
class CriticalSpeed:
    """Speed (rad/s) where a tracked mode's damped frequency equals ``order`` times speed."""

    speed_rad_s: float
    order: float
    whirl: str
    mode: int


@dataclass(frozen=True)
class StabilityThreshold:
    """Lowest speed (rad/s) at which a tracked mode's log decrement crosses zero from
    positive to negative, interpolated linearly between the grid speeds on either side,
    with that mode's damped frequency there (rad/s, interpolated alike), its index and whirl
    (at the grid speed below)."""

    speed_rad_s: float
    frequency_rad_s: float
    mode: int
    whirl: str

    def to_dict(self) -> dict:
        return {"speed_rad_s": self.speed_rad_s, "speed_rpm": self.speed_rad_s * 30.0 / np.pi,
                "frequency_rad_s": self.frequency_rad_s,
                "frequency_hz": self.frequency_rad_s / (2.0 * np.pi),
                "frequency_ratio": self.frequency_rad_s / self.speed_rad_s,
                "mode": self.mode, "whirl": self.whirl}


def stability_threshold(result: CampbellResult) -> StabilityThreshold | None:
    """The linear stability threshold of a Campbell result (:class:`StabilityThreshold`),
    or ``None`` when no tracked mode goes from stable to growing within one branch over
    the grid (a mode growing from the first speed on has no threshold in the range).

    A mode counts as stable at a grid speed when its log decrement is above
    :data:`~rotormbs.linear.modal.UNSTABLE_LOG_DECREMENT` and as growing when below it;
    the crossing of zero is interpolated linearly in speed between the two grid speeds.
    """
    speeds, delta = result.speeds_rad_s, result.log_decrement
    frequency, branch = result.damped_frequency_rad_s, result.branch
    best = None
    for k in range(delta.shape[1]):
        growing = delta[:, k] < UNSTABLE_LOG_DECREMENT
        for i in range(len(speeds) - 1):
            if growing[i] or not growing[i + 1] or branch[i, k] != branch[i + 1, k]:
                continue
            share = float(np.clip(delta[i, k] / (delta[i, k] - delta[i + 1, k]), 0.0, 1.0))
            speed = speeds[i] + share * (speeds[i + 1] - speeds[i])
            if best is None or speed < best.speed_rad_s:
                best = StabilityThreshold(
                    float(speed),
                    float(frequency[i, k] + share * (frequency[i + 1, k] - frequency[i, k])),
                    k, result.whirl[i][k])
            break
    return best


@dataclass(frozen=True, eq=False)
class CampbellResult:
    """Tracked modes over speeds.

    Attributes
    ----------
    speeds_rad_s
        Rotor speeds (rad/s).
    eigenvalues
        (n_speeds, n_modes) complex eigenvalues (1/s); column k is tracked mode k.
    whirl
        (n_speeds, n_modes) whirl labels.
    mac
        (n_speeds, n_modes) MAC of each tracked mode with its shape at the previous speed
        (1 at the first speed).
    critical_speeds
        Crossings of the tracked damped frequencies with the order lines, within branches.
    orders
        Excitation orders searched for critical speeds (1 = synchronous).
    mac_threshold
        MAC below which a track is split into a new branch (:data:`MAC_THRESHOLD`).
    diverging_roots
        Per speed, the real roots > 0 (1/s) of a rotor that diverges without oscillating
        (empty arrays for a stable rotor).
    advice
        What to check in the bearings if it is unstable
        (:func:`~rotormbs.linear.modal.bearing_advice`).
    """

    speeds_rad_s: np.ndarray
    eigenvalues: np.ndarray
    whirl: tuple[tuple[str, ...], ...]
    mac: np.ndarray
    critical_speeds: tuple[CriticalSpeed, ...]
    orders: tuple[float, ...]
    diverging_roots: tuple[np.ndarray, ...] = ()
    mac_threshold: float = MAC_THRESHOLD
    advice: str = ""

    @property
    def damped_frequency_rad_s(self) -> np.ndarray:
        return self.eigenvalues.imag

    @property
    def natural_frequency_rad_s(self) -> np.ndarray:
        return np.abs(self.eigenvalues)

    @property
    def log_decrement(self) -> np.ndarray:
        return -2.0 * np.pi * self.eigenvalues.real / self.eigenvalues.imag

    @property
    def unstable(self) -> np.ndarray:
        """(n_speeds, n_modes) True where a mode grows (log decrement below
        :data:`UNSTABLE_LOG_DECREMENT`; an undamped mode's round-off does not count)."""
        return self.log_decrement < UNSTABLE_LOG_DECREMENT

    def _diverging_at(self, i: int) -> np.ndarray:
        return self.diverging_roots[i] if self.diverging_roots else np.zeros(0)

    @property
    def stable(self) -> np.ndarray:
        """Per speed: True if no tracked mode grows and no real root is positive."""
        return np.array([not self.unstable[i].any() and not len(self._diverging_at(i))
                         for i in range(len(self.speeds_rad_s))], dtype=bool)

    def instability(self) -> str:
        """One line on the speeds at which the rotor is unstable and what grows at the
        worst of them, or ``""`` when it is stable at every speed."""
        bad = np.flatnonzero(~self.stable)
        if not len(bad):
            return ""
        rpm = self.speeds_rad_s[bad] * 30.0 / np.pi

        def worst(i):
            growth = self.eigenvalues[i][self.unstable[i]].real
            roots = self._diverging_at(i)
            return max(np.max(growth, initial=0.0), np.max(roots, initial=0.0))

        i = bad[int(np.argmax([worst(i) for i in bad]))]
        where = (f"{rpm[0]:.6g} rpm" if len(bad) == 1 else
                 f"{len(bad)} of {len(self.speeds_rad_s)} speeds, {rpm.min():.6g} to "
                 f"{rpm.max():.6g} rpm")
        what = instability_text(self.eigenvalues[i][self.unstable[i]], self._diverging_at(i),
                                self.advice)
        return f"unstable at {where}; at {self.speeds_rad_s[i] * 30.0 / np.pi:.6g} rpm: {what}"

    @property
    def branch(self) -> np.ndarray:
        """(n_speeds, n_modes) branch number of each point of a track: 0 from the first
        speed, one more after each split (MAC below :attr:`mac_threshold`)."""
        return np.cumsum(self.mac < self.mac_threshold, axis=0)

    @property
    def splits(self) -> list[dict]:
        """Where a track was split: mode (track index), the speeds (rad/s) on either side
        and the MAC between them."""
        return [{"mode": int(k), "speed_rad_s": float(self.speeds_rad_s[i]),
                 "previous_speed_rad_s": float(self.speeds_rad_s[i - 1]),
                 "mac": float(self.mac[i, k])}
                for i, k in zip(*np.nonzero(self.mac < self.mac_threshold), strict=True)]

    def to_dict(self) -> dict:
        """JSON-ready dictionary (keys as documented in the README)."""
        return {
            "speeds_rad_s": self.speeds_rad_s.tolist(),
            "stable": self.stable.tolist(),
            "diverging_roots_1_s": [self._diverging_at(i).real.tolist()
                                    for i in range(len(self.speeds_rad_s))],
            "modes": [
                {
                    "damped_frequency_rad_s": self.damped_frequency_rad_s[:, k].tolist(),
                    "natural_frequency_rad_s": self.natural_frequency_rad_s[:, k].tolist(),
                    "log_decrement": self.log_decrement[:, k].tolist(),
                    "real_part_1_s": self.eigenvalues[:, k].real.tolist(),
                    "stable": (~self.unstable[:, k]).tolist(),
                    "whirl": [row[k] for row in self.whirl],
                    "mac": self.mac[:, k].tolist(),
                    "branch": self.branch[:, k].tolist(),
                }
                for k in range(self.eigenvalues.shape[1])
            ],
            "critical_speeds": [
                {"speed_rad_s": c.speed_rad_s, "order": c.order, "whirl": c.whirl,
                 "mode": c.mode}
                for c in self.critical_speeds
            ],
            "mac_threshold": self.mac_threshold,
            "splits": self.splits,
            "stability_threshold": (None if self.threshold is None
                                    else self.threshold.to_dict()),
        }

    @property
    def threshold(self) -> StabilityThreshold | None:
        """:func:`stability_threshold` of this result."""
        return stability_threshold(self)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2)

    def save(self, path) -> None:
        """Write :meth:`to_dict` as JSON, atomically."""
        from ..export import write_json

        write_json(path, self.to_dict())


def _track(previous: ModalResult, current: ModalResult, n_tracks: int):
    """Assign current modes to the previous tracks by MAC (frequency breaks near-ties)."""
    mac = mac_matrix(previous.mode_shapes[:, :n_tracks], current.mode_shapes)
    w_prev = previous.damped_frequency_rad_s[:n_tracks, None]
    w_curr = current.damped_frequency_rad_s[None, :]
    gap = np.abs(w_curr - w_prev) / np.maximum(np.abs(w_prev), 1e-12)
    rows, cols = linear_sum_assignment((1.0 - mac) + 0.1 * gap)
    order = np.empty(n_tracks, dtype=int)
    order[rows] = cols
    return order, mac[rows, cols][np.argsort(rows)]


def _critical_speeds(speeds, damped, whirl, orders, joined=None) -> list[CriticalSpeed]:
    """Crossings of each track with each order line; ``joined[i + 1, k]`` False where
    track k is split between speeds i and i + 1 (no crossing interpolated there)."""
    found = []
    for order in orders:
        for mode in range(damped.shape[1]):
            residual = damped[:, mode] - order * speeds
            for i in range(len(speeds) - 1):
                if joined is not None and not joined[i + 1, mode]:
                    continue
                r0, r1 = residual[i], residual[i + 1]
                if r0 == 0.0 or (r0 > 0.0) != (r1 > 0.0):
                    if r1 == r0:
                        continue
                    t = r0 / (r0 - r1)
                    speed = speeds[i] + t * (speeds[i + 1] - speeds[i])
                    label = whirl[i if t < 0.5 else i + 1][mode]
                    found.append(CriticalSpeed(float(speed), float(order), label, mode))
    found.sort(key=lambda c: (c.order, c.speed_rad_s))
    return found


def _check_speeds(speeds_rad_s) -> np.ndarray:
    speeds = np.asarray(speeds_rad_s, dtype=float)
    if speeds.ndim != 1 or len(speeds) < 1:
        raise AnalysisError(f"speeds_rad_s must be a 1-D list of speeds, got shape {speeds.shape}")
    if not np.all(np.isfinite(speeds)):
        raise AnalysisError("speeds_rad_s must be finite")
    if len(speeds) > 1 and not np.all(np.diff(speeds) > 0):
        raise AnalysisError("speeds_rad_s must increase strictly")
    return speeds


@guard_numerics("Campbell diagram")
def campbell(
    model: RotorModel | LinearSystem,
    speeds_rad_s: Sequence[float],
    n_modes: int = 8,
    orders: Sequence[float] = (1.0,),
    solver: EigenSolver | None = None,
    mac_threshold: float = MAC_THRESHOLD,
) -> CampbellResult:
    """Campbell diagram: the ``n_modes`` lowest modes at the first speed, tracked by MAC.

    Parameters
    ----------
    model
        A rotor model or an assembled system.
    speeds_rad_s
        Increasing rotor speeds (rad/s).
    n_modes
        Number of tracked modes.
    orders
        Excitation orders for the critical speeds (1 = synchronous unbalance).
    solver
        Eigen-solver choice (default :class:`EigenSolver()`: automatic).
    mac_threshold
        MAC between neighbouring speeds below which a track is split into a new branch.
    """
    n_modes = _check_n_modes(n_modes)
    if not 0.0 <= mac_threshold <= 1.0:
        raise AnalysisError(f"mac_threshold must be within 0 to 1, got {mac_threshold!r}")
    speeds = _check_speeds(speeds_rad_s)
    for order in orders:
        if not order > 0:
            raise AnalysisError(f"orders must be positive, got {order!r}")
    system = system_of(model)
    space = StateSpace(system, solver or EigenSolver())
    n_candidates = n_modes + TRACKING_MARGIN

    def modes_at(speed):
        return space.modes(speed, n_candidates)

    first = modes_at(speeds[0])
    n_tracks = min(n_modes, len(first.eigenvalues))
    if n_tracks == 0:
        raise AnalysisError("the model has no oscillating modes at the first speed")
    eigenvalues = np.empty((len(speeds), n_tracks), dtype=complex)
    mac = np.ones((len(speeds), n_tracks))
    whirl = []
    eigenvalues[0] = first.eigenvalues[:n_tracks]
    whirl.append(first.whirl[:n_tracks])
    diverging = [first.diverging_roots]
    previous = _subset(first, np.arange(n_tracks))
    for i, speed in enumerate(speeds[1:], start=1):
        current = modes_at(speed)
        if len(current.eigenvalues) < n_tracks:
            raise AnalysisError(
                f"only {len(current.eigenvalues)} oscillating modes at "
                f"{speed:g} rad/s, {n_tracks} tracked"
            )
        diverging.append(current.diverging_roots)
        order, mac[i] = _track(previous, current, n_tracks)
        previous = _subset(current, order)
        eigenvalues[i] = previous.eigenvalues
        whirl.append(previous.whirl)
    whirl = tuple(tuple(row) for row in whirl)
    orders = tuple(float(o) for o in orders)
    crit = _critical_speeds(speeds, eigenvalues.imag, whirl, orders, mac >= mac_threshold)
    return CampbellResult(speeds, eigenvalues, whirl, mac, tuple(crit), orders,
                          tuple(diverging),
                          mac_threshold=float(mac_threshold),
                          advice=first.advice)


def _subset(result: ModalResult, columns: np.ndarray) -> ModalResult:
    return ModalResult(
        speed_rad_s=result.speed_rad_s,
        eigenvalues=result.eigenvalues[columns],
        mode_shapes=result.mode_shapes[:, columns],
        whirl=tuple(result.whirl[c] for c in columns),
        nodes_z=result.nodes_z,
    )
