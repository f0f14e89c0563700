"""The validation report: Markdown and JSON of the checks."""

from __future__ import annotations

from dataclasses import asdict


def report_markdown(model_name: str, checks, figures, command: str = "",
                    notes=()) -> str:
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
    for title, name in figures:
        lines += [f"## {title}", "", f"![{title}]({name})", ""]
    return "\n".join(lines)


def validation_dict(checks) -> dict:
    return {"checks": [asdict(c) for c in checks]}
