r"""Plane Euler–Bernoulli blade elements with centrifugal stiffening (seed 001, eq. 5–7).

The blade, its elements and its DOF numbering are those of :mod:`rotormbs.linear.blade`
(two DOF per node, deflection :math:`v_k` and slope :math:`\theta_k`, root to tip).

Axial force and centrifugal stiffness
-------------------------------------
For a uniform blade of mass per length :math:`\mu = \rho A` (kg/m) with a tip point mass
:math:`m_t` (kg),

.. math::

    N(r) = \int_r^{R_t} \mu\,\Omega^2 s\,ds + m_t\Omega^2 R_t
         = \Omega^2\big[\tfrac{\mu}{2}(R_t^2 - r^2) + m_t R_t\big].

On element :math:`e` (0-based) with local coordinate :math:`\xi\in[0, L]`,
:math:`r = r_e + \xi`, :math:`r_e = R_h + eL`, this is the quadratic
:math:`N = \mu\Omega^2(\alpha_0 + \alpha_1\xi + \alpha_2\xi^2)` with

.. math::

    \alpha_0 = \tfrac12 (R_t^2 - r_e^2) + \frac{m_t R_t}{\mu}, \qquad
    \alpha_1 = -r_e, \qquad \alpha_2 = -\tfrac12 ,

and the element centrifugal (geometric) stiffness is
:math:`\tilde K_c = \int_0^L N(\xi)\, H'(\xi)^T H'(\xi)\,d\xi` with the cubic Hermite
shape functions :math:`H`. The integrand is a polynomial of degree 6, integrated exactly
here by 4-point Gauss–Legendre.

Findings on the seed's printed formulas (eq. 5–7)
-------------------------------------------------
* Eq. (5) (consistent mass and bending stiffness) is the standard Hermite element; the
  generalized-coordinate vector printed beside it, :math:`[v_1,\theta_1,v_2,\theta_2,
  v_3,\theta_3]`, has six entries for a four-DOF element (a typo).
* The :math:`k_{ij}` of eq. (6) are the exact integrals of
  :math:`(\alpha_0+\alpha_1\xi+\alpha_2\xi^2)\,H'^TH'` (checked term by term in
  ``tests/test_blade.py``); ``l`` in :math:`k_{13}` and :math:`k_{33}` stands for :math:`L`.
* The printed :math:`\alpha_0, \alpha_1` (eq. 7, element index :math:`i = 1..N`, :math:`R`
  the root radius) agree with the derivation above only for the root element
  :math:`i = 1`. The printed :math:`\alpha_1 = 2L - 2iL - R = -(R + 2(i-1)L)` counts the
  element's offset :math:`(i-1)L` twice, and the printed :math:`\alpha_0` exceeds the
  correct one by :math:`(i-1)(N-i+1)L^2`; together they are the axial force
  :math:`\tfrac{\mu\Omega^2}{2}[(R_t + a)^2 - (r + a)^2]` with :math:`a = (i-1)L`, i.e.
  every radius shifted outward by :math:`a`. The printed force still vanishes at the tip
  but is too large inside the blade by :math:`\mu\Omega^2 a (R_t - r)`, so it overstates the
  stiffening of the outer elements.
* The seed includes no tip mass and no in-plane (lag) softening term.

The elements are assembled into a blade, and a blade is tied to a turbo node, in
:mod:`rotormbs.linear.blade`.
"""

import numpy as np

__all__ = [
    "blade_element_bending_stiffness",
    "blade_element_centrifugal_stiffness",
    "blade_element_mass",
    "hermite_slopes",
]

# Gauss–Legendre with 4 points integrates degree 7 exactly; the centrifugal integrand
# N(ξ)·H'(ξ)ᵀH'(ξ) has degree 2 + 2 + 2 = 6.
_GAUSS_POINTS, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(4)


def blade_element_mass(length: float, mass_per_length: float) -> np.ndarray:
    r"""Consistent mass matrix of a plane Hermite beam element (seed eq. 5).

    Parameters
    ----------
    length
        Element length :math:`L` (m).
    mass_per_length
        :math:`\rho A` (kg/m).

    Returns
    -------
    numpy.ndarray
        ``(4, 4)`` matrix for ``[v1, θ1, v2, θ2]`` (kg, kg·m, kg·m²).
    """
    L = length
    return mass_per_length * L / 420.0 * np.array([
        [156.0, 22.0 * L, 54.0, -13.0 * L],
        [22.0 * L, 4.0 * L**2, 13.0 * L, -3.0 * L**2],
        [54.0, 13.0 * L, 156.0, -22.0 * L],
        [-13.0 * L, -3.0 * L**2, -22.0 * L, 4.0 * L**2],
    ])


def blade_element_bending_stiffness(length: float, bending_stiffness: float) -> np.ndarray:
    r"""Bending stiffness matrix of a plane Euler–Bernoulli element (seed eq. 5).

    Parameters
    ----------
    length
        Element length :math:`L` (m).
    bending_stiffness
        :math:`EI` (N·m²) for the bending plane of the blade.

    Returns
    -------
    numpy.ndarray
        ``(4, 4)`` matrix for ``[v1, θ1, v2, θ2]`` (N/m, N, N·m).
    """
    L = length
    return bending_stiffness / L**3 * np.array([
        [12.0, 6.0 * L, -12.0, 6.0 * L],
        [6.0 * L, 4.0 * L**2, -6.0 * L, 2.0 * L**2],
        [-12.0, -6.0 * L, 12.0, -6.0 * L],
        [6.0 * L, 2.0 * L**2, -6.0 * L, 4.0 * L**2],
    ])


def hermite_slopes(local_coordinate: np.ndarray, length: float) -> np.ndarray:
    r"""Derivatives :math:`dH/d\xi` of the cubic Hermite shape functions.

    Parameters
    ----------
    local_coordinate
        Points :math:`\xi \in [0, L]` along the element (m), shape ``(p,)``.
    length
        Element length :math:`L` (m).

    Returns
    -------
    numpy.ndarray
        ``(p, 4)`` slopes for ``[v1, θ1, v2, θ2]`` (1/m for the displacement DOF,
        dimensionless for the rotation DOF).
    """
    s = np.asarray(local_coordinate, dtype=float) / length
    return np.column_stack([
        (-6.0 * s + 6.0 * s**2) / length,
        1.0 - 4.0 * s + 3.0 * s**2,
        (6.0 * s - 6.0 * s**2) / length,
        -2.0 * s + 3.0 * s**2,
    ])


def blade_element_centrifugal_stiffness(
    length: float,
    start_radius: float,
    tip_radius: float,
    mass_per_length: float,
    tip_mass: float = 0.0,
) -> np.ndarray:
    r"""Centrifugal (geometric) stiffness of a blade element per :math:`\Omega^2` (seed eq. 6).

    Exact integral :math:`\int_0^L N(\xi)/\Omega^2\; H'^T H'\,d\xi` with the axial force of
    the module docstring, :math:`N/\Omega^2 = \tfrac{\mu}{2}(R_t^2 - r^2) + m_t R_t`,
    :math:`r = r_e + \xi`. Bending-plane terms (the lag softening) are added in
    :func:`~rotormbs.linear.blade.assemble_blade`, not here.

    Parameters
    ----------
    length
        Element length :math:`L` (m).
    start_radius
        Radius :math:`r_e` of the element's inboard node (m).
    tip_radius
        Radius :math:`R_t` of the blade tip (m), ``>= start_radius + length``.
    mass_per_length
        :math:`\mu = \rho A` of the blade (kg/m).
    tip_mass
        Point mass at the blade tip (kg).

    Returns
    -------
    numpy.ndarray
        ``(4, 4)`` symmetric matrix for ``[v1, θ1, v2, θ2]`` (kg/m, kg, kg·m, i.e. N/m per
        (rad/s)² and so on), so that the element stiffness is
        :math:`\tilde K + \Omega^2\tilde K_c`.
    """
    local = 0.5 * length * (_GAUSS_POINTS + 1.0)
    weights = 0.5 * length * _GAUSS_WEIGHTS
    radius = start_radius + local
    axial_force_per_speed_squared = (0.5 * mass_per_length * (tip_radius**2 - radius**2)
                                     + tip_mass * tip_radius)
    slopes = hermite_slopes(local, length)
    return np.einsum("p,pi,pj->ij", weights * axial_force_per_speed_squared, slopes, slopes)
