"""Node sets of a revolved mesh: node planes, rim rings and subsets, surface triangles."""

from __future__ import annotations

import numpy as np

from rotormbs.errors import ModelError

from .mesh import RevolvedMesh

__all__ = ["nodes_in_plane", "rim_node_subset", "surface_triangles"]


def _plane_index(mesh: RevolvedMesh, z: float) -> int:
    scale = max(1.0, float(np.abs(mesh.axial_positions).max()))
    index = int(np.argmin(np.abs(mesh.axial_positions - z)))
    if abs(mesh.axial_positions[index] - z) > 1e-7 * scale:
        raise ModelError(
            f"node plane z = {z} m: not a node plane of the mesh (nearest "
            f"{mesh.axial_positions[index]} m); pass it in axial_planes when meshing"
        )
    return index


def nodes_in_plane(mesh: RevolvedMesh, z: float, radius: float | None = None) -> np.ndarray:
    """Node numbers of the node plane at ``z``, all of them or the rim at one radius.

    Parameters
    ----------
    mesh : RevolvedMesh
        The mesh.
    z : float
        Axial position (m) of a node plane.
    radius : float, optional
        Nominal radius (m) of a ring (an outer, inner or intermediate radius of the grid);
        if given, only the ``N`` nodes of that ring polygon in the plane are returned.

    Returns
    -------
    ndarray of int
        Node numbers, increasing (for a ring: in the order of increasing angle from pi/4).
    """
    in_plane = mesh.node_plane == _plane_index(mesh, z)
    if radius is None:
        return np.flatnonzero(in_plane)
    ring_index = int(np.argmin(np.abs(mesh.ring_radii - radius)))
    if abs(mesh.ring_radii[ring_index] - radius) > 1e-7 * mesh.ring_radii.max():
        raise ModelError(
            f"node ring radius {radius} m: not a ring of the mesh; rings at "
            f"{np.round(mesh.ring_radii, 9).tolist()} m"
        )
    selected = np.flatnonzero(in_plane & (mesh.node_ring == ring_index))
    if len(selected) == 0:
        raise ModelError(
            f"node ring radius {radius} m: the body has no material there at z = {z} m"
        )
    return selected


def rim_node_subset(mesh: RevolvedMesh, z: float, radius: float, count: int = 4) -> np.ndarray:
    """``count`` nodes equally spaced around one ring at plane ``z`` (for cheap markers).

    ``count`` must divide ``N``; the subset keeps the mesh's mirror symmetry when ``count``
    is a multiple of 4, so its weighted mean lies on the axis.
    """
    ring = nodes_in_plane(mesh, z, radius)
    if count < 3 or len(ring) % count != 0:
        raise ModelError(
            f"rim_node_subset: count must be >= 3 and divide the {len(ring)} ring nodes, "
            f"got {count}"
        )
    return ring[:: len(ring) // count]


_HEX_FACES = np.array([[0, 3, 2, 1], [4, 5, 6, 7], [0, 1, 5, 4],
                       [1, 2, 6, 5], [3, 7, 6, 2], [0, 4, 7, 3]])  # outward normals


def surface_triangles(mesh: RevolvedMesh) -> np.ndarray:
    """Outward-oriented triangles (n, 3) of the body's surface (two per boundary face)."""
    faces = mesh.elements[:, _HEX_FACES].reshape(-1, 4)
    keys = np.sort(faces, axis=1)
    _, first, counts = np.unique(keys, axis=0, return_index=True, return_counts=True)
    boundary = faces[first[counts == 1]]
    return np.concatenate([boundary[:, [0, 1, 2]], boundary[:, [0, 2, 3]]])
