"""Active magnetic bearing: a PD-controlled, linearised magnet (one axis pair)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ModelError
from .validators import _non_negative, _number, _positive

MU_0 = 4e-7 * math.pi  # vacuum permeability (H/m)


@dataclass(frozen=True)
class MagneticBearingLaw:
    """Active magnetic bearing with a PD controller, one axis pair (x and y alike).

    The linearised magnet force is ``f = -k_s x - k_i i`` with the control current
    ``i = K_p x + K_d w``, ``w`` the (optionally filtered) velocity
    ``w = s x / (1 + s tau)``. Schweitzer & Maslen (2009), *Magnetic Bearings*, ch. 2 and 7:

    - position stiffness ``k_s = -mu0 N^2 A_g i0^2 cos(alpha) / g0^3`` (negative),
    - current gain ``k_i = mu0 N^2 A_g i0 cos(alpha) / g0^2``,
    - equivalent stiffness ``k_eq = k_s + k_i K_p``, damping ``c_eq = k_i K_d``.

    Parameters
    ----------
    gap
        Nominal air gap g0 (m).
    bias_current
        Bias current i0 (A).
    pole_area
        Pole face area A_g (m^2).
    turns
        Coil turns N.
    pole_angle_deg
        Angle alpha of a pole to the force axis (deg).
    kp
        Proportional gain (A/m).
    kd
        Derivative gain (A s/m).
    derivative_filter_time_constant
        tau (s) of the first-order roll-off of the derivative; 0 for an ideal PD law.
    saturation_current
        Largest control current (A), used by the multibody model; ``None`` for no limit.
    """

    gap: float
    bias_current: float
    pole_area: float
    turns: float
    kp: float
    kd: float
    pole_angle_deg: float = 22.5
    derivative_filter_time_constant: float = 0.0
    saturation_current: float | None = None

    def __post_init__(self):
        _positive("gap", self.gap, "m")
        _positive("bias_current", self.bias_current, "A")
        _positive("pole_area", self.pole_area, "m^2")
        _positive("turns", self.turns)
        _non_negative("kp", self.kp, "A/m")
        _non_negative("kd", self.kd, "A s/m")
        angle = _number("pole_angle_deg", self.pole_angle_deg, "deg")
        if not 0.0 <= angle < 90.0:
            raise ModelError(f"pole_angle_deg must be in [0, 90) deg, got {angle:g} deg")
        _non_negative("derivative_filter_time_constant", self.derivative_filter_time_constant, "s")
        if self.saturation_current is not None:
            _positive("saturation_current", self.saturation_current, "A")
        try:
            stiffness, gain = self.position_stiffness, self.current_gain
        except (OverflowError, ZeroDivisionError):
            stiffness, gain = -math.inf, math.inf
        if not (math.isfinite(stiffness) and math.isfinite(gain) and gain > 0.0):
            raise ModelError(
                f"gap {self.gap:g} m: the magnet's position stiffness k_s (gap**3) and current "
                f"gain k_i (gap**2) are not finite and non-zero in double precision, got "
                f"k_s = {stiffness:g} N/m, k_i = {gain:g} N/A; expected a gap of micrometres "
                "to millimetres"
            )

    @property
    def _magnet_constant(self) -> float:
        return MU_0 * self.turns**2 * self.pole_area * math.cos(math.radians(self.pole_angle_deg))

    @property
    def position_stiffness(self) -> float:
        """Negative position stiffness k_s (N/m)."""
        return -self._magnet_constant * self.bias_current**2 / self.gap**3

    @property
    def current_gain(self) -> float:
        """Force-current factor k_i (N/A)."""
        return self._magnet_constant * self.bias_current / self.gap**2

    @property
    def equivalent_stiffness(self) -> float:
        """Static stiffness k_s + k_i K_p (N/m); must be positive for a levitated rotor."""
        return self.position_stiffness + self.current_gain * self.kp

    @property
    def equivalent_damping(self) -> float:
        """Damping k_i K_d (N s/m) of the unfiltered law (low-frequency limit with a filter)."""
        return self.current_gain * self.kd

    def dynamic_stiffness(self, omega_rad_s):
        """Complex dynamic stiffness ``k_s + k_i (K_p + K_d i w / (1 + i w tau))`` (N/m)."""
        s = 1j * omega_rad_s
        tau = self.derivative_filter_time_constant
        return self.position_stiffness + self.current_gain * (self.kp + self.kd * s / (1 + s * tau))
