r"""Hex8 element with incompatible modes: stiffness and consistent mass.

Trilinear Hex8 with Wilson's nine incompatible modes :math:`1-\xi^2, 1-\eta^2, 1-\zeta^2`
per displacement component, their strains evaluated with the centre Jacobian (Taylor's
modification, which makes the element pass the patch test), statically condensed per
element. Plain Hex8 locks in bending (parasitic shear); the incompatible modes represent
the linear bending strain through a cell exactly on a rectangular mesh. Mass is consistent
(2x2x2 Gauss, exact for these prismatic cells). References: E. L. Wilson, R. L. Taylor,
W. P. Doherty, J. Ghaboussi, "Incompatible displacement models", in Numerical and Computer
Methods in Structural Mechanics, Academic Press 1973, pp. 43-57; R. L. Taylor,
P. J. Beresford, E. L. Wilson, Int. J. Numer. Meth. Eng. 10 (1976) 1211-1219.

The element DOF of node ``a``, direction ``k`` (0, 1, 2 = x, y, z) is ``3 a + k``.
"""

from __future__ import annotations

import math

import numpy as np

from rotormbs.errors import ModelError

__all__ = ["hex8_element_matrices"]

_GAUSS = 1.0 / math.sqrt(3.0)
_CORNERS = np.array([[-1, -1, -1], [1, -1, -1], [1, 1, -1], [-1, 1, -1],
                     [-1, -1, 1], [1, -1, 1], [1, 1, 1], [-1, 1, 1]], dtype=float)
_GAUSS_POINTS = _GAUSS * _CORNERS  # 2x2x2 rule, unit weights


def _shape_functions(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Trilinear shape functions (n_points, 8) and local derivatives (n_points, 3, 8)."""
    factors = 1.0 + points[:, None, :] * _CORNERS[None, :, :]  # (g, 8, 3)
    values = 0.125 * factors.prod(axis=2)
    derivatives = np.empty((len(points), 3, 8))
    for axis in range(3):
        others = [a for a in range(3) if a != axis]
        derivatives[:, axis, :] = (0.125 * _CORNERS[None, :, axis]
                                   * factors[:, :, others[0]] * factors[:, :, others[1]])
    return values, derivatives


def _strain_displacement(gradients: np.ndarray) -> np.ndarray:
    """B matrices (..., 6, 3 n) from shape-function gradients (..., 3, n), Voigt order."""
    shape = gradients.shape[:-2]
    n = gradients.shape[-1]
    b = np.zeros(shape + (6, 3 * n))
    dx, dy, dz = gradients[..., 0, :], gradients[..., 1, :], gradients[..., 2, :]
    b[..., 0, 0::3] = dx
    b[..., 1, 1::3] = dy
    b[..., 2, 2::3] = dz
    b[..., 3, 1::3] = dz
    b[..., 3, 2::3] = dy
    b[..., 4, 0::3] = dz
    b[..., 4, 2::3] = dx
    b[..., 5, 0::3] = dy
    b[..., 5, 1::3] = dx
    return b


def hex8_element_matrices(
    coordinates: np.ndarray,
    elasticity: np.ndarray,
    density: np.ndarray,
    *,
    incompatible_modes: bool = True,
) -> tuple[np.ndarray, np.ndarray]:
    """Stiffness and consistent mass of many Hex8 elements at once.

    Parameters
    ----------
    coordinates : ndarray, shape (n_elements, 8, 3)
        Node positions (m) in the ordering of :class:`RevolvedMesh`.
    elasticity : ndarray, shape (n_elements, 6, 6)
        Elasticity matrices (Pa).
    density : ndarray, shape (n_elements,)
        Densities (kg/m^3).
    incompatible_modes : bool, optional
        Add Wilson's incompatible modes with Taylor's centre-Jacobian modification and
        condense them (default); ``False`` gives the plain, shear-locking Hex8.

    Returns
    -------
    stiffness : ndarray, shape (n_elements, 24, 24)
        Element stiffness (N/m), DOF ``3 a + k`` for node ``a``, direction ``k``.
    mass : ndarray, shape (n_elements, 24, 24)
        Consistent element mass (kg).
    """
    values, local_gradients = _shape_functions(_GAUSS_POINTS)
    jacobian = np.einsum("gan,enb->egab", local_gradients, coordinates)  # d x_b / d xi_a
    det_jacobian = np.linalg.det(jacobian)
    if np.any(det_jacobian <= 0.0):
        raise ModelError("hex8_element_matrices: an element has a non-positive Jacobian")
    gradients = np.linalg.solve(jacobian, local_gradients[None])  # (e, g, 3, 8)
    b = _strain_displacement(gradients)
    db = np.einsum("eij,egjk->egik", elasticity, b)
    stiffness = np.einsum("egji,egjk,eg->eik", b, db, det_jacobian)
    if incompatible_modes:
        # Modes 1 - xi_k^2: d/dxi_m = -2 xi_k delta_km; strains with the centre Jacobian J0,
        # scaled by det J0 / det J so that they integrate to zero (patch test).
        _, centre_gradients = _shape_functions(np.zeros((1, 3)))
        jacobian0 = np.einsum("an,enb->eab", centre_gradients[0], coordinates)
        det0 = np.linalg.det(jacobian0)
        mode_local = np.zeros((len(_GAUSS_POINTS), 3, 3))
        for k in range(3):
            mode_local[:, k, k] = -2.0 * _GAUSS_POINTS[:, k]
        mode_gradients = np.linalg.solve(jacobian0[:, None], mode_local[None])
        mode_gradients *= (det0[:, None] / det_jacobian)[:, :, None, None]
        b_modes = _strain_displacement(mode_gradients)  # (e, g, 6, 9)
        k_ua = np.einsum("egji,egjk,eg->eik", b, np.einsum("eij,egjk->egik", elasticity,
                                                            b_modes), det_jacobian)
        k_aa = np.einsum("egji,egjk,eg->eik", b_modes, np.einsum("eij,egjk->egik",
                                                                 elasticity, b_modes),
                         det_jacobian)
        stiffness -= k_ua @ np.linalg.solve(k_aa, np.swapaxes(k_ua, 1, 2))
    scalar_mass = np.einsum("ga,gb,eg->eab", values, values, det_jacobian) * density[:, None,
                                                                                      None]
    mass = np.zeros_like(stiffness)
    for k in range(3):
        mass[:, k::3, k::3] = scalar_mass
    return stiffness, mass
