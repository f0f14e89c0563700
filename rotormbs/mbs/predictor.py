r"""Newton's start of a step for rotors with blade rows: the blades turned with the rotor.

Generalised-alpha (Arnold and Brüls, "Convergence of the generalized-alpha scheme for
constrained mechanical systems", Multibody System Dynamics 18, 2007, Algorithm 1) starts
Newton's iteration of a step with the new accelerations :math:`\dot v_{n+1} = 0`, so that
the positions start at

.. math:: q^{(0)} = q_n + h v_n + h^2 \left[(\tfrac12 - \beta) a_n + \beta a^{(0)}\right],
          \qquad a^{(0)} = \frac{\alpha_f \dot v_n - \alpha_m a_n}{1 - \alpha_m},

and every iteration moves them by :math:`\Delta q`, the velocities by :math:`\gamma'
\Delta q` and the accelerations by :math:`\beta' \Delta q`, :math:`\gamma' = \gamma / (h
\beta)`, :math:`\beta' = (1 - \alpha_m) / (h^2 \beta (1 - \alpha_f))`. A blade node at
radius r accelerates by :math:`\Omega^2 r` towards the axis, so :math:`q^{(0)}` misses the
circle by about :math:`h^2 \beta (1 - a^{(0)}/\dot v_n)\, \Omega^2 r`, a fraction
:math:`0.25 (\Omega h)^2` of the radius with spectral radius 0.9: at the pump's 36,000 rpm
and 40 us steps (:math:`\Omega h` = 0.151 rad) that is half a millimetre at
the tips, beside elements of a few millimetres, while the blade nodes' rotation
coordinates (body-fixed angular velocities, constant in a steady spin) start right. The
blades start the step strained by that mismatch, the Jacobian taken there is not the one
at the solution, and Newton on that Jacobian contracts the residual only by 0.03-0.08 per
iteration (about :math:`2 (\Omega h)^2`: 0.003 at 9,000 rpm, 0.013 at 18,000 rpm or half
the step), so from that start the pump takes 5.2 iterations per step with a Jacobian every
step and 7 to 9 with one kept over steps.

:class:`BladePredictor` starts the blade nodes where the rotor's rigid turn puts them: each
row's nodes turned about the row's centre c (the mean of its root nodes, which for two or
more equally spaced groups is the turbo's axis there) by the angle the solver's own start
turns the roots about c (so that the blades turn as far as the solver starts the nodes'
rotations and the turbo's), the centre moved as the solver's start moves it; the axial
displacement keeps the solver's start. It is one more Newton-like move
:math:`D = q_{rigid} - q^{(0)}` of those coordinates, with the velocities moved by
:math:`\gamma' D` and the accelerations set to :math:`\beta' D`, so the step's equations
and their solution are those of the plain start: only the start of the iteration moves
(the solution is the same to Newton's tolerance). Measured on the pump at a constant 36,000
rpm (balanced, 100 steps of 40 us, modified Newton with a Jacobian every step, relative
tolerance 1e-8): 3.14 iterations per step against 5.12, the residual at the start ten
times smaller, the second iteration on the same Jacobian contracting by 6e-4 to 1e-3; the
balanced rotor's orbit 1e-15 m either way (``docs/notes/runup_time_split.md``).

Exudyn calls the predictor through its solver's ``ComputeNewtonUpdate`` user function
(Exudyn 1.13: ``MainSolverImplicitSecondOrder.SetUserFunctionComputeNewtonUpdate``),
which replaces the solver's own update: the user function clears itself, calls the
solver's update and sets itself again. For Lie-group nodes the update keeps each
iteration's position increment inside the solver, so the blade nodes' start is moved
through their start velocities (by :math:`D/h`, which moves :math:`q^{(0)}` by D) before
the solver's start update, and their velocities and accelerations are set after it.
"""

from __future__ import annotations

import numpy as np

__all__ = ["BladePredictor", "solve_dynamic"]


class BladePredictor:
    """The blade rows' start of every Newton iteration of a step (module docstring).

    Parameters
    ----------
    mbs
        The assembled Exudyn ``MainSystem``.
    rows
        Per blade row, the (root node, tip node) of every group's beam, whose nodes are
        numbered consecutively from root to tip
        (:func:`~rotormbs.mbs.blades.add_blade_row`).
    """

    def __init__(self, mbs, rows):
        import exudyn as exu

        self.mbs = mbs
        reference = np.asarray(mbs.systemData.GetODE2Coordinates(
            configuration=exu.ConfigurationType.Reference))
        self._rows = []
        for groups in rows:
            roots = np.array([mbs.GetNodeODE2Index(root) for root, _ in groups])
            nodes = np.array([mbs.GetNodeODE2Index(node) for root, tip in groups
                              for node in range(root, tip + 1)])
            self._rows.append((roots, nodes, len(groups) >= 2))
        self._reference = reference
        self._current = exu.ConfigurationType.Current
        self._solver = None
        self._settings = None

    def solve(self, settings) -> None:
        """Integrate with ``settings`` (``exudyn.SimulationSettings``, generalised-alpha),
        the solver kept in ``mbs.sys['dynamicSolver']`` as Exudyn's ``SolveDynamic`` keeps
        it; a run that stops before the end time raises ``ValueError`` with the solver's
        reason, as ``SolveDynamic`` does."""
        import exudyn as exu
        from exudyn.solver import SolverErrorMessage

        solver = exu.MainSolverImplicitSecondOrder()
        self.mbs.sys["dynamicSolver"] = solver
        self.mbs.sys["simulationSettings"] = settings
        self._solver, self._settings = solver, settings
        solver.SetUserFunctionComputeNewtonUpdate(self.mbs, self._update)
        if not solver.SolveSystem(self.mbs, settings):
            reason = SolverErrorMessage(solver, self.mbs, isStatic=False).strip()
            raise ValueError(reason or "the solver stopped before the end time")

    def _solver_update(self, initial: bool) -> None:
        solver = self._solver
        solver.SetUserFunctionComputeNewtonUpdate(self.mbs, None)
        try:
            solver.ComputeNewtonUpdate(self.mbs, self._settings, initial)
        finally:
            solver.SetUserFunctionComputeNewtonUpdate(self.mbs, self._update)

    def _update(self, solver, mbs, settings, initial: bool) -> None:
        if not initial:
            self._solver_update(False)
            return
        current = self._current
        data = mbs.systemData
        h = solver.it.currentStepSize
        alpha_f, alpha_m = solver.alphaF, solver.alphaM
        beta, gamma = solver.newmarkBeta, solver.newmarkGamma
        q = np.asarray(data.GetODE2Coordinates(current))
        v = np.asarray(data.GetODE2Coordinates_t(current))
        vdot = np.asarray(data.GetODE2Coordinates_tt(current))
        algorithmic = np.asarray(solver.GetAAlgorithmic())
        start = q + h * v + h * h * ((0.5 - beta) * algorithmic + beta * (
            alpha_f * vdot - alpha_m * algorithmic) / (1.0 - alpha_m))
        move = np.zeros_like(q)
        for roots, nodes, centred in self._rows:
            move[nodes], move[nodes + 1] = self._turned(q, start, roots, nodes, centred)
        data.SetODE2Coordinates_t(v + move / h, current)
        self._solver_update(True)
        gamma_prime = gamma / (h * beta)
        beta_prime = (1.0 - alpha_m) / (h * h * beta * (1.0 - alpha_f))
        v_start = np.asarray(data.GetODE2Coordinates_t(current))
        data.SetODE2Coordinates_t(v_start + (gamma_prime - 1.0 / h) * move, current)
        data.SetODE2Coordinates_tt(beta_prime * move, current)

    def _turned(self, q, start, roots, nodes, centred):
        """The move of one row's nodes (x, y ODE2 indices ``nodes``, ``nodes + 1``) from
        the solver's start to the rigidly turned one."""
        ref = self._reference
        x, y = ref[nodes] + q[nodes], ref[nodes + 1] + q[nodes + 1]
        rx, ry = ref[roots] + q[roots], ref[roots + 1] + q[roots + 1]
        sx, sy = ref[roots] + start[roots], ref[roots + 1] + start[roots + 1]
        if centred:
            cx, cy, scx, scy = rx.mean(), ry.mean(), sx.mean(), sy.mean()
        else:  # one group: turn about the axis of the model
            cx = cy = scx = scy = 0.0
        dx, dy, ex, ey = rx - cx, ry - cy, sx - scx, sy - scy
        angle = float(np.mean(np.arctan2(dx * ey - dy * ex, dx * ex + dy * ey)))
        c, s = np.cos(angle), np.sin(angle)
        px, py = x - cx, y - cy
        new_x = scx + c * px - s * py
        new_y = scy + s * px + c * py
        return (new_x - ref[nodes] - start[nodes], new_y - ref[nodes + 1] - start[nodes + 1])


def solve_dynamic(rotor, settings, turned_blades: bool = True) -> None:
    """Integrate the assembled multibody ``rotor``
    (:class:`~rotormbs.mbs.system.MultibodyRotor`) with ``settings``: blade rows on
    Lie-group nodes start each step's Newton iteration at their rigid turn
    (:class:`BladePredictor`) unless ``turned_blades`` is False, every other rotor as
    Exudyn's ``SolveDynamic`` starts it.
    A run that stops before the end time raises (``ValueError``, the solver's reason)."""
    if turned_blades and rotor.blade_rows_nodes and rotor.has_lie_group_nodes:
        BladePredictor(rotor.mbs, rotor.blade_rows_nodes).solve(settings)
    else:
        rotor.mbs.SolveDynamic(settings)
