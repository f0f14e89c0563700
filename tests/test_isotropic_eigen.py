"""The half-size real symmetric eigenproblem of undamped isotropic rotors
(:mod:`rotormbs.linear.isotropic`) against the general state-space path (LAPACK ``geev`` of
the 2n states), which shares nothing with it past the assembled matrices."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

import rotormbs
from rotormbs.linear.assembly import assemble
from rotormbs.linear.campbell import campbell
from rotormbs.linear.isotropic import isotropic_form
from rotormbs.linear.modal import EigenSolver, StateSpace, modes_from_eigen
from rotormbs.model import Bearing, Disk, Material, RotorModel, ShaftSection

MODELS = Path(__file__).resolve().parent.parent / "models"


def shaft(elements: int, kyy: float = 1e7) -> RotorModel:
    """bench_eigen_crossover's uniform shaft: 2 m, 50 mm steel, a 20 kg disk with a
    strong gyroscopic effect (Ip = 2 Id) at mid-span, bearings 1e7 N/m."""
    steel = Material(name="steel", E=211e9, G=81.2e9, rho=7810.0)
    section = ShaftSection(length=2.0, outer_diameter=0.05, material=steel, elements=elements)
    return RotorModel(
        name="shaft", shaft=(section,), disks=(Disk(position=1.0, mass=20.0, Ip=0.2, Id=0.1),),
        bearings=(Bearing(position=0.0, kxx=1e7, kyy=kyy),
                  Bearing(position=2.0, kxx=1e7, kyy=kyy)))


def mac(a, b) -> float:
    return abs(np.vdot(a, b)) ** 2 / (np.vdot(a, a).real * np.vdot(b, b).real)


def assert_same_campbell(model, speeds, general, rtol, critical_rtol) -> None:
    """The automatic Campbell of 6 modes (the isotropic form) and the one on the
    ``general`` solver: the same tracks to ``rtol``, the same whirl, the same critical
    speeds to ``critical_rtol``."""
    auto = campbell(model, speeds, n_modes=6)
    reference = campbell(model, speeds, n_modes=6, solver=general)
    np.testing.assert_allclose(auto.eigenvalues.imag, reference.eigenvalues.imag, rtol=rtol)
    assert auto.whirl == reference.whirl
    assert len(auto.critical_speeds) == len(reference.critical_speeds) > 0
    for a, b in zip(auto.critical_speeds, reference.critical_speeds, strict=True):
        assert a.speed_rad_s == pytest.approx(b.speed_rad_s, rel=critical_rtol)


@pytest.mark.parametrize("model", [shaft(6), shaft(25),
                                   rotormbs.load_model(MODELS / "friswell_5_9_1.toml")],
                         ids=["6 elements", "25 elements", "Friswell 5.9.1"])
def test_isotropic_modes_equal_the_general_state_space_modes(model):
    """At rest (where forward and backward coincide) and at 300 and 1000 rad/s, the ten
    lowest modes: frequencies within 1e-10 relative of ``geev``'s (measured 1e-13 to 1.2e-11),
    mode shapes with MAC 1 - 1e-9, the same whirl labels."""
    system = assemble(model)
    form = isotropic_form(system)
    assert form is not None
    general = StateSpace(system, EigenSolver(method="dense"))
    for speed in (0.0, 300.0, 1000.0):
        ref = modes_from_eigen(system, speed, *general.eigen(speed, 10), 10)
        new = modes_from_eigen(system, speed, *form.eigen(speed, 10), 10)
        np.testing.assert_allclose(new.eigenvalues.imag, ref.eigenvalues.imag, rtol=1e-10)
        assert np.all(new.eigenvalues.real == 0.0)
        pairs = zip(new.mode_shapes.T, ref.mode_shapes.T, strict=True)
        assert min(mac(a, b) for a, b in pairs) > 1 - 1e-9
        assert new.whirl == ref.whirl


def test_campbell_takes_the_isotropic_form_and_agrees_with_the_dense_path():
    """The Campbell diagram with the automatic solver (which takes the isotropic form here)
    and with the general dense path forced: the same tracks to 1e-10 and the same whirl,
    and the same critical speeds."""
    model = shaft(12)
    speeds = np.linspace(0.0, 420.0, 15)
    space = StateSpace(assemble(model))
    space.eigen(100.0, 8)
    assert space._isotropic is not None
    assert_same_campbell(model, speeds, EigenSolver(method="dense"), 1e-10, 1e-9)


def test_rotors_that_are_not_undamped_and_isotropic_go_the_general_way():
    """Anisotropic bearings, bearing damping, magnetic bearings (filter states): no
    isotropic form."""
    assert isotropic_form(assemble(shaft(6, kyy=2e7))) is None
    damped = shaft(6)
    damped = dataclasses.replace(damped, bearings=tuple(
        dataclasses.replace(b, cxx=100.0, cyy=100.0) for b in damped.bearings))
    assert isotropic_form(assemble(damped)) is None
    assert isotropic_form(assemble(rotormbs.load_model(MODELS / "friswell_runup.toml"))) is None
    assert isotropic_form(assemble(rotormbs.load_model(MODELS / "amb_rotor.toml"))) is None


def exact_frequency(form, speed, shape, guess) -> float:
    """The root nearest ``guess`` of q^T (K_c + w Omega G_c - w^2 M_c) q = 0 with every
    product exact (rational arithmetic on the floats themselves, the root to 50 digits):
    the Rayleigh quotient of the quadratic problem, exact to second order in the shape's
    error, so an independent measure of a solver's eigenvalue."""
    from decimal import Decimal, getcontext
    from fractions import Fraction

    import scipy.sparse as sp

    getcontext().prec = 50
    q = [Fraction(float(v)) for v in shape]

    def form_of(matrix) -> Fraction:
        m = sp.coo_matrix(matrix)
        return sum((Fraction(float(v)) * q[i] * q[j]
                    for i, j, v in zip(m.row, m.col, m.data, strict=True)), Fraction(0))

    a, b, c = form_of(form.mass), form_of(form.gyroscopic) * Fraction(speed), \
        form_of(form.stiffness)
    a, b, c = (Decimal(x.numerator) / Decimal(x.denominator) for x in (a, b, c))
    root = (b * b + 4 * a * c).sqrt()
    return float(min(((b + root) / (2 * a), (b - root) / (2 * a)),
                     key=lambda w: abs(w - Decimal(guess))))


@pytest.mark.parametrize("elements", [25, 50], ids=["25 elements (dense R)",
                                                   "50 elements (Lanczos)"])
def test_isotropic_frequencies_equal_the_exact_rayleigh_quotients_of_their_shapes(elements):
    """Both ways to the isotropic modes (the dense R up to DENSE_DOF, shift-invert Lanczos
    above) give the 10 lowest signed frequencies within 1e-10 of the exact Rayleigh quotient
    of their own shapes (measured 3e-13 to 2.3e-12) at rest and at 4000 rpm; the general
    sparse shift-invert of the 2n states is off by up to 2.3e-9 on these shafts, so the
    isotropic form is the more accurate path, not an approximation."""
    form = isotropic_form(assemble(shaft(elements)))
    assert form.uses_lanczos(10) == (elements == 50)
    for speed in (0.0, 418.9):
        omega, shapes = form.signed_modes(speed, 10)
        order = np.argsort(np.abs(omega))[:10]
        assert len(order) == 10
        for j in order:
            exact = exact_frequency(form, speed, shapes[:, j], omega[j])
            assert omega[j] == pytest.approx(exact, rel=1e-10)


@pytest.mark.parametrize("stiffening", [0.0, 1e-6], ids=["plain", "speed-squared stiffening"])
def test_lanczos_and_dense_isotropic_modes_agree(stiffening):
    """The 50-element shaft through the Lanczos path and through the dense R (forced): the
    same 10 signed frequencies to 1e-10 and shapes with MAC 1 - 1e-9, at rest (forward and
    backward equal) and at speed; also with a stiffness growing with the speed squared
    (K_c + Omega^2 1e-6 K_c put into the form; measured 5.6e-12..1.3e-11), where both
    refactorise at every speed."""
    form = isotropic_form(assemble(shaft(50)))
    form.centrifugal = stiffening * form.stiffness
    for speed in (0.0, 300.0, 1000.0):
        lanczos = form._lanczos(speed, 10)
        dense = form._dense(speed, 10)
        pick = [np.argsort(np.abs(w))[:10] for w in (lanczos[0], dense[0])]
        w_l, w_d = lanczos[0][pick[0]], dense[0][pick[1]]
        order_l, order_d = np.argsort(w_l), np.argsort(w_d)
        np.testing.assert_allclose(w_l[order_l], w_d[order_d], rtol=1e-10)
        for a, b in zip(lanczos[1][:, pick[0][order_l]].T, dense[1][:, pick[1][order_d]].T,
                        strict=True):
            assert mac(a, b) > 1 - 1e-9


@pytest.mark.parametrize("elements", [6, 50], ids=["6 elements", "50 elements"])
def test_modal_through_the_isotropic_form_labels_as_the_general_path(elements):
    """``modal`` (the isotropic form's modes, whirl read from the frequency's sign) against
    the general path forced (``geev`` at 6 elements, the sparse shift-invert at 50; whirl
    from the node orbits, degenerate pairs circularised): the same frequencies (1e-10
    dense, 1e-8 sparse: that path's own error), MAC 1 - 1e-8 on the normalised shapes,
    the same whirl labels and order, at rest and at speed."""
    system = assemble(shaft(elements))
    general = EigenSolver(method="dense" if elements == 6 else "sparse")
    for speed in (0.0, 300.0, 1000.0):
        new = rotormbs.modal(system, speed, n_modes=8)
        ref = rotormbs.modal(system, speed, n_modes=8, solver=general)
        np.testing.assert_allclose(new.eigenvalues.imag, ref.eigenvalues.imag,
                                   rtol=1e-10 if elements == 6 else 1e-8)
        assert new.whirl == ref.whirl
        assert len(new.real_roots) == len(ref.real_roots) == 0
        for a, b in zip(new.mode_shapes.T, ref.mode_shapes.T, strict=True):
            assert mac(a, b) > 1 - 1e-8


def test_campbell_above_the_dense_size_takes_the_lanczos_path():
    """A 100-element shaft (404 DOF, where the general solver would go sparse): the
    automatic Campbell (isotropic, Lanczos) and the general sparse path: tracks within
    1e-8 (the general sparse path's own error), the same whirl and critical speeds."""
    model = shaft(100)
    speeds = np.linspace(0.0, 420.0, 12)
    space = StateSpace(assemble(model))
    assert space.isotropic is not None and space.isotropic.uses_lanczos(10)
    assert_same_campbell(model, speeds, EigenSolver(method="sparse"), 1e-8, 1e-8)


def test_a_speed_where_the_stiffness_is_not_positive_definite_goes_the_general_way():
    """Where K_c + Omega^2 K_centrifugal has no Cholesky factor (spin softening beyond the
    stiffness; here a softening put into the isotropic form only), that speed's modes come
    from the general path: the same as the general dense path there, and the isotropic
    form's own modes at rest."""
    system = assemble(shaft(6))
    space = StateSpace(system)
    form = space.isotropic
    form.centrifugal = -2e-3 * form.stiffness  # indefinite above 22 rad/s
    at_rest = space.modes(0.0, 6)
    fast = space.modes(100.0, 6)
    ref = rotormbs.modal(system, 100.0, n_modes=6, solver=EigenSolver(method="dense"))
    np.testing.assert_allclose(fast.eigenvalues, ref.eigenvalues, rtol=1e-12)
    assert fast.whirl == ref.whirl
    np.testing.assert_allclose(at_rest.eigenvalues.imag,
                               np.sort(np.abs(form.signed_modes(0.0, 6)[0]))[:6], rtol=1e-12)
