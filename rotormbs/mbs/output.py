"""Run-up results on disk: NPZ, CSV, JSON, plots, and a script that replays the solution file.

Every file is written atomically (:mod:`rotormbs.export`), so an interrupted run never
leaves a half file that looks whole.
"""

from __future__ import annotations

import math

import numpy as np

from .runup import RunupResult

__all__ = ["REPLAY_SCRIPT", "default_step", "run_to_folder", "runup_arrays", "waterfall_orders",
           "write_replay", "write_runup"]


def default_step(profile) -> float:
    """Default time step (s) of a run-up: 1/40 of a revolution at the top speed (0.157 rad,
    half the stability limit of the run-ups' generalised-alpha settings,
    :mod:`rotormbs.mbs.settings`), at most 1 ms."""
    return min(1e-3, 1.0 / (40.0 * max(profile.top_speed / (2 * math.pi), 1.0)))


def waterfall_orders(model) -> tuple[float, ...]:
    """Order lines of a run-up's waterfall: 1x, and on a rotor in journal bearings 0.5x
    beside it, since the film's whirl (oil whirl) runs just below half the speed."""
    return (1.0, 0.5) if model.has_journal_bearings else (1.0,)


def run_to_folder(model, model_path: str, profile, duration: float, out_dir, *,
                  step: float | None = None, stations: tuple[float, ...] = (),
                  options=None, progress: bool = True, vtk: bool = True,
                  animation=None) -> tuple[RunupResult, list]:
    """Run a run-up of ``model`` and write every output into ``out_dir``.

    The files of :func:`write_runup`, with the linear model's steady unbalance orbit over
    the run's speed range on the amplitude plot and the :func:`waterfall_orders` on the
    waterfall, the solution file ``solution.sol`` (written
    under a temporary name and renamed once the run has ended, complete or not) with its
    ``replay.py``, the animation (``animation.mp4`` where ffmpeg is found, else
    ``animation.gif``; frames by ``animation``, a
    :class:`~rotormbs.runup_frames.FrameSampling`, default once per revolution,
    :func:`rotormbs.plot_animation.write_animation`) and (``vtk``) the ParaView series
    ``runup.pvd`` with
    its frames in ``vtk/`` (:func:`rotormbs.export_vtk.runup_series`; a few MB and
    seconds). Returns the result and the files written (``vtk/`` as one folder).
    """
    from pathlib import Path

    from ..export import write_atomic
    from ..linear.response import unbalance_response
    from ..plot_animation import animation_suffix, write_animation
    from ..runup_frames import STROBE
    from .options import resolved_options
    from .runup import simulate_runup
    from .settings import IntegratorSettings, check_rotation_per_step

    settings = IntegratorSettings(step=step or default_step(profile))
    resolved = resolved_options(options, model)
    check_rotation_per_step(profile.top_speed, settings.step,
                            settings.spectral_radius_for(resolved), resolved.lie_group_beams)
    out = Path(out_dir)
    runs = []
    # the solution file under a temporary name until the run has ended
    solution = write_atomic(out / "solution.sol", lambda partial: runs.append(simulate_runup(
        model, profile, duration, settings, stations=stations, options=options,
        progress=progress, solution_file=str(partial), node_sensors=True)))
    result = runs[0]
    interrupted = result.message == "interrupted by the user"
    _stage(progress, "writing runup.npz, runup.csv, runup.json, the plots and replay.py")
    linear = None
    if model.unbalances and len(result.speed):
        speeds = np.linspace(max(float(result.speed.min()), 1.0), float(result.speed.max()),
                             200)
        linear = {float(z): (speeds, unbalance_response(model, speeds, float(z))
                             .major_semi_axis) for z in result.stations}
    written = write_runup(result, out, model_path, str(solution), linear=linear,
                          orders=waterfall_orders(model))
    written.append(solution)
    if interrupted:
        # Ctrl-C asks to stop: the animation and the ParaView series (most of the writing
        # time) are left out; `rotormbs export` makes the series from runup.npz later.
        _stage(progress, "interrupted: the animation and the ParaView series left out")
        return result, written
    if len(result.time) > 1:
        name = f"animation{animation_suffix()}"
        _stage(progress, f"writing {name}")
        written.append(write_animation(runup_arrays(result, model_path), model, out / name,
                                       animation or STROBE))
    if vtk and len(result.time):
        _stage(progress, "writing the ParaView series runup.pvd")
        from ..export_vtk import runup_series

        series = runup_series(runup_arrays(result, model_path), model, out)
        written += [out / "vtk", series[-1]]
    return result, written


def _stage(enabled: bool, text: str) -> None:
    """One line on stderr for each writing stage, so that the time after the run's last
    progress line is accounted for."""
    import sys

    if enabled:
        print(f"rotormbs runup: {text}", file=sys.stderr, flush=True)


REPLAY_SCRIPT = '''"""Replay this {run} in Exudyn's SolutionViewer (needs a display with OpenGL).

    python replay.py

Rebuilds the multibody system from the model file and loads the solution file beside
this script; draws the shaft, disks, blades and bearings, opens a side view of the whole
rotor, magnifies the deflection (the factor is written above the rotor) and starts
playing (rotormbs.mbs.replay). Written by `rotormbs {command}`.
"""

from pathlib import Path

import exudyn.utilities as utilities
from exudyn.interactive import SolutionViewer

import rotormbs
from rotormbs.mbs.options import MultibodyOptions
from rotormbs.mbs.replay import prepare_replay
from rotormbs.mbs.system import build_multibody

HERE = Path(__file__).resolve().parent
# the model file relative to this folder, so that both can move together; else where it was
MODEL = HERE / {model_relative!r}
model = rotormbs.load_model(MODEL if MODEL.exists() else {model_path!r})
rotor = build_multibody(model, stations={stations!r},
                        options=MultibodyOptions(shaft={shaft!r}, turbo={turbo!r},
                                                 beam_nodes={beam_nodes!r}))
solution = utilities.LoadSolutionFile(str(HERE / {solution!r}), safeMode=True, verbose=False)
scene = prepare_replay(rotor, solution)
print(f"{{model.name}}: {{scene.text}}")
# runMode 0: play on in a loop (Exudyn's default, 2, shows the first frame only)
SolutionViewer(rotor.mbs, solution, rowIncrement=scene.row_increment, runOnStart=True,
               runMode=0, title=f"{{model.name}}: {{scene.text}}")
'''


def runup_arrays(result: RunupResult, model_path: str = "") -> dict[str, np.ndarray]:
    """The arrays of ``runup.npz``, SI units in the key names: times, speeds, station and
    node displacements, bearing forces, blade tip deflections, and the model file's path
    (``model_path``, absolute; empty if unknown) for the ParaView export. The turbo's
    nodes, where recorded, are ``turbo_node_z_m``, ``turbo_node_x_m``, ``turbo_node_y_m``
    (absent without a turbo); the rotations about x and y (rad) at the nodes of a beam
    body ``node_rotation_x_rad``, ``node_rotation_y_rad`` (shaft) and
    ``turbo_node_rotation_x_rad``, ``turbo_node_rotation_y_rad`` (absent where not
    recorded: an FFRF body); with the nodes, the flap (m) of every blade group's tip,
    ``blade_group_tip_deflection_m``, its row (index into ``blade_labels``)
    ``blade_group_row`` and its group (0 at the row's first angle) ``blade_group_number``."""
    from pathlib import Path

    arrays = {
        "time_s": result.time, "speed_rad_s": result.speed, "station_z_m": result.stations,
        "x_m": result.x, "y_m": result.y,
        "bearing_force_x_N": result.bearing_force_x, "bearing_force_y_N": result.bearing_force_y,
        "bearing_labels": np.array(result.bearing_labels, dtype=str),
        "blade_tip_deflection_m": result.blade_tip_deflection,
        "blade_labels": np.array(result.blade_labels, dtype=str),
        "node_z_m": result.node_z, "node_x_m": result.node_x, "node_y_m": result.node_y,
        "model_path": np.array(str(Path(model_path).resolve()) if model_path else ""),
    }
    if result.turbo_node_z.size:
        arrays.update(turbo_node_z_m=result.turbo_node_z, turbo_node_x_m=result.turbo_node_x,
                      turbo_node_y_m=result.turbo_node_y)
    if result.blade_group_row.size:
        arrays.update(blade_group_tip_deflection_m=result.blade_group_tip_deflection,
                      blade_group_row=result.blade_group_row,
                      blade_group_number=result.blade_group_number)
    for prefix in ("", "turbo_"):
        rotation_x = getattr(result, f"{prefix}node_rotation_x")
        if rotation_x.size:
            arrays[f"{prefix}node_rotation_x_rad"] = rotation_x
            arrays[f"{prefix}node_rotation_y_rad"] = getattr(result, f"{prefix}node_rotation_y")
    return arrays


def write_runup(result: RunupResult, out_dir, model_path: str = "",
                solution_file: str | None = None, linear=None, orders=(1.0,)) -> list:
    """Write runup.npz, runup.csv, runup.json and the PNGs (amplitude vs speed, waterfall
    and order tracking of the station with the largest orbit) into ``out_dir``.

    Each file is written atomically. ``solution_file`` (already complete) gets a
    ``replay.py`` beside it; ``linear`` is passed to the amplitude plot, ``orders`` (the
    order lines) to the waterfall.
    """
    from pathlib import Path

    from ..export import write_atomic, write_json
    from ..plot_runup import plot_amplitude_vs_speed, plot_order_tracking, plot_waterfall

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    arrays = runup_arrays(result, model_path)

    def save_npz(path):
        with open(path, "wb") as handle:
            np.savez_compressed(handle, **arrays)

    written.append(write_atomic(out / "runup.npz", save_npz))
    header = ["time_s", "speed_rpm"]
    header += [f"x_{z:g}m_m" for z in result.stations] + [f"y_{z:g}m_m" for z in result.stations]
    header += [f"Fx_{b}_N" for b in result.bearing_labels]
    header += [f"Fy_{b}_N" for b in result.bearing_labels]
    header += [f"tip_{b}_m" for b in result.blade_labels]
    table = np.column_stack([result.time, result.speed * 30 / math.pi, result.x, result.y,
                             result.bearing_force_x, result.bearing_force_y,
                             result.blade_tip_deflection.reshape(len(result.time), -1)])

    def save_csv(path):
        np.savetxt(path, table, delimiter=",", header=",".join(h.replace(",", ";")
                                                              for h in header),
                   comments="", fmt="%.9g")

    written.append(write_atomic(out / "runup.csv", save_csv))
    written.append(write_json(out / "runup.json", result.summary()))
    if len(result.time) > 1:
        written.append(out / "amplitude_vs_speed.png")
        plot_amplitude_vs_speed(result, written[-1], linear=linear)
        main_station = int(np.argmax(np.max(result.orbit_radius, axis=0)))
        written.append(out / "waterfall.png")
        plot_waterfall(result, main_station, written[-1], orders=orders)
        written.append(out / "order_tracking.png")
        plot_order_tracking(result, main_station, written[-1])
    if solution_file is not None and Path(solution_file).exists():
        written.append(write_replay(result, out, model_path, solution_file))
    return written


def write_replay(result, out_dir, model_path: str, solution_file, command: str = "runup"):
    """``replay.py`` (:data:`REPLAY_SCRIPT`) in ``out_dir`` for a run of ``rotormbs
    COMMAND`` (``runup`` or ``drop``: a drop integrates the model's multibody system with
    sensors and the failure event added, so the same rebuild replays it): ``result`` is
    the :class:`~rotormbs.mbs.runup.RunupResult`, the model file is named by its path
    relative to the folder and by its absolute path, atomically written."""
    import os
    from pathlib import Path

    from ..export import write_text

    out = Path(out_dir)
    model_file = Path(model_path).resolve()
    try:
        relative = os.path.relpath(model_file, out.resolve())
    except ValueError:  # another drive (Windows): only the absolute path is left
        relative = str(model_file)
    return write_text(out / "replay.py", REPLAY_SCRIPT.format(
        run="drop" if command == "drop" else "run-up", command=command,
        model_path=str(model_file), model_relative=Path(relative).as_posix(),
        stations=tuple(float(z) for z in result.stations),
        solution=Path(solution_file).name, shaft=result.shaft, turbo=result.turbo or "beam",
        beam_nodes=result.beam_nodes))
