"""Plots of the API report (:mod:`rotormbs.report`): unbalance response per case, the
undamped critical speed map, the level-1 stability sweep. Reads results, computes no
physics; every axis has units."""

from __future__ import annotations

import numpy as np

from .plot import _figure, save_figure


def plot_unbalance_case(case, operating_rpm, path=None, title: str = ""):
    """Peak-to-peak response (um) at each station vs speed (rpm), the operating range
    shaded, the vibration limit dashed, each peak's half-power points marked."""
    figure, axes = _figure()
    axes.axvspan(*operating_rpm, color="tab:green", alpha=0.12, label="operating range")
    for station in case.stations:
        line, = axes.plot(case.speeds_rpm, station.amplitude_um_pp,
                          label=f"{station.kind} {station.position_m:g} m")
        for check in station.peaks:
            peak = check.peak
            axes.plot(peak.speed, peak.amplitude, "o", color=line.get_color(), ms=4)
            for edge in (peak.lower, peak.upper):
                if edge is not None:
                    axes.plot(edge, 0.707 * peak.amplitude, "|", color=line.get_color(), ms=8)
        low, high = station.limit_speed_range_rpm
        axes.hlines(station.limit_um_pp, low, high, colors=line.get_color(),
                    linestyles="--", lw=0.9)
    axes.set_yscale("log")
    axes.set_xlabel("rotor speed (rpm)")
    axes.set_ylabel("response (um peak-to-peak)")
    axes.set_title(title or f"unbalance response, mode {case.mode} test unbalance")
    axes.grid(alpha=0.3, which="both")
    axes.legend(fontsize=8)
    if path is not None:
        save_figure(figure, path)
    return figure


def plot_critical_speed_map(result, operating_rpm, path=None, title: str = ""):
    """Undamped critical speeds (rpm) vs support stiffness (N/m), log-log, with the
    bearings' synchronous stiffness against speed and the operating speeds."""
    figure, axes = _figure()
    for j in range(result.critical_speeds_rpm.shape[1]):
        axes.loglog(result.support_stiffness_n_m, result.critical_speeds_rpm[:, j], "k-",
                    lw=1.2, label="undamped critical speeds" if j == 0 else None)
    for curve in result.bearings:
        speeds = curve.speeds_rpm
        keep = speeds > 0
        axes.loglog(curve.kxx_n_m[keep], speeds[keep], "-", lw=1.0,
                    label=f"{curve.name} kxx ({curve.position_m:g} m)")
        if not np.allclose(curve.kyy_n_m, curve.kxx_n_m):
            axes.loglog(curve.kyy_n_m[keep], speeds[keep], "--", lw=1.0,
                        label=f"{curve.name} kyy ({curve.position_m:g} m)")
    for speed, name in zip(operating_rpm, ("minimum operating", "maximum continuous"),
                           strict=True):
        axes.axhline(speed, color="tab:green", ls=":", lw=1.0, label=f"{name} speed")
    axes.set_xlim(result.support_stiffness_n_m[0], result.support_stiffness_n_m[-1])
    axes.set_xlabel("support stiffness (N/m)")
    axes.set_ylabel("critical speed (rpm)")
    axes.set_title(title or "undamped critical speed map")
    axes.grid(alpha=0.3, which="both")
    axes.legend(fontsize=7)
    if path is not None:
        save_figure(figure, path)
    return figure


def plot_level1(result, path=None, title: str = ""):
    """Log decrement of the first forward mode vs applied cross-coupling (N/m), with Q_A,
    Q_0 and the 0.1 criterion."""
    figure, axes = _figure()
    axes.plot(result.applied_n_m, result.log_decrement, "k.-", label="first forward mode")
    axes.axvline(result.anticipated_n_m, color="tab:orange", ls="--",
                 label=f"Q_A = {result.anticipated_n_m:.4g} N/m")
    if result.q0_n_m is not None:
        axes.axvline(result.q0_n_m, color="tab:red", ls=":",
                     label=f"Q_0 = {result.q0_n_m:.4g} N/m")
    axes.axhline(0.1, color="tab:blue", ls="--", lw=0.9, label="log decrement 0.1")
    axes.axhline(0.0, color="0.5", lw=0.8)
    axes.set_xlabel("applied cross-coupled stiffness Q (N/m)")
    axes.set_ylabel("log decrement (-)")
    axes.set_title(title or f"level-1 stability at {result.speed_rpm:g} rpm")
    axes.grid(alpha=0.3)
    axes.legend(fontsize=8)
    if path is not None:
        save_figure(figure, path)
    return figure
