r"""Level-1 stability screening: the log decrement of the first forward mode at the
maximum continuous speed against applied aerodynamic cross-coupling, from zero to ten times
the anticipated :math:`Q_A` (Wachel, :mod:`rotormbs.report.api684`).

The cross-coupling is a stiffness :math:`K = Q\,[[0, 1], [-1, 0]]` on (x, y) (kxy = Q,
kyx = -Q): a tangential force that pushes a forward orbit (+x towards +y) along, so it
lowers the forward modes' damping. It acts at the stages' positions (each its share
:math:`q_i/Q_A`) when the ``[stability]`` table gives them, else at mid-span between the
bearings. The mode is followed over Q by its shape (MAC), starting from the lowest
forward mode without cross-coupling; :math:`Q_0`, where its log decrement crosses zero,
is found by root finding between sweep points.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import scipy.sparse as sp
from scipy.optimize import brentq

from ..errors import AnalysisError
from ..linear.assembly import LinearSystem, assemble
from ..linear.campbell import mac_matrix
from ..linear.modal import ModalResult, modal
from ..model import RotorModel
from ..model.stability import StabilityInputs
from ..units import rpm_to_rad_s
from . import api684
from .unbalance import journal_static_loads_kg

#: Sweep points from 0 to 10 Q_A (Q_A is the third).
SWEEP_POINTS = 21
SWEEP_RANGE = 10.0
_CANDIDATE_MODES = 16


@dataclass(frozen=True, eq=False)
class Level1Result:
    """Log decrement of the first forward mode over applied cross-coupling.

    Attributes
    ----------
    speed_rpm
        Rotor speed of the analysis (the maximum continuous speed) (rpm).
    wachel_speed_rpm
        Speed N of the Wachel formula (rpm).
    stage_cross_coupling_n_m
        q_i of every stage (N/m); their sum is ``anticipated_n_m`` (Q_A).
    stations_m, shares
        Where the cross-coupling acts (m) and the share of Q at each.
    applied_n_m, log_decrement, damped_frequency_rad_s
        The sweep: Q (N/m), the tracked mode's log decrement and damped frequency (rad/s).
    q0_n_m
        Q at zero log decrement (N/m); ``None`` when the log decrement stays positive up to
        10 Q_A (Q_0/Q_A is then reported as more than 10).
    """

    speed_rpm: float
    wachel_speed_rpm: float
    machine: str
    stage_cross_coupling_n_m: tuple[float, ...]
    stations_m: tuple[float, ...]
    shares: tuple[float, ...]
    applied_n_m: np.ndarray
    log_decrement: np.ndarray
    damped_frequency_rad_s: np.ndarray
    q0_n_m: float | None

    @property
    def anticipated_n_m(self) -> float:
        return float(sum(self.stage_cross_coupling_n_m))

    @property
    def log_decrement_at_qa(self) -> float:
        return float(np.interp(self.anticipated_n_m, self.applied_n_m, self.log_decrement))

    @property
    def q0_over_qa(self) -> float:
        """Q_0/Q_A; the sweep's top (10) as a lower bound when Q_0 was not reached."""
        if self.q0_n_m is None:
            return SWEEP_RANGE
        return self.q0_n_m / self.anticipated_n_m

    @property
    def passed(self) -> bool:
        return api684.level1_passes(self.q0_over_qa, self.log_decrement_at_qa)

    def to_dict(self) -> dict:
        return {
            "speed_rpm": self.speed_rpm,
            "wachel_speed_rpm": self.wachel_speed_rpm,
            "machine": self.machine,
            "stage_cross_coupling_n_m": list(self.stage_cross_coupling_n_m),
            "anticipated_cross_coupling_n_m": self.anticipated_n_m,
            "stations_m": list(self.stations_m),
            "shares": list(self.shares),
            "applied_cross_coupling_n_m": self.applied_n_m.tolist(),
            "log_decrement": self.log_decrement.tolist(),
            "damped_frequency_rad_s": self.damped_frequency_rad_s.tolist(),
            "q0_n_m": self.q0_n_m,
            "q0_over_qa": self.q0_over_qa,
            "q0_over_qa_is_lower_bound": self.q0_n_m is None,
            "log_decrement_at_qa": self.log_decrement_at_qa,
            "criteria": {"min_q0_over_qa": api684.LEVEL1_MIN_Q0_OVER_QA,
                         "min_log_decrement_at_qa": api684.LEVEL1_MIN_LOG_DECREMENT},
            "passed": self.passed,
        }


def cross_coupling_matrix(system: LinearSystem, stations, shares) -> sp.csr_matrix:
    """Unit cross-coupling (per N/m of Q) on the free DOF: kxy = share, kyx = -share."""
    rows, cols, values = [], [], []
    for number, (z, share) in enumerate(zip(stations, shares, strict=True), start=1):
        ix = system.dof_at(z, "x", f"cross-coupling station {number}")
        iy = system.dof_at(z, "y", f"cross-coupling station {number}")
        rows += [ix, iy]
        cols += [iy, ix]
        values += [share, -share]
    return sp.csr_matrix((values, (rows, cols)), shape=(system.n_dofs, system.n_dofs))


def _first_forward(result: ModalResult) -> int:
    for k, whirl in enumerate(result.whirl):
        if whirl == "forward":
            return k
    raise AnalysisError(f"level-1 stability: no forward mode at {result.speed_rad_s:g} rad/s")


def _follow(result: ModalResult, previous_shape: np.ndarray) -> int:
    return int(np.argmax(mac_matrix(previous_shape[:, None], result.mode_shapes)[0]))


def level1_sweep(model: RotorModel, stability: StabilityInputs, mcs_rpm: float
                 ) -> Level1Result:
    """Level-1 sweep at the maximum continuous speed ``mcs_rpm`` (module docstring)."""
    wachel_rpm = stability.speed_rpm or mcs_rpm
    q_stage = tuple(api684.stage_cross_coupling_n_m(
        stability.machine, s.power, s.diameter, s.height, wachel_rpm, s.density_ratio)
        for s in stability.stages)
    q_a = sum(q_stage)
    if stability.stages[0].position is not None:
        stations = tuple(float(s.position) for s in stability.stages)
        shares = tuple(q / q_a for q in q_stage)
    else:
        journals, _ = journal_static_loads_kg(model)
        stations, shares = (0.5 * (journals[0] + journals[1]),), (1.0,)
    system = assemble(model, stations=stations)
    unit = cross_coupling_matrix(system, stations, shares)
    speed = rpm_to_rad_s(mcs_rpm)

    def modes_at(q):
        coupled = replace(system, stiffness=(system.stiffness + q * unit).tocsr())
        return modal(coupled, speed, n_modes=_CANDIDATE_MODES)

    applied = np.linspace(0.0, SWEEP_RANGE * q_a, SWEEP_POINTS)
    results = [modes_at(0.0)]
    tracked = [_first_forward(results[0])]
    for q in applied[1:]:
        current = modes_at(q)
        tracked.append(_follow(current, results[-1].mode_shapes[:, tracked[-1]]))
        results.append(current)
    log_dec = np.array([r.log_decrement[k] for r, k in zip(results, tracked, strict=True)])
    freq = np.array([r.damped_frequency_rad_s[k] for r, k in zip(results, tracked,
                                                                     strict=True)])
    q0 = None
    if log_dec[0] <= 0.0:
        q0 = 0.0
    else:
        for i in range(len(applied) - 1):
            if log_dec[i + 1] <= 0.0 < log_dec[i]:
                shape = results[i].mode_shapes[:, tracked[i]]

                def log_dec_at(q, shape=shape):
                    current = modes_at(q)
                    return float(current.log_decrement[_follow(current, shape)])

                q0 = brentq(log_dec_at, applied[i], applied[i + 1], xtol=1e-9 * q_a)
                break
    return Level1Result(float(mcs_rpm), float(wachel_rpm), stability.machine, q_stage,
                        stations, shares, applied, log_dec, freq, q0)
