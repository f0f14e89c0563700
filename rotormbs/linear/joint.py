r"""Bolted shaft–turbo joint as a bed of massless contact springs (seed 001, eq. 2–4).

The interface between the shaft and the turbo (the bladed body bolted onto it) is an annulus
of inner radius :math:`R_i` and outer radius :math:`R_o` in a plane normal to the shaft axis
:math:`z`. Every area element :math:`dA` of it carries two tangential springs
:math:`k_q\,dA` (along :math:`x` and :math:`y`) and one normal spring :math:`k_f\,dA`
(along :math:`z`) between the point A on the shaft face and the facing point B on the turbo
face. :math:`k_q` and :math:`k_f` are contact stiffnesses per unit area (N/m³), which the seed
takes from a microscopic contact model identified against the bolt torque.

Derivation (seed eq. 2)
-----------------------
Let face :math:`i` (shaft) and face :math:`j` (turbo) have the lateral DOF
:math:`q = [x, y, r_x, r_y]` of :mod:`rotormbs.linear.dofs`, taken at the centre of the
contact annulus. A point of a face at :math:`p = (\rho\cos\theta, \rho\sin\theta, 0)`
moves by :math:`u = (x, y, 0) + (r_x, r_y, 0)\times p
= (x,\; y,\; \rho\sin\theta\, r_x - \rho\cos\theta\, r_y)`; to first order a tilt moves
the face only normal to itself. With :math:`\Delta(\cdot) = (\cdot)_j - (\cdot)_i`,

.. math::

    U = \tfrac12 \iint_S \big(k_q\,\Delta u_x^2 + k_q\,\Delta u_y^2
        + k_f\,\Delta u_z^2\big)\, dS
      = \tfrac12 k_q A \,(\Delta x^2 + \Delta y^2)
      + \tfrac12 k_f \big(I_{xx}\,\Delta r_x^2 + I_{yy}\,\Delta r_y^2
      - 2 I_{xy}\,\Delta r_x \Delta r_y\big),

with the area and second moments of the annulus

.. math::

    A = \pi (R_o^2 - R_i^2), \qquad I_{xx} = \iint y^2\,dS = I_{yy} = \iint x^2\,dS
      = \tfrac{\pi}{4} (R_o^4 - R_i^4), \qquad I_{xy} = \iint x y\,dS = 0 .

Hence (seed eq. 3) :math:`U = \tfrac12 [q_i;\,q_j]^T K_{Eb} [q_i;\,q_j]` with

.. math::

    K_{Eb} = \begin{bmatrix} D & -D \\ -D & D \end{bmatrix}, \quad
    D = \operatorname{diag}(k_p, k_p, k_c, k_c), \quad
    k_p = k_q\,\pi (R_o^2 - R_i^2), \quad k_c = \tfrac14 k_f\,\pi (R_o^4 - R_i^4).

Findings on the seed's printed formulas
---------------------------------------
* The seed (section 3.1) names the *outer* radius of the contact area the contact radius
  :math:`R_b` and the *inner* radius :math:`R`, and prints
  :math:`k_p = k_q\pi(R^2 - R_b^2)` and :math:`k_c = 0.25 k_f\pi(R^4 - R_b^4)` (eq. 3).
  With that naming both are negative (inner minus outer); the strain energy of eq. (2)
  gives outer minus inner, as above. Either the radii names or the order of the
  subtraction is swapped in print; the magnitudes agree.
* Eq. (2) drops the :math:`\Delta r_x \Delta r_y` cross term; that is right only because
  :math:`I_{xy} = 0` for a full annulus (it would not be for a segmented interface).
* The joint has no axial and no torsional springs here because the beam nodes carry only
  the four lateral DOF; eq. (2) lists :math:`k_f\Delta z^2` only through the tilt.
* The centres :math:`i` and :math:`j` are taken in the interface plane. A node off that
  plane needs a rigid-link transformation first (the seed's :math:`T_e` of eq. 4 is the
  Boolean placement of the 8 joint DOF in the global vector).
"""

import numpy as np

from rotormbs.errors import ModelError
from rotormbs.model import BoltedJoint

__all__ = ["bolted_joint_stiffness", "contact_annulus_stiffnesses", "joint_stiffness_matrix"]


def _check_positive(name: str, value: float, unit: str) -> float:
    value = float(value)
    if not np.isfinite(value) or value <= 0.0:
        raise ModelError(f"bolted joint: {name} must be a positive finite number ({unit}), "
                         f"got {value!r}")
    return value


def contact_annulus_stiffnesses(
    normal_stiffness_per_area: float,
    tangential_stiffness_per_area: float,
    inner_radius: float,
    outer_radius: float,
) -> tuple[float, float]:
    r"""Lateral and tilt stiffness of a contact annulus (seed eq. 2–3, corrected sign).

    Parameters
    ----------
    normal_stiffness_per_area
        Normal contact stiffness :math:`k_f` per unit area (N/m³).
    tangential_stiffness_per_area
        Tangential contact stiffness :math:`k_q` per unit area (N/m³).
    inner_radius
        Inner radius :math:`R_i` of the contact annulus (m), ``0 <= inner_radius``
        (the seed's :math:`R`).
    outer_radius
        Outer radius :math:`R_o` of the contact annulus (m), ``outer_radius > inner_radius``
        (the seed's contact radius :math:`R_b`).

    Returns
    -------
    lateral_stiffness : float
        :math:`k_p = k_q\pi(R_o^2 - R_i^2)` (N/m), resisting relative translation in
        :math:`x` and in :math:`y`.
    tilt_stiffness : float
        :math:`k_c = \tfrac14 k_f\pi(R_o^4 - R_i^4)` (N·m/rad), resisting relative rotation
        about :math:`x` and about :math:`y`.

    Raises
    ------
    ModelError
        If a stiffness is not positive, or the radii are not ``0 <= inner < outer``.
    """
    k_f = _check_positive("normal_stiffness_per_area", normal_stiffness_per_area, "N/m^3")
    k_q = _check_positive("tangential_stiffness_per_area", tangential_stiffness_per_area,
                          "N/m^3")
    r_i = float(inner_radius)
    r_o = float(outer_radius)
    if not np.isfinite(r_i) or r_i < 0.0:
        raise ModelError(f"bolted joint: inner_radius must be >= 0 m, got {r_i!r} m")
    if not np.isfinite(r_o) or r_o <= r_i:
        raise ModelError(f"bolted joint: outer_radius must exceed inner_radius {r_i!r} m, "
                         f"got {r_o!r} m")
    lateral_stiffness = k_q * np.pi * (r_o**2 - r_i**2)
    tilt_stiffness = 0.25 * k_f * np.pi * (r_o**4 - r_i**4)
    return float(lateral_stiffness), float(tilt_stiffness)


def bolted_joint_stiffness(
    normal_stiffness_per_area: float,
    tangential_stiffness_per_area: float,
    inner_radius: float,
    outer_radius: float,
) -> np.ndarray:
    r"""Stiffness matrix :math:`K_{Eb}` of a bolted joint (seed eq. 3), 8×8.

    The DOF order is ``[x_i, y_i, rx_i, ry_i, x_j, y_j, rx_j, ry_j]``: the shaft node
    :math:`i` then the turbo node :math:`j`, each in the order of
    :data:`rotormbs.linear.dofs.DOF_NAMES`, both nodes at the centre of the contact annulus.
    The derivation and the sign finding on the seed's eq. (3) are in the module docstring.

    Parameters
    ----------
    normal_stiffness_per_area
        Normal contact stiffness :math:`k_f` per unit area (N/m³).
    tangential_stiffness_per_area
        Tangential contact stiffness :math:`k_q` per unit area (N/m³).
    inner_radius
        Inner radius of the contact annulus (m), ``>= 0``.
    outer_radius
        Outer radius of the contact annulus (m), ``> inner_radius``.

    Returns
    -------
    numpy.ndarray
        ``(8, 8)`` symmetric positive semi-definite matrix
        :math:`[[D, -D], [-D, D]]`, :math:`D = \operatorname{diag}(k_p, k_p, k_c, k_c)`,
        with N/m in the translation rows and N·m/rad in the rotation rows (no
        translation–rotation coupling, since the annulus is centred on the node).
        Its null space is the four common (rigid) motions of the two nodes.

    Raises
    ------
    ModelError
        If a stiffness is not positive, or the radii are not ``0 <= inner < outer``.
    """
    lateral_stiffness, tilt_stiffness = contact_annulus_stiffnesses(
        normal_stiffness_per_area, tangential_stiffness_per_area, inner_radius, outer_radius
    )
    node_block = np.diag([lateral_stiffness, lateral_stiffness, tilt_stiffness, tilt_stiffness])
    return np.block([[node_block, -node_block], [-node_block, node_block]])


def joint_stiffness_matrix(joint: BoltedJoint) -> np.ndarray:
    r"""Stiffness matrix :math:`K_{Eb}` (seed eq. 3) of a model's bolted joint, 8×8.

    :func:`bolted_joint_stiffness` of the joint's contact stiffnesses and annulus radii.

    Parameters
    ----------
    joint
        The joint; its nodes are the shaft node at ``shaft_position`` and the turbo node at
        ``turbo_position``, both taken at the centre of the contact annulus.

    Returns
    -------
    numpy.ndarray
        ``(8, 8)`` matrix on ``[x_i, y_i, rx_i, ry_i, x_j, y_j, rx_j, ry_j]`` (N/m,
        N·m/rad), shaft node :math:`i` first.
    """
    return bolted_joint_stiffness(joint.k_f, joint.k_q, joint.inner_radius, joint.outer_radius)
