r"""Blades as plane Euler–Bernoulli beams with centrifugal stiffening (seed 001, eq. 5–10).

A blade is a straight radial beam from the root radius :math:`R_h` (the turbo's rim, m) to
the tip radius :math:`R_t = R_h + L_b`, in the frame that rotates with the rotor at
:math:`\Omega` (rad/s) about :math:`+z`. It is cut into ``n`` equal two-node elements of
length :math:`L = L_b/n`; node :math:`k` sits at radius :math:`r_k = R_h + kL` and carries
the two DOF of the seed's plane beam element,

.. math::

    q_k = [\,v_k,\; \theta_k\,], \qquad \theta = \partial v / \partial r ,

with :math:`v` the bending deflection (m) and :math:`\theta` its slope (rad). Blade DOF are
numbered root to tip, ``2k`` for :math:`v_k` and ``2k + 1`` for :math:`\theta_k`
(``2k - 2`` and ``2k - 1`` once a clamped root node 0 is removed).

Bending planes
--------------
``"flap"``
    :math:`v` along :math:`+z`, out of the plane of rotation (the shaft-axis direction).
    The centrifugal load only stiffens it: :math:`U_c = \tfrac12\int N v'^2\,dr`.
``"lag"``
    :math:`v` along the circumferential direction
    :math:`e_t = (-\sin\varphi, \cos\varphi, 0)`, in the plane of rotation. Besides the same
    :math:`N v'^2` term, the centrifugal field pulls a laterally displaced mass outward
    along the deflection, :math:`-\tfrac12\Omega^2\int\rho A v^2\,dr`, so that
    :math:`K_c^{lag} = K_c^{flap} - M` and :math:`\omega_{lag}^2 = \omega_{flap}^2 - \Omega^2`
    exactly for the same mesh.

Coriolis coupling with the (stiff) axial stretching of the blade is neglected, as in the seed.

Element matrices, the axial force and the findings on the seed's eq. (5)–(7) are in
:mod:`rotormbs.linear.blade_elements`.

Blade root on a turbo node (seed eq. 8–9)
-----------------------------------------
The blade at circumferential angle :math:`\varphi` (from :math:`+x` towards :math:`+y`)
lies along :math:`e_r = (\cos\varphi, \sin\varphi, 0)` in the plane normal to the shaft
through the turbo node, whose lateral DOF are :math:`[x, y, r_x, r_y]`
(:mod:`rotormbs.linear.dofs`). Treating the turbo's cross-section as rigid, the root point
:math:`R_h e_r` moves by :math:`(x, y, 0) + (r_x, r_y, 0)\times R_h e_r`, i.e. axially by
:math:`R_h(r_x\sin\varphi - r_y\cos\varphi)`, and a tilt turns the blade axis out of plane
by the same :math:`r_x\sin\varphi - r_y\cos\varphi`. Hence the root conditions

.. math::

    \text{flap:}\quad v_0 = R_h\,s, \quad \theta_0 = s, \quad
    s = r_x\sin\varphi - r_y\cos\varphi; \qquad
    \text{lag:}\quad v_0 = -x\sin\varphi + y\cos\varphi, \quad \theta_0 = 0 .

In flap the root couples only with the turbo's *tilt*, never with its lateral
translation; in lag only with the translation (the in-plane root slope is the turbo's
torsion, which the four lateral DOF do not carry, so it is clamped).

The seed's eq. (8) rotates the turbo node's :math:`[x, y, \alpha, \beta]` pairs by
:math:`\varphi` and then identifies the blade's :math:`v` with the rotated :math:`x` and
:math:`\theta` with the rotated :math:`\alpha` (rotation about :math:`x`). Taken literally,
with :math:`\varphi` the blade's angle, the rotated :math:`x` is the *radial* direction
(blade stretching, not bending) and the rotated :math:`\alpha` is the rotation about the
blade's own axis (torsion). Read with :math:`\varphi = \varphi_{blade} - 90°` (the angle
of the blade's circumferential normal), the rotated :math:`\alpha` is exactly the flap
slope :math:`s`, but :math:`v` is then tied to minus the blade's circumferential
translation, which drives lag, a different bending plane; and the flap root offset
:math:`v_0 = R_h\theta_0` is missing. A plane beam with one :math:`v` cannot do both:
:func:`blade_root_transformation` implements the consistent kinematics above. Eq. (9),
:math:`T^T\tilde M T`, is dimensionally mixed if :math:`T` acts on :math:`[v, \theta]`
directly; here the transformation is a rectangular map from turbo and blade DOF to the
element DOF, and :math:`T^T M T` is then consistent.

Frame caveat
------------
Blade matrices live in the frame rotating with the rotor. With :math:`\Omega = 0` (the seed's
free-free modal test) they can be added to any model. At speed, the flap map gives the
turbo tilt a centrifugal stiffness :math:`\int N\,dr` per blade (energy
:math:`\tfrac12 s^2\int N\,dr`: a rigidly tilted spinning row, seen in the rotating
frame), while a stationary-frame shaft model represents the
same spinning inertia through :math:`\Omega G`; combining the two at speed needs the
gyroscopic terms of the row (see :attr:`BladedRowMatrices.polar_moment_of_inertia`) and
care not to count that effect twice. The seed's eq. (10) has no blade gyroscopic term.
The assembled model therefore does not use :func:`bladed_row_matrices` at speed: it
transforms each row to multi-blade coordinates, where the one-nodal-diameter flap motion
has time-invariant stationary-frame equations with the row's gyroscopic and
:math:`\Omega^2` terms (:func:`rotormbs.linear.assembly.multiblade_row_matrices`, which
also adds the root term :math:`R_h N(R_h)` that the hub's tilt contributes).
"""

from dataclasses import dataclass
from typing import Literal

import numpy as np

from rotormbs.errors import ModelError
from rotormbs.linear.blade_elements import (
    blade_element_bending_stiffness,
    blade_element_centrifugal_stiffness,
    blade_element_mass,
)

__all__ = [
    "BENDING_PLANES",
    "BladeMatrices",
    "BladedRowMatrices",
    "assemble_blade",
    "blade_root_transformation",
    "bladed_row_matrices",
]

BendingPlane = Literal["flap", "lag"]
BENDING_PLANES = ("flap", "lag")
DOFS_PER_BLADE_NODE = 2


def _positive(item: str, field: str, value: float, unit: str) -> float:
    value = float(value)
    if not np.isfinite(value) or value <= 0.0:
        raise ModelError(f"{item}: {field} must be a positive finite number ({unit}), "
                         f"got {value!r}")
    return value


def _non_negative(item: str, field: str, value: float, unit: str) -> float:
    value = float(value)
    if not np.isfinite(value) or value < 0.0:
        raise ModelError(f"{item}: {field} must be >= 0 {unit}, got {value!r}")
    return value


def _check_bending(item: str, bending: str) -> None:
    if bending not in BENDING_PLANES:
        raise ModelError(f"{item}: bending must be one of {', '.join(BENDING_PLANES)}, "
                         f"got {bending!r}")


@dataclass(frozen=True)
class BladeMatrices:
    r"""Matrices of one blade, :math:`M\ddot q + (K + \Omega^2 K_c) q = 0`.

    Attributes
    ----------
    mass
        Mass matrix (kg, kg·m, kg·m²).
    stiffness
        Bending stiffness matrix at rest (N/m, N, N·m).
    centrifugal_stiffness
        :math:`K_c` per :math:`\Omega^2`, so that :math:`K(\Omega) = K + \Omega^2 K_c`
        with :math:`\Omega` in rad/s.
    node_radii
        Radii of all blade nodes, root first (m).
    clamp_root
        ``True`` if the root DOF :math:`(v_0, \theta_0)` are removed (blade clamped to a
        rigid hub); ``False`` if they are kept for attachment to a turbo node.
    bending
        ``"flap"`` or ``"lag"`` (module docstring).
    mass_per_length
        :math:`\rho A` of the blade (kg/m).
    tip_mass
        Point mass at the tip (kg).
    """

    mass: np.ndarray
    stiffness: np.ndarray
    centrifugal_stiffness: np.ndarray
    node_radii: np.ndarray
    clamp_root: bool
    bending: str
    mass_per_length: float
    tip_mass: float

    @property
    def blade_mass(self) -> float:
        """Mass of the blade including its tip mass (kg)."""
        return self.mass_per_length * (self.node_radii[-1] - self.node_radii[0]) + self.tip_mass

    @property
    def n_elements(self) -> int:
        """Number of beam elements along the blade."""
        return len(self.node_radii) - 1

    def stiffness_at(self, speed: float) -> np.ndarray:
        """Stiffness :math:`K + \\Omega^2 K_c` at spin speed ``speed`` (rad/s)."""
        return self.stiffness + speed**2 * self.centrifugal_stiffness


def assemble_blade(
    n_elements: int,
    root_radius: float,
    length: float,
    area: float,
    second_moment: float,
    youngs_modulus: float,
    density: float,
    tip_mass: float = 0.0,
    clamp_root: bool = True,
    bending: BendingPlane = "flap",
) -> BladeMatrices:
    r"""Assemble one uniform blade of equal plane beam elements (seed eq. 5–7).

    Parameters
    ----------
    n_elements
        Number of elements along the blade (the seed uses 3).
    root_radius
        Radius of the blade root :math:`R_h` from the spin axis (m), ``>= 0``.
    length
        Blade length :math:`L_b` (m); the tip is at :math:`R_h + L_b`.
    area
        Cross-section area :math:`A` (m²).
    second_moment
        Second moment of area :math:`I` for the bending plane (m⁴).
    youngs_modulus
        :math:`E` (Pa).
    density
        :math:`\rho` (kg/m³).
    tip_mass
        Point mass at the tip (kg); it adds :math:`m_t` to the tip's :math:`v` inertia and
        :math:`m_t\Omega^2 R_t` to the axial force everywhere (no rotary inertia).
    clamp_root
        ``True``: root DOF removed, matrices of size ``2 n``. ``False``: root kept, size
        ``2 (n + 1)``, for :func:`blade_root_transformation`.
    bending
        ``"flap"`` (out of the plane of rotation) or ``"lag"`` (in it).

    Returns
    -------
    BladeMatrices

    Raises
    ------
    ModelError
        On a non-positive size, property or element count, a negative root radius or tip
        mass, or an unknown bending plane.
    """
    item = "blade"
    if isinstance(n_elements, bool) or not isinstance(n_elements, int | np.integer) \
            or n_elements < 1:
        raise ModelError(f"{item}: n_elements must be an integer >= 1, got {n_elements!r}")
    root_radius = _non_negative(item, "root_radius", root_radius, "m")
    length = _positive(item, "length", length, "m")
    area = _positive(item, "area", area, "m^2")
    second_moment = _positive(item, "second_moment", second_moment, "m^4")
    youngs_modulus = _positive(item, "youngs_modulus", youngs_modulus, "Pa")
    density = _positive(item, "density", density, "kg/m^3")
    tip_mass = _non_negative(item, "tip_mass", tip_mass, "kg")
    _check_bending(item, bending)

    n_elements = int(n_elements)
    element_length = length / n_elements
    tip_radius = root_radius + length
    mass_per_length = density * area
    node_radii = root_radius + element_length * np.arange(n_elements + 1)

    n_dofs = DOFS_PER_BLADE_NODE * (n_elements + 1)
    mass = np.zeros((n_dofs, n_dofs))
    stiffness = np.zeros((n_dofs, n_dofs))
    centrifugal = np.zeros((n_dofs, n_dofs))
    element_mass = blade_element_mass(element_length, mass_per_length)
    element_stiffness = blade_element_bending_stiffness(element_length,
                                                        youngs_modulus * second_moment)
    for element in range(n_elements):
        dofs = slice(2 * element, 2 * element + 4)
        mass[dofs, dofs] += element_mass
        stiffness[dofs, dofs] += element_stiffness
        centrifugal[dofs, dofs] += blade_element_centrifugal_stiffness(
            element_length, node_radii[element], tip_radius, mass_per_length, tip_mass)
    tip_v = n_dofs - 2
    mass[tip_v, tip_v] += tip_mass
    if bending == "lag":
        # In the plane of rotation the centrifugal field also acts along the deflection.
        centrifugal = centrifugal - mass

    if clamp_root:
        kept = slice(DOFS_PER_BLADE_NODE, None)
        mass, stiffness, centrifugal = (a[kept, kept] for a in (mass, stiffness, centrifugal))
    return BladeMatrices(
        mass=mass,
        stiffness=stiffness,
        centrifugal_stiffness=centrifugal,
        node_radii=node_radii,
        clamp_root=bool(clamp_root),
        bending=bending,
        mass_per_length=mass_per_length,
        tip_mass=tip_mass,
    )


def blade_root_transformation(
    n_elements: int,
    angle: float,
    root_radius: float,
    bending: BendingPlane = "flap",
) -> np.ndarray:
    r"""Map turbo-node DOF and blade internal DOF to all blade DOF (replaces seed eq. 8).

    .. math::

        [v_0, \theta_0, v_1, \theta_1, \dots, v_n, \theta_n]^T
        = T\,[x, y, r_x, r_y, v_1, \theta_1, \dots, v_n, \theta_n]^T

    with the root rows of the module docstring (flap: :math:`v_0 = R_h s`,
    :math:`\theta_0 = s`, :math:`s = r_x\sin\varphi - r_y\cos\varphi`; lag:
    :math:`v_0 = -x\sin\varphi + y\cos\varphi`, :math:`\theta_0 = 0`) and identity rows for
    the internal DOF, which stay absolute (deflection from the undeformed plane of rotation,
    not from the tilted turbo). A blade with the root kept then contributes
    :math:`T^T M T`, :math:`T^T K T`, :math:`T^T K_c T` (seed eq. 9).

    Parameters
    ----------
    n_elements
        Number of elements of the blade.
    angle
        Circumferential angle :math:`\varphi` of the blade axis from :math:`+x` towards
        :math:`+y` (rad).
    root_radius
        Root radius :math:`R_h` (m).
    bending
        ``"flap"`` or ``"lag"``.

    Returns
    -------
    numpy.ndarray
        ``(2 (n + 1), 4 + 2 n)`` matrix (m/m, m/rad, rad/rad entries).
    """
    _check_bending("blade root", bending)
    n_internal = DOFS_PER_BLADE_NODE * n_elements
    transformation = np.zeros((n_internal + 2, 4 + n_internal))
    c, s = np.cos(angle), np.sin(angle)
    if bending == "flap":
        tilt_to_slope = np.array([0.0, 0.0, s, -c])
        transformation[0, :4] = root_radius * tilt_to_slope
        transformation[1, :4] = tilt_to_slope
    else:
        transformation[0, :4] = [-s, c, 0.0, 0.0]
    transformation[2:, 4:] = np.eye(n_internal)
    return transformation


@dataclass(frozen=True)
class BladedRowMatrices:
    r"""A row of blades on one turbo node, :math:`M\ddot q + (K + \Omega^2 K_c) q = 0`.

    DOF order: the turbo node's ``[x, y, rx, ry]``, then the internal DOF
    ``[v_1, θ_1, …, v_n, θ_n]`` of each (equivalent) blade in turn.

    Attributes
    ----------
    mass, stiffness, centrifugal_stiffness
        Matrices of the row in that DOF order (see :class:`BladeMatrices` for units).
    angles
        Angle of each modelled (equivalent) blade (rad).
    blades_per_model_blade
        How many physical blades each modelled blade stands for (1 without grouping).
    polar_moment_of_inertia
        Polar moment of the whole row about the spin axis (kg·m²), for the turbo's
        gyroscopic matrix; the blade matrices carry no gyroscopic term.
    row_mass
        Mass of the whole row (kg).
    """

    mass: np.ndarray
    stiffness: np.ndarray
    centrifugal_stiffness: np.ndarray
    angles: np.ndarray
    blades_per_model_blade: int
    polar_moment_of_inertia: float
    row_mass: float

    def stiffness_at(self, speed: float) -> np.ndarray:
        """Stiffness :math:`K + \\Omega^2 K_c` at spin speed ``speed`` (rad/s)."""
        return self.stiffness + speed**2 * self.centrifugal_stiffness


def bladed_row_matrices(
    blade: BladeMatrices,
    n_blades: int,
    first_angle: float = 0.0,
    n_groups: int | None = None,
    rigid_in_plane_mass: bool = True,
) -> BladedRowMatrices:
    r"""Matrices of a row of equal, equally spaced blades tied to one turbo node.

    The blades of a row sit at :math:`\varphi_k = \varphi_0 + 2\pi k/n_b` at the turbo node's
    axial station; every blade's root follows the node through
    :func:`blade_root_transformation`.

    Notes
    -----
    The seed (section 3.2) divides the blades into eight groups, "each group has its
    corresponding node on the turbo" and consists of blades :math:`A_1 \dots A_n` each at
    its own angle :math:`\varphi_{An}`; its coupled modes f2–f5 are "the coupling motion
    between the shaft and different layers of blades". That reads as one group per blade
    row (layer) and axial node, each blade of the group at its own angle, which is what
    ``n_groups=None`` builds: every blade modelled, the exact row.

    With ``n_groups`` = :math:`n_g`, the row is reduced to :math:`n_g` equally spaced
    equivalent blades, each with :math:`n_b/n_g` times the mass, stiffness and centrifugal
    stiffness of one blade, at the mean angle of the :math:`n_b/n_g` blades it replaces.
    Physically a group is a circumferential sector of the row moving in phase. For
    :math:`n_g \ge 3` and :math:`n_b \ge 3` this is exact for everything the turbo node
    sees: the root of blade :math:`k` follows :math:`c_k = \cos\varphi_k`,
    :math:`s_k = \sin\varphi_k` times node DOF, and the row's coupling only involves
    :math:`\sum c_k^2 = \sum s_k^2 = n_b/2`, :math:`\sum c_k s_k = 0`, which the groups
    reproduce (:math:`\sum_g (n_b/n_g)\cos^2\varphi_g = n_b/2`, …). Only the one-nodal-
    diameter blade motion couples with the node; the other blade patterns have a fixed
    root and the clamped-blade frequencies, with multiplicity :math:`n_b - 2` in the exact
    row and :math:`n_g - 2` in the reduced one. The same frequencies, fewer DOF.

    Parameters
    ----------
    blade
        One blade assembled with ``clamp_root=False``.
    n_blades
        Number of blades :math:`n_b` in the row.
    first_angle
        Angle :math:`\varphi_0` of the first blade (rad).
    n_groups
        Number of equivalent blades :math:`n_g`, ``>= 3`` and a divisor of ``n_blades``;
        ``None`` models every blade.
    rigid_in_plane_mass
        Add the in-plane inertia of the blades, taken as rigid in-plane, to the node's
        :math:`x, y` DOF: :math:`m_b I_2` per blade for flap blades (which have no in-plane
        DOF), :math:`m_b e_r e_r^T` for lag blades (the radial part; the circumferential
        part is in the lag DOF); :math:`m_b` includes the tip mass. Without it a flap row
        adds no translational mass to the turbo.

    Returns
    -------
    BladedRowMatrices

    Raises
    ------
    ModelError
        If the blade is clamped, ``n_blades < 1``, or ``n_groups`` is not a divisor
        ``>= 3`` of ``n_blades``.
    """
    item = "bladed row"
    if blade.clamp_root:
        raise ModelError(f"{item}: blade must be assembled with clamp_root=False to attach it "
                         "to a turbo node, got a clamped blade")
    if isinstance(n_blades, bool) or not isinstance(n_blades, int | np.integer) \
            or n_blades < 1:
        raise ModelError(f"{item}: n_blades must be an integer >= 1, got {n_blades!r}")
    n_blades = int(n_blades)
    if n_groups is None:
        blades_per_group = 1
    else:
        if (isinstance(n_groups, bool) or not isinstance(n_groups, int | np.integer)
                or n_groups < 3 or n_blades % n_groups != 0):
            raise ModelError(f"{item}: n_groups must be an integer >= 3 that divides "
                             f"n_blades {n_blades}, got {n_groups!r}")
        blades_per_group = n_blades // int(n_groups)
    n_model_blades = n_blades // blades_per_group
    # Mean angle of the blades 0..m-1 of each group.
    angles = first_angle + 2.0 * np.pi / n_blades * (
        blades_per_group * np.arange(n_model_blades) + 0.5 * (blades_per_group - 1))

    n_internal = blade.mass.shape[0] - DOFS_PER_BLADE_NODE
    n_dofs = 4 + n_model_blades * n_internal
    matrices = [np.zeros((n_dofs, n_dofs)) for _ in range(3)]
    root_radius = float(blade.node_radii[0])
    for index, angle in enumerate(angles):
        transformation = blade_root_transformation(blade.n_elements, angle, root_radius,
                                                   blade.bending)
        dofs = np.r_[0:4, 4 + index * n_internal + np.arange(n_internal)]
        for total, part in zip(matrices, (blade.mass, blade.stiffness,
                                          blade.centrifugal_stiffness), strict=True):
            total[np.ix_(dofs, dofs)] += blades_per_group * (transformation.T @ part
                                                              @ transformation)
    mass, stiffness, centrifugal = matrices
    if rigid_in_plane_mass:
        for angle in angles:
            radial = np.array([np.cos(angle), np.sin(angle)])
            in_plane = np.eye(2) if blade.bending == "flap" else np.outer(radial, radial)
            mass[:2, :2] += blades_per_group * blade.blade_mass * in_plane

    root, tip = blade.node_radii[0], blade.node_radii[-1]
    polar_per_blade = (blade.mass_per_length * (tip**3 - root**3) / 3.0
                       + blade.tip_mass * tip**2)
    return BladedRowMatrices(
        mass=mass,
        stiffness=stiffness,
        centrifugal_stiffness=centrifugal,
        angles=angles,
        blades_per_model_blade=blades_per_group,
        polar_moment_of_inertia=float(n_blades * polar_per_blade),
        row_mass=float(n_blades * blade.blade_mass),
    )
