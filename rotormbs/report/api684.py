r"""Formulas of the API rotordynamic checks, as implemented here.

Sources: API Standard 617, *Axial and Centrifugal Compressors and Expander-compressors*,
8th edition (2014), and API Recommended Practice 684, *Rotordynamic Tutorial: Lateral
Critical Speeds, Unbalance Response, Stability, Train Torsionals, and Rotor Balancing*,
2nd edition (2005). The standards' own text was not available to check while writing this
module, so no clause numbers are given; each formula below says where its form comes from
and what was checked.

- Test unbalance (SI form): :math:`U = 6350\,W/N` in g mm, :math:`W` the static load
  (kg) the unbalance is based on, :math:`N` the maximum continuous speed (rpm); the US form
  :math:`U = 4\,W/N` (oz in, W in lb) is the same rule: 4 oz in/lb = 4 x 28.35 g x 25.4 mm
  / 0.4536 kg = 6350 g mm/kg. Whether the analysis applies a multiple of it is a choice
  of the caller (``multiple``).
- Amplification factor from the half-power points of a response peak,
  :math:`AF = N_c / (N_2 - N_1)`, :math:`N_{1,2}` where the amplitude is 0.707 of the
  peak's; for one viscously damped mode :math:`AF \approx 1/(2\zeta)`.
- Required separation margin (percent), for :math:`AF \ge 2.5`:
  below the minimum operating speed :math:`\min(16,\ 17\,(1 - 1/(AF - 1.5)))`, above the
  maximum continuous speed :math:`\min(26,\ 10 + 17\,(1 - 1/(AF - 1.5)))`; none for
  :math:`AF < 2.5`. This is the form of the API 617 7th/8th-edition rule as commonly
  quoted (and as ROSS implements it); a variant with a 15 % / 5 % band for
  :math:`2.5 \le AF \le 3.55` and :math:`16 - 6/(AF - 1.5)` below was *not* used: it jumps
  at AF = 3.55 (5 % to 13.1 % below, 15 % to 18.7 % above), which a margin rule should not.
- Vibration limit :math:`A_1 = 25.4\sqrt{12000/N}` um peak-to-peak, capped at 25.4 um
  (N the maximum continuous speed, rpm).
- Anticipated cross-coupling (Wachel's formula as adopted by API 617/684):
  :math:`q_A = B\,C\,P\,(\rho_d/\rho_s) / (D\,H\,N)` summed over the stages, :math:`B = 3`
  for compressors (:math:`B = 1.5` and no density ratio for turbines). The constant is the
  torque per power: :math:`C = 60/(2\pi) = 9.549` with :math:`P` in W, :math:`D, H` in m
  and :math:`N` in rpm gives N/m (:math:`q = B\,T\,(\rho_d/\rho_s)/(D H)`, :math:`T =
  P/\Omega`); the US form's :math:`C = 63` (hp, in, rpm) gives klbf/in, because
  63,025 lbf in is the torque of 1 hp at 1 rpm. The same :math:`C = 9.55` with P in kW and
  D, H in mm would give MN/mm, not N/mm or kN/mm: only the base-SI reading is used here.
- Level-1 screening, as implemented: a level-2 analysis is required when
  :math:`Q_0/Q_A < 2` or when the log decrement of the first forward mode at :math:`Q_A`
  is below 0.1. The CSR-vs-mean-gas-density criterion of the same screening is not
  implemented.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from ..errors import AnalysisError

#: Half-power amplitude ratio of the API amplification factor.
HALF_POWER_RATIO = 0.707
#: SI test-unbalance constant (g mm per kg of static load, times rpm).
UNBALANCE_CONSTANT_G_MM_RPM_PER_KG = 6350.0
#: Amplification factor from which a separation margin is required.
AF_MARGIN_THRESHOLD = 2.5
#: Torque per power, 60/(2 pi): N m per (W / rpm).
WACHEL_C_SI = 60.0 / (2.0 * math.pi)
WACHEL_B = {"compressor": 3.0, "turbine": 1.5}
LEVEL1_MIN_Q0_OVER_QA = 2.0
LEVEL1_MIN_LOG_DECREMENT = 0.1


def standard_unbalance_kg_m(static_load_kg: float, mcs_rpm: float, multiple: float = 1.0) -> float:
    """Test unbalance ``multiple x 6350 W/N`` g mm, returned in kg m.

    Parameters
    ----------
    static_load_kg
        Static load W (kg) the unbalance is based on (a journal's, or their sum).
    mcs_rpm
        Maximum continuous speed N (rpm).
    multiple
        Factor applied to the 6350 W/N rule (1: the rule itself).
    """
    if not (static_load_kg > 0 and mcs_rpm > 0 and multiple > 0):
        raise AnalysisError(
            f"test unbalance: load, speed and multiple must be positive, got W = "
            f"{static_load_kg:g} kg, N = {mcs_rpm:g} rpm, multiple {multiple:g}")
    return multiple * UNBALANCE_CONSTANT_G_MM_RPM_PER_KG * static_load_kg / mcs_rpm * 1e-6


def vibration_limit_um_pp(mcs_rpm: float) -> float:
    """API vibration limit 25.4 sqrt(12000/N) um peak-to-peak, capped at 25.4 um."""
    if not mcs_rpm > 0:
        raise AnalysisError(f"vibration limit: speed must be positive, got {mcs_rpm:g} rpm")
    return min(25.4, 25.4 * math.sqrt(12000.0 / mcs_rpm))


def required_separation_margin(af: float) -> tuple[float, float]:
    """Required separation margins (percent) ``(below_minimum, above_maximum)`` for an
    amplification factor (see the module docstring for the form used)."""
    if not af >= AF_MARGIN_THRESHOLD:
        return 0.0, 0.0
    share = 17.0 * (1.0 - 1.0 / (af - 1.5))
    return min(16.0, share), min(26.0, 10.0 + share)


def actual_separation_margin(critical_rpm: float, min_rpm: float, max_rpm: float) -> float:
    """Distance (percent) of a critical speed from the operating range: below it as a
    share of the minimum speed, above it as a share of the maximum continuous speed;
    negative inside the range (by the distance to the nearer edge)."""
    if critical_rpm <= min_rpm:
        return 100.0 * (min_rpm - critical_rpm) / min_rpm
    if critical_rpm >= max_rpm:
        return 100.0 * (critical_rpm - max_rpm) / max_rpm
    return -100.0 * min(critical_rpm - min_rpm, max_rpm - critical_rpm) / max_rpm


def stage_cross_coupling_n_m(machine: str, power_w: float, diameter_m: float,
                             height_m: float, speed_rpm: float,
                             density_ratio: float = 1.0) -> float:
    """Wachel's anticipated cross-coupling of one stage (N/m), base-SI form
    ``B C P (rho_d/rho_s) / (D H N)`` with C = 60/(2 pi) (module docstring)."""
    if machine not in WACHEL_B:
        raise AnalysisError(f"machine must be one of {', '.join(WACHEL_B)}, got {machine!r}")
    if machine == "turbine" and density_ratio != 1.0:
        raise AnalysisError("the Wachel turbine form has no density ratio")
    return (WACHEL_B[machine] * WACHEL_C_SI * power_w * density_ratio
            / (diameter_m * height_m * speed_rpm))


def level1_passes(q0_over_qa: float, log_decrement_at_qa: float) -> bool:
    """Level-1 screening as implemented: Q_0/Q_A >= 2 and log decrement at Q_A >= 0.1."""
    return (q0_over_qa >= LEVEL1_MIN_Q0_OVER_QA
            and log_decrement_at_qa >= LEVEL1_MIN_LOG_DECREMENT)


@dataclass(frozen=True)
class ResonancePeak:
    """One resonance of an amplitude-vs-speed curve.

    ``speed`` is the peak's speed and ``lower``, ``upper`` the half-power (0.707) speeds
    (same unit as the grid, ``None`` where the curve does not fall to 0.707 of the peak
    inside the grid); ``amplitude`` the peak amplitude (unit of the curve).
    """

    speed: float
    amplitude: float
    lower: float | None
    upper: float | None

    @property
    def amplification_factor(self) -> float | None:
        """N_c / (N_2 - N_1), or ``None`` when a half-power point is missing."""
        if self.lower is None or self.upper is None:
            return None
        return self.speed / (self.upper - self.lower)


def resonance_peaks(amplitude: Callable[[np.ndarray], np.ndarray],
                    speeds: np.ndarray) -> list[ResonancePeak]:
    """Peaks of ``amplitude(speeds)`` with their half-power speeds.

    The grid ``speeds`` (increasing) finds interior local maxima; each is then located by a
    bounded scalar search between its grid neighbours and its half-power points by root
    finding on the continuous curve between the peak and the first grid point on each side
    below 0.707 of it, so the result does not depend on the grid once the grid separates
    the peaks. A rise at the end of the grid is not a peak.
    """
    speeds = np.asarray(speeds, dtype=float)
    values = np.asarray(amplitude(speeds), dtype=float)

    def scalar(s):
        return float(amplitude(np.array([s]))[0])

    peaks = []
    for i in range(1, len(speeds) - 1):
        if not (values[i] > values[i - 1] and values[i] >= values[i + 1]):
            continue
        found = minimize_scalar(lambda s: -scalar(s), bounds=(speeds[i - 1], speeds[i + 1]),
                                method="bounded", options={"xatol": 1e-10 * speeds[i + 1]})
        peak_speed, peak = float(found.x), -float(found.fun)
        if peak < values[i]:
            peak_speed, peak = float(speeds[i]), float(values[i])
        level = HALF_POWER_RATIO * peak

        def crossing(indices, peak_speed=peak_speed, level=level):
            for j in indices:
                if values[j] < level:
                    return brentq(lambda s: scalar(s) - level, *sorted((speeds[j], peak_speed)),
                                  xtol=1e-12 * peak_speed, rtol=1e-13)
            return None

        lower = crossing(range(i - 1, -1, -1))
        upper = crossing(range(i + 1, len(speeds)))
        peaks.append(ResonancePeak(peak_speed, peak, lower, upper))
    return peaks
