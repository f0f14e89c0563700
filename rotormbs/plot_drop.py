"""Plots of a rotor drop (:class:`~rotormbs.mbs.drop.DropResult`): the journal orbits inside
their clearance circles and the contact forces over time. Units on every axis."""

from __future__ import annotations

import numpy as np

from .plot import _figure, save_figure

__all__ = ["plot_contact_force", "plot_orbits"]


def plot_orbits(result, path=None, title: str = ""):
    """One panel per touchdown bearing: the journal centre's orbit (mm) in the clearance
    circle (dashed), equal axes. Returns the path written, or the figure without ``path``."""
    count = max(len(result.touchdown), 1)
    figure, _ = _figure(width=4.2 * count, height=4.4)
    figure.clear()
    axes = figure.subplots(1, count, squeeze=False)[0]
    angle = np.linspace(0.0, 2.0 * np.pi, 361)
    for ax, series in zip(axes, result.touchdown, strict=False):
        clearance = series.item.radial_clearance * 1e3
        ax.plot(clearance * np.cos(angle), clearance * np.sin(angle), "k--", lw=0.8,
                label=f"clearance {clearance:g} mm")
        ax.plot(series.journal_xy[:, 0] * 1e3, series.journal_xy[:, 1] * 1e3, lw=0.8,
                label="journal centre")
        ax.plot(series.journal_xy[0, 0] * 1e3, series.journal_xy[0, 1] * 1e3, "o", ms=4,
                label="start")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x (mm)")
        ax.set_ylabel("y (mm)")
        ax.set_title(f"{series.label} at z = {series.item.position:g} m")
        ax.legend(loc="upper right", fontsize="small")
    if title:
        figure.suptitle(title)
    return save_figure(figure, path) if path is not None else figure


def plot_contact_force(result, path=None, title: str = ""):
    """The contact force (N) of each touchdown bearing over time (s), the failure time
    marked. Returns the path written, or the figure without ``path``."""
    figure, ax = _figure()
    for series in result.touchdown:
        ax.plot(result.time, series.law["normal_force_N"], lw=0.8, label=series.label)
    ax.axvline(result.failure.time, color="k", ls=":", lw=0.8, label="bearings fail")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("contact force (N)")
    ax.legend(loc="upper right", fontsize="small")
    ax.set_title(title or "contact force of the touchdown bearings")
    return save_figure(figure, path) if path is not None else figure
