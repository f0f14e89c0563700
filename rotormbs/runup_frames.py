"""Which instants of a run-up an animation shows: every N recorded samples, or
stroboscopically once per revolution, at equal rotor angle.

The rotor angle is the time integral of the recorded speed (trapezoidal rule, zero at the
first sample), :func:`rotor_angle`; the ParaView export writes the same angle. A
stroboscopic frame shows the rotor whenever it has turned a whole number of revolutions:
the synchronous (1x) response then stands still from frame to frame, so its slow change
through a critical speed (the growing deflected shape, the phase turning by half a
revolution) plays as the animation, while whirl at other frequencies moves. Between two
recorded samples the displacements are interpolated linearly to the instant at which the
angle is reached.

No plotting and no Exudyn here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["MAX_ANIMATION_FRAMES", "SAMPLINGS", "STROBE", "FrameSampling", "Frames",
           "animation_frames", "rotor_angle"]

#: Largest number of frames of an animation: 240 frames play 20 s at 12 frames per second
#: and make a GIF of a few MB; a longer run shows every k-th sample or revolution instead
#: (the animation's caption says which).
MAX_ANIMATION_FRAMES = 240

#: The samplings :class:`FrameSampling` takes.
SAMPLINGS = ("every", "strobe")


@dataclass(frozen=True)
class FrameSampling:
    """How frames are taken from a run: ``every`` ``n`` recorded samples, or ``strobe``,
    once per revolution at equal rotor angle."""

    kind: str = "strobe"
    n: int = 1

    def __post_init__(self):
        if self.kind not in SAMPLINGS:
            raise ValueError(f"frame sampling: expected one of {', '.join(SAMPLINGS)}, got "
                             f"{self.kind!r}")
        if isinstance(self.n, bool) or not isinstance(self.n, int) or self.n < 1:
            raise ValueError(f"frame sampling: expected a whole number n >= 1, got {self.n!r}")

    def __str__(self) -> str:
        return "strobe" if self.kind == "strobe" else f"every:{self.n}"


@dataclass(frozen=True)
class Frames:
    """The instants of an animation's frames.

    Frame k lies between samples ``index[k]`` and ``index[k] + 1``, at ``fraction[k]`` of
    the way (0 at a recorded sample); ``stride`` counts the samples (``every``) or the
    revolutions (``strobe``) from one frame to the next.
    """

    kind: str
    index: np.ndarray
    fraction: np.ndarray
    time_s: np.ndarray
    speed_rad_s: np.ndarray
    angle_rad: np.ndarray
    stride: int

    def __len__(self) -> int:
        return len(self.index)

    def values(self, samples: np.ndarray) -> np.ndarray:
        """``samples`` (first axis: the recorded samples) at the frames, interpolated
        linearly between neighbouring samples."""
        samples = np.asarray(samples)
        following = np.minimum(self.index + 1, len(samples) - 1)
        weight = self.fraction.reshape((-1,) + (1,) * (samples.ndim - 1))
        return (1.0 - weight) * samples[self.index] + weight * samples[following]

    def caption(self) -> str:
        """What the frames are, for the animation's caption."""
        if self.kind == "strobe":
            every = "every revolution" if self.stride == 1 else (
                f"every {self.stride} revolutions")
            return f"stroboscopic: one frame {every}, at equal rotor angle"
        return ("every recorded sample" if self.stride == 1 else
                f"one frame every {self.stride} recorded samples")


#: Once per revolution, the default of run-up animations.
STROBE = FrameSampling("strobe")


def rotor_angle(time_s, speed_rad_s) -> np.ndarray:
    """Rotor angle (rad) at each sample: the recorded speed (rad/s) integrated over the
    time (s) by the trapezoidal rule, zero at the first sample."""
    time_s = np.asarray(time_s, dtype=float)
    speed = np.asarray(speed_rad_s, dtype=float)
    if len(time_s) == 0:
        return np.zeros(0)
    return np.concatenate([[0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1])
                                            * np.diff(time_s))])


def animation_frames(time_s, speed_rad_s, sampling: FrameSampling = STROBE,
                     max_frames: int = MAX_ANIMATION_FRAMES) -> Frames:
    """The frames of ``sampling`` over a run recorded at ``time_s`` (s) with the speed
    ``speed_rad_s`` (rad/s); their number follows the run's length (samples or
    revolutions) up to ``max_frames``, beyond which the stride grows to fit.

    A stroboscopic run that turns less than one revolution has its first sample as its
    only frame.
    """
    if max_frames < 1:
        raise ValueError(f"max_frames: expected a whole number >= 1, got {max_frames}")
    time_s = np.asarray(time_s, dtype=float)
    speed = np.asarray(speed_rad_s, dtype=float)
    n = min(len(time_s), len(speed))
    if n == 0:
        raise ValueError("animation frames: the run recorded no samples")
    time_s, speed = time_s[:n], speed[:n]
    angle = rotor_angle(time_s, speed)
    if sampling.kind == "every":
        stride = max(sampling.n, math.ceil(n / max_frames))
        index = np.arange(0, n, stride)
        fraction = np.zeros(len(index))
    else:
        revolutions = int(np.floor(angle[-1] / (2.0 * math.pi) + 1e-9)) + 1
        stride = max(1, math.ceil(revolutions / max_frames))
        targets = 2.0 * math.pi * np.arange(0, revolutions, stride)
        # the angle never decreases (a run-up does not turn backwards); where it stands
        # still, the last sample at that angle is taken
        index = np.clip(np.searchsorted(angle, targets, side="right") - 1, 0, max(n - 2, 0))
        following = np.minimum(index + 1, n - 1)
        span = angle[following] - angle[index]
        fraction = np.where(span > 0, (targets - angle[index]) / np.where(span > 0, span, 1.0),
                            0.0)
        fraction = np.clip(fraction, 0.0, 1.0)
    following = np.minimum(index + 1, n - 1)

    def at(values):
        return (1.0 - fraction) * values[index] + fraction * values[following]

    return Frames(kind=sampling.kind, index=index, fraction=fraction, time_s=at(time_s),
                  speed_rad_s=at(speed), angle_rad=at(angle), stride=stride)
