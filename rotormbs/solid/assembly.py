r"""Global mass and stiffness of a revolved mesh, and rigid interfaces for reference models.

DOF layout
----------
Three displacements per node, node-major: global DOF of node ``n``, direction ``k``
(0, 1, 2 = x, y, z) is ``3 n + k`` -- the layout Exudyn's ``FEMinterface`` expects.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp

from rotormbs.errors import ModelError

from .hex8 import hex8_element_matrices
from .mesh import RevolvedMesh

__all__ = ["SolidMatrices", "assemble_solid", "rigid_interface_transformation"]


@dataclass(frozen=True, eq=False)
class SolidMatrices:
    """Global sparse mass (kg) and stiffness (N/m) matrices in the layout ``3 n + k``."""

    mass: sp.csr_matrix
    stiffness: sp.csr_matrix


def assemble_solid(mesh: RevolvedMesh, *, incompatible_modes: bool = True) -> SolidMatrices:
    """Assemble the global sparse mass and stiffness matrices of a mesh.

    Parameters
    ----------
    mesh : RevolvedMesh
        The mesh.
    incompatible_modes : bool, optional
        Use the incompatible-mode Hex8 (default) or the plain, locking Hex8.

    Returns
    -------
    SolidMatrices
        Mass (kg) and stiffness (N/m), symmetric CSR matrices, DOF ``3 n + k``.
    """
    elasticity_by_segment = np.array([s.material.elasticity_matrix() for s in mesh.segments])
    density_by_segment = np.array([s.material.density for s in mesh.segments])
    stiffness, mass = hex8_element_matrices(
        mesh.nodes[mesh.elements],
        elasticity_by_segment[mesh.element_segment],
        density_by_segment[mesh.element_segment],
        incompatible_modes=incompatible_modes,
    )
    dofs = (3 * mesh.elements[:, :, None] + np.arange(3)).reshape(len(mesh.elements), 24)
    rows = np.broadcast_to(dofs[:, :, None], stiffness.shape).ravel()
    cols = np.broadcast_to(dofs[:, None, :], stiffness.shape).ravel()
    n = mesh.number_of_dofs

    def to_csr(values):
        matrix = sp.coo_matrix((values.ravel(), (rows, cols)), shape=(n, n)).tocsr()
        # Symmetrise: the condensation leaves round-off asymmetry that eigensolvers dislike.
        return ((matrix + matrix.T) * 0.5).tocsr()

    return SolidMatrices(mass=to_csr(mass), stiffness=to_csr(stiffness))


def rigid_interface_transformation(
    nodes: np.ndarray, interface_node_sets: Sequence[np.ndarray]
) -> tuple[sp.csr_matrix, np.ndarray]:
    r"""Transformation that makes node sets rigid (RBE2), for full-mesh reference models.

    Each interface set moves as a rigid body about its mean reference position
    :math:`p_0`: :math:`u_i = u_0 + \theta \times (x_i - p_0)`. The reduced coordinates are
    all DOF of nodes outside the sets, then six per set :math:`(u_0, \theta)`.

    Parameters
    ----------
    nodes : ndarray, shape (n_nodes, 3)
        Node positions (m).
    interface_node_sets : sequence of int arrays
        Disjoint node sets.

    Returns
    -------
    transformation : csr_matrix, shape (3 n_nodes, n_reduced)
        ``u_full = transformation @ q``.
    master_columns : ndarray of int, shape (n_sets, 6)
        Columns of ``(u0_x, u0_y, u0_z, theta_x, theta_y, theta_z)`` of every set.
    """
    n_nodes = len(nodes)
    owner = np.full(n_nodes, -1)
    for index, node_set in enumerate(interface_node_sets):
        if np.any(owner[node_set] >= 0):
            raise ModelError("rigid_interface_transformation: interface node sets overlap")
        owner[node_set] = index
    free_dofs = (3 * np.flatnonzero(owner < 0)[:, None] + np.arange(3)).ravel()
    n_free = len(free_dofs)
    rows = [free_dofs]
    cols = [np.arange(n_free)]
    vals = [np.ones(n_free)]
    master_columns = n_free + np.arange(6 * len(interface_node_sets)).reshape(-1, 6)
    for index, node_set in enumerate(interface_node_sets):
        node_set = np.asarray(node_set)
        arm = nodes[node_set] - nodes[node_set].mean(axis=0)
        base = 3 * node_set
        m = master_columns[index]
        for k in range(3):
            rows.append(base + k)
            cols.append(np.full(len(node_set), m[k]))
            vals.append(np.ones(len(node_set)))
        # theta x arm: the x row gets arm_z theta_y - arm_y theta_z, and cyclically.
        cross_terms = [(0, 4, arm[:, 2]), (0, 5, -arm[:, 1]), (1, 3, -arm[:, 2]),
                       (1, 5, arm[:, 0]), (2, 3, arm[:, 1]), (2, 4, -arm[:, 0])]
        for direction, column, value in cross_terms:
            rows.append(base + direction)
            cols.append(np.full(len(node_set), m[column]))
            vals.append(value)
    n_reduced = n_free + 6 * len(interface_node_sets)
    transformation = sp.coo_matrix(
        (np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
        shape=(3 * n_nodes, n_reduced),
    ).tocsr()
    return transformation, master_columns
