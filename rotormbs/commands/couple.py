"""``rotormbs couple MODEL --freq-hz START:STOP:N --speed-rpm S --out DIR``: coupled
structure–rotor modal synthesis (seed 000) of a model file with a ``[structure]`` table.

Writes ``couple.json`` (the four load-amplification studies, the modes used and, for a
lumped structure, the synthesis error against the direct physical model as modes are
added) and the plots ``interaction_lateral.png``, ``interaction_vertical.png``,
``gyroscopic_lateral.png``, ``gyroscopic_vertical.png`` and ``convergence.png``.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import AnalysisError
from .arguments import non_negative_count, output_folder, parse_frequencies, parse_speed


def _run(args) -> list[Path]:
    from dataclasses import replace

    from ..linear.coupling import (
        convergence_study,
        coupling_study,
        default_mode_counts,
        load_coupling_input,
    )
    from ..plot_coupling import plot_convergence, plot_load_amplification

    out = output_folder(args)
    data = load_coupling_input(args.model)
    overrides = {key: value for key, value in (("structure_modes", args.structure_modes),
                                               ("rotor_modes", args.rotor_modes))
                 if value is not None}
    if overrides.get("structure_modes") == 0:
        raise AnalysisError("--structure-modes: at least one structure mode is needed")
    data = replace(data, settings=replace(data.settings, **overrides))
    speed = parse_speed(args.speed_rpm, "--speed-rpm")
    freqs = parse_frequencies(args.freq_hz, "--freq-hz")
    structure, rotor = data.modes_used()
    settings = data.settings
    convergence = ()
    if data.lumped is not None:
        # The counts actually used are part of the table, so the file states their error.
        counts = sorted(set(default_mode_counts(data.structure.n_modes, data.rotor.n_modes))
                        | {(structure.n_modes, rotor.n_modes)})
        convergence = convergence_study(data.lumped, data.rotor, speed, freqs, settings.member,
                                        settings.force_position, settings.spin_axis,
                                        data.damping, counts, settings.spinning_disks)
    study = coupling_study(structure, rotor, speed, freqs, settings.member,
                           settings.force_position, settings.spin_axis, data.damping,
                           convergence, settings.spinning_disks)
    written = [out / "couple.json"]
    study.save(written[0])
    for kind in ("interaction", "gyroscopic"):
        for direction in ("lateral", "vertical"):
            path = out / f"{kind}_{direction}.png"
            plot_load_amplification(study, kind, direction, path)
            written.append(path)
    if convergence:
        written.append(out / "convergence.png")
        plot_convergence(convergence, written[-1])
    return written


def register(command) -> None:
    """Add the ``couple`` sub-command to the command line."""
    sub = command("couple", _run,
                  "coupled structure-rotor modal synthesis: support-member load amplification")
    sub.add_argument("--freq-hz", required=True, help="START:STOP:N excitation frequencies (Hz)")
    sub.add_argument("--speed-rpm", required=True, help="shaft speed (rpm)")
    sub.add_argument("--structure-modes", type=non_negative_count, default=None,
                     help="structure modes kept (default: the model file's, else all)")
    sub.add_argument("--rotor-modes", type=non_negative_count, default=None,
                     help="rotor free-free modes kept (default: the model file's, else all)")
