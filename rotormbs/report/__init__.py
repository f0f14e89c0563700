"""Industry checks from the linear model: API unbalance response with amplification factors
and separation margins, the undamped critical speed map, level-1 stability.

``rotormbs.report.run(model, operating_rpm, ...)`` runs them and returns an
:class:`ApiReport`; :func:`write_report` writes ``report.json``, the plots and
``report.md``. Formulas, their editions and what could not be checked:
:mod:`rotormbs.report.api684`. Linear model only.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import AnalysisError
from ..model import RotorModel
from ..model.stability import StabilityInputs
from . import api684
from .stability import Level1Result, level1_sweep
from .ucs import CriticalSpeedMap, critical_speed_map
from .unbalance import UnbalanceCase, unbalance_cases
from .write import write_report

__all__ = ["ApiReport", "api684", "run", "write_report"]


@dataclass(frozen=True, eq=False)
class ApiReport:
    """Results of :func:`run` (speeds in rpm, amplitudes in um peak-to-peak)."""

    model_name: str
    operating_rpm: tuple[float, float]
    vibration_limit_um_pp: float
    unbalance: tuple[UnbalanceCase, ...]
    critical_speed_map: CriticalSpeedMap
    level1: Level1Result | None
    unbalance_multiple: float
    clearance_fraction: float

    @property
    def failures(self) -> list[str]:
        """One line per failed criterion (empty: every criterion passed)."""
        lines = []
        for case in self.unbalance:
            for station in case.stations:
                where = f"mode {case.mode} case, {station.kind} {station.position_m:g} m"
                for check in station.peaks:
                    if check.verdict == "fail":
                        lines.append(f"{where}: peak at {check.peak.speed:.0f} rpm "
                                     f"(AF {check.peak.amplification_factor:.3g}) has margin "
                                     f"{check.actual_margin_percent:.1f} %, needs more")
                if not station.within_limit:
                    lines.append(f"{where}: {station.largest_in_range_um_pp:.3g} um p-p exceeds"
                                 f" {station.limit_um_pp:.3g} um p-p")
        if self.level1 is not None and not self.level1.passed:
            lines.append(f"level-1 stability: Q_0/Q_A = {self.level1.q0_over_qa:.3g}, log "
                         f"decrement at Q_A = {self.level1.log_decrement_at_qa:.3g}")
        return lines

    def to_dict(self) -> dict:
        return {
            "model": self.model_name,
            "operating_range_rpm": list(self.operating_rpm),
            "vibration_limit_um_pp": self.vibration_limit_um_pp,
            "unbalance_multiple": self.unbalance_multiple,
            "clearance_fraction": self.clearance_fraction,
            "unbalance_response": [case.to_dict() for case in self.unbalance],
            "undamped_critical_speed_map": self.critical_speed_map.to_dict(),
            "level1_stability": None if self.level1 is None else self.level1.to_dict(),
            "failures": self.failures,
            "passed": not self.failures,
        }


def run(model: RotorModel, operating_rpm: tuple[float, float], *,
        stability: StabilityInputs | None = None, probes=None, clearances=(),
        clearance_fraction: float = 0.75, n_modes: int = 2, max_rpm: float | None = None,
        unbalance_multiple: float = 1.0,
        stiffness_range_n_m: tuple[float, float] | None = None) -> ApiReport:
    """All checks of the report.

    Parameters
    ----------
    model
        The rotor (two load-carrying bearings for the test unbalance).
    operating_rpm
        ``(minimum operating speed, maximum continuous speed)`` (rpm).
    stability
        The ``[stability]`` table (:func:`rotormbs.model.stability.load_stability`);
        ``None`` skips the level-1 screening.
    probes, clearances, clearance_fraction, n_modes, max_rpm, unbalance_multiple
        See :func:`rotormbs.report.unbalance.unbalance_cases`.
    stiffness_range_n_m
        Support-stiffness range (N/m) of the critical speed map.
    """
    low, high = (float(v) for v in operating_rpm)
    if not 0 < low <= high:
        raise AnalysisError(f"operating range: expected 0 < MIN <= MAX rpm, got {low:g} to "
                            f"{high:g} rpm")
    cases = unbalance_cases(model, (low, high), n_modes=n_modes, probes=probes,
                            clearances=clearances, clearance_fraction=clearance_fraction,
                            max_rpm=max_rpm, multiple=unbalance_multiple)
    ucs = critical_speed_map(model, high, stiffness_range_n_m=stiffness_range_n_m,
                             max_rpm=max_rpm)
    level1 = None if stability is None else level1_sweep(model, stability, high)
    return ApiReport(model.name, (low, high), api684.vibration_limit_um_pp(high), cases, ucs,
                     level1, unbalance_multiple, clearance_fraction)
