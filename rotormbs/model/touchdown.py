r"""Touchdown (catcher, auxiliary) bearings: the contact that catches a rotor whose magnetic
bearings have failed.

A touchdown bearing is a ball bearing whose inner race surrounds the journal with a
radial clearance c smaller than the magnetic bearings' air gap; in normal operation the
contact is open and the linear model ignores it. The data here are the contact law's and
the race's; the physics is in :mod:`rotormbs.mbs.touchdown`.

Contact law (penetration :math:`\delta = |\mathbf r_j - \mathbf r_r| - c`, journal centre
relative to race centre): normal force :math:`F_n = k\,\delta^{n}(1 + \chi\dot\delta)` for
:math:`\delta > 0` (Hunt & Crossley, "Coefficient of restitution interpreted as damping in
vibroimpact", J. Appl. Mech. 42 (1975) 440-445), zero otherwise and never pulling;
Coulomb friction :math:`F_t = -\mu \tanh(v_s / v_\varepsilon) F_n` on the slip velocity
:math:`v_s` of the journal's surface against the race's, regularised over
:math:`v_\varepsilon`.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import ModelError
from .validators import _non_negative, _number, _positive


@dataclass(frozen=True)
class TouchdownBearing:
    """A touchdown bearing: contact law, inner race and housing.

    Parameters
    ----------
    position
        Axial coordinate (m) of the journal on its body.
    radial_clearance
        Radial clearance c between journal and inner race at rest (m).
    journal_radius
        Radius of the journal surface that touches the race (m); the race's inner radius
        is ``journal_radius + radial_clearance``.
    contact_stiffness
        k of the Hertzian law :math:`F = k\\delta^n` (N/m^n).
    contact_exponent
        n: 1.5 for a point (ball) contact, about 10/9 for a line (roller) contact;
        between 1 and 3.
    contact_damping
        Hunt-Crossley factor :math:`\\chi` (s/m): the damping force
        :math:`k\\chi\\delta^n\\dot\\delta` vanishes at zero penetration.
    friction_coefficient
        Coulomb friction coefficient :math:`\\mu` between journal and race.
    friction_velocity
        Regularisation velocity :math:`v_\\varepsilon` (m/s) of the friction law
        :math:`\\mu\\tanh(v_s/v_\\varepsilon)`.
    race_mass, race_polar_inertia
        Mass (kg) and polar moment of inertia (kg m^2) of the inner race with what spins
        with it (balls and cage counted at their share).
    race_drag
        Viscous drag torque coefficient of the race (N m s/rad): the bearing's own
        friction, which the race spins up against.
    housing_stiffness, housing_damping
        Radial support of the race in the housing (N/m, N s/m), alike in x and y.
    body
        ``"shaft"`` or the turbo's name.
    name
        Label.
    """

    position: float
    radial_clearance: float
    journal_radius: float
    contact_stiffness: float
    contact_exponent: float
    contact_damping: float
    friction_coefficient: float
    friction_velocity: float
    race_mass: float
    race_polar_inertia: float
    race_drag: float
    housing_stiffness: float
    housing_damping: float
    body: str = "shaft"
    name: str = ""

    def __post_init__(self):
        _number("position", self.position, "m")
        _positive("radial_clearance", self.radial_clearance, "m")
        _positive("journal_radius", self.journal_radius, "m")
        _positive("contact_stiffness", self.contact_stiffness, "N/m^n")
        exponent = _number("contact_exponent", self.contact_exponent)
        if not 1.0 <= exponent <= 3.0:
            raise ModelError(f"contact_exponent must be between 1 and 3 (1.5 point contact, "
                             f"10/9 line contact), got {exponent:g}")
        _non_negative("contact_damping", self.contact_damping, "s/m")
        _non_negative("friction_coefficient", self.friction_coefficient)
        _positive("friction_velocity", self.friction_velocity, "m/s")
        _positive("race_mass", self.race_mass, "kg")
        _positive("race_polar_inertia", self.race_polar_inertia, "kg m^2")
        _non_negative("race_drag", self.race_drag, "N m s/rad")
        _positive("housing_stiffness", self.housing_stiffness, "N/m")
        _non_negative("housing_damping", self.housing_damping, "N s/m")
        if self.radial_clearance >= self.journal_radius:
            raise ModelError(f"radial_clearance {self.radial_clearance:g} m must be smaller "
                             f"than journal_radius {self.journal_radius:g} m")

    @property
    def race_radius(self) -> float:
        """Inner radius of the race (m)."""
        return self.journal_radius + self.radial_clearance

    def static_penetration(self, load: float) -> float:
        """Penetration (m) under a steady radial ``load`` (N): :math:`(F/k)^{1/n}`."""
        return (load / self.contact_stiffness) ** (1.0 / self.contact_exponent)


def check_gravity(value) -> tuple[float, float, float]:
    """Gravity as a vector of three finite numbers (m/s^2) in the model axes."""
    if isinstance(value, str) or not hasattr(value, "__len__") or len(value) != 3:
        raise ModelError(f"gravity must be a vector of three numbers [gx, gy, gz] (in m/s^2),"
                         f" got {value!r}")
    return tuple(_number(f"gravity[{k}]", v, "m/s^2") for k, v in enumerate(value))
