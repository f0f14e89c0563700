"""The validation report: Markdown and JSON of the checks."""

from __future__ import annotations

from dataclasses import asdict


def report_markdown(model_name: str, checks, figures, command: str = "",
                    notes=(), identified=()) -> str:
    """The report: the checks' table, ``notes``, the identified poles of the Campbell
    overlay matched to no linear mode (``identified``, rows of
    :func:`~rotormbs.validate.checks.match_identified`) and the figures."""
    lines = [f"# Validation: {model_name}", "",
             "Linear beam FE model vs the geometrically nonlinear Exudyn model, written by "
             f"`{command}`." if command else "Linear beam FE model vs the geometrically "
             "nonlinear Exudyn model (`rotormbs validate`).", "",
             "| check | quantity | linear | multibody | error | tolerance | verdict |",
             "|---|---|---|---|---|---|---|"]
    for c in checks:
        lines.append(f"| {c.name} | {c.quantity} | {c.linear:.6g} | {c.multibody:.6g} | "
                     f"{c.error:.2e} | {c.tolerance:.0e} | {'pass' if c.passed else 'FAIL'} |")
    passed = sum(c.passed for c in checks)
    lines += ["", f"{passed} of {len(checks)} checks pass.", ""]
    lines += [line for note in notes for line in (note, "")]
    lines += unmatched_markdown(identified)
    for title, name in figures:
        lines += [f"## {title}", "", f"![{title}]({name})", ""]
    return "\n".join(lines)


def unmatched_markdown(identified) -> list[str]:
    """Lines of the section on the overlay's poles that no linear mode explains, and of
    those the transients' step does not resolve."""
    from .checks import MATCH_TOLERANCE, STEP_RESOLUTION_ANGLE

    if not identified:
        return []
    unmatched = [p for p in identified
                 if p["linear_mode"] is None and not p.get("beyond_step_resolution")]
    beyond = [p for p in identified
              if p["linear_mode"] is None and p.get("beyond_step_resolution")]
    head = ["## Identified poles matched to no linear mode", ""]
    if not unmatched:
        lines = head + [f"Each of the {len(identified) - len(beyond)} poles in the Campbell "
                        f"overlay that its transient's step resolves lies within "
                        f"{MATCH_TOLERANCE:.0%} of a linear mode of the same whirl."
                        if beyond else
                        f"Each of the {len(identified)} poles in the Campbell overlay lies "
                        f"within {MATCH_TOLERANCE:.0%} of a linear mode of the same whirl.", ""]
    else:
        lines = head + [
            f"{len(unmatched)} of the {len(identified)} poles in the Campbell overlay (crosses "
            f"there) {'lies' if len(unmatched) == 1 else 'lie'} farther than "
            f"{MATCH_TOLERANCE:.0%} from every linear mode of the same whirl at their speed; "
            "the amplitude is that of x + i y at the start of the fitted record, the "
            "relative amplitude over the strongest pole's.", "",
            "| speed (rpm) | frequency (Hz) | whirl | damping ratio | amplitude (m) | "
            "relative amplitude |", "|---|---|---|---|---|---|"] + [
            f"| {p['speed_rpm']:.0f} | {p['frequency_hz']:.4g} | {p['whirl']} | "
            f"{p['damping_ratio']:.3g} | {p['amplitude_m']:.3g} | "
            f"{p['relative_amplitude']:.3g} |" for p in unmatched] + [""]
    if beyond:
        lines += [
            "## Identified poles beyond the transients' step resolution", "",
            f"{len(beyond)} of the {len(identified)} poles (crosses in the overlay) "
            f"{'turns' if len(beyond) == 1 else 'turn'} by more than "
            f"{STEP_RESOLUTION_ANGLE:g} rad per step of {'its' if len(beyond) == 1 else 'their'} "
            "transient (in space or in the spinning frame, whichever is faster), where "
            "generalised-alpha's period error, about (omega h)^2 / 12, exceeds 1 %: the "
            "integrator shifts them, lower in frequency and damping, and they are not "
            "compared; the nearest linear mode of the same whirl is named.", "",
            "| speed (rpm) | frequency (Hz) | whirl | damping ratio | rad per step | "
            "nearest linear mode (Hz) | distance |", "|---|---|---|---|---|---|---|"]
        lines += [_beyond_row(p) for p in beyond] + [""]
    return lines


def _beyond_row(pole) -> str:
    row = (f"| {pole['speed_rpm']:.0f} | {pole['frequency_hz']:.4g} | {pole['whirl']} | "
           f"{pole['damping_ratio']:.3g} | {pole['angle_per_step_rad']:.2f} | ")
    nearest = pole.get("nearest_linear_mode")
    if nearest is None:
        return row + "- | - |"
    below = pole["frequency_hz"] < nearest["frequency_hz"]
    distance = -nearest["relative_distance"] if below else nearest["relative_distance"]
    return row + f"{nearest['frequency_hz']:.4g} | {distance:+.1%} |"


def validation_dict(checks, identified=()) -> dict:
    """``validation.json``: the checks and (``identified``) the Campbell overlay's poles
    with their linear modes (``linear_mode`` null: matched to none)."""
    out = {"checks": [asdict(c) for c in checks]}
    if identified:
        out["identified_points"] = list(identified)
    return out
