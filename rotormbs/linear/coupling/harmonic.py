r"""Harmonic response of a coupled or a direct structure–rotor system.

:math:`M\ddot q + (C + \Omega G)\dot q + K q = F e^{i\omega t}` solved on a grid of
excitation frequencies, the load in a structure member read from it, and the Rayleigh
damping :math:`C = \alpha M + \beta K` both systems use.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...errors import AnalysisError


@dataclass(frozen=True)
class RayleighDamping:
    r"""Proportional damping :math:`C = \alpha M + \beta K`.

    Parameters
    ----------
    mass_coefficient
        :math:`\alpha` (1/s).
    stiffness_coefficient
        :math:`\beta` (s).
    """

    mass_coefficient: float = 0.0
    stiffness_coefficient: float = 0.0

    def __post_init__(self):
        if self.mass_coefficient < 0 or self.stiffness_coefficient < 0:
            raise AnalysisError("damping: Rayleigh coefficients must not be negative")

    @classmethod
    def from_ratio(cls, ratio: float, low_hz: float, high_hz: float) -> RayleighDamping:
        r"""Damping ratio ``ratio`` exactly at ``low_hz`` and ``high_hz`` (Hz), a little
        less between: :math:`\zeta(\omega) = \alpha/(2\omega) + \beta\omega/2`."""
        if not 0 < low_hz < high_hz:
            raise AnalysisError(f"damping: expected 0 < low < high, got {low_hz}, {high_hz} Hz")
        w1, w2 = 2 * np.pi * low_hz, 2 * np.pi * high_hz
        return cls(2 * ratio * w1 * w2 / (w1 + w2), 2 * ratio / (w1 + w2))

    def ratio_at(self, omega_rad_s):
        """Modal damping ratio at a natural frequency (rad/s)."""
        return self.mass_coefficient / (2 * omega_rad_s) + self.stiffness_coefficient * \
            omega_rad_s / 2

    def matrix(self, mass: np.ndarray, stiffness: np.ndarray) -> np.ndarray:
        return self.mass_coefficient * mass + self.stiffness_coefficient * stiffness


class _HarmonicSystem:
    """Shared harmonic solution of M q'' + (C + Omega G) q' + K q = F e^{i w t}."""

    mass: np.ndarray
    damping: np.ndarray
    gyroscopic: np.ndarray
    stiffness: np.ndarray

    @property
    def n_dofs(self) -> int:
        return self.mass.shape[0]

    def harmonic_response(self, speed_rad_s: float, omegas_rad_s, load: np.ndarray,
                          gyroscopic: bool = True) -> np.ndarray:
        """Complex amplitudes (n_freq, n_dofs) for a load vector (n_dofs,) at each w (rad/s).

        The gyroscopic term is left out when ``gyroscopic`` is false.
        """
        w = np.asarray(omegas_rad_s, dtype=float)[:, None, None]
        spin = float(speed_rad_s) if gyroscopic else 0.0
        z = self.stiffness - w**2 * self.mass + 1j * w * (self.damping + spin * self.gyroscopic)
        try:
            return np.linalg.solve(z, np.broadcast_to(load.astype(complex)[:, None],
                                                      (len(w), self.n_dofs, 1)))[:, :, 0]
        except np.linalg.LinAlgError:
            raise AnalysisError(
                "coupled response: the dynamic stiffness is singular (an undamped natural "
                "frequency on the grid); add damping or move the grid"
            ) from None

    def member_load(self, member: str, speed_rad_s: float, frequencies_hz,
                    force_position: float, force=(1.0, 1.0), rotor: int = 0,
                    gyroscopic: bool = True) -> MemberLoad:
        """Load in a spring member (N) for point forces on a rotor, over frequency.

        Parameters
        ----------
        member
            Spring name.
        speed_rad_s
            Shaft speed :math:`\\omega_s` (rad/s).
        frequencies_hz
            Excitation frequencies (Hz).
        force_position
            Axial position (m) of the forces on the rotor.
        force
            Complex amplitudes (N) of the lateral (x) and vertical (y) forces.
        rotor
            Index of the rotor loaded.
        gyroscopic
            Include the gyroscopic matrix.
        """
        freqs = np.asarray(frequencies_hz, dtype=float)
        if freqs.ndim != 1 or len(freqs) == 0 or np.any(freqs < 0):
            raise AnalysisError("frequencies_hz must be a non-empty list of values >= 0")
        load = self.point_force(rotor, force_position, np.asarray(force, dtype=complex))
        rows = self.member_rows(member)
        omegas = 2 * np.pi * freqs
        member_load = self.harmonic_response(speed_rad_s, omegas, load, gyroscopic) @ rows.T
        static = np.linalg.solve(self.stiffness, load) @ rows.T
        return MemberLoad(member=member, speed_rad_s=float(speed_rad_s) if gyroscopic else 0.0,
                          frequency_hz=freqs, load=member_load, static_load=static)

    def member_rows(self, member: str) -> np.ndarray:  # pragma: no cover - interface
        raise NotImplementedError

    def point_force(self, rotor: int, position: float, force) -> np.ndarray:  # pragma: no cover
        raise NotImplementedError


@dataclass(frozen=True, eq=False)
class MemberLoad:
    """Load in a structural member over excitation frequency.

    Attributes
    ----------
    member
        Spring name.
    speed_rad_s
        Shaft speed used in the gyroscopic term (rad/s; 0 when it was left out).
    frequency_hz
        Excitation frequencies (Hz).
    load
        (n_freq, 2) complex member load, x (lateral) and y (vertical) components (N).
    static_load
        (2,) member load under the same forces applied statically (N).
    """

    member: str
    speed_rad_s: float
    frequency_hz: np.ndarray
    load: np.ndarray
    static_load: np.ndarray

    @property
    def amplification(self) -> np.ndarray:
        """(n_freq, 2) load amplification |F(w)| / |F_static| per direction (-)."""
        static = np.abs(self.static_load)
        if np.any(static == 0):
            raise AnalysisError(
                f"member {self.member!r}: its static load is zero in a direction; the load "
                "amplification is undefined there"
            )
        return np.abs(self.load) / static

    def to_dict(self) -> dict:
        amplification = self.amplification
        return {
            "member": self.member,
            "speed_rad_s": self.speed_rad_s,
            "static_load_n": {"x": abs(complex(self.static_load[0])),
                              "y": abs(complex(self.static_load[1]))},
            "lateral_amplification": amplification[:, 0].tolist(),
            "vertical_amplification": amplification[:, 1].tolist(),
        }
