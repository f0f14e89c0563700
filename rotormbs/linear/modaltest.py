r"""Simulated impact (modal) test: accelerance between two stations, peaks named by energy.

An impact hammer at one station and an accelerometer at another measure the accelerance
:math:`A(\omega) = \hat a/\hat f = -\omega^2 H(\omega)`, with the receptance :math:`H` from
the dynamic stiffness

.. math::

    Z(\Omega, \omega) = K(\Omega) + i\eta K_s - \omega^2 M + i\omega (C + \Omega G),

where :math:`K(\Omega) = K + \Omega^2 K_c` and :math:`K_s` is the rotor's own (structural)
stiffness, without bearings: a loss factor :math:`\eta` stands for the light material and
joint damping that keeps measured peaks finite. The seed's test (seed 001, section 4) is
free-free at rest: ``free_free=True, speed_rad_s=0``. Each FRF peak is named by the
kinetic-energy shares (:mod:`rotormbs.linear.energy`) of the forced response at the peak,
which a resonance makes the shape of the mode there.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as la
from scipy.signal import find_peaks

from ..errors import AnalysisError, guard_numerics
from ..model import RotorModel
from .assembly import LinearSystem, assemble, station_text
from .dofs import DOF_NAMES
from .energy import energy_label, kinetic_energy_shares

QUANTITIES = ("accelerance", "receptance")
#: A peak must stand this many decades above the surrounding FRF (scipy prominence).
PEAK_PROMINENCE_DECADES = 0.3
#: Default loss factor of the modal test (light damping of a bolted metal rotor).
DEFAULT_LOSS_FACTOR = 0.005
#: Frequencies solved together in one batched dense solve.
_BATCH = 64


def parse_test_point(point, name: str) -> tuple[str, float, str]:
    """``(position_m, dof)`` (shaft) or ``(body, position_m, dof)`` to ``(body, z, dof)``."""
    try:
        if len(point) == 3:
            body, position, dof = point
        else:
            body, (position, dof) = "shaft", point
        position = float(position)
        body = str(body)
    except (TypeError, ValueError):
        raise AnalysisError(
            f"{name}: expected (position_m, dof) or (body, position_m, dof) with dof one of "
            f"{', '.join(DOF_NAMES)}, got {point!r}"
        ) from None
    if dof not in DOF_NAMES:
        raise AnalysisError(f"{name}: unknown DOF {dof!r}; valid: {', '.join(DOF_NAMES)}")
    return body, position, dof


@dataclass(frozen=True)
class FrfPeak:
    """A peak of the FRF: frequency (Hz), label and kinetic-energy shares (1)."""

    frequency_hz: float
    label: str
    shares: dict[str, float] = field(default_factory=dict)


@dataclass(frozen=True, eq=False)
class ModalTestResult:
    """FRF of a simulated impact test.

    ``response`` is the accelerance ((m/s^2)/N for translation per force) or the receptance
    (m/N), as ``quantity`` says; ``input`` and ``output`` are ``(body, position_m, dof)``.
    """

    speed_rad_s: float
    frequency_hz: np.ndarray
    response: np.ndarray
    input: tuple[str, float, str]
    output: tuple[str, float, str]
    peaks: tuple[FrfPeak, ...]
    quantity: str = "accelerance"
    free_free: bool = True
    loss_factor: float = DEFAULT_LOSS_FACTOR

    @property
    def magnitude(self) -> np.ndarray:
        return np.abs(self.response)

    def to_dict(self) -> dict:
        """The keys of ``frf.json`` plus ``peaks``: [{frequency_hz, label}]."""
        return {
            "speed_rad_s": float(self.speed_rad_s),
            "frequency_hz": self.frequency_hz.tolist(),
            "real": self.response.real.tolist(),
            "imag": self.response.imag.tolist(),
            "peaks": [{"frequency_hz": p.frequency_hz, "label": p.label} for p in self.peaks],
        }

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2)

    def save(self, path) -> None:
        """Write :meth:`to_dict` as JSON, atomically."""
        from ..export import write_json

        write_json(path, self.to_dict())


def _structural_stiffness(model: RotorModel, system: LinearSystem, stations) -> np.ndarray:
    if not model.bearings:
        return system.stiffness.toarray()
    bare = assemble(model.free_free(), stations=stations)
    rows = np.searchsorted(bare.free_dofs, system.free_dofs)
    return bare.stiffness.toarray()[np.ix_(rows, rows)]


def _dense_matrices(system: LinearSystem, speed: float):
    return (system.stiffness_at(speed).toarray(), system.mass.toarray(),
            system.damping_at(speed).toarray())


def harmonic_solutions(system: LinearSystem, speed_rad_s: float, omegas: np.ndarray,
                       load: np.ndarray, structural_stiffness: np.ndarray | None = None,
                       loss_factor: float = 0.0) -> np.ndarray:
    """Complex responses (n_freq, n_dofs) to one harmonic load vector at each frequency.

    ``omegas`` in rad/s, all > 0; ``structural_stiffness`` (dense, over the free DOF) gets
    the loss factor (default: the whole stiffness).
    """
    stiffness, mass, damping = _dense_matrices(system, speed_rad_s)
    if structural_stiffness is None:
        structural_stiffness = stiffness
    base = stiffness + 1j * loss_factor * structural_stiffness
    filters = system.filters
    out = np.empty((len(omegas), system.n_dofs), dtype=complex)
    for start in range(0, len(omegas), _BATCH):
        w = omegas[start:start + _BATCH]
        z = base[None] - w[:, None, None] ** 2 * mass[None] + 1j * w[:, None, None] * damping
        if len(filters):
            z[:, filters.dofs, filters.dofs] -= filters.gain[None, :] / (
                1.0 + 1j * w[:, None] * filters.time_constant[None, :])
        try:
            out[start:start + len(w)] = np.linalg.solve(
                z, np.broadcast_to(load.astype(complex), (len(w), len(load)))[:, :, None]
            )[:, :, 0]
        except np.linalg.LinAlgError:
            raise AnalysisError(
                "modal test: the dynamic stiffness is singular between "
                f"{w[0] / (2 * np.pi):g} and {w[-1] / (2 * np.pi):g} Hz (an undamped "
                "natural frequency on the grid); give a loss factor > 0 or move the grid"
            ) from None
    return out


def _accelerance_at_rest(system: LinearSystem, speed: float, i_in: int, i_out: int) -> complex:
    """lim_{w->0} -w^2 H: zero for a supported rotor, the rigid-body mass line if free."""
    stiffness, mass, _ = _dense_matrices(system, speed)
    rigid = la.null_space(stiffness, rcond=1e-10)
    if rigid.shape[1] == 0:
        return 0.0
    modal_mass = rigid.T @ mass @ rigid
    return complex(rigid[i_out] @ np.linalg.solve(modal_mass, rigid[i_in]))


def _receptance_at_rest(system: LinearSystem, speed: float, load, i_out: int) -> complex:
    """Static compliance; not a number for a free rotor (it moves away)."""
    stiffness = system.stiffness_at(speed).toarray()
    if la.null_space(stiffness, rcond=1e-10).shape[1]:
        return complex(np.nan)
    return complex(np.linalg.solve(stiffness, load)[i_out])


@guard_numerics("modal test")
def modal_test(
    model: RotorModel,
    input: tuple,
    output: tuple,
    frequencies_hz: Sequence[float],
    speed_rad_s: float = 0.0,
    free_free: bool = True,
    loss_factor: float = DEFAULT_LOSS_FACTOR,
    quantity: str = "accelerance",
) -> ModalTestResult:
    """Simulated impact test: FRF between two stations, its peaks named by energy share.

    Parameters
    ----------
    model
        The rotor; with ``free_free`` its bearings are removed.
    input, output
        ``(position_m, dof)`` on the shaft or ``(body, position_m, dof)``, body ``"shaft"``
        or the turbo's name; dof one of x, y, rx, ry. A force (N) or moment (N m) acts at
        the input; the acceleration (m/s^2, rad/s^2) or displacement is read at the output.
    frequencies_hz
        Excitation frequencies (Hz), >= 0 and increasing.
    speed_rad_s
        Rotor speed (rad/s); K(Omega) = K + Omega^2 K_c and Omega G enter.
    free_free
        Remove the bearings (the seed's test on soft supports).
    loss_factor
        Structural loss factor eta (1), >= 0.
    quantity
        ``"accelerance"`` (default, as an accelerometer measures) or ``"receptance"``.
    """
    in_body, in_pos, in_dof = parse_test_point(input, "input")
    out_body, out_pos, out_dof = parse_test_point(output, "output")
    if quantity not in QUANTITIES:
        raise AnalysisError(f"quantity must be one of {', '.join(QUANTITIES)}, got {quantity!r}")
    if not (np.isfinite(loss_factor) and loss_factor >= 0):
        raise AnalysisError(f"loss_factor must be >= 0, got {loss_factor!r}")
    freqs = np.asarray(frequencies_hz, dtype=float)
    if freqs.ndim != 1 or len(freqs) == 0 or not np.all(np.isfinite(freqs)):
        raise AnalysisError("frequencies_hz must be a non-empty 1-D list of finite values")
    if np.any(freqs < 0) or np.any(np.diff(freqs) <= 0):
        raise AnalysisError("frequencies_hz must be >= 0 and increase strictly")
    tested = model.free_free() if free_free else model
    stations = [(in_body, in_pos), (out_body, out_pos)]
    system = assemble(tested, stations=stations)
    i_in = system.dof_at((in_body, in_pos), in_dof, "input")
    i_out = system.dof_at((out_body, out_pos), out_dof, "output")
    structural = _structural_stiffness(tested, system, stations)
    load = np.zeros(system.n_dofs)
    load[i_in] = 1.0
    omegas = 2.0 * np.pi * freqs
    moving = omegas > 0
    solutions = np.zeros((len(freqs), system.n_dofs), dtype=complex)
    solutions[moving] = harmonic_solutions(system, float(speed_rad_s), omegas[moving], load,
                                           structural, loss_factor)
    if quantity == "accelerance":
        response = -omegas**2 * solutions[:, i_out]
        if not moving.all():
            response[~moving] = _accelerance_at_rest(system, float(speed_rad_s), i_in, i_out)
    else:
        response = solutions[:, i_out]
        if not moving.all():
            response[~moving] = _receptance_at_rest(system, float(speed_rad_s), load, i_out)
    peaks = _find_peaks(system, freqs, response, solutions)
    return ModalTestResult(
        speed_rad_s=float(speed_rad_s),
        frequency_hz=freqs,
        response=response,
        input=(in_body, in_pos, in_dof),
        output=(out_body, out_pos, out_dof),
        peaks=peaks,
        quantity=quantity,
        free_free=bool(free_free),
        loss_factor=float(loss_factor),
    )


def _find_peaks(system, freqs, response, solutions) -> tuple[FrfPeak, ...]:
    magnitude = np.abs(response)
    valid = np.isfinite(magnitude) & (magnitude > 0)
    level = np.full(len(magnitude), -np.inf)
    level[valid] = np.log10(magnitude[valid])
    floor = level[valid].min() if valid.any() else 0.0
    level[~valid] = floor
    indices, _ = find_peaks(level, prominence=PEAK_PROMINENCE_DECADES)
    peaks = []
    for k in indices:
        frequency = freqs[k]
        if 0 < k < len(freqs) - 1:
            # Parabola through the three points of log|A| around the grid maximum.
            left, centre, right = level[k - 1:k + 2]
            curvature = left - 2 * centre + right
            if curvature < 0:
                offset = 0.5 * (left - right) / curvature
                frequency = freqs[k] + offset * 0.5 * (freqs[k + 1] - freqs[k - 1])
        shares = kinetic_energy_shares(system, solutions[k])[0]
        peaks.append(FrfPeak(float(frequency), energy_label(shares), shares))
    return tuple(peaks)


def point_text(point: tuple[str, float, str]) -> str:
    """``"x at 0.3 m"`` or ``"x at turbo@0.3 m"`` for plot labels."""
    body, position, dof = point
    return f"{dof} at {station_text((body, position))} m"


__all__ = ["FrfPeak", "ModalTestResult", "harmonic_solutions", "modal_test",
           "parse_test_point", "point_text"]
