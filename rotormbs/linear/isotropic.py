r"""Eigenvalues of an undamped isotropic rotor as a real symmetric problem of half the size.

A rotor whose mass, stiffness and gyroscopic matrices treat the :math:`x`-:math:`z` plane
:math:`p_1 = (x, r_y)` and the :math:`y`-:math:`z` plane :math:`p_2 = (y, -r_x)` alike
(:mod:`rotormbs.linear.dofs`: isotropic bearings, no cross-coupling, no damping, no
magnetic-bearing filters) has, in the planes' order,

.. math::

    M = \begin{bmatrix} M_c & 0 \\ 0 & M_c \end{bmatrix}, \quad
    K = \begin{bmatrix} K_c & 0 \\ 0 & K_c \end{bmatrix}, \quad
    G = \begin{bmatrix} 0 & G_c \\ -G_c & 0 \end{bmatrix},

with :math:`M_c, K_c, G_c` symmetric. In the complex coordinate :math:`w = p_1 + i p_2` the
equations :math:`M_c \ddot p_1 + \Omega G_c \dot p_2 + K_c p_1 = 0`,
:math:`M_c \ddot p_2 - \Omega G_c \dot p_1 + K_c p_2 = 0` become
:math:`M_c \ddot w - i\Omega G_c \dot w + K_c w = 0`, and :math:`w = q\,e^{i\omega t}`
gives :math:`(K_c + \omega\Omega G_c - \omega^2 M_c)\,q = 0`: a whirl frequency
:math:`\omega > 0` is a forward mode, :math:`\omega < 0` a backward one (:math:`x + iy`
turns with or against the spin). Its first-order form :math:`A z = i\omega B z`,
:math:`z = (q, i\omega q)`, :math:`B = \mathrm{diag}(K_c, M_c)`,
:math:`A = [[0, K_c], [-K_c, i\Omega G_c]]`, has :math:`A` anti-Hermitian; with
:math:`B = L L^T` (Cholesky, :math:`K_c` positive definite) and
:math:`D = \mathrm{diag}(I, iI)`, :math:`D^H(-i L^{-1} A L^{-T}) D` is the real symmetric

.. math:: R(\Omega) = \begin{bmatrix} 0 & L_K^T L_M^{-T} \\ L_M^{-1} L_K & \Omega\,
          L_M^{-1} G_c L_M^{-T} \end{bmatrix},

whose eigenvalues are the signed whirl frequencies :math:`\omega` and whose eigenvectors
give the real mode shapes :math:`q = L_K^{-T} y_1`. One symmetric eigen-decomposition of
the rotor's size n (``scipy.linalg.eigh``, only the wanted frequencies nearest zero)
replaces the nonsymmetric one of the 2n states: the same eigenvalues to round-off
(``tests/test_isotropic_eigen.py``: 1e-13 to 1.2e-11 relative). Measured per speed on the
uniform shafts of ``benchmarks/bench_eigen_crossover.py`` (one BLAS thread, 10 modes, two
runs): 6.6-6.7, 4.9-5.0, 9.3-9.5 and 19 times faster than ``geev`` of the state matrix at
6, 12, 25 and 40 elements. Above the dense path's size
(:data:`~rotormbs.linear.modal.DENSE_STATE_LIMIT`) it is not used: there it agrees with
the sparse shift-invert only to 1.4e-9 (50 elements) and 1.3e-8 (200 elements), the
round-off of the stiffness's Cholesky factor growing with its condition number, and the
sparse path is as fast from about 100 elements.

:func:`isotropic_form` decides from the assembled matrices themselves (to round-off), so a
model that is not isotropic goes the general way.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as la

__all__ = ["IsotropicForm", "isotropic_form"]

#: Largest relative deviation (to each matrix's largest entry) still taken as isotropic.
ISOTROPY_TOLERANCE = 1e-12


@dataclass(eq=False)
class IsotropicForm:
    """The half-size real symmetric form of an undamped isotropic rotor (module docstring).

    ``plane1`` and ``plane2`` are the free-DOF indices of :math:`p_1 = (x, r_y)` and
    :math:`p_2 = (y, -r_x)` (in pairs), ``sign2`` the sign that turns the free DOF into
    :math:`p_2` (-1 for :math:`r_x`)."""

    plane1: np.ndarray
    plane2: np.ndarray
    sign2: np.ndarray
    stiffness: np.ndarray
    centrifugal: np.ndarray
    mass_factor: np.ndarray
    gyroscopic: np.ndarray
    n_dofs: int
    _factors: tuple | None = field(default=None, init=False, repr=False)

    def matrix(self, speed_rad_s: float) -> tuple[np.ndarray, np.ndarray]:
        r""":math:`R(\Omega)` (module docstring) at a speed (rad/s), and :math:`L_K`."""
        nc = len(self.plane1)
        if self._factors is None or self.centrifugal.any():
            # without geometric stiffening both are the same at every speed: kept
            stiffness = self.stiffness + speed_rad_s**2 * self.centrifugal
            lk = la.cholesky(stiffness, lower=True, check_finite=False)
            coupling = la.solve_triangular(self.mass_factor, lk, lower=True,
                                           check_finite=False)  # L_M^-1 L_K
            self._factors = (lk, coupling)
        lk, coupling = self._factors
        r = np.zeros((2 * nc, 2 * nc))
        r[:nc, nc:] = coupling.T
        r[nc:, :nc] = coupling
        r[nc:, nc:] = speed_rad_s * self.gyroscopic
        if not np.all(np.isfinite(r)):
            # as the general path: LAPACK given an inf or a NaN prints to the terminal
            raise FloatingPointError("the state matrix has entries that are not finite")
        return r, lk

    def wanted(self, n_wanted: int) -> tuple[int, int]:
        """``subset_by_index`` of ``scipy.linalg.eigh`` on :meth:`matrix`: the ``n_wanted``
        + 4 backward and forward frequencies nearest zero (R has as many negative as
        positive eigenvalues at any speed, [[0, C^T], [C, X]] with C invertible being
        congruent to [[0, C^T], [C, 0]])."""
        nc = len(self.plane1)
        k = min(nc, n_wanted + 4)
        return nc - k, nc + k - 1

    def eigen(self, speed_rad_s: float, n_wanted: int) -> tuple[np.ndarray, np.ndarray]:
        r"""Eigenvalues :math:`i|\omega|` of the ``n_wanted`` + 4 lowest forward and
        backward modes each, and their displacement shapes over the free DOF (columns),
        in the convention of the general solver (:math:`q(t) = \mathrm{Re}(z e^{\lambda t})`)."""
        nc = len(self.plane1)
        r, lk = self.matrix(speed_rad_s)
        omega, y = la.eigh(r, subset_by_index=self.wanted(n_wanted), check_finite=False,
                           overwrite_a=True)
        shapes_c = la.solve_triangular(lk, y[:nc], lower=True, trans="T", check_finite=False)
        shapes = np.zeros((self.n_dofs, len(omega)), dtype=complex)
        backward = omega < 0
        shapes[self.plane1] = shapes_c
        # p2 = Re(z2 e^{i|w|t}) = q sin(w t): z2 = -i q forward, +i q backward
        shapes[self.plane2] = (self.sign2[:, None] * np.where(backward, 1j, -1j)[None, :]
                               * shapes_c)
        return 1j * np.abs(omega), shapes


def _planes(system):
    """Free-DOF indices of the two planes, paired node by node, or None."""
    if system.n_full_dofs % 4:
        return None
    position = np.full(system.n_full_dofs, -1)
    position[system.free_dofs] = np.arange(len(system.free_dofs))
    full = system.free_dofs
    first = full[np.isin(full % 4, (0, 3))]          # x, r_y
    partner = first + np.where(first % 4 == 0, 1, -1)  # y, r_x
    if len(first) * 2 != len(full) or np.any(position[partner] < 0):
        return None
    sign = np.where(first % 4 == 0, 1.0, -1.0)
    return position[first], position[partner], sign


def _split(matrix, plane1, plane2, sign2):
    a = matrix[np.ix_(plane1, plane1)]
    b = matrix[np.ix_(plane1, plane2)] * sign2[None, :]
    c = matrix[np.ix_(plane2, plane1)] * sign2[:, None]
    d = matrix[np.ix_(plane2, plane2)] * np.outer(sign2, sign2)
    return a, b, c, d


def _close(x, y, scale):
    return np.max(np.abs(x - y), initial=0.0) <= ISOTROPY_TOLERANCE * scale


def isotropic_form(system) -> IsotropicForm | None:
    """The half-size form of ``system`` (:class:`~rotormbs.linear.assembly.LinearSystem`)
    if it is undamped, without filters and speed tables, and isotropic with a positive
    definite stiffness and mass (checked on the assembled matrices); else None."""
    if system.filters.dofs.size or system.speed_bearings is not None:
        return None
    if system.damping.nnz and np.max(np.abs(system.damping.data)) > 0.0:
        return None
    planes = _planes(system)
    if planes is None:
        return None
    plane1, plane2, sign2 = planes
    blocks = {}
    for name, matrix in (("mass", system.mass), ("stiffness", system.stiffness),
                         ("centrifugal", system.centrifugal_stiffness),
                         ("gyroscopic", system.gyroscopic)):
        dense = matrix.toarray()
        scale = max(np.max(np.abs(dense), initial=0.0), 1e-300)
        a, b, c, d = _split(dense, plane1, plane2, sign2)
        if name == "gyroscopic":  # [[0, G_c], [-G_c, 0]], G_c symmetric
            ok = (_close(a, 0.0, scale) and _close(d, 0.0, scale) and _close(b, -c, scale)
                  and _close(b, b.T, scale))
            blocks[name] = b
        else:  # [[X_c, 0], [0, X_c]], X_c symmetric
            ok = (_close(a, d, scale) and _close(b, 0.0, scale) and _close(c, 0.0, scale)
                  and _close(a, a.T, scale))
            blocks[name] = 0.5 * (a + a.T)
        if not ok:
            return None
    try:
        la.cholesky(blocks["stiffness"], lower=True, check_finite=False)
        mass_factor = la.cholesky(blocks["mass"], lower=True, check_finite=False)
    except la.LinAlgError:
        return None  # a free-free rotor, or a DOF without mass: the general way
    gyro = la.solve_triangular(mass_factor, blocks["gyroscopic"], lower=True,
                               check_finite=False)
    gyro = la.solve_triangular(mass_factor, gyro.T, lower=True, check_finite=False).T
    return IsotropicForm(plane1=plane1, plane2=plane2, sign2=sign2,
                         stiffness=blocks["stiffness"], centrifugal=blocks["centrifugal"],
                         mass_factor=mass_factor, gyroscopic=0.5 * (gyro + gyro.T),
                         n_dofs=system.n_dofs)
