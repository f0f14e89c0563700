"""Which multibody formulation when: accuracy against the linear model and cost per step of
every body formulation on the shipped rotors.

    python benchmarks/bench_formulations.py [--cases friswell,jeffcott,amb,pump] [--divisions 16]

Per model and formulation (shaft, turbo): the build time; the largest relative error of the
undamped standstill frequencies below the model's limit against the nearest multibody
frequency, and which mode it is; the steady unbalance orbit at a constant speed against the
linear steady response (largest error of the x and y semi-axes at the named station); and
the steps per second of that run with the model's default Newton settings. FFRF meshes have
``--divisions`` cells around (16 by default) and elements of length / 120 axially.
Prints a Markdown table (the one in docs/multibody.md). Nothing is asserted here; the tests
hold each combination to its tolerance.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import time
from pathlib import Path

import numpy as np

import rotormbs
from rotormbs.mbs.options import MultibodyOptions
from rotormbs.mbs.runup import IntegratorSettings, simulate_runup
from rotormbs.mbs.system import natural_frequencies_at_rest
from rotormbs.model import Bearing, Unbalance
from rotormbs.profiles import SpeedProfile
from rotormbs.validate import conservative

MODELS = Path(__file__).resolve().parents[1] / "models"


def _cases():
    jeffcott = rotormbs.load_model(MODELS / "jeffcott.toml")
    amb = rotormbs.load_model(MODELS / "amb_rotor.toml")
    pump = rotormbs.load_model(MODELS / "mstmp.toml")
    return {
        # name: model, station (m), speed (rad/s), duration (s), step (s), frequency limit
        "friswell": (rotormbs.load_model(MODELS / "friswell_runup.toml"), None, None, None,
                     None, 800.0),
        "jeffcott": (dataclasses.replace(jeffcott, bearings=jeffcott.bearings + (
            Bearing(position=0.3, cxx=200.0, cyy=200.0),)), 0.3, 150.0, 0.6, 3e-4, 1000.0),
        "amb": (dataclasses.replace(amb, unbalances=(
            Unbalance(position=0.35, mass_eccentricity=1e-4),)), 0.35, 400.0, 0.3, 2e-4,
            3000.0),
        "pump": (pump, 0.41, rotormbs.rpm_to_rad_s(18000.0), 0.1, 8e-5, 2 * math.pi * 1700),
    }


def _orbit_error(model, options, station, speed, duration, step):
    profile = SpeedProfile(kind="ramp", final_speed=speed, start_speed=speed, ramp_time=1e-9)
    result = simulate_runup(model, profile, duration, IntegratorSettings(step=step),
                            stations=(station,), options=options, progress=False)
    k = int(np.argmin(np.abs(result.stations - station)))
    tail = result.time > duration - 2 * 2 * math.pi / speed
    measured = np.array([0.5 * np.ptp(v[tail, k]) for v in (result.x, result.y)])
    linear = rotormbs.unbalance_response(model, [speed], station)
    reference = np.array([abs(linear.x[0]), abs(linear.y[0])])
    return float(np.max(np.abs(measured / reference - 1))), result.steps / result.wall_time


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", default="friswell,jeffcott,amb,pump")
    parser.add_argument("--divisions", type=int, default=16,
                        help="cells around the FFRF meshes (16)")
    arguments = parser.parse_args(argv)
    mesh = {"ffrf_circumferential_divisions": arguments.divisions}
    print("| model | shaft | turbo | build + eigenvalues (s) | standstill, largest error (mode) | "
          "orbit at speed, largest error | steps/s |")
    print("|---|---|---|---|---|---|---|")
    cases = _cases()
    for name in arguments.cases.split(","):
        model, station, speed, duration, step, limit = cases[name]
        linear = rotormbs.modal(conservative(model), 0.0, 30).natural_frequency_rad_s
        linear = linear[linear < limit]
        turbos = ("beam", "ffrf") if model.turbo is not None else ("beam",)
        for shaft in ("beam", "ffrf"):
            for turbo in turbos:
                options = MultibodyOptions(shaft=shaft, turbo=turbo, **mesh)
                start = time.perf_counter()
                multibody = natural_frequencies_at_rest(model, options)
                build = time.perf_counter() - start
                nearest = np.array([multibody[np.argmin(np.abs(multibody - w))]
                                    for w in linear])
                errors = nearest / linear - 1
                worst = int(np.argmax(np.abs(errors)))
                standstill = (f"{100 * errors[worst]:+.2f} % (mode {worst + 1}, "
                              f"{linear[worst] / (2 * math.pi):.0f} Hz)")
                orbit, rate = ("-", "-")
                if station is not None:
                    error, steps = _orbit_error(model, options, station, speed, duration, step)
                    orbit, rate = f"{100 * error:.2f} % at {speed:.0f} rad/s", f"{steps:.0f}"
                print(f"| {name} | {shaft} | {turbo if model.turbo else '-'} | {build:.1f} | "
                      f"{standstill} | {orbit} | {rate} |", flush=True)


if __name__ == "__main__":
    main()
