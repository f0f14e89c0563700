"""Headless animation of a run-up: the deflected rotor seen from the side, and its orbit
seen from the end.

Each frame shows, in the x-z and the y-z plane (m), the shaft's rest outline, the centre
line of the recorded nodes with its lateral deflection magnified (the factor is written
as "deflection x 6580"; geometry is drawn at true size), every disk as a bar of its
diameter and width (the cylinder of its mass and inertias,
:func:`rotormbs.export_vtk.disk_cylinder`), every blade row as its radial span at the
row's position, every bearing as a marker on the centre line; and (``end_view``) the
orbit x, y (m, not magnified) of the station with the largest orbit over the last
revolution. Disks, blade rows and bearings follow the shaft's deflection at their axial
position. The frames are chosen by :mod:`rotormbs.runup_frames` (every N samples, or
once per revolution).

MP4 (matplotlib's ``FFMpegWriter``) where an ``ffmpeg`` executable is on ``PATH``, GIF
otherwise (``PillowWriter``): :func:`animation_suffix`. Reads the arrays of
``runup.npz`` (:func:`rotormbs.mbs.output.runup_arrays`) and the model; computes no
physics.
"""

from __future__ import annotations

import math
import shutil
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .export import write_atomic
from .export_vtk import disk_cylinder, section_outer_radius
from .runup_frames import (
    MAX_ANIMATION_FRAMES,
    STROBE,
    Frames,
    FrameSampling,
    animation_frames,
    rotor_angle,
)
from .units import rad_s_to_rpm

__all__ = ["FRAMES_PER_SECOND", "animation_figure", "animation_suffix", "magnification_text",
           "write_animation"]

#: Playback rate of the animation (frames per second).
FRAMES_PER_SECOND = 12

#: Largest magnified deflection drawn, as a share of the largest radius drawn (disk,
#: blade tip or shaft).
DEFLECTION_SHARE = 0.5


def animation_suffix() -> str:
    """``.mp4`` where ``ffmpeg`` is on ``PATH`` (smaller files, any frame count), else
    ``.gif``."""
    return ".mp4" if shutil.which("ffmpeg") else ".gif"


def magnification_text(factor: float) -> str:
    """``"deflection x 6580"``: the factor as written on the animation."""
    shown = f"{factor:.0f}" if factor >= 10 else f"{factor:.3g}"
    return f"deflection x {shown}"


def _magnification(peak_m: float, radius_m: float) -> float:
    """Factor (three significant digits) that draws ``peak_m`` as
    :data:`DEFLECTION_SHARE` of ``radius_m``."""
    if not peak_m > 0:
        return 1.0
    return float(f"{DEFLECTION_SHARE * radius_m / peak_m:.3g}")


def _recorded_line(arrays: Mapping[str, np.ndarray]):
    """(z m, x m, y m) of the recorded nodes (the stations without node records), z
    increasing."""
    node_x = np.asarray(arrays.get("node_x_m", np.zeros((0, 0))), dtype=float)
    if node_x.size:
        z, x, y = arrays["node_z_m"], node_x, arrays["node_y_m"]
    else:
        z, x, y = arrays["station_z_m"], arrays["x_m"], arrays["y_m"]
    z, x, y = (np.asarray(v, dtype=float) for v in (z, x, y))
    order = np.argsort(z)
    return z[order], x[:, order], y[:, order]


def _parts(model):
    """Disks ((z, radius, width)), blade rows ((z, root radius, tip radius)), bearings (z)
    and the shaft's rest outline (z, radius), all in m."""
    disks = list(model.disks) + (list(model.turbo.disks) if model.turbo is not None else [])
    bars = [(d.position, *disk_cylinder(d)) for d in disks]
    rows = [(r.position, r.root_radius, r.root_radius + r.length) for r in model.blade_rows]
    edges = np.cumsum([0.0] + [s.length for s in model.shaft])
    z = np.repeat(edges, 2)[1:-1]
    outline = np.array([section_outer_radius(model.shaft, 0.0, 0.5 * (a + b))
                        for a, b in zip(edges[:-1], edges[1:], strict=True)])
    return bars, rows, [b.position for b in model.bearings], (z, np.repeat(outline, 2))


def _side_view(axes, model, z, scale, label: str):
    """Artists of one side view; returns a function that moves them to a centre line."""
    from matplotlib.patches import Rectangle

    bars, rows, bearings, (outline_z, outline_r) = _parts(model)
    axes.fill_between(outline_z, -outline_r, outline_r, color="0.88", lw=0,
                      label="shaft at rest")
    line, = axes.plot(z, np.zeros_like(z), "-", color="tab:red", lw=1.5,
                      label="centre line, deflected")
    disks = []
    for number, (_, radius, width) in enumerate(bars):
        patch = Rectangle((0.0, 0.0), width, 2 * radius, color="tab:blue", alpha=0.7,
                          label="disk (diameter)" if number == 0 else None)
        axes.add_patch(patch)
        disks.append(patch)
    blades = [axes.plot([], [], "-", color="tab:green", lw=2.0,
                        label="blade row" if number == 0 else None)[0]
              for number in range(len(rows))]
    markers, = axes.plot([], [], "^", color="black", ms=7, ls="none", label="bearing")
    largest = _largest_radius(model)
    axes.set_ylim(-1.25 * largest, 1.25 * largest)
    axes.set_ylabel(f"{label} (m)")
    axes.grid(alpha=0.3)

    def move(deflection):
        magnified = deflection * scale
        line.set_ydata(magnified)
        for patch, (position, radius, width) in zip(disks, bars, strict=True):
            patch.set_xy((position - width / 2, np.interp(position, z, magnified) - radius))
        for artist, (position, root, tip) in zip(blades, rows, strict=True):
            centre = np.interp(position, z, magnified)
            artist.set_data([position, position, np.nan, position, position],
                            [centre + root, centre + tip, np.nan, centre - root,
                             centre - tip])
        markers.set_data(bearings, np.interp(bearings, z, magnified))

    return move


def animation_figure(arrays: Mapping[str, np.ndarray], model, frames: Frames,
                     magnification: float | None = None, end_view: bool = True,
                     title: str = ""):
    """The animation's figure and ``draw(k)``, which moves it to frame k of ``frames``;
    the arguments as for :func:`write_animation`."""
    from .plot import _figure

    z, node_x, node_y = _recorded_line(arrays)
    x_frames, y_frames = frames.values(node_x), frames.values(node_y)
    figure, _ = _figure(width=10.0 if end_view else 7.0, height=5.5)
    figure.clear()
    grid = figure.add_gridspec(2, 3 if end_view else 2)
    side = [figure.add_subplot(grid[0, :2]), figure.add_subplot(grid[1, :2])]
    side[0].sharex(side[1])
    peak = float(np.max(np.abs(np.concatenate([node_x, node_y])), initial=0.0))
    scale = magnification or _magnification(peak, _largest_radius(model))
    movers = [_side_view(axes, model, z, scale, f"lateral position {label}")
              for axes, label in zip(side, ("x", "y"), strict=True)]
    side[0].text(0.99, 0.96, magnification_text(scale), transform=side[0].transAxes,
                 ha="right", va="top", fontsize=9,
                 bbox={"facecolor": "white", "alpha": 0.8, "lw": 0})
    side[0].tick_params(labelbottom=False)
    side[1].set_xlabel("axial position z (m)")
    orbit = _end_view(figure.add_subplot(grid[:, 2]), arrays, frames) if end_view else None
    handles = [h for axes in figure.axes[:1] + figure.axes[2:]
               for h in axes.get_legend_handles_labels()[0]]
    figure.legend(handles=handles, loc="outside lower center", ncol=4, fontsize=7)
    caption = figure.suptitle("", fontsize=9)
    name = title or (model.name or "rotor")

    def draw(k):
        movers[0](x_frames[k])
        movers[1](y_frames[k])
        if orbit is not None:
            orbit(k)
        caption.set_text(f"{name}: t = {frames.time_s[k]:.3f} s, "
                         f"{rad_s_to_rpm(frames.speed_rad_s[k]):.0f} rpm; {frames.caption()}")

    draw(0)
    figure.canvas.draw()
    # the layout of the first frame holds for all: constrained layout at every frame
    # would take most of the writing time
    figure.set_layout_engine("none")
    return figure, draw


def write_animation(arrays: Mapping[str, np.ndarray], model, path,
                    sampling: FrameSampling = STROBE,
                    max_frames: int = MAX_ANIMATION_FRAMES,
                    magnification: float | None = None, end_view: bool = True,
                    title: str = "") -> Path:
    """Write the animation of a run-up to ``path`` (GIF or MP4 by its suffix, see
    :func:`animation_suffix`), atomically, and return the path.

    Parameters
    ----------
    arrays
        The arrays of ``runup.npz``: times (s), speeds (rad/s), node (or station)
        displacements (m).
    model
        The rotor model of the run (disks, blade rows, bearings, shaft sections).
    sampling
        Which instants become frames (:class:`~rotormbs.runup_frames.FrameSampling`), at
        most ``max_frames``.
    magnification
        Factor on the lateral deflection in the side views; default: the largest
        deflection drawn as half the largest radius.
    end_view
        Also draw the orbit of the station with the largest orbit.
    """
    from matplotlib.animation import FFMpegWriter, PillowWriter

    path = Path(path)
    if path.suffix not in (".gif", ".mp4"):
        raise ValueError(f"animation {path}: expected a .gif or .mp4 file name")
    frames = animation_frames(arrays["time_s"], arrays["speed_rad_s"], sampling, max_frames)
    figure, draw = animation_figure(arrays, model, frames, magnification, end_view, title)
    if path.suffix == ".mp4":
        writer = FFMpegWriter(fps=FRAMES_PER_SECOND, codec="libx264",
                              extra_args=["-pix_fmt", "yuv420p"])
    else:
        writer = PillowWriter(fps=FRAMES_PER_SECOND)

    def save(temporary):
        # one draw per frame (FuncAnimation draws each frame three times)
        with writer.saving(figure, str(temporary), dpi=80):
            for k in range(len(frames)):
                draw(k)
                writer.grab_frame()

    return write_atomic(path, save)


def _largest_radius(model) -> float:
    bars, rows, _, (_, outline_r) = _parts(model)
    return max([r for _, r, _ in bars] + [tip for _, _, tip in rows]
               + [float(np.max(outline_r))])


def _end_view(axes, arrays, frames):
    """The orbit (m) of the station with the largest orbit over the revolution before
    each frame, the frame's position, and (stroboscopic frames) the positions of the
    frames so far: the locus of the synchronous response."""
    x = np.asarray(arrays["x_m"], dtype=float)
    y = np.asarray(arrays["y_m"], dtype=float)
    stations = np.asarray(arrays["station_z_m"], dtype=float)
    radius = np.hypot(x, y)
    k = int(np.argmax(np.max(radius, axis=0))) if radius.size else 0
    x, y = x[:, k], y[:, k]
    angle = rotor_angle(arrays["time_s"], arrays["speed_rad_s"])[:len(x)]
    limit = 1.1 * float(np.max(np.hypot(x, y), initial=0.0)) or 1e-9
    axes.set_xlim(-limit, limit)
    axes.set_ylim(-limit, limit)
    axes.set_aspect("equal")
    axes.set_xlabel("x (m)")
    axes.set_ylabel("y (m)")
    axes.set_title(f"orbit at z = {stations[k]:g} m (true size)", fontsize=9)
    axes.ticklabel_format(style="sci", scilimits=(-2, 2))
    axes.grid(alpha=0.3)
    trail, = axes.plot([], [], "-", color="tab:red", lw=0.8, label="last revolution")
    locus, = axes.plot([], [], ".", color="0.4", ms=3,
                       label="frames so far" if frames.kind == "strobe" else None)
    dot, = axes.plot([], [], "o", color="tab:red", ms=5)
    fx, fy = frames.values(x), frames.values(y)

    def draw(n):
        now = frames.angle_rad[n]
        start = int(np.searchsorted(angle, now - 2 * math.pi, side="left"))
        stop = int(frames.index[n]) + 1
        trail.set_data(np.r_[x[start:stop], fx[n]], np.r_[y[start:stop], fy[n]])
        if frames.kind == "strobe":
            locus.set_data(fx[:n + 1], fy[:n + 1])
        dot.set_data([fx[n]], [fy[n]])

    return draw
