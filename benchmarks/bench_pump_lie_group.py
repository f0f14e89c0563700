"""The pump (``models/mstmp.toml``, beam shaft and beam turbo, 32 blade beams) on Euler-parameter
and on Lie-group beam nodes (``MultibodyOptions.beam_nodes``): step stability, accuracy and
cost side by side.

    python benchmarks/bench_pump_lie_group.py limit [--duration 0.02]   # about 17 min
    python benchmarks/bench_pump_lie_group.py ramp  [--duration 0.02]   # about 9 min
    python benchmarks/bench_pump_lie_group.py newton [--duration 0.02] [--nodes euler] [--only TEXT]
    python benchmarks/bench_pump_lie_group.py balanced [--duration 0.012]
    python benchmarks/bench_pump_lie_group.py pieces [--duration 0.02]

``limit``: constant 36,000 rpm from t = 0 for ``duration`` s, with rho_inf 0.9 and 0.5 and
1/40, 1/20, 1/13, 1/10 and 1/7 revolution per step (0.157, 0.314, 0.483, 0.628, 0.898 rad).
A run is stable if it completes and the orbit at the turbo flange (z = 0.41 m) over the
last quarter stays below both its peak over the first half (the start transient decays)
and ten times the linear steady orbit (the criterion of ``tests/test_mbs_pump.py``); DIV
otherwise. Each run against a reference on the same node type (1/160 revolution, rho_inf
0.9, Newton's relative tolerance 1e-10, full Newton; one at 1/80 shows how far the
reference itself has converged): the peak orbit at the flange over the last half, the
peak blade-tip flap (largest over the rows) over the last half, and the RMS error of the
flange's x(t) and of the four tips' flap(t) over the whole run, relative to the
reference's RMS (the reference interpolated by cubic splines to the run's times), and of
the flange's orbit radius r(t), which a phase error of the whirl does not change.

``ramp``: 30,000 to 36,000 rpm in ``duration`` s (the README run-up's top speed and
acceleration order), EP at the README run-up's step (4e-5 s, rho_inf 0.5) against
Lie-group nodes at that step and at larger ones, the same reference. CPU per simulated ms
and its ratio to the README step on EP: the speed-up of that run-up's step.

``newton``: Newton's variants (:data:`NEWTON_VARIANTS`: full, modified with a Jacobian
every step, modified; the blades started where the solver starts them or turned with the
rotor, :mod:`rotormbs.mbs.predictor`) at the README step, on the ramp and at constant
36,000 rpm from t = 0, against the 1/160-revolution references only; speed-up over the
first variant run (production). ``balanced``: the same variants on the pump without
unbalance at 2000 rad/s and 36,000 rpm, whose orbit must stay near zero
(``newton_defaults``).
``pieces``: the README run-up's start from rest and a ramp at 18,000 rpm, cost only.

Prints tables (``docs/notes/rotation_parametrisation.md``, section 5); nothing is
asserted. CPU times are single runs on a shared machine.
"""

from __future__ import annotations

import argparse
import contextlib
import io
import math
import time
from pathlib import Path

import numpy as np

import rotormbs
from rotormbs.mbs.options import MultibodyOptions
from rotormbs.mbs.runup import IntegratorSettings, simulate_runup
from rotormbs.profiles import SpeedProfile

PUMP = Path(__file__).resolve().parent.parent / "models" / "mstmp.toml"
TOP = rotormbs.rpm_to_rad_s(36000.0)
FLANGE = 0.41
STEPS_PER_REVOLUTION = (40, 20, 13, 10, 7)
REFERENCE_STEPS_PER_REVOLUTION = (80, 160)
NODES = ("euler", "lie_group")


def run(model, profile, duration, step, spectral_radius, nodes, tolerance=None,
        modified=None, every_step=None, turned=True):
    """One run; returns the result (or None if it raised) and its CPU time (s). With a
    ``tolerance`` and no ``modified``, full Newton; ``turned``: the blades' turned start
    (``IntegratorSettings.turned_blade_start``)."""
    if modified is None and tolerance:
        modified = False
    settings = IntegratorSettings(step=step, spectral_radius=spectral_radius,
                                  relative_tolerance=tolerance, modified_newton=modified,
                                  jacobian_every_step=every_step, turned_blade_start=turned)
    start = time.process_time()
    # Exudyn prints its failure banner on stdout; keep the tables readable
    with contextlib.redirect_stdout(io.StringIO()):
        result = simulate_runup(model, profile, duration, settings, stations=(FLANGE,),
                                progress=False, options=MultibodyOptions(beam_nodes=nodes))
    return result, time.process_time() - start


def measures(result, duration) -> dict:
    """Peak orbit (m) at the flange over the first half, the last half and the last
    quarter; peak |blade-tip flap| (m) over the last half, largest over the rows."""
    k = int(np.argmin(np.abs(result.stations - FLANGE)))
    radius, t = result.orbit_radius[:, k], result.time
    tips = np.abs(result.blade_tip_deflection).max(axis=1) if len(t) else np.zeros(0)

    def peak(values, mask):
        return float(values[mask].max()) if np.any(mask) else float("nan")

    return {"early": peak(radius, t <= duration / 2),
            "late_half": peak(radius, t >= duration / 2),
            "late": peak(radius, t >= 0.75 * duration), "tip": peak(tips, t >= duration / 2),
            "iterations": result.newton_iterations_per_step,
            "jacobians": result.jacobians_per_step,
            "time": t, "x": result.x[:, k], "r": radius, "flap": result.blade_tip_deflection}


def rms_error(values, ref, name) -> float:
    """RMS of ``values[name]`` less the reference's at the same times, over the reference's
    RMS (over all columns)."""
    from scipy.interpolate import CubicSpline

    t = values["time"]
    inside = t <= ref["time"][-1]
    exact = CubicSpline(ref["time"], ref[name])(t[inside])
    return float(np.sqrt(np.mean((values[name][inside] - exact)**2))
                 / np.sqrt(np.mean(ref[name]**2)))


def stable(result, values, linear) -> bool:
    return (result.complete and values["late"] < values["early"]
            and values["late"] < 10.0 * linear)


def constant_speed(duration):
    return SpeedProfile(kind="ramp", final_speed=TOP, start_speed=TOP, ramp_time=1e-9)


def ramp(duration):
    return SpeedProfile(kind="ramp", final_speed=TOP,
                        start_speed=rotormbs.rpm_to_rad_s(30000.0), ramp_time=duration)


def reference(model, profile, duration, nodes, others=(),
              per_revolutions=REFERENCE_STEPS_PER_REVOLUTION) -> dict:
    """The reference runs of ``nodes`` (the finest returned), each compared with the
    previous one and with the finest of ``others`` (the other node type's)."""
    values = None
    for per_revolution in per_revolutions:
        step = 2 * math.pi / TOP / per_revolution
        result, cpu = run(model, profile, duration, step, 0.9, nodes, tolerance=1e-10)
        finer = measures(result, duration)
        text = (f"reference {nodes:9s}: 1/{per_revolution} rev ({step * 1e6:.2f} us), rho 0.9, "
                f"Newton 1e-10 full: complete {result.complete}, peak orbit (last half) "
                f"{finer['late_half']:.6e} m, tip {finer['tip']:.6e} m, CPU {cpu:.0f} s")
        for label, other in ([("previous", values)] if values else []) + [
                (f"{o['nodes']}", o) for o in others]:
            text += (f"; against {label}: RMS x {rms_error(other, finer, 'x'):.1e}, "
                     f"r {rms_error(other, finer, 'r'):.1e}, "
                     f"flap {rms_error(other, finer, 'flap'):.1e}")
        print(text, flush=True)
        values = finer
    values["nodes"] = nodes
    return values


def line(label, result, values, ref, cpu, duration, linear, base=None) -> float:
    per_ms = cpu / (duration * 1e3)
    verdict = "stable" if stable(result, values, linear) else (
        "DIV" if result.complete else f"DIV (stopped at {result.end_time * 1e3:.2f} ms)")
    text = f"  {label:44s} {verdict:8s}"
    if verdict == "stable":
        orbit, tip = values["late_half"], values["tip"]
        text += (f" orbit {orbit:.5e} m ({orbit / ref['late_half'] - 1:+.1e}),"
                 f" tip {tip:.5e} m ({tip / ref['tip'] - 1:+.1e}), RMS error x "
                 f"{rms_error(values, ref, 'x'):.1e}, r {rms_error(values, ref, 'r'):.1e}, "
                 f"flap {rms_error(values, ref, 'flap'):.1e}")
    else:
        text += f" late orbit {values['late']:.3g} m"
    text += (f" | {values['iterations']:.2f} it/step, {values['jacobians']:.2f} Jacobians/step,"
             f" CPU {per_ms:.2f} s per ms")
    if base is not None:
        text += f" ({base / per_ms:.2f}x)"
    print(text, flush=True)
    return per_ms


def limit(duration):
    model = rotormbs.load_model(PUMP)
    linear = float(rotormbs.unbalance_response(model, [TOP], FLANGE).major_semi_axis[0])
    print(f"Pump at 36,000 rpm from t = 0 for {duration * 1e3:g} ms; linear steady orbit at "
          f"z = {FLANGE} m: {linear:.4e} m", flush=True)
    profile = constant_speed(duration)
    refs = {}
    for nodes in NODES:
        refs[nodes] = reference(model, profile, duration, nodes, tuple(refs.values()))
    for spectral_radius in (0.9, 0.5):
        for per_revolution in STEPS_PER_REVOLUTION:
            step = 2 * math.pi / TOP / per_revolution
            base = None
            for nodes in NODES:
                result, cpu = run(model, profile, duration, step, spectral_radius, nodes)
                per_ms = line(f"{nodes} rho {spectral_radius} 1/{per_revolution} rev "
                              f"({TOP * step:.3f} rad)", result, measures(result, duration),
                              refs[nodes], cpu, duration, linear, base)
                base = base or per_ms


def ramp_runs(duration):
    model = rotormbs.load_model(PUMP)
    linear = float(rotormbs.unbalance_response(model, [TOP], FLANGE).major_semi_axis[0])
    print(f"Pump from 30,000 to 36,000 rpm in {duration * 1e3:g} ms (ramp)", flush=True)
    profile = ramp(duration)
    refs = {}
    for nodes in NODES:
        refs[nodes] = reference(model, profile, duration, nodes, tuple(refs.values()))
    readme_step = 4e-5
    cases = [("euler", 0.5, readme_step), ("lie_group", 0.5, readme_step),
             ("lie_group", 0.9, readme_step)]
    cases += [("lie_group", rho, 2 * math.pi / TOP / n) for rho in (0.9, 0.5) for n in (20, 13)]
    base = None
    for nodes, spectral_radius, step in cases:
        result, cpu = run(model, profile, duration, step, spectral_radius, nodes)
        per_ms = line(f"{nodes} rho {spectral_radius} {step * 1e6:.1f} us "
                      f"({TOP * step:.3f} rad)", result, measures(result, duration),
                      refs[nodes], cpu, duration, linear, base)
        base = base or per_ms


#: Newton's variants of ``newton``: label, nodes, rho_inf, relative tolerance, modified
#: Newton, a Jacobian every step, the blades' turned start. The first is production (blade
#: rows: newton_defaults, IntegratorSettings.turned_blade_start).
NEWTON_VARIANTS = (
    # label, nodes, rho_inf, relative tolerance, modified, Jacobian every step, turned blades
    ("LG 0.9 mod., Jac/step 1e-7, turned (prod.)", "lie_group", 0.9, 1e-7, True, True, True),
    ("LG 0.9 modified, Jac/step 1e-8, turned", "lie_group", 0.9, 1e-8, True, True, True),
    ("EP 0.5 full 1e-8 (EP production)", "euler", 0.5, 1e-8, False, False, False),
    ("LG 0.9 full 1e-8", "lie_group", 0.9, 1e-8, False, False, False),
    ("LG 0.9 full 1e-8, turned", "lie_group", 0.9, 1e-8, False, False, True),
    ("LG 0.9 modified, Jac/step 1e-8", "lie_group", 0.9, 1e-8, True, True, False),
    ("LG 0.9 modified, Jac/step 1e-9", "lie_group", 0.9, 1e-9, True, True, False),
    ("LG 0.9 modified 1e-9", "lie_group", 0.9, 1e-9, True, False, False),
    ("EP 0.5 modified, Jac/step 1e-8", "euler", 0.5, 1e-8, True, True, False),
    ("LG 0.9 modified 1e-8 (last production)", "lie_group", 0.9, 1e-8, True, False, False),
    ("LG 0.9 modified 1e-7, turned", "lie_group", 0.9, 1e-7, True, False, True),
    ("LG 0.5 full 1e-8", "lie_group", 0.5, 1e-8, False, False, False),
    ("LG 0.5 modified 1e-8", "lie_group", 0.5, 1e-8, True, False, False),
)


def newton_runs(duration, node_types=NODES, only=None):
    """Newton's variants at the README run-up's step (4e-5 s) on the ramp and at constant
    36,000 rpm from t = 0, against the 1/160-revolution reference of each node type (only
    the variants on ``node_types``, and if ``only`` is given those whose label holds it;
    the speed-up is then over the first variant run)."""
    model = rotormbs.load_model(PUMP)
    linear = float(rotormbs.unbalance_response(model, [TOP], FLANGE).major_semi_axis[0])
    for name, profile in (("ramp from 30,000 to 36,000 rpm", ramp(duration)),
                          ("constant 36,000 rpm from t = 0", constant_speed(duration))):
        print(f"Pump, {name}, {duration * 1e3:g} ms, 40 us steps", flush=True)
        refs = {}
        for nodes in node_types:
            refs[nodes] = reference(model, profile, duration, nodes, tuple(refs.values()),
                                    per_revolutions=(160,))
        base = None
        for label, nodes, rho, tolerance, modified, every_step, turned in NEWTON_VARIANTS:
            if nodes not in node_types or (only and only not in label):
                continue
            result, cpu = run(model, profile, duration, 4e-5, rho, nodes, tolerance,
                              modified, every_step, turned)
            per_ms = line(label, result, measures(result, duration), refs[nodes], cpu,
                          duration, linear, base)
            base = base or per_ms


def balanced_runs(duration):
    """The pump without unbalance started at 2000 rad/s and at 36,000 rpm, ``duration`` s
    in 40 us steps, each of :data:`NEWTON_VARIANTS`: the largest orbit over all stations,
    which should stay near zero (``newton_defaults``: looser Newton let it grow to 2e-6 m)."""
    import dataclasses

    model = rotormbs.load_model(PUMP)
    balanced = dataclasses.replace(model, unbalances=())
    for speed in (2000.0, TOP):
        linear = float(rotormbs.unbalance_response(model, [speed], FLANGE).major_semi_axis[0])
        print(f"Balanced pump at {speed:.0f} rad/s from t = 0, {duration * 1e3:g} ms in 40 us "
              f"steps; the unbalanced model's linear steady orbit at z = {FLANGE} m "
              f"{linear:.3e} m", flush=True)
        profile = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed,
                               ramp_time=1e-9)
        for label, nodes, rho, tolerance, modified, every_step, turned in NEWTON_VARIANTS:
            result, cpu = run(balanced, profile, duration, 4e-5, rho, nodes, tolerance,
                              modified, every_step, turned)
            radius = result.orbit_radius.max(axis=1) if len(result.time) else np.zeros(1)
            peak = float(radius.max())
            blocks = " ".join(f"{radius[i:i + 100].max():.2e}"
                              for i in range(0, len(radius), 100))
            print(f"  {label:44s} complete {result.complete}, largest orbit {peak:.3e} m "
                  f"({peak / linear:.1e} of the linear orbit; per 100 steps {blocks}) | "
                  f"{result.newton_iterations_per_step:.2f} it/step, "
                  f"{result.jacobians_per_step:.2f} Jacobians/step, CPU {cpu:.0f} s",
                  flush=True)


def pieces_runs(duration):
    """The README run-up's other stretches at its step (4e-5 s), ``duration`` s each: the
    smooth law's start from rest, and a ramp 17,500 -> 18,500 rpm started at speed (the
    law's largest acceleration at mid run); the production variants (this one's, the last
    one's, EP's) of :data:`NEWTON_VARIANTS`, peaks and cost only (no reference)."""
    model = rotormbs.load_model(PUMP)
    rpm = rotormbs.rpm_to_rad_s
    for name, profile in (
            ("README smooth run-up from rest", SpeedProfile(kind="smooth", final_speed=TOP,
                                                            ramp_time=1.5)),
            ("ramp 17,500 -> 18,500 rpm", SpeedProfile(kind="ramp", start_speed=rpm(17500.0),
                                                       final_speed=rpm(18500.0),
                                                       ramp_time=duration))):
        print(f"Pump, {name}, {duration * 1e3:g} ms, 40 us steps", flush=True)
        base = None
        for label, nodes, rho, tolerance, modified, every_step, turned in NEWTON_VARIANTS:
            if "prod" not in label:
                continue
            result, cpu = run(model, profile, duration, 4e-5, rho, nodes, tolerance,
                              modified, every_step, turned)
            k = int(np.argmin(np.abs(result.stations - FLANGE)))
            per_ms = cpu / (duration * 1e3)
            base = base or per_ms
            print(f"  {label:44s} complete {result.complete}, peak orbit "
                  f"{result.orbit_radius[:, k].max():.5e} m, tip "
                  f"{np.abs(result.blade_tip_deflection).max():.5e} m | "
                  f"{result.newton_iterations_per_step:.2f} it/step, "
                  f"{result.jacobians_per_step:.2f} Jacobians/step, CPU {per_ms:.2f} s per ms "
                  f"({base / per_ms:.2f}x)", flush=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case", choices=("limit", "ramp", "newton", "balanced", "pieces"))
    parser.add_argument("--duration", type=float, default=0.02)
    parser.add_argument("--nodes", choices=NODES, help="newton: only this node type")
    parser.add_argument("--only", help="newton: only the variants whose label holds this")
    args = parser.parse_args()
    if args.case == "newton":
        newton_runs(args.duration, (args.nodes,) if args.nodes else NODES, args.only)
    else:
        {"limit": limit, "ramp": ramp_runs, "balanced": balanced_runs,
         "pieces": pieces_runs}[args.case](args.duration)


if __name__ == "__main__":
    main()
