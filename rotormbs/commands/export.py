"""``rotormbs export SOLUTION_DIR --vtk [--model MODEL] [--frames N] [--out DIR]``: the
ParaView series (``runup.pvd`` + ``vtk/``) of a finished run-up, from its ``runup.npz``
(:func:`rotormbs.export_vtk.export_runup_folder`)."""

from __future__ import annotations

from pathlib import Path

from ..errors import AnalysisError
from .arguments import positive_count


def _run(args) -> list[Path]:
    from ..export_vtk import export_runup_folder

    if not args.vtk:
        raise AnalysisError("--vtk: expected an export format flag (--vtk), got none")
    written = export_runup_folder(args.solution_dir, args.out, args.model,
                                  max_frames=args.frames)
    return [written[-1].parent / "vtk", written[-1]]  # the frames' folder and the collection


def register(command) -> None:
    """Add the ``export`` sub-command (see the module docstring)."""
    sub = command("export", _run, "ParaView (VTK) series of a finished run-up",
                  positional=("solution_dir", "output folder of rotormbs runup (runup.npz)"),
                  out_required=False)
    sub.add_argument("--vtk", action="store_true",
                     help="write runup.pvd and one VTK PolyData file per frame in vtk/")
    sub.add_argument("--model", default=None,
                     help="model file; default: the one recorded in runup.npz")
    sub.add_argument("--frames", type=positive_count, default=500,
                     help="largest number of frames, evenly spread over the run (500)")
