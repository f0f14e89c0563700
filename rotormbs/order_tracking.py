"""Order tracking of a run-up: the amplitude and phase of each order (1x, 2x, ...) of the
lateral displacement at a station, as the rotor speeds up.

The displacement recorded at equal time steps is resampled at equal increments of the
rotor angle (:func:`rotormbs.runup_frames.rotor_angle`, the recorded speed integrated),
``samples_per_revolution`` per revolution, by linear interpolation; over blocks of whole
revolutions the order-k component is the discrete Fourier coefficient in the angle,

    X_k = (2 / N) sum_n x(theta_n) exp(-i k theta_n),

so that x = A cos(k theta + phi) gives X_k = A exp(i phi) exactly: the orders of the
rotor's revolution stay in their bins while the speed changes, which a spectrum over time
smears (computed order tracking; Fyfe & Munck, "Analysis of computed order tracking",
Mechanical Systems and Signal Processing 11(2), 1997). Blocks overlap by three quarters,
so that a run of a few revolutions still gives a curve.

No Exudyn and no plotting here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .runup_frames import rotor_angle

__all__ = ["OrderTrack", "order_track"]


@dataclass(frozen=True)
class OrderTrack:
    """Order components of x and y at one station over a run-up (SI units).

    ``x[j, k]`` is the complex amplitude (m) of order ``orders[k]`` in block j:
    x(t) = Re(x[j, k] exp(i orders[k] theta(t))) for that order, theta the rotor angle.
    """

    orders: tuple[float, ...]
    time_s: np.ndarray
    speed_rad_s: np.ndarray
    x: np.ndarray
    y: np.ndarray
    revolutions_per_block: int

    @property
    def x_amplitude(self) -> np.ndarray:
        """(n_blocks, n_orders) amplitude of x per order (m)."""
        return np.abs(self.x)

    @property
    def y_amplitude(self) -> np.ndarray:
        """(n_blocks, n_orders) amplitude of y per order (m)."""
        return np.abs(self.y)


def order_track(time_s, speed_rad_s, x, y, orders=(1.0, 2.0),
                samples_per_revolution: int = 64,
                revolutions_per_block: int | None = None) -> OrderTrack:
    """Order components of the displacements ``x``, ``y`` (m) recorded at ``time_s`` (s)
    with the rotor speed ``speed_rad_s`` (rad/s).

    Parameters
    ----------
    orders
        Orders of the rotor speed (1 the synchronous response).
    samples_per_revolution
        Samples of the resampled signal per revolution (above twice the highest order).
    revolutions_per_block
        Revolutions per block; default one for runs of up to 64 revolutions, then one per
        64 revolutions, at most 8 (longer blocks average the short-lived transients out).

    A run of less than one whole revolution gives an empty track.
    """
    orders = tuple(float(k) for k in orders)
    if samples_per_revolution <= 2 * max(orders, default=0.0):
        raise ValueError(f"samples_per_revolution {samples_per_revolution}: expected more "
                         f"than twice the highest order {max(orders):g}")
    time_s = np.asarray(time_s, dtype=float)
    n = min(len(time_s), len(speed_rad_s), len(x), len(y))
    time_s = time_s[:n]
    speed = np.asarray(speed_rad_s, dtype=float)[:n]
    x, y = np.asarray(x, dtype=float)[:n], np.asarray(y, dtype=float)[:n]
    angle = rotor_angle(time_s, speed)
    revolutions = int(np.floor(angle[-1] / (2 * math.pi))) if n else 0
    blocks_revolutions = revolutions_per_block or max(1, min(8, revolutions // 64))
    length = blocks_revolutions * samples_per_revolution
    empty = np.zeros((0, len(orders)), dtype=complex)
    if revolutions < blocks_revolutions:
        return OrderTrack(orders, np.zeros(0), np.zeros(0), empty, empty.copy(),
                          blocks_revolutions)
    grid = 2 * math.pi * np.arange(revolutions * samples_per_revolution) / (
        samples_per_revolution)
    # where the rotor stands still the angle repeats: keep one sample per angle
    moving = np.r_[True, np.diff(angle) > 0]
    resampled = {name: np.interp(grid, angle[moving], values[moving])
                 for name, values in (("x", x), ("y", y), ("t", time_s), ("w", speed))}
    hop = max(1, length // 4)
    starts = np.arange(0, len(grid) - length + 1, hop)
    kernel = np.exp(-1j * np.outer(grid[:length], orders)) * 2.0 / length
    components = {}
    for name in ("x", "y"):
        windows = np.lib.stride_tricks.sliding_window_view(resampled[name], length)[starts]
        # the block's own angle offset: theta_n = grid[start] + grid[:length]
        offset = np.exp(-1j * np.outer(grid[starts], orders))
        components[name] = (windows @ kernel) * offset
    middle = starts + length // 2
    return OrderTrack(orders, resampled["t"][middle],
                      np.array([resampled["w"][s:s + length].mean() for s in starts]),
                      components["x"], components["y"], blocks_revolutions)
