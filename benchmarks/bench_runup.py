"""Run-up benchmark: steps per second and real-time factor of the multibody run-up, side by
side with ROSS's linear Newmark time response of the same rotor at the same step.

    python benchmarks/bench_runup.py [--duration 2] [--ross-python PATH] [--no-ross]

Cases: the Friswell 5.9.1 run-up model (``models/friswell_runup.toml``, 0 -> 4000 rpm,
through the first critical speeds), the Jeffcott rotor, and the pump rotor
(``models/mstmp.toml``, 0 -> 36,000 rpm; rotormbs only). Both rotormbs and ROSS integrate
the same time span with the same step (1/40 revolution at top speed); ROSS gets the
unbalance as an applied rotating force (with the angular-acceleration term), rotormbs has
it as an eccentric mass. Prints steps/s, real-time factor (simulated / wall time), their
ratio, both peak orbit radii at the unbalance station, and Newton's iterations and
Jacobians per step (the run-ups' settings of ``rotormbs.mbs.settings``). Nothing is asserted.
"""

from __future__ import annotations

import argparse
import math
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
    parser.add_argument("--pump-duration", type=float, default=0.5,
                        help="simulated time of the pump run-up (s)")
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
        result = simulate_runup(model, profile, args.duration, IntegratorSettings(step=step),
                                progress=False)
        rate = result.steps / result.wall_time
        print(f"\n{name}: 0 -> {top_rpm:.0f} rpm in {args.duration:g} s, step {step:.3g} s")
        k = int(np.argmin(np.abs(result.stations - model.unbalances[0].position)))
        print(f"  rotormbs (Exudyn, nonlinear GE beams): {result.steps} steps, "
              f"{rate:9.0f} steps/s, real-time factor {args.duration / result.wall_time:.3f}, "
              f"peak orbit {np.max(result.orbit_radius[:, k]):.3e} m"
              + ("" if result.complete else f"  (INCOMPLETE: {result.message})"))
        print(f"    Newton iterations per step {result.newton_iterations_per_step:.2f}, "
              f"Jacobians per step {result.jacobians_per_step:.2f}")
        if ross_python:
            ross = ross_time_response(ross_python, model, profile, args.duration, step)
            if ross:
                ross_rate = ross["time_response_steps"] / ross["time_response_seconds"]
                print(f"  ROSS {ross['ross_version']} (linear Newmark):       "
                      f"{ross['time_response_steps']} steps, {ross_rate:9.0f} steps/s, "
                      f"real-time factor {args.duration / ross['time_response_seconds']:.3f}, "
                      f"peak orbit {ross['time_response_peak_radius_m']:.3e} m")
                print(f"  rotormbs / ROSS steps per second: {rate / ross_rate:.2f}")
    pump_run(args.pump_duration)


def pump_run(duration: float) -> None:
    """The pump rotor (``models/mstmp.toml``: shaft, bolted turbo, 4 x 8 blade beams, two
    filtered AMBs) from rest to the rated 36,000 rpm. ROSS has no turbo joint, blade rows
    or filtered AMBs, so there is no side-by-side run. Measured with Exudyn's timers
    (docs/notes/pump_multibody.md): about 4.4 full-Newton iterations per step at speed, 43 % of the
    time in the sparse factorisation and 36 % in the Jacobian."""
    model = rotormbs.load_model(ROOT / "models" / "mstmp.toml")
    top = rotormbs.rpm_to_rad_s(36000.0)
    profile = SpeedProfile(kind="ramp", final_speed=top, ramp_time=duration)
    step = 2 * math.pi / top / 40
    result = simulate_runup(model, profile, duration, IntegratorSettings(step=step),
                            progress=False)
    rate = result.steps / result.wall_time
    print(f"\nPump rotor: 0 -> 36000 rpm in {duration:g} s, step {step:.3g} s")
    peak = max(p["amplitude_m"] for p in result.peaks())
    print(f"  rotormbs (Exudyn, GE beams, blades clamped to the turbo): {result.steps} "
          f"steps, {rate:7.1f} steps/s, real-time factor {duration / result.wall_time:.4f}, "
          f"peak orbit {peak:.3e} m" + ("" if result.complete else
                                         f"  (INCOMPLETE: {result.message})"))
    print(f"    Newton iterations per step {result.newton_iterations_per_step:.2f}, "
          f"Jacobians per step {result.jacobians_per_step:.2f}")
    print("  ROSS: no side-by-side run (no turbo joint, blade rows or filtered AMBs there)")


if __name__ == "__main__":
    main()
