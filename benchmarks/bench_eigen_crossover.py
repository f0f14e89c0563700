"""Dense/sparse eigen-solver crossover: Campbell diagrams of uniform shafts of 6 to 200 elements.

    python benchmarks/bench_eigen_crossover.py [--repeat 3] [--sizes 6,12,25,50,100,200]
        [--ross-python PATH] [--no-ross]

The shaft is bench_linear's (2 m, 50 mm steel, bearings 1e7 N/m at both ends, a 20 kg disk
at mid-span) with N elements. For each N it times a Campbell diagram of 6 modes at 50
speeds (0-4000 rpm) with the dense LAPACK path and with the sparse ARPACK shift-invert path
forced, with the automatic solver, which takes the shaft's (undamped, isotropic bearings)
half-size real symmetric form of :mod:`rotormbs.linear.isotropic` ("isotropic": the dense R
up to its ``DENSE_DOF``, shift-invert Lanczos above), and the bare work of each path alone
(``scipy.linalg.eig`` of the prebuilt state matrices; sparse LU +
``scipy.sparse.linalg.eigs`` on the prebuilt pencils, with the Campbell's shift, mode count
and tolerance; the isotropic form's ``nearest_zero`` of the prebuilt R, or
``lanczos_nearest_zero``, its band LU included, on the prebuilt pencils started as the
Campbell starts them). It
prints per size the dense, sparse, isotropic and bare seconds, the path ``EigenSolver()``
chooses (for the isotropic form, which way) and its ratio to that path's bare work, and
ROSS's Campbell time and its ratio to ours where ROSS is found (as in ``bench_linear.py``).

BLAS runs on one thread (the script re-executes itself with ``OPENBLAS_NUM_THREADS=1``
and the like unless they are set), so that the measurement does not depend on other work on
the machine; ROSS inherits the setting. A dense path that is not chosen and would take
minutes (above ``--dense-full`` DOF) is timed on 5 speeds and scaled to 50 (marked ``~``).
Timings are best-of-``--repeat`` wall-clock seconds, the dense and sparse runs interleaved;
nothing here is asserted.
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import numpy as np
import scipy.linalg as la
import scipy.sparse.linalg as spla
from bench_linear import find_ross_python, peer_description, run_ross, speeds

import rotormbs
from rotormbs.linear.assembly import assemble
from rotormbs.linear.campbell import TRACKING_MARGIN
from rotormbs.linear.isotropic import isotropic_form, lanczos_nearest_zero, nearest_zero
from rotormbs.linear.modal import EigenSolver, StateSpace
from rotormbs.model import Bearing, Disk, Material, RotorModel, ShaftSection

THREAD_VARIABLES = ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS")
N_MODES = 6
N_SPEEDS = 50
SCALED_SPEEDS = 5


def uniform_shaft(elements: int) -> RotorModel:
    steel = Material(name="steel", E=211e9, G=81.2e9, rho=7810.0)
    section = ShaftSection(length=2.0, outer_diameter=0.05, material=steel, elements=elements)
    return RotorModel(
        name=f"{elements}-element shaft", shaft=(section,),
        disks=(Disk(position=1.0, mass=20.0, Ip=0.2, Id=0.1),),
        bearings=(Bearing(position=0.0, kxx=1e7, kyy=1e7),
                  Bearing(position=2.0, kxx=1e7, kyy=1e7)))


def timed(work) -> float:
    start = time.perf_counter()
    work()
    return time.perf_counter() - start


def bare_dense(space: StateSpace, speed_list) -> callable:
    matrices = [space.dense_matrix(s) for s in speed_list]
    return lambda: [la.eig(a, check_finite=False) for a in matrices]


def bare_isotropic(form, speed_list) -> callable:
    """The isotropic form's LAPACK/ARPACK work on prebuilt matrices: :func:`nearest_zero`
    of each R (dense), or each S's factorisation and Lanczos from the last speed's vectors."""
    n_wanted = N_MODES + TRACKING_MARGIN
    if not form.uses_lanczos(n_wanted):
        matrices = [form.matrix(s)[0] for s in speed_list]
        return lambda: [nearest_zero(r, n_wanted + 4) for r in matrices]
    pencils = [form.pencil(s) for s in speed_list]

    def work():
        start = None
        for pencil in pencils:
            _, x, _ = lanczos_nearest_zero(*pencil, n_wanted + 2, start)
            start = x.sum(axis=1)

    return work


def bare_sparse(space: StateSpace, speed_list) -> callable:
    pencils = [space.sparse_pencil(s) for s in speed_list]
    shift = space.solver.shift_rad_s
    k = min(2 * (N_MODES + TRACKING_MARGIN) + 8 + space.n_filters, space.n_states - 2)

    def work():
        for a, e in pencils:
            lu = spla.splu((a - shift * e).tocsc())
            operator = spla.LinearOperator(
                a.shape, matvec=lambda y, lu=lu, e=e: lu.solve(e @ y), dtype=float)
            spla.eigs(operator, k=k, which="LM", tol=space.solver.tolerance)

    return work


def measure(elements: int, repeat: int, dense_full: int) -> dict:
    system = assemble(uniform_shaft(elements))
    speed_list = speeds(N_SPEEDS)
    scaled = system.n_dofs > dense_full
    dense_speeds = speed_list[:SCALED_SPEEDS] if scaled else speed_list
    scale = N_SPEEDS / len(dense_speeds)
    dense_space = StateSpace(system, EigenSolver("dense"))
    sparse_space = StateSpace(system, EigenSolver("sparse"))
    works = {
        "dense": lambda: rotormbs.campbell(system, dense_speeds, N_MODES,
                                           solver=EigenSolver("dense")),
        "sparse": lambda: rotormbs.campbell(system, speed_list, N_MODES,
                                            solver=EigenSolver("sparse")),
        "bare_dense": bare_dense(dense_space, dense_speeds),
        "bare_sparse": bare_sparse(sparse_space, speed_list),
    }
    form = isotropic_form(system)
    if form is not None:  # what EigenSolver() takes
        works["isotropic"] = lambda: rotormbs.campbell(system, speed_list, N_MODES)
        works["bare_isotropic"] = bare_isotropic(form, speed_list)
    best = dict.fromkeys(works, np.inf)
    for _ in range(1 if scaled else repeat):
        for name, work in works.items():
            best[name] = min(best[name], timed(work))
    best["dense"] *= scale
    best["bare_dense"] *= scale
    dense_regime = EigenSolver().use_dense(dense_space.n_states, N_MODES + TRACKING_MARGIN)
    chosen = "isotropic" if form is not None else "dense" if dense_regime else "sparse"
    way = "" if form is None else "Lanczos" if form.uses_lanczos(N_MODES + TRACKING_MARGIN) \
        else "dense R"
    return {"elements": elements, "system": system, "speeds": speed_list, "scaled": scaled,
            "chosen": chosen, "way": way, **best}


def ensure_one_thread() -> None:
    if all(name in os.environ for name in THREAD_VARIABLES):
        return
    for name in THREAD_VARIABLES:
        os.environ.setdefault(name, "1")
    os.execv(sys.executable, [sys.executable, *sys.argv])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--sizes", default="6,12,25,50,100,200")
    parser.add_argument("--dense-full", type=int, default=250,
                        help="DOF above which an unchosen dense path is timed on 5 speeds")
    parser.add_argument("--ross-python", default=None)
    parser.add_argument("--no-ross", action="store_true")
    args = parser.parse_args()
    ensure_one_thread()
    ross_python = None if args.no_ross else find_ross_python(args.ross_python)
    print(f"BLAS threads: {os.environ['OPENBLAS_NUM_THREADS']}; ROSS: "
          f"{ross_python or 'not found (ROSS columns skipped)'}")
    print(f"Campbell of {N_MODES} modes at {N_SPEEDS} speeds; EigenSolver() dense up to "
          f"{EigenSolver().dense_limit} states")
    print(f"{'elements':>8} {'DOF':>5} {'dense s':>9} {'sparse s':>9} {'isotr. s':>9} "
          f"{'bare d s':>9} {'bare s s':>9} {'bare i s':>9} {'chosen':>19} {'/bare':>6} "
          f"{'ROSS s':>8} {'ROSS/ours':>9}")
    for elements in (int(n) for n in args.sizes.split(",")):
        row = measure(elements, args.repeat, args.dense_full)
        ours = row[row["chosen"]]
        ratio = ours / row[f"bare_{row['chosen']}"]
        ross_text = f"{'-':>8} {'-':>9}"
        if ross_python:
            description = peer_description(row["system"], 0.0, 0.0, row["speeds"],
                                           with_frf=False)
            description["tasks"].pop("modal_speeds_rad_s")
            description["tasks"]["campbell_n_modes"] = N_MODES
            ross = run_ross(ross_python, description)
            if ross:
                ross_text = (f"{ross['campbell_seconds']:8.2f} "
                             f"{ross['campbell_seconds'] / ours:9.0f}")
        mark = "~" if row["scaled"] else " "
        chosen = f"{row['chosen']} ({row['way']})" if row["way"] else row["chosen"]
        isotropic = (f"{row['isotropic']:9.4f}", f"{row['bare_isotropic']:9.4f}") \
            if "isotropic" in row else (f"{'-':>9}", f"{'-':>9}")
        print(f"{elements:8d} {row['system'].n_dofs:5d} {row['dense']:8.3f}{mark} "
              f"{row['sparse']:9.3f} {isotropic[0]} {row['bare_dense']:8.3f}{mark} "
              f"{row['bare_sparse']:9.3f} {isotropic[1]} {chosen:>19} {ratio:6.2f} "
              f"{ross_text}", flush=True)


if __name__ == "__main__":
    main()
