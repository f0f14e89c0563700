r"""Modal analysis at a rotor speed: complex eigenvalues, mode shapes, whirl.

The second-order system of :mod:`rotormbs.linear.assembly` is written in first-order form
:math:`E\dot y = A y` with :math:`y = (q, \dot q, p)`. Small systems use dense LAPACK
(``geev`` on :math:`E^{-1}A`); large ones use ARPACK in shift-invert mode about a real
shift near zero, so that the lowest modes come first. :class:`EigenSolver` chooses.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np
import scipy.linalg as la
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from ..errors import AnalysisError, guard_numerics
from ..model import RotorModel
from .assembly import LinearSystem, assemble
from .dofs import DOFS_PER_NODE, X, Y
from .isotropic import isotropic_form

WHIRL_KINDS = ("forward", "backward", "mixed")

#: Log decrement below which a mode counts as growing: undamped modes come out of the
#: eigen-solver with log decrements of about +-1e-12.
UNSTABLE_LOG_DECREMENT = -1e-6

#: A root whose damped frequency is below this fraction of its real part's magnitude
#: (damping ratio above 0.99995) is a non-oscillating motion, not a mode: at speed the
#: gyroscopic coupling turns the real roots of filter poles or of a statically diverging
#: rotor into pairs with a tiny imaginary part (measured: -9670 + 0.17j 1/s for an AMB
#: filter at 3000 rpm).
OVERDAMPED_RATIO = 1e-2

#: Largest first-order system (states) that :class:`EigenSolver` ``"auto"`` solves with
#: dense LAPACK. On uniform shafts with two bearings (6 modes, 50 speeds, one BLAS thread)
#: the sparse shift-invert overtakes the dense path at about 68 DOF (136 states); the limit
#: is set at 180 DOF (360 states), above the largest shipped model (the AMB rotor, 348
#: states), because the two paths differ there by up to 2e-5 in the upper modes (dense
#: ``geev`` loses relative accuracy on modes far below the largest root), more than the
#: 1e-8 within which its published results are kept. Measurement:
#: ``benchmarks/bench_eigen_crossover.py``.
DENSE_STATE_LIMIT = 360


@dataclass(frozen=True)
class EigenSolver:
    """How eigenvalues are computed.

    Parameters
    ----------
    method
        ``"auto"`` (an undamped isotropic rotor of up to
        :data:`~rotormbs.linear.isotropic.MAX_DOF` DOF takes the half-size real symmetric
        form of :mod:`rotormbs.linear.isotropic`, the same modes more accurately than the
        general paths; any other rotor goes dense up to ``dense_limit`` first-order states,
        or when the wanted modes are a large part of the spectrum, sparse otherwise),
        ``"dense"`` (the general state matrix, LAPACK ``geev``) or ``"sparse"``.
    dense_limit
        Largest first-order system solved densely by ``"auto"`` (default
        :data:`DENSE_STATE_LIMIT`).
    shift_rad_s
        Real shift (rad/s) of the sparse shift-invert; slightly negative so that a free-free
        (singular) stiffness can still be factorised.
    tolerance
        ARPACK relative tolerance.
    """

    method: str = "auto"
    dense_limit: int = DENSE_STATE_LIMIT
    shift_rad_s: float = -1.0
    tolerance: float = 1e-12

    def __post_init__(self):
        if self.method not in ("auto", "dense", "sparse"):
            raise AnalysisError(
                f"eigen solver: method must be auto, dense or sparse, got {self.method!r}"
            )

    def use_dense(self, n_states: int, n_wanted: int) -> bool:
        """True where ``n_states`` first-order states with ``n_wanted`` modes go to LAPACK."""
        if self.method == "dense":
            return True
        if self.method == "sparse":
            return False
        return n_states <= self.dense_limit or 2 * n_wanted + 20 >= n_states // 2


class StateSpace:
    """First-order form of a :class:`LinearSystem`, reusable over speeds.

    The speed-independent products with :math:`M^{-1}` are formed once, so that each speed
    costs one matrix fill and one eigen-decomposition.
    """

    def __init__(self, system: LinearSystem, solver: EigenSolver | None = None):
        self.system = system
        self.solver = solver or EigenSolver()
        n, m = system.n_dofs, len(system.filters)
        self.n_dofs, self.n_filters = n, m
        self.n_states = 2 * n + m
        self._dense_ready = False
        self._isotropic, self._isotropic_ready = None, False
        self._advice = None
        self._layout = self._nodes_z = None

    # ------------------------------------------------------------------ dense
    def _prepare_dense(self) -> None:
        system = self.system
        mass = system.mass.toarray()
        if not np.all(np.isfinite(mass)):
            raise FloatingPointError("the mass matrix has entries that are not finite")
        try:
            factor = la.cho_factor(mass, check_finite=False)
        except la.LinAlgError:
            raise AnalysisError(
                "mass matrix is not positive definite: every free DOF needs mass or inertia"
            ) from None

        def solve(matrix):
            if sp.issparse(matrix) and matrix.nnz == 0:
                return np.zeros(matrix.shape)  # no damping, gyroscopics or stiffening
            dense = matrix.toarray() if sp.issparse(matrix) else matrix
            return la.cho_solve(factor, dense, check_finite=False)

        self.mass_solve = solve

        self._mk = solve(system.stiffness)
        self._mkc = solve(system.centrifugal_stiffness)
        self._mc = solve(system.damping)
        self._mg = solve(system.gyroscopic)
        filters = system.filters
        coupling = np.zeros((self.n_dofs, self.n_filters))
        coupling[filters.dofs, np.arange(self.n_filters)] = filters.gain
        self._mp = solve(coupling)
        bearings = system.speed_bearings
        if bearings is not None:
            pick = np.zeros((self.n_dofs, len(bearings.flat_dofs)))
            pick[bearings.flat_dofs, np.arange(pick.shape[1])] = 1.0
            self._m_bearings = solve(pick)  # M^-1 P^T, P picking the bearings' DOF
        self._dense_ready = True

    def dense_matrix(self, speed_rad_s: float) -> np.ndarray:
        """State matrix :math:`E^{-1}A` at a speed (rad/s)."""
        if not self._dense_ready:
            self._prepare_dense()
        n, m = self.n_dofs, self.n_filters
        a = np.zeros((self.n_states, self.n_states))
        a[:n, n:2 * n] = np.eye(n)
        a[n:2 * n, :n] = -(self._mk + speed_rad_s**2 * self._mkc)
        a[n:2 * n, n:2 * n] = -(self._mc + speed_rad_s * self._mg)
        blocks = self.system.bearing_blocks(speed_rad_s)
        if blocks is not None:
            dofs, stiffness, damping = blocks
            # add.at: two bearings may share a node
            np.add.at(a, (slice(n, 2 * n), dofs), -(self._m_bearings @ stiffness))
            np.add.at(a, (slice(n, 2 * n), n + dofs), -(self._m_bearings @ damping))
        if m:
            filters = self.system.filters
            a[n:2 * n, 2 * n:] = self._mp
            a[2 * n + np.arange(m), filters.dofs] = 1.0 / filters.time_constant
            a[2 * n + np.arange(m), 2 * n + np.arange(m)] = -1.0 / filters.time_constant
        if not np.all(np.isfinite(a)):
            # LAPACK given an inf or a NaN prints to the terminal; stop here instead
            raise FloatingPointError("the state matrix has entries that are not finite")
        return a

    # ----------------------------------------------------------------- sparse
    def sparse_pencil(self, speed_rad_s: float) -> tuple[sp.csc_matrix, sp.csc_matrix]:
        """Sparse ``(A, E)`` of :math:`E\\dot y = A y` at a speed (rad/s)."""
        system, n, m = self.system, self.n_dofs, self.n_filters
        filters = system.filters
        identity = sp.identity(n, format="csr")
        coupling = sp.csr_matrix(
            (filters.gain, (filters.dofs, np.arange(m))), shape=(n, m)
        )
        pick = sp.csr_matrix(
            (1.0 / filters.time_constant, (np.arange(m), filters.dofs)), shape=(m, n)
        )
        decay = sp.diags(-1.0 / filters.time_constant) if m else sp.csr_matrix((0, 0))
        a = sp.bmat(
            [
                [None, identity, sp.csr_matrix((n, m))],
                [-system.stiffness_at(speed_rad_s), -system.damping_at(speed_rad_s), coupling],
                [pick, sp.csr_matrix((m, n)), decay],
            ],
            format="csc",
        )
        e = sp.block_diag((identity, system.mass, sp.identity(m)), format="csc")
        return a, e

    # ------------------------------------------------------------------ solve
    @property
    def isotropic(self):
        """The rotor's :class:`~rotormbs.linear.isotropic.IsotropicForm` where the automatic
        solver takes it (undamped, isotropic; any size up to its limit), else None."""
        if self.solver.method != "auto":
            return None
        if not self._isotropic_ready:
            self._isotropic, self._isotropic_ready = isotropic_form(self.system), True
        return self._isotropic

    def eigen(self, speed_rad_s: float, n_wanted: int) -> tuple[np.ndarray, np.ndarray]:
        """Eigenvalues (1/s) and displacement parts of eigenvectors (free DOF) at a speed.

        Returns at least the ``n_wanted`` lowest oscillating modes when they exist; the
        general dense path returns all of them.
        """
        if self.isotropic is not None:
            try:
                return self.isotropic.eigen(speed_rad_s, n_wanted)
            except la.LinAlgError:
                pass  # stiffness not positive definite at this speed: the general way
        return self._general_eigen(speed_rad_s, n_wanted)

    def _general_eigen(self, speed_rad_s: float, n_wanted: int):
        n = self.n_dofs
        if self.solver.use_dense(self.n_states, n_wanted):
            values, vectors = la.eig(
                self.dense_matrix(speed_rad_s), overwrite_a=True, check_finite=False
            )
            return values, vectors[:n]
        a, e = self.sparse_pencil(speed_rad_s)
        shift = self.solver.shift_rad_s
        lu = spla.splu((a - shift * e).tocsc())
        operator = spla.LinearOperator(
            a.shape, matvec=lambda y: lu.solve(e @ y), dtype=float
        )
        # Rigid-body (4 per free-free body, defective) and real filter poles crowd the
        # shift too; ask for enough to keep n_wanted oscillating pairs.
        k = min(2 * n_wanted + 8 + self.n_filters, self.n_states - 2)
        mu, vectors = spla.eigs(operator, k=k, which="LM", tol=self.solver.tolerance)
        return shift + 1.0 / mu, vectors[:n]

    def modes(self, speed_rad_s: float, n_modes: int) -> ModalResult:
        """The ``n_modes`` lowest oscillating, non-rigid modes at a speed (rad/s), their
        whirl labelled (:func:`modes_from_eigen`). An isotropic rotor's modes are circular
        by construction, forward where its signed frequency is positive: labelled from
        that sign (what :func:`whirl_direction` finds on them; tested)."""
        form, omega = self.isotropic, None
        if form is not None:
            try:
                omega, shapes_c, whirl = form.ordered_modes(speed_rad_s, n_modes)
            except la.LinAlgError:
                pass  # stiffness not positive definite at this speed: the general way
        if omega is None:
            values, shapes = self._general_eigen(speed_rad_s, n_modes)
            return modes_from_eigen(self.system, speed_rad_s, values, shapes, n_modes,
                                    advice=self.advice)
        if self._layout is None:
            self._layout = form.nodal_layout(self.system) or False
        if self._layout:
            full = form.full_shapes(omega, shapes_c, self._layout)
        else:
            full = self.system.expand(form.full_shapes(omega, shapes_c))
        if self._nodes_z is None:
            self._nodes_z = self.system.nodes_z
        return ModalResult(speed_rad_s=float(speed_rad_s), eigenvalues=1j * np.abs(omega),
                           mode_shapes=_normalise(full), whirl=whirl, nodes_z=self._nodes_z,
                           real_roots=np.zeros(0), advice=self.advice)

    @property
    def advice(self) -> str:
        """:func:`bearing_advice` of the system's model, computed once."""
        if self._advice is None:
            self._advice = bearing_advice(self.system.model)
        return self._advice


@dataclass(frozen=True, eq=False)
class ModalResult:
    """Modes of a rotor at one speed.

    Attributes
    ----------
    speed_rad_s
        Rotor speed (rad/s).
    eigenvalues
        Complex eigenvalues lambda (1/s), sorted by damped frequency Im(lambda) > 0.
    mode_shapes
        Complex mode shapes in the full DOF layout, one column a mode, largest
        translation 1 and real.
    whirl
        ``"forward"``, ``"backward"`` or ``"mixed"`` per mode, from the node orbits.
    nodes_z
        Axial node coordinates (m).
    real_roots
        Real parts (1/s) of the non-oscillating, non-rigid eigenvalues: overdamped motions
        and filter poles; a positive one means the rotor diverges (e.g. an AMB whose
        proportional gain does not overcome its negative stiffness), at rest or at speed.
    advice
        What to check in the bearings if it is unstable (:func:`bearing_advice`).
    """

    speed_rad_s: float
    eigenvalues: np.ndarray
    mode_shapes: np.ndarray
    whirl: tuple[str, ...]
    nodes_z: np.ndarray
    real_roots: np.ndarray = field(default_factory=lambda: np.zeros(0))
    advice: str = ""

    @property
    def diverging_roots(self) -> np.ndarray:
        """Real eigenvalues > 0 (1/s): static divergence."""
        return self.real_roots[self.real_roots.real > 0]

    @property
    def stable_modes(self) -> np.ndarray:
        """Per mode: True unless it grows (log decrement below
        :data:`UNSTABLE_LOG_DECREMENT`; an undamped mode's round-off does not count)."""
        return ~(self.log_decrement < UNSTABLE_LOG_DECREMENT)

    @property
    def stable(self) -> bool:
        """No mode grows and no real root is positive."""
        return bool(np.all(self.stable_modes)) and not len(self.diverging_roots)

    @property
    def natural_frequency_rad_s(self) -> np.ndarray:
        """Undamped-equivalent natural frequency |lambda| (rad/s)."""
        return np.abs(self.eigenvalues)

    @property
    def damped_frequency_rad_s(self) -> np.ndarray:
        """Damped natural frequency Im(lambda) (rad/s)."""
        return self.eigenvalues.imag

    @property
    def damping_ratio(self) -> np.ndarray:
        """Damping ratio -Re(lambda)/|lambda| (negative: unstable)."""
        return -self.eigenvalues.real / np.abs(self.eigenvalues)

    @property
    def log_decrement(self) -> np.ndarray:
        """Logarithmic decrement -2 pi Re(lambda) / Im(lambda) (negative: unstable)."""
        return -2.0 * np.pi * self.eigenvalues.real / self.eigenvalues.imag

    def instability(self) -> str:
        """One line on what grows at this speed, or ``""`` when the rotor is stable."""
        return instability_text(self.eigenvalues[~self.stable_modes], self.diverging_roots,
                                self.advice)

    def to_dict(self) -> dict:
        """JSON-ready dictionary (keys as documented in the README)."""
        return {
            "speed_rad_s": float(self.speed_rad_s),
            "stable": self.stable,
            "diverging_roots_1_s": [float(r) for r in self.diverging_roots.real],
            "modes": [
                {
                    "natural_frequency_rad_s": float(wn),
                    "damped_frequency_rad_s": float(wd),
                    "damping_ratio": float(zeta),
                    "log_decrement": float(delta),
                    "real_part_1_s": float(value.real),
                    "stable": bool(stable),
                    "whirl": whirl,
                }
                for wn, wd, zeta, delta, value, stable, whirl in zip(
                    self.natural_frequency_rad_s,
                    self.damped_frequency_rad_s,
                    self.damping_ratio,
                    self.log_decrement,
                    self.eigenvalues,
                    self.stable_modes,
                    self.whirl,
                    strict=True,
                )
            ],
        }

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), indent=2)

    def save(self, path) -> None:
        """Write :meth:`to_dict` as JSON, atomically."""
        from ..export import write_json

        write_json(path, self.to_dict())


def bearing_advice(model: RotorModel) -> str:
    """What to check in ``model``'s bearings when it is unstable, for the kinds it has:
    magnetic bearings (their gains), journal bearings (the film's cross-coupling above the
    stability threshold), spring bearings with cross-coupled terms (scalar or in a speed
    table); the bearings' stiffness and damping when it has none of them."""
    def labels(kind) -> str:
        return ", ".join(b.name or f"bearing {k}" for k, b in
                         enumerate(model.bearings, start=1) if kind(b))

    def cross(bearing) -> bool:
        names = ("kxy", "kyx", "cxy", "cyx")
        if bearing.table is not None:
            return any(v != 0.0 for n in names for v in bearing.table.column(n))
        return bearing.journal is None and any(getattr(bearing, n) != 0.0 for n in names)

    parts = []
    if amb := labels(lambda b: b.amb is not None):
        parts.append(f"check the gains of the AMBs ({amb}): one levitates only with "
                     "k_i*kp > |k_s|")
    if journal := labels(lambda b: b.journal is not None):
        parts.append(f"the cross-coupled film stiffness of the journal bearings ({journal}) "
                     "outgrows their damping above the stability threshold speed (oil "
                     "whirl; rotormbs campbell gives the threshold)")
    if coupled := labels(lambda b: b.amb is None and cross(b)):
        parts.append(f"check the cross-coupled terms kxy, kyx, cxy, cyx of {coupled}")
    return "; ".join(parts) or "check the bearings' stiffness and damping"


def instability_text(growing: np.ndarray, diverging: np.ndarray, advice: str = "") -> str:
    """What grows: ``growing`` oscillating eigenvalues and ``diverging`` real roots > 0
    (1/s), in one phrase, with ``advice`` (:func:`bearing_advice`; a general one if
    empty); ``""`` when both are empty."""
    parts = []
    if len(growing):
        worst = growing[np.argmax(growing.real)]
        parts.append(f"{len(growing)} growing mode(s) (largest growth rate Re(lambda) = "
                     f"{worst.real:.4g} 1/s, at {worst.imag:.4g} rad/s)")
    if len(diverging):
        parts.append(f"{len(diverging)} real root(s) > 0 (largest {np.max(diverging.real):.4g}"
                     " 1/s): it diverges without oscillating")
    if not parts:
        return ""
    advice = advice or ("check the bearings (an AMB levitates only with k_i*kp > |k_s|) "
                        "and any cross-coupled stiffness")
    return " and ".join(parts) + "; " + advice


# ----------------------------------------------------------------------- whirl
def orbit_sense(shapes_full: np.ndarray) -> np.ndarray:
    r"""Per-node orbit sense :math:`h = -2\,\mathrm{Im}(\bar x\, y)` (see ``dofs``).

    ``shapes_full`` has the full DOF layout in rows; returns (n_nodes, n_modes), positive
    for forward whirl.
    """
    x = shapes_full[X::DOFS_PER_NODE]
    y = shapes_full[Y::DOFS_PER_NODE]
    return -2.0 * np.imag(np.conj(x) * y)


def whirl_direction(shapes_full: np.ndarray, tolerance: float = 1e-3) -> tuple[str, ...]:
    """Forward / backward / mixed for each mode (column), judged from the node orbits.

    Nodes whose orbit is nearly a line (|h| below ``tolerance`` times the mode's largest
    squared translation) do not vote; a mode whose voting nodes disagree is mixed.
    """
    sense = orbit_sense(shapes_full)
    x = shapes_full[X::DOFS_PER_NODE]
    y = shapes_full[Y::DOFS_PER_NODE]
    size = np.max(np.abs(x) ** 2 + np.abs(y) ** 2, axis=0)
    kinds = []
    for column in range(sense.shape[1]):
        votes = sense[:, column][np.abs(sense[:, column]) > tolerance * size[column]]
        if len(votes) and np.all(votes > 0):
            kinds.append("forward")
        elif len(votes) and np.all(votes < 0):
            kinds.append("backward")
        else:
            kinds.append("mixed")
    return tuple(kinds)


def _circularise_degenerate(values: np.ndarray, shapes: np.ndarray, relative: float = 1e-7):
    """Within each cluster of (numerically) equal eigenvalues, pick the combinations of
    largest and smallest orbit sense, so that an isotropic rotor at rest shows a backward
    and a forward circular mode instead of LAPACK's arbitrary planar pair."""
    order = np.argsort(values.imag)
    values, shapes = values[order], shapes[:, order]
    start = 0
    while start < len(values):
        stop = start + 1
        while stop < len(values) and abs(values[stop] - values[start]) <= relative * abs(
            values[start]
        ):
            stop += 1
        if stop - start > 1:
            basis = shapes[:, start:stop]
            x = basis[X::DOFS_PER_NODE]
            y = basis[Y::DOFS_PER_NODE]
            # Hermitian form of the orbit sense summed over nodes: h(v) = v^H H v.
            sense_form = 1j * (x.conj().T @ y - y.conj().T @ x)
            gram = basis.conj().T @ basis
            _, combination = la.eigh(sense_form, gram)
            shapes[:, start:stop] = basis @ combination
        start = stop
    return values, shapes


def _normalise(shapes_full: np.ndarray) -> np.ndarray:
    translations = np.concatenate(
        [shapes_full[X::DOFS_PER_NODE], shapes_full[Y::DOFS_PER_NODE]]
    )
    index = np.argmax(np.abs(translations), axis=0)
    peak = translations[index, np.arange(shapes_full.shape[1])]
    peak[peak == 0] = 1.0
    return shapes_full / peak


def rigid_body_tolerance(values: np.ndarray) -> float:
    """Eigenvalues below this magnitude (1/s) are rigid-body modes, not vibrations.

    A free-free rotor's rigid-body roots form Jordan blocks; round-off of size eps*|A|
    (|A| ~ the largest root squared) splits them into roots of about sqrt(eps) times the
    largest root, so the threshold scales with the largest root: 1e-7 of it (measured:
    about 1.5e-8 on the pump model) plus 1e-3 1/s.
    """
    return 1e-3 + 1e-7 * float(np.max(np.abs(values), initial=0.0))


def oscillating_modes(values: np.ndarray, shapes: np.ndarray):
    """The oscillating, non-rigid roots (Im > 0) and their shapes, sorted by damped
    frequency, and the real parts of the non-oscillating, non-rigid roots (real, or split
    by the gyroscopic coupling by less than :data:`OVERDAMPED_RATIO` of their real part);
    the one selection every analysis uses."""
    tolerance = rigid_body_tolerance(values)
    flexible = np.abs(values) > tolerance
    non_oscillating = np.abs(values.imag) <= np.maximum(tolerance,
                                                        OVERDAMPED_RATIO * np.abs(values.real))
    keep = (values.imag > 0) & ~non_oscillating & flexible
    real_roots = values[non_oscillating & flexible].real
    values, shapes = values[keep], shapes[:, keep]
    order = np.argsort(values.imag, kind="stable")
    return values[order], shapes[:, order], real_roots


def modes_from_eigen(
    system: LinearSystem, speed_rad_s: float, values: np.ndarray, shapes: np.ndarray,
    n_modes: int, advice: str | None = None,
) -> ModalResult:
    """Select the ``n_modes`` lowest oscillating, non-rigid modes and label their whirl."""
    values, shapes, real_roots = oscillating_modes(values, shapes)
    full = system.expand(shapes)
    values, full = _circularise_degenerate(values, full)
    order = np.argsort(values.imag, kind="stable")[:n_modes]
    values, full = values[order], _normalise(full[:, order])
    return ModalResult(
        speed_rad_s=float(speed_rad_s),
        eigenvalues=values,
        mode_shapes=full,
        whirl=whirl_direction(full),
        nodes_z=system.nodes_z,
        real_roots=np.sort(real_roots),
        advice=bearing_advice(system.model) if advice is None else advice,
    )


def _check_n_modes(n_modes) -> int:
    if isinstance(n_modes, bool) or not isinstance(n_modes, int | np.integer) or n_modes < 1:
        raise AnalysisError(f"n_modes must be a whole number >= 1, got {n_modes!r}")
    return int(n_modes)


def system_of(model_or_system) -> LinearSystem:
    """Accept a model or an already assembled system."""
    if isinstance(model_or_system, LinearSystem):
        return model_or_system
    if isinstance(model_or_system, RotorModel):
        return assemble(model_or_system)
    raise AnalysisError(
        f"expected a RotorModel or LinearSystem, got {type(model_or_system).__name__}"
    )


@guard_numerics("modal analysis")
def modal(
    model: RotorModel | LinearSystem,
    speed_rad_s: float,
    n_modes: int = 12,
    solver: EigenSolver | None = None,
) -> ModalResult:
    """Natural and damped frequencies, damping, whirl and mode shapes at one speed.

    Parameters
    ----------
    model
        A rotor model (assembled here) or an assembled :class:`LinearSystem`.
    speed_rad_s
        Rotor speed (rad/s).
    n_modes
        Number of oscillating modes to return, lowest damped frequency first; rigid-body
        (zero-frequency) modes are left out.
    solver
        Eigen-solver choice (default :class:`EigenSolver()`: automatic).
    """
    n_modes = _check_n_modes(n_modes)
    system = system_of(model)
    return StateSpace(system, solver or EigenSolver()).modes(float(speed_rad_s), n_modes)
