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
    """Lines of the section on the overlay's poles that no linear mode explains."""
    from .checks import MATCH_TOLERANCE

    if not identified:
        return []
    unmatched = [p for p in identified if p["linear_mode"] is None]
    head = ["## Identified poles matched to no linear mode", ""]
    if not unmatched:
        return head + [f"Each of the {len(identified)} poles in the Campbell overlay lies "
                       f"within {MATCH_TOLERANCE:.0%} of a linear mode of the same whirl.", ""]
    return head + [
        f"{len(unmatched)} of the {len(identified)} poles in the Campbell overlay (crosses "
        f"there) {'lies' if len(unmatched) == 1 else 'lie'} farther than "
        f"{MATCH_TOLERANCE:.0%} from every linear mode of the same whirl at their speed; "
        "the amplitude is that of x + i y at the start of the fitted record, the relative "
        "amplitude over the strongest pole's.", "",
        "| speed (rpm) | frequency (Hz) | whirl | damping ratio | amplitude (m) | "
        "relative amplitude |", "|---|---|---|---|---|---|"] + [
        f"| {p['speed_rpm']:.0f} | {p['frequency_hz']:.4g} | {p['whirl']} | "
        f"{p['damping_ratio']:.3g} | {p['amplitude_m']:.3g} | {p['relative_amplitude']:.3g} |"
        for p in unmatched] + [""]


def validation_dict(checks, identified=()) -> dict:
    """``validation.json``: the checks and (``identified``) the Campbell overlay's poles
    with their linear modes (``linear_mode`` null: matched to none)."""
    out = {"checks": [asdict(c) for c in checks]}
    if identified:
        out["identified_points"] = list(identified)
    return out
