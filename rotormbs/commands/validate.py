"""``rotormbs validate MODEL --out DIR [--speeds-rpm START:STOP:N] [--quick]``: the linear
model against the Exudyn model; exit code 1 if any check fails its tolerance."""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from ..errors import AnalysisError
from ..units import rad_s_to_hz, rad_s_to_rpm
from .arguments import output_folder, parse_speeds, positive_count


class ChecksFailed(AnalysisError):
    """Some validation checks failed; the report was written."""

    def __init__(self, failed: int, total: int, written):
        super().__init__(f"{failed} of {total} validation checks failed; see the report")
        self.written = written


def plot_overlay(diagram, overlay, path, title):
    from ..plot import _figure, save_figure

    figure, axes = _figure()
    rpm = rad_s_to_rpm(diagram.speeds_rad_s)
    for k in range(diagram.eigenvalues.shape[1]):
        axes.plot(rpm, rad_s_to_hz(diagram.damped_frequency_rad_s[:, k]), color="0.6", lw=1,
                  label="linear model" if k == 0 else None)
    shown = set()
    for speed, found in overlay:
        for w in found:
            kind = "forward" if w > 0 else "backward"
            color = "tab:red" if w > 0 else "tab:blue"
            if abs(w) <= 1.3 * np.max(diagram.damped_frequency_rad_s):
                axes.plot(rad_s_to_rpm(speed), rad_s_to_hz(abs(w)), "o", mfc="none",
                          color=color, label=None if kind in shown else
                          f"multibody, identified {kind}")
                shown.add(kind)
    axes.set_xlabel("rotor speed (rpm)")
    axes.set_ylabel("damped natural frequency (Hz)")
    axes.set_title(title)
    axes.grid(alpha=0.3)
    axes.legend(fontsize=8)
    save_figure(figure, path)


def plot_frf_overlay(data, speed, path, title):
    from ..plot import _figure, save_figure

    omegas, linear, measured, sigma = data
    figure, (top, bottom) = _figure(rows=2, height=5.5)
    hz = rad_s_to_hz(omegas)
    top.semilogy(hz, np.abs(linear), label="linear model")
    top.semilogy(hz, np.abs(measured), "--", label="multibody, kicked transient")
    top.set_ylabel("|x/F| on s = sigma + i w (m/N)")
    top.set_title(f"{title} (sigma = {sigma:.3g} 1/s, {rad_s_to_rpm(speed):.0f} rpm)")
    top.legend(fontsize=8)
    top.grid(alpha=0.3, which="both")
    bottom.plot(hz, np.degrees(np.angle(linear)))
    bottom.plot(hz, np.degrees(np.angle(measured)), "--")
    bottom.set_ylabel("phase (deg)")
    bottom.set_xlabel("frequency (Hz)")
    bottom.grid(alpha=0.3)
    save_figure(figure, path)


class _Stages:
    """One line on stderr per validation stage, with its wall time when it ends."""

    def __init__(self):
        self.started = None

    def __call__(self, text: str | None) -> None:
        now = time.perf_counter()
        if self.started is not None:
            sys.stderr.write(f"validate: done in {now - self.started:.0f} s\n")
        self.started = now
        if text is not None:
            sys.stderr.write(f"validate: {text}\n")
        sys.stderr.flush()


def _task(function: str, arguments: tuple, keywords: dict, progress: bool):
    """One validation transient (a function of :mod:`rotormbs.validate` by name, so that a
    worker process can be handed it)."""
    from .. import validate

    return getattr(validate, function)(*arguments, progress=progress, **keywords)


def _run_tasks(tasks, jobs: int, stage) -> dict:
    """Results by function name, each list in task order, whatever ``jobs`` is: the
    transients are deterministic, so the report does not depend on it."""
    results: dict = {}
    if jobs <= 1:
        for text, function, arguments, keywords in tasks:
            stage(text)
            results.setdefault(function, []).append(_task(function, arguments, keywords, True))
        return results
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    stage(f"{len(tasks)} transients in {min(jobs, len(tasks))} worker processes")
    done = [None] * len(tasks)
    started = time.perf_counter()
    # spawn, not fork: the parent has loaded Exudyn and BLAS, which are not fork-safe
    with ProcessPoolExecutor(max_workers=jobs,
                             mp_context=multiprocessing.get_context("spawn")) as pool:
        futures = {pool.submit(_task, function, arguments, keywords, False): i
                   for i, (_, function, arguments, keywords) in enumerate(tasks)}
        for future in as_completed(futures):
            i = futures[future]
            done[i] = future.result()
            sys.stderr.write(f"validate:   finished {tasks[i][0]} "
                             f"({time.perf_counter() - started:.0f} s since start)\n")
            sys.stderr.flush()
    for (_, function, _, _), result in zip(tasks, done, strict=True):
        results.setdefault(function, []).append(result)
    return results


def _run(args) -> list[Path]:
    from ..export import write_json, write_text
    from ..mbs.rotor import MultibodyOptions
    from ..model import load_model
    from ..validate import (
        campbell_diagram,
        report_markdown,
        runup_note,
        standstill_checks,
        validation_dict,
    )

    model = load_model(args.model)
    options = MultibodyOptions(shaft=args.shaft)
    if args.speeds_rpm:
        speeds = parse_speeds(args.speeds_rpm, "--speeds-rpm", minimum_count=1)
    else:
        from ..linear.modal import modal

        lowest = float(modal(model, 0.0, 1).natural_frequency_rad_s[0])
        speeds = np.linspace(0.0, 1.5 * lowest, 2 if args.quick else 3)
    out = output_folder(args)
    # "Frequencies below the top speed": modes up to 3x the top speed are compared.
    max_frequency = 3.0 * float(np.max(speeds)) if np.max(speeds) > 0 else None
    stage = _Stages()
    stage("standstill: linear modes vs the multibody system linearised at rest")
    checks = standstill_checks(model, options=options, max_frequency=max_frequency)
    n_modes = 2 if args.quick else 4
    diagram = campbell_diagram(model, speeds, n_modes)
    # The transients, longest first: each is one task, run here or in a worker process.
    tasks = []
    if not args.quick:
        tasks.append(("run-up through the first forward critical speed at two sweep rates",
                      "runup_peak_check", (model,), {"options": options}))
    frf_speed = float(speeds[-1])
    tasks.append((f"FRF at {rad_s_to_rpm(frf_speed):.0f} rpm: kicked transient",
                  "frf_checks", (model, frf_speed), {"options": options}))
    tasks.append((f"Campbell: kicked constant-speed transients at {len(speeds)} "
                  + ("speed" if len(speeds) == 1 else "speeds"), "campbell_checks",
                  (model, speeds), {"n_modes": n_modes, "options": options,
                                    "max_frequency": max_frequency}))
    if (model.blade_rows or model.turbo is not None) and max_frequency is not None:
        # bending and blade-row modes at every speed but rest (the standstill check has
        # them there), above the tracked ones
        tracked = float(np.max(diagram.damped_frequency_rad_s[: len(speeds)]))
        for speed in speeds[speeds > 0]:
            tasks.append((f"higher modes at {rad_s_to_rpm(float(speed)):.0f} rpm: kicked "
                          "transient", "high_mode_checks",
                          (model, float(speed), 1.1 * tracked, max_frequency),
                          {"options": options}))
    results = _run_tasks(tasks, args.jobs, stage)
    camp, _, overlay = results["campbell_checks"][0]
    checks += camp
    for high, _ in results.get("high_mode_checks", []):
        checks += high
    frf, frf_data = results["frf_checks"][0]
    checks += frf
    figures = [("Campbell: linear model and identified multibody frequencies",
                "campbell_overlay.png"),
               ("FRF: linear model and multibody transient", "frf_overlay.png")]
    from ..linear.campbell import campbell

    dense = campbell(model, np.linspace(float(np.min(speeds)), float(np.max(speeds)), 41)
                     if np.ptp(speeds) > 0 else np.r_[speeds, speeds + 1.0],
                     n_modes=diagram.eigenvalues.shape[1])
    plot_overlay(dense, overlay, out / "campbell_overlay.png", f"{model.name}: Campbell")
    plot_frf_overlay(frf_data, frf_speed, out / "frf_overlay.png", f"{model.name}: FRF")
    notes = []
    for runup, data in results.get("runup_peak_check", []):
        checks += runup
        if data is not None:
            notes.append(runup_note(data))
    stage(None)
    written = [write_json(out / "validation.json", validation_dict(checks)),
               write_text(out / "report.md", report_markdown(
                   model.name, checks, figures,
                   command=f"rotormbs validate {args.model} --out {args.out}"
                   + (f" --speeds-rpm {args.speeds_rpm}" if args.speeds_rpm else "")
                   + (" --quick" if args.quick else "") + f" --shaft {args.shaft}",
                   notes=notes)),
               out / "campbell_overlay.png", out / "frf_overlay.png"]
    failed = sum(not c.passed for c in checks)
    if failed:
        raise ChecksFailed(failed, len(checks), written)
    return written


def register(command) -> None:
    sub = command("validate", _run, "cross-validate the linear and the multibody model")
    sub.add_argument("--speeds-rpm", default=None,
                     help="START:STOP:N speeds for the Campbell check (rpm); default 0 to "
                          "1.5x the first natural frequency")
    sub.add_argument("--shaft", choices=("beam", "ffrf"), default="beam",
                     help="shaft formulation of the multibody model (beam)")
    sub.add_argument("--jobs", type=positive_count, default=1,
                     help="worker processes for the transients (1); the results do not "
                          "depend on it")
    sub.add_argument("--quick", action="store_true",
                     help="two speeds, two modes, no run-up check")
