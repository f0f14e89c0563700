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
    auto = campbell(model, speeds, n_modes=6)
    dense = campbell(model, speeds, n_modes=6, solver=EigenSolver(method="dense"))
    np.testing.assert_allclose(auto.eigenvalues.imag, dense.eigenvalues.imag, rtol=1e-10)
    assert auto.whirl == dense.whirl
    assert len(auto.critical_speeds) == len(dense.critical_speeds) > 0
    for a, b in zip(auto.critical_speeds, dense.critical_speeds, strict=True):
        assert a.speed_rad_s == pytest.approx(b.speed_rad_s, rel=1e-9)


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
