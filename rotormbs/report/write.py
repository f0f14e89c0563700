"""Files of the API report: ``report.json``, the PNGs and ``report.md`` (tables and
figures). Every file is written atomically."""

from __future__ import annotations

from pathlib import Path

from ..export import write_json, write_text

_SOURCES = (
    "Sources: API Standard 617, 8th edition (2014); API RP 684, 2nd edition (2005). The "
    "standards' text was not available to check while this report's code was written: no "
    "clause numbers are given, and the forms used are stated in "
    "`rotormbs/report/api684.py` (separation margins: the min(16, 17(1 - 1/(AF - 1.5))) / "
    "min(26, 10 + 17(1 - 1/(AF - 1.5))) form; Wachel's C = 60/(2 pi) with W, m, rpm, N/m).")


def _number(value, digits: int = 4) -> str:
    return "-" if value is None else f"{value:.{digits}g}"


def _unbalance_section(report, figures: dict) -> list[str]:
    lines = ["## Unbalance response", "",
             f"Vibration limit A1 = 25.4 sqrt(12000/N) um, capped at 25.4 um: "
             f"**{report.vibration_limit_um_pp:.3g} um peak-to-peak** (N = "
             f"{report.operating_rpm[1]:g} rpm), held at the probes over the operating range. "
             f"Clearance stations: {report.clearance_fraction:g} of the diametral clearance, "
             f"peak-to-peak, over the whole sweep. Test unbalance {report.unbalance_multiple:g}"
             f" x 6350 W/N g mm per plane (W in kg, N the maximum continuous speed in rpm). "
             "All amplitudes are peak-to-peak (twice the orbit's major semi-axis).", ""]
    for case in report.unbalance:
        lines += [f"### Mode {case.mode} test unbalance "
                  f"(natural frequency at MCS {case.natural_frequency_rpm:.0f} rpm)", "",
                  "| plane (m) | W (kg) | unbalance (g mm) | phase (deg) |", "|---|---|---|---|"]
        for u, w in zip(case.unbalances, case.static_loads_kg, strict=True):
            lines.append(f"| {u.position:g} | {w:.4g} | {u.mass_eccentricity * 1e6:.4g} | "
                         f"{u.phase_deg:g} |")
        lines += ["", "| station | peak (rpm) | peak (um p-p) | N1 (rpm) | N2 (rpm) | AF | "
                  "SM required below / above (%) | SM actual (%) | verdict |",
                  "|---|---|---|---|---|---|---|---|---|"]
        for station in case.stations:
            for check in station.peaks:
                peak = check.peak
                lines.append(
                    f"| {station.kind} {station.position_m:g} m | {peak.speed:.0f} | "
                    f"{peak.amplitude:.3g} | {_number(peak.lower, 5)} | "
                    f"{_number(peak.upper, 5)} | {_number(peak.amplification_factor, 3)} | "
                    f"{_number(check.required_margin_below_percent, 3)} / "
                    f"{_number(check.required_margin_above_percent, 3)} | "
                    f"{check.actual_margin_percent:.1f} | {check.verdict} |")
        lines += ["", "| station | largest in range (um p-p) | limit (um p-p) | range (rpm) | "
                  "verdict |", "|---|---|---|---|---|"]
        for station in case.stations:
            low, high = station.limit_speed_range_rpm
            lines.append(f"| {station.kind} {station.position_m:g} m | "
                         f"{station.largest_in_range_um_pp:.3g} | {station.limit_um_pp:.3g} | "
                         f"{low:g}-{high:g} | {'pass' if station.within_limit else 'fail'} |")
        lines += ["", f"![mode {case.mode} unbalance response]({figures[case.mode]})", ""]
    return lines


def _ucs_section(report, figure: str) -> list[str]:
    ucs = report.critical_speed_map
    lines = ["## Undamped critical speed map", "",
             "Natural frequencies at rest (no gyroscopic or centrifugal terms), every bearing "
             "replaced by the same isotropic undamped spring; bearing curves are each "
             "bearing's synchronous stiffness against speed.", "",
             "| support stiffness (N/m) | " + " | ".join(
                 f"mode {j + 1} (rpm)" for j in range(ucs.critical_speeds_rpm.shape[1])) + " |",
             "|---" * (ucs.critical_speeds_rpm.shape[1] + 1) + "|"]
    for i in range(0, len(ucs.support_stiffness_n_m), 5):
        lines.append(f"| {ucs.support_stiffness_n_m[i]:.3g} | " + " | ".join(
            f"{v:.0f}" for v in ucs.critical_speeds_rpm[i]) + " |")
    return lines + ["", f"![undamped critical speed map]({figure})", ""]


def _level1_section(report, figure: str | None) -> list[str]:
    level1 = report.level1
    if level1 is None:
        return ["## Level-1 stability", "",
                "Not run: the model file has no `[stability]` table.", ""]
    bound = ">= " if level1.q0_n_m is None else ""
    return [
        "## Level-1 stability", "",
        f"{level1.machine}, Wachel speed {level1.wachel_speed_rpm:g} rpm, analysis at "
        f"{level1.speed_rpm:g} rpm; cross-coupling at "
        + ", ".join(f"{z:g} m ({s:.3g})" for z, s in zip(level1.stations_m, level1.shares,
                                                          strict=True)) + ".", "",
        "| quantity | value | criterion | verdict |", "|---|---|---|---|",
        f"| Q_A (N/m) | {level1.anticipated_n_m:.4g} | | |",
        f"| Q_0 (N/m) | {_number(level1.q0_n_m)} | | |",
        f"| Q_0/Q_A | {bound}{level1.q0_over_qa:.3g} | >= 2 | "
        f"{'pass' if level1.q0_over_qa >= 2 else 'fail'} |",
        f"| log decrement at Q_A | {level1.log_decrement_at_qa:.3g} | >= 0.1 | "
        f"{'pass' if level1.log_decrement_at_qa >= 0.1 else 'fail'} |", "",
        f"![level-1 stability]({figure})", ""]


def write_report(report, out, command: str = "") -> list[Path]:
    """Write ``report.json``, the PNGs and ``report.md`` into ``out``; returns the paths."""
    from ..plot_report import plot_critical_speed_map, plot_level1, plot_unbalance_case

    out = Path(out)
    written = [write_json(out / "report.json", report.to_dict())]
    figures = {}
    for case in report.unbalance:
        name = f"unbalance_mode{case.mode}.png"
        plot_unbalance_case(case, report.operating_rpm, out / name,
                            title=f"{report.model_name}: mode {case.mode} test unbalance")
        figures[case.mode] = name
        written.append(out / name)
    plot_critical_speed_map(report.critical_speed_map, report.operating_rpm,
                            out / "ucs_map.png",
                            title=f"{report.model_name}: undamped critical speed map")
    written.append(out / "ucs_map.png")
    level1_figure = None
    if report.level1 is not None:
        plot_level1(report.level1, out / "level1_stability.png",
                    title=f"{report.model_name}: level-1 stability")
        level1_figure = "level1_stability.png"
        written.append(out / level1_figure)
    failures = report.failures
    lines = [f"# API rotordynamic report: {report.model_name}", "",
             f"Operating range {report.operating_rpm[0]:g}-{report.operating_rpm[1]:g} rpm. "
             + (f"Regenerate: `{command}`." if command else ""), "", _SOURCES, "",
             "**Verdict: " + ("all criteria pass**" if not failures else
                              f"{len(failures)} criteria fail**"), ""]
    lines += [f"- {line}" for line in failures] + ([""] if failures else [])
    lines += _unbalance_section(report, figures)
    lines += _ucs_section(report, "ucs_map.png")
    lines += _level1_section(report, level1_figure)
    written.append(write_text(out / "report.md", "\n".join(lines)))
    return written
