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
give the real mode shapes :math:`q = L_K^{-T} y_1`. Two ways to its modes nearest zero:

- up to :data:`DENSE_DOF` DOF, the wanted eigenpairs of :math:`R` by LAPACK's
  tridiagonalisation, all its eigenvalues and inverse iteration for the wanted vectors
  (:func:`nearest_zero`; ``eigh``'s subset drivers bisect for the eigenvalues, which costs
  more than the tridiagonalisation at these sizes);
- above, shift-invert Lanczos at zero (ARPACK ``eigsh``) on the real symmetric pencil
  :math:`S y = \omega B y`, :math:`S = [[0, K_c], [K_c, \Omega G_c]]`,
  :math:`y = (q, \omega q)`, made standard with the sparse factor :math:`L` of :math:`B`:
  :math:`L^T S^{-1} L x = x / \omega`, :math:`x = L^T y`; one band LU of :math:`S` per
  speed (:class:`SymmetricPencil`).

Both replace the nonsymmetric eigenproblem of the 2n states. Accuracy, checked against the
exact Rayleigh quotients of their own mode shapes (``tests/test_isotropic_eigen.py``; the
quotient is exact to second order in the shape's error): 3e-13 to 8.1e-12 relative on the
10 lowest modes of the 25- to 200-element shafts of ``benchmarks/bench_eigen_crossover.py``
at rest and at 4000 rpm, where the general sparse shift-invert of the 2n states is off by
5e-11 to 2e-8 (its Arnoldi round-off, different from run to run with ARPACK's random
start: a tighter ARPACK tolerance moves it by as much as it removes) and ``geev`` of the
state matrix agrees with the dense R to 5e-11.
Speed: ``benchmarks/bench_eigen_crossover.py``.

:func:`isotropic_form` decides from the assembled matrices themselves (to round-off), so a
model that is not isotropic goes the general way.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from scipy.linalg import lapack

__all__ = ["IsotropicForm", "isotropic_form"]

#: Largest relative deviation (to each matrix's largest entry) still taken as isotropic.
ISOTROPY_TOLERANCE = 1e-12

#: Largest rotor (free DOF) whose modes come from the dense R (:func:`nearest_zero`); above,
#: the shift-invert Lanczos. Measured on the uniform shafts of
#: ``benchmarks/bench_eigen_crossover.py`` (Campbell of 6 modes, one BLAS thread, ms per
#: speed, dense / Lanczos): 0.69 / 0.99 at 100 DOF, 0.90 / 1.08 at 116, 1.17 / 1.18 at 132,
#: 1.24 / 1.16 at 140, 1.26 / 1.09 at 148, 2.45 / 1.23 at 204.
DENSE_DOF = 132

#: Largest rotor (free DOF) given the isotropic form at all: its checks and factors are
#: dense (n^2 memory); above, the general sparse path.
MAX_DOF = 2000

#: ARPACK relative tolerance of the Lanczos path.
LANCZOS_TOLERANCE = 1e-12

#: Widest band (entries off the diagonal) that the Lanczos path factorises as a band.
MAX_BAND = 40


@dataclass(eq=False)
class IsotropicForm:
    """The half-size real symmetric form of an undamped isotropic rotor (module docstring).

    ``plane1`` and ``plane2`` are the free-DOF indices of :math:`p_1 = (x, r_y)` and
    :math:`p_2 = (y, -r_x)` (in pairs), ``sign2`` the sign that turns the free DOF into
    :math:`p_2` (-1 for :math:`r_x`); ``stiffness``, ``centrifugal``, ``mass`` and
    ``gyroscopic`` are :math:`K_c`, its speed-squared part, :math:`M_c` and :math:`G_c`,
    ``mass_factor`` :math:`L_M`."""

    plane1: np.ndarray
    plane2: np.ndarray
    sign2: np.ndarray
    stiffness: np.ndarray
    centrifugal: np.ndarray
    mass: np.ndarray
    gyroscopic: np.ndarray
    mass_factor: np.ndarray
    n_dofs: int
    _factors: dict = field(default_factory=dict, init=False, repr=False)
    _start: np.ndarray | None = field(default=None, init=False, repr=False)

    def uses_lanczos(self, n_wanted: int) -> bool:
        """True above :data:`DENSE_DOF` free DOF (module docstring), unless the wanted
        modes are a large part of the spectrum."""
        return self.n_dofs > DENSE_DOF and 2 * n_wanted + 20 < self.n_dofs

    def _stiffness_factor(self, speed_rad_s: float) -> np.ndarray:
        return la.cholesky(self.stiffness + speed_rad_s**2 * self.centrifugal, lower=True,
                           check_finite=False)

    def _cached(self, speed_rad_s: float, build):
        # without geometric stiffening the factors are the same at every speed: kept
        if build.__name__ not in self._factors or self.centrifugal.any():
            self._factors[build.__name__] = build(self._stiffness_factor(speed_rad_s))
        return self._factors[build.__name__]

    # ------------------------------------------------------------------ dense
    def matrix(self, speed_rad_s: float) -> tuple[np.ndarray, np.ndarray]:
        r""":math:`R(\Omega)` (module docstring) at a speed (rad/s), and :math:`L_K`."""
        nc = len(self.plane1)

        def dense_factors(lk):
            mass_factor = self.mass_factor
            coupling = la.solve_triangular(mass_factor, lk, lower=True,
                                           check_finite=False)  # L_M^-1 L_K
            gyro = la.solve_triangular(mass_factor, self.gyroscopic, lower=True,
                                       check_finite=False)
            gyro = la.solve_triangular(mass_factor, gyro.T, lower=True, check_finite=False).T
            return lk, coupling, 0.5 * (gyro + gyro.T)  # L_M^-1 G_c L_M^-T

        lk, coupling, gyro = self._cached(speed_rad_s, dense_factors)
        r = np.zeros((2 * nc, 2 * nc))
        r[:nc, nc:] = coupling.T
        r[nc:, :nc] = coupling
        r[nc:, nc:] = speed_rad_s * gyro
        _check_finite(r)
        return r, lk

    def _dense(self, speed_rad_s: float, n_wanted: int):
        nc = len(self.plane1)
        r, lk = self.matrix(speed_rad_s)
        omega, y = nearest_zero(r, n_wanted + 4)
        shapes = la.solve_triangular(lk, y[:nc], lower=True, trans="T", check_finite=False)
        return omega, shapes

    # ---------------------------------------------------------------- Lanczos
    def pencil(self, speed_rad_s: float):
        r""":math:`S(\Omega)` (module docstring, :class:`SymmetricPencil`) and the factor
        :math:`L` of :math:`B`, both in the interleaved order :math:`(q_1, \omega q_1, q_2,
        \omega q_2, ...)` that keeps them banded: ``(S, L, L^T)``."""
        nc = len(self.plane1)

        def pencil_factors(lk):
            lm = self.mass_factor
            order = np.arange(2 * nc).reshape(2, nc).T.ravel()  # (q, w q) interleaved
            factor = sp.block_diag((sp.csr_matrix(lk), sp.csr_matrix(lm)), format="csr")
            factor = factor[order][:, order].tocsr()

            def interleaved(upper_right, lower_right):
                blocks = [[None, sp.csr_matrix(upper_right)],
                          [sp.csr_matrix(upper_right), sp.csr_matrix(lower_right)]]
                return sp.bmat(blocks, format="csr")[order][:, order]

            zero = np.zeros((nc, nc))
            parts = (interleaved(self.stiffness, zero), interleaved(zero, self.gyroscopic),
                     interleaved(self.centrifugal, zero))
            return factor, factor.T.tocsr(), SymmetricPencil.of(parts)

        factor, factor_t, pattern = self._cached(speed_rad_s, pencil_factors)
        return pattern.at(speed_rad_s), factor, factor_t

    def _lanczos(self, speed_rad_s: float, n_wanted: int):
        s, factor, factor_t = self.pencil(speed_rad_s)
        omega, x, lu = lanczos_nearest_zero(s, factor, factor_t, n_wanted + 2, self._start)
        # started from the last speed's modes (a Campbell's neighbour): fewer iterations
        self._start = x.sum(axis=1)
        y = lu.solve(factor @ x) * omega[None, :]  # S^-1 L x = y / omega
        order = np.argsort(omega)
        return omega[order], y[0::2, order]  # q: the even places of (q, w q) interleaved

    # ------------------------------------------------------------------ modes
    def signed_modes(self, speed_rad_s: float, n_wanted: int) -> tuple[np.ndarray, np.ndarray]:
        r"""Signed whirl frequencies :math:`\omega` (rad/s, > 0 forward) of at least the
        ``n_wanted`` modes nearest zero and their real shapes :math:`q` (columns, the
        complex coordinate's :math:`n` DOF)."""
        if self.uses_lanczos(n_wanted):
            return self._lanczos(speed_rad_s, n_wanted)
        return self._dense(speed_rad_s, n_wanted)

    def full_shapes(self, omega: np.ndarray, shapes_c: np.ndarray,
                    layout: tuple | None = None) -> np.ndarray:
        r"""The shapes over the free DOF in the convention of the general solver
        (:math:`q(t) = \mathrm{Re}(z e^{\lambda t})`, :math:`\lambda = i|\omega|`), or over
        another ``layout``: ``(rows of p1, rows of p2, number of rows)``, each plane's DOF
        placed at its rows (:meth:`nodal_layout`)."""
        rows1, rows2, n_rows = layout or (self.plane1, self.plane2, self.n_dofs)
        shapes = np.zeros((n_rows, len(omega)), dtype=complex)
        shapes[rows1] = shapes_c
        # p2 = Re(z2 e^{i|w|t}) = q sin(w t): z2 = -i q forward, +i q backward
        shapes[rows2] = (self.sign2[:, None] * np.where(omega < 0, 1j, -1j)[None, :]
                         * shapes_c)
        return shapes

    def nodal_layout(self, system) -> tuple | None:
        """The ``layout`` of :meth:`full_shapes` that gives ``system.expand``'s nodal shapes
        directly, or None where a plane DOF is not nodal."""
        rows1, rows2 = system.free_dofs[self.plane1], system.free_dofs[self.plane2]
        n_rows = system.n_nodal_dofs
        if max(rows1.max(initial=0), rows2.max(initial=0)) >= n_rows:
            return None
        return rows1, rows2, n_rows

    def ordered_modes(self, speed_rad_s: float, n_modes: int):
        """The ``n_modes`` lowest modes as the general path orders and labels them: by
        frequency, equal frequencies (at rest) backward first as
        ``modal._circularise_degenerate`` orders them, rigid-body roots left out; whirl
        forward where the signed frequency is positive (a mode without translation: mixed).
        Returns ``(omega, q, labels)`` (:meth:`signed_modes`); raises ``LinAlgError`` where
        the stiffness has no Cholesky factor at this speed."""
        from .modal import rigid_body_tolerance

        omega, shapes_c = self.signed_modes(speed_rad_s, n_modes)
        order = np.argsort(np.abs(omega), kind="stable")
        size = np.abs(omega[order])
        cluster = np.cumsum(np.concatenate(([True], np.diff(size) > 1e-7 * size[1:])))
        order = order[np.lexsort((omega[order], cluster))]
        omega = omega[order]
        keep = np.abs(omega) > rigid_body_tolerance(omega)
        omega, shapes_c = omega[keep][:n_modes], shapes_c[:, order[keep][:n_modes]]
        moves = np.any(shapes_c[self.sign2 > 0] != 0, axis=0)  # the x translations
        labels = np.where(moves, np.where(omega > 0, "forward", "backward"), "mixed")
        return omega, shapes_c, tuple(labels.tolist())

    def eigen(self, speed_rad_s: float, n_wanted: int) -> tuple[np.ndarray, np.ndarray]:
        r"""Eigenvalues :math:`i|\omega|` of at least the ``n_wanted`` modes nearest zero
        and their displacement shapes over the free DOF (:meth:`full_shapes`)."""
        omega, shapes_c = self.signed_modes(speed_rad_s, n_wanted)
        return 1j * np.abs(omega), self.full_shapes(omega, shapes_c)


def nearest_zero(r: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray]:
    """The ``k`` eigenvalues of the real symmetric ``r`` nearest zero (ascending) and their
    eigenvectors: Householder tridiagonalisation (``dsytrd``), all eigenvalues of the
    tridiagonal (``dsterf``), inverse iteration for the ``k`` (``dstein``), back-transform
    (``dormqr``) -- at 100 DOF 0.44 against 0.71 ms for the whole ``eigh`` (divide and
    conquer), whose vectors are most of its cost. Where the tridiagonal splits or inverse
    iteration does not converge, the whole ``eigh``."""
    n = r.shape[0]
    k = min(k, n)
    lwork = max(int(lapack.dsytrd_lwork(n, lower=1)[0]), 64 * n)
    householder, d, e, tau, info = lapack.dsytrd(r, lower=1, lwork=lwork)
    if info == 0 and n > 1 and np.all(e != 0.0):
        values, info = lapack.dsterf(d, e)
        if info == 0:
            values = np.sort(values[np.argsort(np.abs(values), kind="stable")[:k]])
            block, split = np.ones(n, dtype=np.int32), np.full(n, n, dtype=np.int32)
            z, info = lapack.dstein(d, e, values, block, split)
            if info == 0:
                z = np.array(z[:, :k])
                z[1:] = lapack.dormqr(b"L", b"N", householder[1:, :n - 1], tau[:n - 1],
                                      z[1:], lwork=lwork, overwrite_c=1)[0]
                return values, z
    values, vectors = la.eigh(r, driver="evd", check_finite=False)
    keep = np.sort(np.argsort(np.abs(values), kind="stable")[:k])
    return values[keep], vectors[:, keep]


@dataclass(eq=False)
class SymmetricPencil:
    r""":math:`S(\Omega) = S_0 + \Omega S_1 + \Omega^2 S_2` on the sparsity pattern
    ``rows``, ``cols`` of the three; ``values`` (of :meth:`at`) at one speed. Factorised
    (:meth:`factor`) by LAPACK's band LU (``dgbtrf``) where the pattern lies within a band
    of :data:`MAX_BAND` of the diagonal (a shaft's, in the interleaved order: 7), else by
    SuperLU; on the 50- and 200-element shafts one band solve costs 8 and 25 us against 16
    and 52 for SuperLU's."""

    rows: np.ndarray
    cols: np.ndarray
    parts: tuple
    size: int
    values: np.ndarray | None = None

    @classmethod
    def of(cls, parts) -> SymmetricPencil:
        union = sp.coo_matrix(sum(abs(p) for p in parts))
        rows, cols = union.row, union.col
        return cls(rows, cols, tuple(np.asarray(sp.csr_matrix(p)[rows, cols]).ravel()
                                     for p in parts), union.shape[0])

    def at(self, speed_rad_s: float) -> SymmetricPencil:
        stiff, gyro, centrifugal = self.parts
        values = stiff + speed_rad_s * gyro + speed_rad_s**2 * centrifugal
        _check_finite(values)
        return SymmetricPencil(self.rows, self.cols, self.parts, self.size, values)

    def factor(self):
        """An object whose ``solve`` applies :math:`S^{-1}` to a vector or the columns of a
        matrix."""
        band = int(np.max(np.abs(self.rows - self.cols), initial=0))
        if band > MAX_BAND:
            matrix = sp.csc_matrix((self.values, (self.rows, self.cols)),
                                   shape=(self.size, self.size))
            return spla.splu(matrix)
        return _BandLU(self.rows, self.cols, self.values, self.size, band)


class _BandLU:
    """LAPACK's band LU (``dgbtrf``/``dgbtrs``) of a square matrix given by its entries."""

    def __init__(self, rows, cols, values, size: int, band: int):
        storage = np.zeros((3 * band + 1, size))
        storage[2 * band + rows - cols, cols] = values
        self.lu, self.pivots, info = lapack.dgbtrf(storage, band, band, overwrite_ab=1)
        if info != 0:
            raise la.LinAlgError("singular pencil")
        self.band = band

    def solve(self, b: np.ndarray) -> np.ndarray:
        x, _ = lapack.dgbtrs(self.lu, self.band, self.band, b.reshape(len(b), -1),
                             self.pivots)
        return x.reshape(b.shape)


def lanczos_nearest_zero(s: SymmetricPencil, factor, factor_t, k: int, start=None):
    r"""The ``k`` eigenvalues :math:`\omega` of :math:`S y = \omega L L^T y` nearest zero
    (``S`` symmetric, a :class:`SymmetricPencil` at one speed, ``L`` sparse lower
    triangular) by ARPACK's Lanczos on :math:`L^T S^{-1} L` (eigenvalues :math:`1/\omega`),
    from the vector ``start`` if given: ``(omega, x, lu)`` with :math:`x = L^T y` and the
    factorisation of ``S``."""
    lu = s.factor()
    n = s.size
    operator = spla.LinearOperator((n, n), matvec=lambda v: factor_t @ lu.solve(factor @ v),
                                   dtype=float)
    mu, x = spla.eigsh(operator, k=min(k, n - 2), which="LM", tol=LANCZOS_TOLERANCE,
                       v0=start)
    return 1.0 / mu, x, lu


def _check_finite(values) -> None:
    if not np.all(np.isfinite(values)):
        # as the general path: LAPACK given an inf or a NaN prints to the terminal
        raise FloatingPointError("the state matrix has entries that are not finite")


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
    """The four plane blocks of a dense matrix (p2's sign applied), views of one copy."""
    nc = len(plane1)
    order = np.concatenate((plane1, plane2))
    sign = np.concatenate((np.ones(nc), sign2))
    m = matrix[np.ix_(order, order)]
    m *= sign[:, None]
    m *= sign[None, :]
    return m[:nc, :nc], m[:nc, nc:], m[nc:, :nc], m[nc:, nc:]


def _close(x, y, scale):
    return np.max(np.abs(x - y), initial=0.0) <= ISOTROPY_TOLERANCE * scale


def isotropic_form(system) -> IsotropicForm | None:
    """The half-size form of ``system`` (:class:`~rotormbs.linear.assembly.LinearSystem`)
    if it is undamped, without filters and speed tables, and isotropic with a positive
    definite stiffness and mass (checked on the assembled matrices); else None."""
    if (system.filters.dofs.size or system.speed_bearings is not None
            or system.n_dofs > MAX_DOF):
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
        if not np.all(np.isfinite(dense)):
            return None  # the general path reports it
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
    return IsotropicForm(plane1=plane1, plane2=plane2, sign2=sign2,
                         stiffness=blocks["stiffness"], centrifugal=blocks["centrifugal"],
                         mass=blocks["mass"], gyroscopic=0.5 * (blocks["gyroscopic"]
                                                                + blocks["gyroscopic"].T),
                         mass_factor=mass_factor, n_dofs=system.n_dofs)
