"""``rotormbs verify geometric-stiffness --out DIR [--quick]``: the geometric-stiffness
verification cases (Kane spin-up beam, rotating Wright blade, Likins' gimbal).

Writes ``geometric_stiffness.json`` (every number, error, tolerance and verdict),
``kane_tip_deflection.png``, ``blade_frequencies.png``, ``gimbal_frequencies.png`` and
``geometric_stiffness.md`` (tables and the plots); exit code 1 if any check fails.
"""

from __future__ import annotations

import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..errors import AnalysisError
from .arguments import output_folder

CASES = ("geometric-stiffness",)

#: Tolerances of the checks (relative unless stated); sources in :func:`_kane_case` etc.
KANE_PEAK_TOLERANCE = 0.05
KANE_DIVERGENCE_RATIO = 10.0
KANE_RETURN_TOLERANCE_M = 0.01
BLADE_TOLERANCE = 0.01
GIMBAL_TOLERANCE = 0.01
GIMBAL_WITHOUT_K_DELTA_MIN_ERROR = 0.05
GIMBAL_PRINTED_EQ21_MIN_ERROR = 0.10


class ChecksFailed(AnalysisError):
    """Some verification checks failed; every file was written."""

    def __init__(self, failed: int, total: int, written):
        super().__init__(f"{failed} of {total} verification checks failed; see the report")
        self.written = written


@dataclass(frozen=True)
class Check:
    """One comparison: ``value`` against ``tolerance`` with the sense ``relation``."""

    case: str
    name: str
    value: float
    tolerance: float
    relation: str  # "<=" (error within tolerance) or ">=" (must differ by at least)

    @property
    def passed(self) -> bool:
        if not np.isfinite(self.value):
            return False
        return self.value <= self.tolerance if self.relation == "<=" else \
            self.value >= self.tolerance

    def to_dict(self) -> dict:
        return {"case": self.case, "name": self.name, "value": self.value,
                "relation": self.relation, "tolerance": self.tolerance,
                "verdict": "pass" if self.passed else "FAIL"}


def _progress(text: str) -> None:
    print(f"rotormbs verify: {text}", file=sys.stderr, flush=True)


def _plain(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def _kane_case(quick: bool):
    """Kane, Ryan & Banerjee (1987): (a) vs (c) peak within 5 %, (b) >= 10x max|(a)| by
    t = T, |(a)(T)| < 1 cm (the targets of tests/test_verify_kane.py)."""
    from ..verify.kane import compare_spinup_models

    runs = ((6.0, 1e-2, 16.0),) if quick else ((6.0, 5e-3, 20.0), (4.0, 5e-3, 20.0))
    checks, summary, histories = [], [], {}
    for final_speed, step, end_time in runs:
        start = time.perf_counter()
        comparison = compare_spinup_models(final_speed, n_elements_exudyn=10, step_size=step,
                                           n_elements_linear=10, n_modes=16,
                                           end_time=end_time)
        results = comparison.pop("results")
        comparison["exudyn_step_size_s"] = step
        comparison["exudyn_elements"] = 10
        comparison["wall_time_s"] = {k: r.wall_time for k, r in results.items()}
        _progress(f"Kane Omega_s = {final_speed:g} rad/s done "
                  f"({time.perf_counter() - start:.0f} s)")
        summary.append(comparison)
        histories[final_speed] = results
        label = f"Omega_s = {final_speed:g} rad/s"
        checks += [
            Check("kane", f"{label}: abs(peak (c) / peak (a) - 1)",
                  abs(comparison["peak_relative_difference"]), KANE_PEAK_TOLERANCE, "<="),
            Check("kane", f"{label}: abs((b)(T)) / max abs((a)) up to T",
                  comparison["ratio_b_at_T_to_max_a"], KANE_DIVERGENCE_RATIO, ">="),
            Check("kane", f"{label}: abs((a)(T)) (m)", abs(comparison["at_T_a_m"]),
                  KANE_RETURN_TOLERANCE_M, "<="),
        ]
    return checks, summary, histories


def _blade_case(quick: bool):
    """Wright et al. (1982) / collocation: identified flap-1, flap-2 within 1 %."""
    from ..verify.blade import blade_frequency_sweep, mesh_convergence

    if quick:
        rows = blade_frequency_sweep((0, 3, 12), n_elements=20, record_time=4.0,
                                     progress=_progress)
        convergence = []
    else:
        rows = blade_frequency_sweep(tuple(range(13)), n_elements=24, record_time=6.0,
                                     progress=_progress)
        convergence = [mesh_convergence(speed, (8, 16, 32), progress=_progress)
                       for speed in (0.0, 12.0)]
    checks = []
    for row in rows:
        errors = row["error_vs_reference"]
        for mode in range(2):
            value = abs(errors[mode]) if errors is not None else float("nan")
            checks.append(Check("blade", f"Omega = {row['speed_rad_s']:g} rad/s: flap-{mode + 1}"
                                f" vs {row['reference_source']}", value, BLADE_TOLERANCE,
                                "<="))
    return checks, {"sweep": rows, "mesh_convergence": convergence}


def _gimbal_case(quick: bool):
    """Likins gimbal (seed 002): Exudyn vs eq. (18) with k_Delta within 1 %; eq. (18)
    without k_Delta off by > 5 % in some frequency, printed eq. (21) by > 10 % in all."""
    from ..verify.gimbal import GimbalParameters, compare_gimbal_frequencies

    params = replace(GimbalParameters(), gimbal_inertia=1e-3)
    end_time, step = (20.0, 2e-3) if quick else (100.0, 1e-3)
    out = compare_gimbal_frequencies(params, end_time=end_time, step_size=step)
    out["end_time_s"], out["step_size_s"] = end_time, step
    _progress(f"gimbal done ({out['wall_time_s']:.0f} s)")

    def worst(name, reduce):
        errors = out.get(name + "_relative_error")
        return float(reduce(np.abs(errors))) if errors is not None else float("nan")

    checks = [
        Check("gimbal", "max abs(Exudyn / eq. (18) with k_Delta - 1)", worst("eq18", np.max),
              GIMBAL_TOLERANCE, "<="),
        Check("gimbal", "max abs(Exudyn / eq. (18) without k_Delta - 1) (must differ)",
              worst("eq18_without_geometric_stiffness", np.max),
              GIMBAL_WITHOUT_K_DELTA_MIN_ERROR, ">="),
        Check("gimbal", "min abs(Exudyn / printed eq. (21) - 1) (must differ)",
              worst("eq21_printed", np.min), GIMBAL_PRINTED_EQ21_MIN_ERROR, ">="),
    ]
    return checks, out


# --- plots ---------------------------------------------------------------------------------


def plot_kane(histories: dict, path) -> Path:
    """Tip deflection (m) vs time (s) of models (a), (b), (c) on a symlog axis."""
    from ..plot import _figure, save_figure

    figure, axes = _figure()
    styles = {"a": ("-", "(a) Exudyn geometrically exact beam"),
              "b": (":", "(b) floating frame, no geometric stiffness"),
              "c": ("--", "(c) floating frame + geometric stiffness")}
    colors = ("tab:blue", "tab:orange")
    for color, (final_speed, results) in zip(colors, histories.items(), strict=False):
        for key, (style, label) in styles.items():
            result = results[key]
            axes.plot(result.time, result.tip_deflection, style, color=color, lw=1.2,
                      label=f"{label}, Omega_s = {final_speed:g} rad/s")
    axes.set_yscale("symlog", linthresh=1e-2)
    limit = 1e4
    axes.set_ylim(-limit, limit)
    clipped = [f"{final_speed:g} rad/s: {results['b'].value_at(15.0):.2g} m"
               for final_speed, results in histories.items()
               if abs(results["b"].value_at(15.0)) > limit]
    if clipped:
        axes.text(0.99, 0.98, "(b) clipped; at t = T: " + ", ".join(clipped),
                  transform=axes.transAxes, ha="right", va="top", fontsize=8)
    axes.axvline(15.0, color="0.5", lw=0.8)
    axes.set_xlabel("time (s)")
    axes.set_ylabel("tip deflection in the hub frame (m), symlog")
    axes.set_title("Kane spin-up beam: (b) diverges, (a) and (c) stay bounded (T = 15 s)")
    axes.grid(alpha=0.3)
    axes.legend(fontsize=7, loc="lower left")
    return save_figure(figure, path)


def plot_blade(rows: list[dict], path) -> Path:
    """Flap-1 and flap-2 (rad/s) vs hub speed (rad/s): Exudyn, linear model, tables."""
    from ..plot import _figure, save_figure
    from ..verify.blade import COLLOCATION_TABLE, WRIGHT_TABLE, linear_flap_frequencies

    figure, axes = _figure()
    fine = np.linspace(0.0, 12.0, 61)
    linear = np.array([linear_flap_frequencies(s) for s in fine])
    axes.plot(fine, linear[:, 0], color="0.5", lw=1, label="linear model K + Omega^2 K_c")
    axes.plot(fine, linear[:, 1], color="0.5", lw=1)
    for table, marker, label in ((WRIGHT_TABLE, "s", "Wright et al. 1982 (Bir 2009)"),
                                 (COLLOCATION_TABLE, "D", "Chebyshev collocation")):
        speeds = np.array(sorted(table))
        values = np.array([table[s] for s in speeds])
        axes.plot(speeds, values[:, 0], marker, mfc="none", color="k", ms=7, label=label)
        axes.plot(speeds, values[:, 1], marker, mfc="none", color="k", ms=7)
    speeds = np.array([r["speed_rad_s"] for r in rows])
    identified = np.array([r["identified_rad_s"] for r in rows])
    axes.plot(speeds, identified[:, 0], "o", color="tab:red", ms=4,
              label=f"Exudyn GE beam, {rows[0]['n_elements']} elements, identified")
    axes.plot(speeds, identified[:, 1], "o", color="tab:red", ms=4)
    axes.set_xlabel("hub speed Omega (rad/s)")
    axes.set_ylabel("flap natural frequency (rad/s)")
    axes.set_title("Rotating cantilever (Wright beam): flap-1 and flap-2")
    axes.grid(alpha=0.3)
    axes.legend(fontsize=8)
    return save_figure(figure, path)


def plot_gimbal(out: dict, path) -> Path:
    """Gimbal frequencies (rad/s): Exudyn against the linear equations of the seed."""
    from ..plot import _figure, save_figure

    figure, axes = _figure()
    series = (("identified", "o", "tab:red", "Exudyn, identified"),
              ("eq18", "s", "k", "eq. (18) with k_Delta"),
              ("eq18_without_geometric_stiffness", "^", "tab:blue", "eq. (18) without k_Delta"),
              ("eq21_printed", "v", "tab:orange", "eq. (21) as printed"))
    for offset, (key, marker, color, label) in zip((-0.15, -0.05, 0.05, 0.15), series,
                                                   strict=True):
        values = np.asarray(out[key])
        axes.plot(np.arange(1, values.size + 1) + offset, values, marker, color=color,
                  mfc="none" if key != "identified" else color, ms=7, label=label)
    axes.set_xticks([1, 2, 3])
    axes.set_xlabel("mode")
    axes.set_ylabel("natural frequency (rad/s)")
    axes.set_title("Likins gimbal, Omega = (3, 2, 1) rad/s")
    axes.grid(alpha=0.3)
    axes.legend(fontsize=8)
    return save_figure(figure, path)


# --- report --------------------------------------------------------------------------------


def _fmt(value, digits=4):
    return f"{value:.{digits}f}" if isinstance(value, float) else str(value)


def report_markdown(command: str, checks: list[Check], kane: list[dict], blade: dict,
                    gimbal: dict, wall: dict) -> str:
    """Markdown summary: the command, the verdicts, one table per case and the plots."""
    failed = sum(not c.passed for c in checks)
    lines = [
        "# Geometric stiffness verification",
        "",
        "Generated by",
        "",
        "```",
        command,
        "```",
        "",
        f"**{len(checks) - failed} of {len(checks)} checks passed.** "
        "Cases and sources: `rotormbs/verify/kane.py`, `rotormbs/verify/blade.py`, "
        "`rotormbs/verify/gimbal.py`; discussion in `docs/notes/geometric_stiffness.md`. "
        "Wall times (s): " + ", ".join(f"{k} {v:.0f}" for k, v in wall.items()) + ".",
        "",
        "| case | check | value | tolerance | verdict |",
        "|---|---|---|---|---|",
    ]
    for c in checks:
        lines.append(f"| {c.case} | {c.name} | {c.value:.4g} | {c.relation} {c.tolerance:g} "
                     f"| {'pass' if c.passed else '**FAIL**'} |")
    lines += [
        "",
        "## 1. Kane, Ryan & Banerjee (1987) spin-up beam",
        "",
        "Tip deflection in the hub frame; (a) Exudyn geometrically exact beam (10 elements), "
        "(b) linear floating frame without geometric stiffness, (c) with Omega^2 K_g.",
        "",
        "| Omega_s (rad/s) | h (s) | peak (a) (m) | peak (c) (m) | (c)/(a) - 1 | (a)(T) (m) "
        "| (c)(T) (m) | (b)(T) (m) |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for k in kane:
        lines.append(f"| {k['final_speed_rad_s']:g} | {k['exudyn_step_size_s']:g} "
                     f"| {k['peak_a_m']:.5f} | {k['peak_c_m']:.5f} "
                     f"| {100 * k['peak_relative_difference']:+.2f} % | {k['at_T_a_m']:.2e} "
                     f"| {k['at_T_c_m']:.2e} | {k['at_T_b_m']:.3g} |")
    lines += ["", "![Kane tip deflection](kane_tip_deflection.png)", "",
              "## 2. Rotating cantilever blade (Wright et al. 1982)", "",
              "L = 31.623 m, m = 100 kg/m, EI = 1e8 N m^2, hub radius 0 (rad/s = "
              "dimensionless). Identified: matrix pencil of the flap response of the "
              "Exudyn beam after a tip pulse at constant speed; linear: Hermite FE "
              "(40 elements) K + Omega^2 K_c; reference: Wright et al. (1982) via Bir (2009) "
              "Table 3a for Omega <= 5, Chebyshev collocation of the strong form above. "
              "The GE element interpolates linearly (second-order convergence, table "
              "below): the error is the mesh's and positive; 16 elements give flap-2 "
              "within 1 % only just, hence the element count used here.",
              "",
              "| Omega (rad/s) | elements | flap-1 Exudyn | flap-1 linear | flap-1 ref. "
              "| error | flap-2 Exudyn | flap-2 linear | flap-2 ref. | error | reference "
              "| wall (s) |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in blade["sweep"]:
        ident, lin, ref = r["identified_rad_s"], r["linear_rad_s"], r["reference_rad_s"]
        err = r["error_vs_reference"] or [float("nan")] * 2
        lines.append(f"| {r['speed_rad_s']:g} | {r['n_elements']} | {ident[0]:.4f} "
                     f"| {lin[0]:.4f} | {ref[0]:g} | {100 * err[0]:+.3f} % | {ident[1]:.4f} "
                     f"| {lin[1]:.4f} | {ref[1]:g} | {100 * err[1]:+.3f} % "
                     f"| {r['reference_source']} | {r['wall_time_s']:.0f} |")
    if blade["mesh_convergence"]:
        lines += ["", "Mesh convergence (error against the linear model, h = 2 ms):", "",
                  "| Omega (rad/s) | elements | flap-1 | error | flap-2 | error |",
                  "|---|---|---|---|---|---|"]
        for conv in blade["mesh_convergence"]:
            for n, f, e in zip(conv["element_counts"], conv["identified_rad_s"],
                               conv["error_vs_linear"], strict=True):
                lines.append(f"| {conv['speed_rad_s']:g} | {n} | {f[0]:.4f} "
                             f"| {100 * e[0]:+.3f} % | {f[1]:.4f} | {100 * e[1]:+.3f} % |")
            rates = ", ".join(f"{p:.2f}" for p in conv["convergence_rate"])
            lines.append(f"| {conv['speed_rad_s']:g} | observed order | | {rates} | | |")
    lines += ["", "![Blade frequencies](blade_frequencies.png)", "",
              "## 3. Likins' gimbal (seed 002)", "",
              f"Exudyn record {gimbal['end_time_s']:g} s, h = {gimbal['step_size_s']:g} s; "
              "gimbals 1e-3 kg m^2 (the seed's are massless).", "",
              "| model | omega_1 | omega_2 | omega_3 (rad/s) | Exudyn / model - 1 |",
              "|---|---|---|---|---|"]
    names = (("identified", "Exudyn (matrix pencil)"),
             ("exact_linearisation", "exact linearisation (gimbal inertia included)"),
             ("eq18", "eq. (18) with k_Delta"),
             ("eq18_without_geometric_stiffness", "eq. (18) without k_Delta"),
             ("eq21_printed", "eq. (21) as printed"))
    for key, label in names:
        values = gimbal[key]
        errors = gimbal.get(key + "_relative_error")
        err_text = ", ".join(f"{100 * e:+.3g} %" for e in errors) if errors is not None else ""
        lines.append(f"| {label} | {values[0]:.6f} | {values[1]:.6f} | {values[2]:.6f} "
                     f"| {err_text} |")
    lines += ["", "![Gimbal frequencies](gimbal_frequencies.png)", ""]
    return "\n".join(lines)


def _run(args) -> list[Path]:
    from ..export import write_json, write_text

    out = output_folder(args)
    command = f"rotormbs verify {args.model} --out {args.out}" + (" --quick" if args.quick
                                                                   else "")
    wall = {}
    start = time.perf_counter()
    kane_checks, kane, histories = _kane_case(args.quick)
    wall["kane"] = time.perf_counter() - start
    start = time.perf_counter()
    blade_checks, blade = _blade_case(args.quick)
    wall["blade"] = time.perf_counter() - start
    start = time.perf_counter()
    gimbal_checks, gimbal = _gimbal_case(args.quick)
    wall["gimbal"] = time.perf_counter() - start
    checks = kane_checks + blade_checks + gimbal_checks
    gimbal = _plain(gimbal)
    written = [plot_kane(histories, out / "kane_tip_deflection.png"),
               plot_blade(blade["sweep"], out / "blade_frequencies.png"),
               plot_gimbal(gimbal, out / "gimbal_frequencies.png")]
    failed = sum(not c.passed for c in checks)
    data = {"case": args.model, "command": command, "quick": bool(args.quick),
            "passed": failed == 0, "n_checks": len(checks), "n_failed": failed,
            "checks": [c.to_dict() for c in checks],
            "kane": _plain(kane), "blade": _plain(blade), "gimbal": gimbal,
            "wall_time_s": wall}
    written = [write_json(out / "geometric_stiffness.json", data),
               write_text(out / "geometric_stiffness.md",
                          report_markdown(command, checks, kane, blade, gimbal, wall))
               ] + written
    if failed:
        raise ChecksFailed(failed, len(checks), written)
    return written


def register(command) -> None:
    """Add the ``verify`` sub-command (see the module docstring)."""
    sub = command("verify", _run, "verification cases with published or derived references")
    for action in sub._actions:
        # the shared positional is a model file elsewhere; here it names the case
        if action.dest == "model":
            action.metavar = "CASE"
            action.choices = CASES
            action.help = f"verification case: {', '.join(CASES)}"
    sub.add_argument("--quick", action="store_true",
                     help="short runs: Kane at 6 rad/s only, blade at 0, 3, 12 rad/s, "
                          "20 s gimbal record")
