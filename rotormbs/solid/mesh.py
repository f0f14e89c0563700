r"""Structured, revolved Hex8 mesh of an axisymmetric body.

The body is a stack of axial segments, each a solid or hollow cylinder
``(z_start, z_end, inner_radius, outer_radius)`` with its own isotropic material. The shaft
axis is :math:`z` (see :mod:`rotormbs.linear.dofs`).

Cross-section
-------------
A solid section is a square core of ``N/4 x N/4`` cells surrounded by rings; a hollow
section is rings only. Every ring boundary is a regular polygon with ``N`` vertices at the
angles :math:`\pi/4 + 2\pi p/N`. Its vertex radius is the nominal radius times

.. math::

    s_N = \sqrt{\frac{2\pi}{N \sin(2\pi/N)}},

so that the polygon encloses exactly the area :math:`\pi r^2` of the circle it stands for:
mass and section area are exact, and the polar moment of a polygon of area :math:`A` and
vertex radius :math:`s_N r`, :math:`J = A (s_N r)^2 (2 + \cos(2\pi/N))/6`, exceeds the
circle's by :math:`s_N^2 (2 + \cos(2\pi/N))/3 - 1` (1.3e-4 for ``N = 16``). All radial
breakpoints of all segments are rings of one global radial grid, so segments of different
radii share their nodes where they touch. The mesh is mirror-symmetric about the
:math:`x`-:math:`z` and :math:`y`-:math:`z` planes by construction, hence the centre of mass
is on the axis to round-off (an unstructured mesh puts it microns off: a spurious unbalance).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from rotormbs.errors import ModelError

from .material import SolidMaterial

__all__ = [
    "AxialSegment",
    "RevolvedMesh",
    "polygon_area_scale",
    "revolved_hex_mesh",
]

# Relative tolerance used to match radii and axial positions to the mesh grid.
_GRID_TOLERANCE = 1e-9


@dataclass(frozen=True)
class AxialSegment:
    """One axial segment of the body: a solid (``inner_radius == 0``) or hollow cylinder.

    Parameters
    ----------
    z_start, z_end : float
        Axial extent (m), ``z_end > z_start``.
    inner_radius, outer_radius : float
        Radii (m), ``0 <= inner_radius < outer_radius``.
    material : SolidMaterial
        Material of the segment.
    """

    z_start: float
    z_end: float
    inner_radius: float
    outer_radius: float
    material: SolidMaterial

    def __post_init__(self):
        if not self.z_end > self.z_start:
            raise ModelError(
                f"segment: z_end {self.z_end} m must exceed z_start {self.z_start} m"
            )
        if not 0.0 <= self.inner_radius < self.outer_radius:
            raise ModelError(
                f"segment: need 0 <= inner_radius < outer_radius, got inner_radius "
                f"{self.inner_radius} m, outer_radius {self.outer_radius} m"
            )


@dataclass(frozen=True, eq=False)
class RevolvedMesh:
    """A structured revolved Hex8 mesh (arrays are read-only by convention).

    Attributes
    ----------
    nodes : ndarray, shape (n_nodes, 3)
        Node positions (m).
    elements : ndarray of int, shape (n_elements, 8)
        Hex8 connectivity; nodes 0-3 at the lower ``z``, counter-clockwise seen from ``+z``,
        nodes 4-7 above them.
    element_segment : ndarray of int, shape (n_elements,)
        Index of the segment each element belongs to.
    segments : tuple of AxialSegment
        The segments, sorted by ``z``.
    axial_positions : ndarray, shape (n_planes,)
        The ``z`` of every node plane (m), increasing.
    ring_radii : ndarray, shape (n_rings,)
        Nominal radius (m) of every ring polygon, increasing (the polygon vertices lie at
        ``polygon_area_scale(N) * ring_radii``).
    node_plane : ndarray of int, shape (n_nodes,)
        Index into ``axial_positions`` of each node.
    node_ring : ndarray of int, shape (n_nodes,)
        Index into ``ring_radii`` of each node, -1 for nodes of the square core.
    circumferential_divisions : int
        Number ``N`` of ring vertices (a multiple of 4).
    """

    nodes: np.ndarray
    elements: np.ndarray
    element_segment: np.ndarray
    segments: tuple[AxialSegment, ...]
    axial_positions: np.ndarray
    ring_radii: np.ndarray
    node_plane: np.ndarray
    node_ring: np.ndarray
    circumferential_divisions: int

    @property
    def number_of_dofs(self) -> int:
        """Number of displacement DOF, three per node."""
        return 3 * len(self.nodes)



def polygon_area_scale(circumferential_divisions: int) -> float:
    """Vertex-radius factor that gives an ``N``-gon the area of its circle (-)."""
    n = circumferential_divisions
    return math.sqrt(2.0 * math.pi / (n * math.sin(2.0 * math.pi / n)))


def _as_segments(segments, materials) -> tuple[AxialSegment, ...]:
    """Normalise the segment and material inputs into sorted, contiguous AxialSegments."""
    if len(segments) == 0:
        raise ModelError("revolved_hex_mesh: segments: expected at least one segment, got none")
    if isinstance(materials, SolidMaterial) or (
        len(materials) == 3 and all(isinstance(v, int | float) for v in materials)
    ):
        materials = [materials] * len(segments)
    if len(materials) != len(segments):
        raise ModelError(
            f"revolved_hex_mesh: materials: expected one material or {len(segments)} "
            f"(one per segment), got {len(materials)}"
        )
    result = []
    for index, (segment, material) in enumerate(zip(segments, materials, strict=True)):
        if not isinstance(material, SolidMaterial):
            if len(material) != 3:
                raise ModelError(
                    f"revolved_hex_mesh: material {index}: expected (E, nu, rho), got {material!r}"
                )
            material = SolidMaterial(*(float(v) for v in material))
        if len(segment) != 4:
            raise ModelError(
                f"revolved_hex_mesh: segment {index}: expected (z_start, z_end, inner_radius, "
                f"outer_radius), got {segment!r}"
            )
        try:
            result.append(AxialSegment(*(float(v) for v in segment), material=material))
        except ModelError as error:
            raise ModelError(f"revolved_hex_mesh: segment {index}: {error}") from None
    result.sort(key=lambda s: s.z_start)
    for previous, following in zip(result[:-1], result[1:], strict=True):
        if not math.isclose(previous.z_end, following.z_start, rel_tol=0.0,
                            abs_tol=_GRID_TOLERANCE * max(1.0, abs(following.z_start))):
            raise ModelError(
                f"revolved_hex_mesh: segments must be contiguous: one ends at z = "
                f"{previous.z_end} m, the next starts at z = {following.z_start} m"
            )
    return tuple(result)


def _subdivide(breakpoints: np.ndarray, target_size: float) -> np.ndarray:
    """Split every interval between sorted breakpoints into equal parts <= target_size."""
    points = [breakpoints[:1]]
    for lower, upper in zip(breakpoints[:-1], breakpoints[1:], strict=True):
        count = max(1, math.ceil((upper - lower) / target_size - 1e-9))
        points.append(np.linspace(lower, upper, count + 1)[1:])
    return np.concatenate(points)


def _unique_sorted(values, scale: float) -> np.ndarray:
    """Sorted values with near-duplicates (relative to scale) merged."""
    values = np.sort(np.asarray(values, dtype=float))
    keep = np.concatenate(([True], np.diff(values) > _GRID_TOLERANCE * scale))
    return values[keep]


def revolved_hex_mesh(
    segments: Sequence[tuple[float, float, float, float]],
    materials: SolidMaterial | Sequence[SolidMaterial | tuple[float, float, float]],
    *,
    axial_element_size: float,
    circumferential_divisions: int = 16,
    radial_element_size: float | None = None,
    axial_planes: Sequence[float] = (),
) -> RevolvedMesh:
    """Mesh an axisymmetric body with a structured, revolved Hex8 mesh.

    Parameters
    ----------
    segments : sequence of (z_start, z_end, inner_radius, outer_radius)
        Contiguous axial segments (m); ``inner_radius = 0`` makes a solid section.
    materials : SolidMaterial, (E, nu, rho), or a sequence of them
        One material for all segments or one per segment (Pa, -, kg/m^3).
    axial_element_size : float
        Largest axial element length (m).
    circumferential_divisions : int, optional
        Number ``N`` of cells around the circumference, a multiple of 4, at least 8.
    radial_element_size : float, optional
        Largest radial cell size in the rings (m); default: the circumferential cell size
        ``2 pi r_max / N`` at the largest radius.
    axial_planes : sequence of float, optional
        Axial positions (m) that must be node planes (bearings, joints, blade roots).

    Returns
    -------
    RevolvedMesh
    """
    segments_sorted = _as_segments(segments, materials)
    n_circ = int(circumferential_divisions)
    if n_circ != circumferential_divisions or n_circ < 8 or n_circ % 4 != 0:
        raise ModelError(
            f"revolved_hex_mesh: circumferential_divisions must be a multiple of 4 and >= 8, "
            f"got {circumferential_divisions}"
        )
    if not axial_element_size > 0.0:
        raise ModelError(
            f"revolved_hex_mesh: axial_element_size must be > 0 m, got {axial_element_size}"
        )
    z_min, z_max = segments_sorted[0].z_start, segments_sorted[-1].z_end
    length_scale = max(z_max - z_min, max(s.outer_radius for s in segments_sorted))
    slack = _GRID_TOLERANCE * length_scale
    for z in axial_planes:
        if not z_min - slack <= z <= z_max + slack:
            raise ModelError(
                f"revolved_hex_mesh: axial plane z = {z} m lies outside the body "
                f"[{z_min}, {z_max}] m"
            )

    # ---- radial grid shared by all segments ----
    r_max = max(s.outer_radius for s in segments_sorted)
    if radial_element_size is None:
        radial_element_size = 2.0 * math.pi * r_max / n_circ
    if not radial_element_size > 0.0:
        raise ModelError(
            f"revolved_hex_mesh: radial_element_size must be > 0 m, got {radial_element_size}"
        )
    breakpoints = _unique_sorted(
        [s.outer_radius for s in segments_sorted]
        + [s.inner_radius for s in segments_sorted if s.inner_radius > 0.0],
        r_max,
    )
    has_core = any(s.inner_radius == 0.0 for s in segments_sorted)
    if has_core:
        # The core square (half side a) sits inside the first ring at r_t = 2a; with
        # r_t = r_0 / 2 the transition cells are roughly square for N = 16.
        transition_radius = 0.5 * breakpoints[0]
        ring_radii = _subdivide(np.concatenate(([transition_radius], breakpoints)),
                                radial_element_size)
        core_half_side = 0.5 * transition_radius
    else:
        ring_radii = _subdivide(breakpoints, radial_element_size)
        core_half_side = 0.0
    n_rings = len(ring_radii)

    # ---- section template: every possible node of a cross-section ----
    n_core = n_circ // 4
    scale = polygon_area_scale(n_circ)
    section_xy = []
    section_ring = []
    if has_core:
        grid = np.linspace(-core_half_side, core_half_side, n_core + 1)
        core_x, core_y = np.meshgrid(grid, grid, indexing="ij")
        section_xy.append(np.column_stack([core_x.ravel(), core_y.ravel()]))
        section_ring.append(np.full(core_x.size, -1))
        core_id = np.arange(core_x.size).reshape(n_core + 1, n_core + 1)  # [i_x, i_y]
        # Core perimeter counter-clockwise from the corner (a, a), to match ring vertex p
        # at angle pi/4 + 2 pi p / N.
        k = np.arange(n_core)
        perimeter = np.concatenate([
            core_id[n_core - k, n_core],  # top side, towards (-a, a)
            core_id[0, n_core - k],  # left side, downwards
            core_id[k, 0],  # bottom side, towards (a, -a)
            core_id[n_core, k],  # right side, upwards
        ])
    n_template_core = sum(len(a) for a in section_xy)
    angles = math.pi / 4.0 + 2.0 * math.pi * np.arange(n_circ) / n_circ
    ring_id = n_template_core + np.arange(n_rings * n_circ).reshape(n_rings, n_circ)
    for ring_index, radius in enumerate(ring_radii):
        section_xy.append(scale * radius * np.column_stack([np.cos(angles), np.sin(angles)]))
        section_ring.append(np.full(n_circ, ring_index))
    section_xy = np.concatenate(section_xy)
    section_ring = np.concatenate(section_ring)
    n_template = len(section_xy)

    # ---- section cells (counter-clockwise quads) grouped by radial band ----
    # band -1: core square; band 0: core perimeter to ring 0; band b >= 1: ring b-1 to ring b.
    cells = []
    cell_band = []
    p = np.arange(n_circ)
    p_next = (p + 1) % n_circ
    if has_core:
        i, j = np.meshgrid(np.arange(n_core), np.arange(n_core), indexing="ij")
        i, j = i.ravel(), j.ravel()
        cells.append(np.column_stack([core_id[i, j], core_id[i + 1, j],
                                      core_id[i + 1, j + 1], core_id[i, j + 1]]))
        cell_band.append(np.full(len(i), -1))
        cells.append(np.column_stack([perimeter[p], ring_id[0, p],
                                      ring_id[0, p_next], perimeter[p_next]]))
        cell_band.append(np.full(n_circ, 0))
    for band in range(1, n_rings):
        cells.append(np.column_stack([ring_id[band - 1, p], ring_id[band, p],
                                      ring_id[band, p_next], ring_id[band - 1, p_next]]))
        cell_band.append(np.full(n_circ, band))
    cells = np.concatenate(cells)
    cell_band = np.concatenate(cell_band)
    band_inner = np.concatenate(([0.0, 0.0], ring_radii[:-1]))  # index band + 1
    band_outer = np.concatenate(([ring_radii[0], ring_radii[0]], ring_radii[1:]))

    # ---- axial grid ----
    z_breaks = _unique_sorted(
        [s.z_start for s in segments_sorted] + [z_max] + list(axial_planes), length_scale
    )
    z_planes = _subdivide(z_breaks, axial_element_size)

    # ---- elements, segment by segment and layer by layer ----
    elements = []
    element_segment = []
    z_mid = 0.5 * (z_planes[:-1] + z_planes[1:])
    starts = np.array([s.z_start for s in segments_sorted])
    layer_segment = np.searchsorted(starts, z_mid, side="right") - 1
    radial_tolerance = _GRID_TOLERANCE * r_max
    for segment_index, segment in enumerate(segments_sorted):
        in_section = ((band_inner[cell_band + 1] >= segment.inner_radius - radial_tolerance)
                      & (band_outer[cell_band + 1] <= segment.outer_radius + radial_tolerance))
        if segment.inner_radius > 0.0:
            in_section &= cell_band >= 1
        section_cells = cells[in_section]
        for layer in np.flatnonzero(layer_segment == segment_index):
            lower = layer * n_template + section_cells
            upper = (layer + 1) * n_template + section_cells
            elements.append(np.hstack([lower, upper]))
            element_segment.append(np.full(len(section_cells), segment_index))
    elements = np.concatenate(elements)
    element_segment = np.concatenate(element_segment)

    # ---- keep only the nodes that elements use ----
    used, elements = np.unique(elements, return_inverse=True)
    elements = elements.reshape(-1, 8)
    plane = used // n_template
    template_index = used % n_template
    nodes = np.column_stack([section_xy[template_index], z_planes[plane]])
    for array in (nodes, elements, element_segment, z_planes, ring_radii, plane):
        array.flags.writeable = False
    node_ring = section_ring[template_index]
    node_ring.flags.writeable = False
    return RevolvedMesh(
        nodes=nodes,
        elements=elements,
        element_segment=element_segment,
        segments=segments_sorted,
        axial_positions=z_planes,
        ring_radii=ring_radii,
        node_plane=plane,
        node_ring=node_ring,
        circumferential_divisions=n_circ,
    )
