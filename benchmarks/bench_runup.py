"""Run-up benchmark: steps per second and real-time factor of the multibody run-up, side by
side with ROSS's linear Newmark time response of the same rotor at the same step.

    python benchmarks/bench_runup.py [--duration 2] [--pump-duration 0.02]
                                     [--ross-python PATH] [--no-ross]

Cases: the Friswell 5.9.1 run-up model (``models/friswell_runup.toml``, 0 -> 4000 rpm,
through the first critical speeds), the Jeffcott rotor, and the pump rotor
(``models/mstmp.toml``, 0 -> 36,000 rpm; rotormbs only). Both rotormbs and ROSS integrate
the same time span with the same step (1/40 revolution at top speed); ROSS gets the
unbalance as an applied rotating force (with the angular-acceleration term), rotormbs has
it as an eccentric mass. Prints steps/s, real-time factor (simulated / wall time), their
ratio, both peak orbit radii at the unbalance station, and Newton's iterations and
Jacobians per step (the run-ups' settings of ``rotormbs.mbs.settings``).

Every rotormbs run has Exudyn's solver timers on (``IntegratorSettings(timers=True)``;
``RunupResult.time_split``), and the benchmark prints

- the time split in % of the solver's measured total: the residual (mass matrix, ODE2
  right-hand side, constraints, reaction forces), the Jacobian (with the mass matrix's
  addition into it, which Exudyn's massMatrix timer also counts), the factorisation, the
  back-substitution and integration-formula update, the Python pre-step function, the
  sensors, the rest;
- the cost of one residual evaluation (per evaluation: one per Newton iteration plus one
  at the start of each step's Newton call), of one Newton iteration (a residual, a
  back-substitution and the update), of one Jacobian and of one factorisation;
- the floor: one Jacobian, one factorisation and three Newton iterations per step (the
  start-of-step residual left out), and the ratio of the measured step time (wall time
  over steps, as steps/s) to it, with what the excess is made of (iterations beyond three,
  Jacobians beyond one, the per-step work outside Newton).

The timers cost nothing measurable; a run's printed table and what it says are in
docs/notes/runup_time_split.md. Nothing is asserted.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np

import rotormbs
from rotormbs.linear.assembly import assemble
from rotormbs.mbs.runup import IntegratorSettings, simulate_runup
from rotormbs.profiles import SpeedProfile

ROOT = Path(__file__).resolve().parent.parent

try:  # the same peer description and interpreter discovery as the linear benchmark
    from bench_linear import find_ross_python, peer_description, run_ross
except ImportError:  # run from another folder
    import sys

    sys.path.insert(0, str(Path(__file__).resolve().parent))
    from bench_linear import find_ross_python, peer_description, run_ross


def ross_time_response(python, model, profile, duration, step):
    system = assemble(model)
    description = peer_description(system, model.disks[0].position, model.disks[0].position)
    unbalance = model.unbalances[0]
    times = np.arange(0.0, duration + 0.5 * step, step)
    description["tasks"] = {
        "time_response": {
            "time_s": times.tolist(),
            "speed_rad_s": [profile.speed(t) for t in times],
            "unbalance": {"node": system.node_at(unbalance.position),
                          "me": unbalance.mass_eccentricity, "phase_deg": unbalance.phase_deg},
        },
        "repeat": 1,
    }
    return run_ross(python, description)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=2.0, help="simulated time (s)")
    parser.add_argument("--ross-python", default=None)
    parser.add_argument("--no-ross", action="store_true")
    parser.add_argument("--pump-duration", type=float, default=0.02,
                        help="simulated time of the pump run-up (s); 0 skips it")
    args = parser.parse_args()
    ross_python = None if args.no_ross else find_ross_python(args.ross_python)
    print(f"ROSS: {ross_python or 'not found (side-by-side skipped)'}")
    cases = [("Friswell 5.9.1 run-up", "friswell_runup.toml", 4000.0),
             ("Jeffcott rotor", "jeffcott.toml", 3000.0)]
    for name, file, top_rpm in cases:
        model = rotormbs.load_model(ROOT / "models" / file)
        top = rotormbs.rpm_to_rad_s(top_rpm)
        profile = SpeedProfile(kind="ramp", final_speed=top, ramp_time=args.duration)
        step = 2 * math.pi / top / 40
        result, cpu_share = timed_runup(model, profile, args.duration, step)
        rate = result.steps / result.wall_time
        print(f"\n{name}: 0 -> {top_rpm:.0f} rpm in {args.duration:g} s, step {step:.3g} s")
        k = int(np.argmin(np.abs(result.stations - model.unbalances[0].position)))
        print(f"  rotormbs (Exudyn, nonlinear GE beams): {result.steps} steps, "
              f"{rate:9.0f} steps/s, real-time factor {args.duration / result.wall_time:.3f}, "
              f"peak orbit {np.max(result.orbit_radius[:, k]):.3e} m"
              + ("" if result.complete else f"  (INCOMPLETE: {result.message})"))
        print(f"    Newton iterations per step {result.newton_iterations_per_step:.2f}, "
              f"Jacobians per step {result.jacobians_per_step:.2f}")
        print_time_split(result, cpu_share)
        if ross_python:
            ross = ross_time_response(ross_python, model, profile, args.duration, step)
            if ross:
                ross_rate = ross["time_response_steps"] / ross["time_response_seconds"]
                print(f"  ROSS {ross['ross_version']} (linear Newmark):       "
                      f"{ross['time_response_steps']} steps, {ross_rate:9.0f} steps/s, "
                      f"real-time factor {args.duration / ross['time_response_seconds']:.3f}, "
                      f"peak orbit {ross['time_response_peak_radius_m']:.3e} m")
                print(f"  rotormbs / ROSS steps per second: {rate / ross_rate:.2f}")
    if args.pump_duration > 0:
        pump_run(args.pump_duration)


def pump_run(duration: float) -> None:
    """The pump rotor (``models/mstmp.toml``: shaft, bolted turbo, 4 x 8 blade beams, two
    filtered AMBs) from rest to the rated 36,000 rpm. ROSS has no turbo joint, blade rows
    or filtered AMBs, so there is no side-by-side run. The default 0.02 s is a quick look
    (a far steeper ramp than the README's 1.5 s); its split on the bladed rotors' settings
    is in docs/notes/runup_time_split.md."""
    model = rotormbs.load_model(ROOT / "models" / "mstmp.toml")
    top = rotormbs.rpm_to_rad_s(36000.0)
    profile = SpeedProfile(kind="ramp", final_speed=top, ramp_time=duration)
    step = 2 * math.pi / top / 40
    result, cpu_share = timed_runup(model, profile, duration, step)
    rate = result.steps / result.wall_time
    print(f"\nPump rotor: 0 -> 36000 rpm in {duration:g} s, step {step:.3g} s")
    peak = max(p["amplitude_m"] for p in result.peaks())
    print(f"  rotormbs (Exudyn, GE beams, blades clamped to the turbo): {result.steps} "
          f"steps, {rate:7.1f} steps/s, real-time factor {duration / result.wall_time:.4f}, "
          f"peak orbit {peak:.3e} m" + ("" if result.complete else
                                         f"  (INCOMPLETE: {result.message})"))
    print(f"    Newton iterations per step {result.newton_iterations_per_step:.2f}, "
          f"Jacobians per step {result.jacobians_per_step:.2f}")
    print_time_split(result, cpu_share)
    print("  ROSS: no side-by-side run (no turbo joint, blade rows or filtered AMBs there)")


RESIDUAL_PARTS = (("mass matrix", "massMatrix"), ("ODE2 RHS", "ODE2RHS"),
                  ("ODE1 RHS", "ODE1RHS"), ("constraints", "AERHS"),
                  ("reaction forces", "reactionForces"))
ITERATION_PARTS = ("newtonIncrement", "integrationFormula")
STEP_PARTS = (("Python pre-step", "python"), ("sensors", "writeSolution"),
              ("post-Newton", "postNewton"))


def jacobian_mass(split: dict) -> float:
    """The mass matrix's addition into the Jacobians (s), which both the massMatrix and the
    totalJacobian timers cover: totalJacobian less its sub-timers (an upper bound; it
    also holds the zeroing of the matrix)."""
    inside = split["jacobianODE2"] + split["jacobianODE1"] + split["jacobianAE"]
    return min(max(split["totalJacobian"] - inside, 0.0), split["massMatrix"])


def floor_analysis(split: dict, wall_time: float) -> dict:
    """Per-call costs (s), the floor per step and the measured step from a time split;
    the residual's mass matrix without its addition into the Jacobians."""
    residual = sum(split[key] for _, key in RESIDUAL_PARTS) - jacobian_mass(split)
    per_residual = residual / max(split["residuals"], 1)
    iterations = max(split["newton_iterations"], 1)
    per_iteration = per_residual + sum(split[key] for key in ITERATION_PARTS) / iterations
    jacobians = max(split["jacobians"], 1)
    per_jacobian = split["totalJacobian"] / jacobians
    per_factorisation = split["factorization"] / jacobians
    steps = max(split["steps"], 1)
    floor = per_jacobian + per_factorisation + 3.0 * per_iteration
    step_time = wall_time / steps
    return {
        "residual": residual, "per_residual": per_residual, "per_iteration": per_iteration,
        "per_jacobian": per_jacobian, "per_factorisation": per_factorisation, "floor": floor,
        "step_time": step_time, "ratio": step_time / floor,
        "extra_iterations": (split["newton_iterations"] / steps - 3.0) * per_iteration,
        "extra_jacobians": (split["jacobians"] / steps - 1.0) * (per_jacobian
                                                                   + per_factorisation),
        "start_residual": split["newton_calls"] / steps * per_residual,
        "per_step_rest": sum(split[key] for _, key in STEP_PARTS) / steps,
    }


def timed_runup(model, profile, duration, step):
    """The run-up with the solver timers on, and the share of one core this process had
    over the whole call (model build included): below 100 % the machine is loaded."""
    wall, cpu = time.perf_counter(), time.process_time()
    result = simulate_runup(model, profile, duration, IntegratorSettings(step=step, timers=True),
                            progress=False)
    return result, (time.process_time() - cpu) / (time.perf_counter() - wall)


def print_time_split(result, cpu_share: float) -> None:
    """The time split, the per-call costs and the ratio to the floor (module docstring)."""
    split = result.time_split
    total = split["total"]

    def pct(seconds: float) -> str:
        return f"{100.0 * seconds / total:.1f}"

    cost = floor_analysis(split, result.wall_time)
    parts = dict(split, massMatrix=split["massMatrix"] - jacobian_mass(split))
    other = total - cost["residual"] - split["totalJacobian"] - split["factorization"] - sum(
        split[key] for key in ITERATION_PARTS) - sum(split[key] for _, key in STEP_PARTS)
    residual_parts = ", ".join(f"{label} {pct(parts[key])}" for label, key in RESIDUAL_PARTS
                               if parts[key] > 0.0005 * total)
    print(f"    time split, % of the solver's {total:.2f} s: residual {pct(cost['residual'])} "
          f"({residual_parts}), Jacobian {pct(split['totalJacobian'])}, factorisation "
          f"{pct(split['factorization'])}, back-substitution {pct(split['newtonIncrement'])}, "
          f"integration formula {pct(split['integrationFormula'])}, "
          + ", ".join(f"{label} {pct(split[key])}" for label, key in STEP_PARTS)
          + f", other {pct(other)}")
    steps = max(split["steps"], 1)
    print(f"    per call: residual {1e6 * cost['per_residual']:.0f} us "
          f"({split['residuals'] / steps:.2f} per step), Newton iteration "
          f"{1e6 * cost['per_iteration']:.0f} us, Jacobian {1e6 * cost['per_jacobian']:.0f} us, "
          f"factorisation {1e6 * cost['per_factorisation']:.0f} us")
    print(f"    floor (1 Jacobian + 1 factorisation + 3 iterations) {1e3 * cost['floor']:.3f} ms "
          f"per step; measured {1e3 * cost['step_time']:.3f} ms per step (wall) = "
          f"{cost['ratio']:.2f} x the floor")
    print(f"    above the floor per step: iterations beyond 3 "
          f"{1e3 * cost['extra_iterations']:+.3f} ms, Jacobians beyond 1 "
          f"{1e3 * cost['extra_jacobians']:+.3f} ms, start-of-step residual "
          f"{1e3 * cost['start_residual']:.3f} ms, pre-step and sensors "
          f"{1e3 * cost['per_step_rest']:.3f} ms, outside the solver's timers "
          f"{1e3 * (result.wall_time - total) / steps:.3f} ms")
    print(f"    CPU share of this process over the case: {100.0 * cpu_share:.0f} % of a core "
          f"(the timers are wall-clock: below 100 % the machine is loaded)")


if __name__ == "__main__":
    main()
