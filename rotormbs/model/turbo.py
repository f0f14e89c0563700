"""The turbo of a turbomolecular pump: a second beam body, its bolted joints to the shaft
and its blade rows."""

from __future__ import annotations

import math
from dataclasses import dataclass

from ..errors import ModelError
from .items import Disk, Material, ShaftSection
from .validators import _non_negative, _number, _positive, _whole


@dataclass(frozen=True)
class TurboBody:
    """Second beam body coaxial with the shaft (the bladed turbo of a turbomolecular pump).

    It has nodes of its own and touches the shaft only through :class:`BoltedJoint` items.

    Parameters
    ----------
    start
        Axial coordinate (m, in the shaft's z) where the first section begins.
    sections
        Consecutive sections from ``start``.
    disks
        Rigid disks on the turbo (positions in the shaft's z, m).
    name
        Label used for the body in positions (``turbo@POS``) and energy shares.
    """

    start: float
    sections: tuple[ShaftSection, ...]
    disks: tuple[Disk, ...] = ()
    name: str = "turbo"

    def __post_init__(self):
        _number("start", self.start, "m")
        if not self.sections:
            raise ModelError("at least one [[turbo.section]] is expected, got none")
        if (not isinstance(self.name, str) or not self.name or self.name == "shaft"
                or "@" in self.name or ":" in self.name):
            raise ModelError(f"name must be a non-empty label other than 'shaft', without "
                             f"'@' or ':', got {self.name!r}")
        for number, disk in enumerate(self.disks, start=1):
            self.check_on_body(f"turbo disk {number}", disk.position)

    @property
    def length(self) -> float:
        """Axial length of the body (m)."""
        return math.fsum(section.length for section in self.sections)

    @property
    def end(self) -> float:
        """Axial coordinate of the body's far end (m)."""
        return self.start + self.length

    def check_on_body(self, item: str, position: float) -> None:
        """Raise a ModelError if ``position`` (m) is not within the body."""
        tolerance = 1e-12 * max(self.length, 1.0)
        if not self.start - tolerance <= position <= self.end + tolerance:
            raise ModelError(
                f"{item}: position {position:g} m is off the turbo "
                f"({self.start:g} to {self.end:g} m)"
            )

    def outer_radius_at(self, position: float) -> float:
        """Largest outer radius (m) of the sections that touch ``position`` (m)."""
        radius, z = 0.0, self.start
        tolerance = 1e-12 * max(self.length, 1.0)
        for section in self.sections:
            if z - tolerance <= position <= z + section.length + tolerance:
                radius = max(radius, section.outer_diameter / 2.0)
            z += section.length
        return radius


JOINT_TYPES = ("bolted",)


@dataclass(frozen=True)
class BoltedJoint:
    """Bolted shaft-turbo joint as distributed contact springs (seed 001, eq. 2-3).

    The contact annulus lies in the plane normal to the shaft axis at ``turbo_position``;
    the shaft node at ``shaft_position`` is carried to that plane as a rigid cross-section
    (see :func:`rotormbs.linear.assembly.assemble`). Stiffness:
    :func:`rotormbs.linear.joint.joint_stiffness_matrix`.

    Parameters
    ----------
    shaft_position, turbo_position
        Axial coordinates (m, shaft z) of the joined shaft and turbo nodes.
    k_f, k_q
        Normal and tangential contact stiffness per unit area (N/m^3).
    inner_radius, outer_radius
        Radii of the contact annulus (m), ``0 <= inner < outer``.
    type
        ``"bolted"``.
    name
        Optional label.
    """

    shaft_position: float
    turbo_position: float
    k_f: float
    k_q: float
    inner_radius: float
    outer_radius: float
    type: str = "bolted"
    name: str = ""

    def __post_init__(self):
        if self.type not in JOINT_TYPES:
            raise ModelError(f"type must be one of {', '.join(JOINT_TYPES)}, got {self.type!r}")
        _number("shaft_position", self.shaft_position, "m")
        _number("turbo_position", self.turbo_position, "m")
        _positive("k_f", self.k_f, "N/m^3")
        _positive("k_q", self.k_q, "N/m^3")
        _non_negative("inner_radius", self.inner_radius, "m")
        _positive("outer_radius", self.outer_radius, "m")
        if self.outer_radius <= self.inner_radius:
            raise ModelError(
                f"outer_radius {self.outer_radius:g} m must exceed "
                f"inner_radius {self.inner_radius:g} m"
            )


@dataclass(frozen=True)
class BladeRow:
    """A row of equal, equally spaced radial blades at one turbo station (seed 001, 3.2).

    Each blade is a plane Euler-Bernoulli beam bending out of the plane of rotation
    (flap, along the shaft axis) with centrifugal stiffening
    (:mod:`rotormbs.linear.blade`); its root follows the tilt of the turbo node.

    Parameters
    ----------
    position
        Axial coordinate of the row on the turbo (m, shaft z).
    blades
        Number of blades, >= 3 (the multi-blade transformation needs three or more).
    root_radius
        Radius of the blade roots from the spin axis (m).
    length
        Radial blade length (m).
    area, second_moment
        Cross-section area (m^2) and second moment of area for flap bending (m^4); from
        ``width`` w and ``thickness`` t in the model file as A = w t, I = w t^3 / 12.
    material
        Blade material.
    groups
        Number of circumferential groups (the seed uses eight), >= 3 and a divisor of
        ``blades``; ``None``: every blade its own group.
    elements
        Beam elements per blade (the seed uses three).
    first_angle_deg
        Angle of the first blade from +x towards +y (deg).
    name
        Label; default ``"blade row N"``.
    casing_radius
        Inner radius of the casing (stator) around the row (m), beyond the blade tips;
        ``None`` if not given. The tip clearance of a rotor drop is measured against it.
    """

    position: float
    blades: int
    root_radius: float
    length: float
    area: float
    second_moment: float
    material: Material
    groups: int | None = None
    elements: int = 3
    first_angle_deg: float = 0.0
    name: str = ""
    casing_radius: float | None = None

    def __post_init__(self):
        _number("position", self.position, "m")
        _whole("blades", self.blades, 3)
        _positive("root_radius", self.root_radius, "m")
        _positive("length", self.length, "m")
        _positive("area", self.area, "m^2")
        _positive("second_moment", self.second_moment, "m^4")
        _whole("elements", self.elements, 1)
        _number("first_angle_deg", self.first_angle_deg, "deg")
        if self.groups is not None:
            _whole("groups", self.groups, 3)
            if self.blades % self.groups:
                raise ModelError(
                    f"groups {self.groups} must divide blades {self.blades}"
                )
        if self.casing_radius is not None:
            _positive("casing_radius", self.casing_radius, "m")
            if self.casing_radius <= self.tip_radius:
                raise ModelError(f"casing_radius {self.casing_radius:g} m must exceed the "
                                 f"blade tip radius {self.tip_radius:g} m")

    @property
    def tip_radius(self) -> float:
        """Radius of the blade tips (m)."""
        return self.root_radius + self.length

    @property
    def mass(self) -> float:
        """Mass of the whole row (kg)."""
        return self.blades * self.material.rho * self.area * self.length
