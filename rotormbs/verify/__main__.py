"""Print the numbers of the geometric-stiffness verification cases as JSON.

Usage::

    python -m rotormbs.verify kane      # Kane spin-up: comparison + convergence tables
    python -m rotormbs.verify gimbal    # Likins gimbal: steady states + frequencies
    python -m rotormbs.verify blade     # rotating Wright blade: sweep + mesh convergence

The tables in docs/notes/geometric_stiffness.md were produced by these commands.
"""

from __future__ import annotations

import dataclasses
import json
import sys

import numpy as np


def _kane_report() -> dict:
    from rotormbs.verify.kane import (
        KaneBeam,
        compare_spinup_models,
        exudyn_convergence_table,
        first_bending_frequency,
        kane_spinup,
        simulate_floating_frame_spinup,
    )

    beam = KaneBeam()
    report = {"first_bending_frequency_rad_s": first_bending_frequency(beam)}
    for final_speed in (6.0, 4.0):
        comparison = compare_spinup_models(final_speed)
        results = comparison.pop("results")
        comparison["wall_time_s"] = {k: r.wall_time for k, r in results.items()}
        report[f"comparison_{final_speed:g}"] = comparison
        report[f"exudyn_convergence_{final_speed:g}"] = exudyn_convergence_table(final_speed)
        report[f"linear_convergence_{final_speed:g}"] = [
            simulate_floating_frame_spinup(beam, kane_spinup(final_speed), n_elements,
                                           geometric_stiffness=True,
                                           n_modes=None if n_elements <= 4 else 16).to_dict()
            for n_elements in (4, 10, 20, 40)]
    return report


def _gimbal_report() -> dict:
    from rotormbs.verify.gimbal import (
        GimbalParameters,
        compare_gimbal_frequencies,
        first_order_steady_state,
        geometric_stiffness,
        simulate_exudyn_gimbal,
        solve_steady_state,
        steady_state_deflection,
    )

    params = GimbalParameters()
    unpreset = dataclasses.replace(params, spring_preset=False)
    settled = simulate_exudyn_gimbal(dataclasses.replace(unpreset, gimbal_inertia=1e-3),
                                     end_time=30.0, perturbation_rates=(0, 0, 0),
                                     spring_damping=5.0)
    report = {
        "parameters": dataclasses.asdict(params),
        "delta_eq19_rad": steady_state_deflection(params),
        "k_delta_eq20": geometric_stiffness(params),
        "unpreset_steady_state": {
            "eq19_rad": steady_state_deflection(unpreset),
            "first_order_with_centrifugal_stiffness_rad": first_order_steady_state(unpreset),
            "exact_rad": solve_steady_state(unpreset),
            "exudyn_damped_settled_rad": settled.hinge_angles[-1],
        },
    }
    for end_time, step in ((20.0, 2e-3), (100.0, 1e-3)):
        params_mbs = dataclasses.replace(params, gimbal_inertia=1e-3)
        out = compare_gimbal_frequencies(params_mbs, end_time=end_time, step_size=step)
        report[f"frequencies_T{end_time:g}_h{step:g}"] = out
    return report


def _blade_report() -> dict:
    from rotormbs.verify.blade import blade_frequency_sweep, mesh_convergence

    return {"sweep_24_elements": blade_frequency_sweep(tuple(range(13)), n_elements=24),
            "mesh_convergence": [mesh_convergence(speed, (8, 16, 32)) for speed in (0.0, 12.0)],
            "time_step_convergence_12": [
                blade_frequency_sweep((12,), n_elements=16, step_size=step)[0]
                for step in (4e-3, 2e-3, 1e-3)]}


def _to_plain(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, dict):
        return {k: _to_plain(v) for k, v in value.items() if v is not None}
    if isinstance(value, list | tuple):
        return [_to_plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def main(argv: list[str] | None = None) -> int:
    """Run the report named on the command line (``kane``, ``gimbal`` or ``blade``)."""
    argv = sys.argv[1:] if argv is None else argv
    reports = {"kane": _kane_report, "gimbal": _gimbal_report, "blade": _blade_report}
    if len(argv) != 1 or argv[0] not in reports:
        print(f"usage: python -m rotormbs.verify {{{'|'.join(reports)}}}", file=sys.stderr)
        return 2
    print(json.dumps(_to_plain(reports[argv[0]]()), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
