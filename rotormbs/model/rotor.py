"""Rotor model: frozen, self-checking dataclasses and the TOML loader.

A model file describes one rotor in SI units (format: ``docs/model-format.md``).
:func:`load_model` turns it into a :class:`RotorModel`; every problem is reported as a
:class:`~rotormbs.errors.ModelError` naming the file, the item and the field. Variants are
made with :func:`dataclasses.replace`; nothing mutates a model once it is built.
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field, replace
from pathlib import Path

from ..errors import ModelError

MU_0 = 4e-7 * math.pi  # vacuum permeability (H/m)


# --------------------------------------------------------------------------- checks
def _number(name: str, value, unit: str = "") -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise ModelError(f"{name} must be a number{_in(unit)}, got {value!r}")
    if not math.isfinite(value):
        raise ModelError(f"{name} must be finite, got {value!r}")
    return float(value)


def _in(unit: str) -> str:
    return f" (in {unit})" if unit else ""


def _positive(name: str, value, unit: str = "") -> float:
    value = _number(name, value, unit)
    if value <= 0.0:
        raise ModelError(f"{name} must be positive, got {value:g}{_sp(unit)}")
    return value


def _non_negative(name: str, value, unit: str = "") -> float:
    value = _number(name, value, unit)
    if value < 0.0:
        raise ModelError(f"{name} must not be negative, got {value:g}{_sp(unit)}")
    return value


def _sp(unit: str) -> str:
    return f" {unit}" if unit else ""


@contextmanager
def _where(prefix: str) -> Iterator[None]:
    """Prefix any ModelError raised inside with ``prefix: `` (file, item)."""
    try:
        yield
    except ModelError as err:
        raise ModelError(f"{prefix}: {err}") from None


# --------------------------------------------------------------------------- items
@dataclass(frozen=True)
class Material:
    """Isotropic linear-elastic material.

    Parameters
    ----------
    name
        Name used by sections and disks to refer to it.
    E
        Young's modulus (Pa).
    G
        Shear modulus (Pa).
    rho
        Density (kg/m^3).
    """

    name: str
    E: float
    G: float
    rho: float

    def __post_init__(self):
        _positive("E", self.E, "Pa")
        _positive("G", self.G, "Pa")
        _positive("rho", self.rho, "kg/m^3")
        if not -1.0 < self.poisson_ratio < 0.5:
            raise ModelError(
                f"E {self.E:g} Pa and G {self.G:g} Pa give Poisson's ratio "
                f"{self.poisson_ratio:.4g}, expected between -1 and 0.5"
            )

    @property
    def poisson_ratio(self) -> float:
        """Poisson's ratio ``E / (2 G) - 1``."""
        return self.E / (2.0 * self.G) - 1.0

    @classmethod
    def from_any_two(cls, name: str, *, rho, E=None, G=None, nu=None) -> Material:
        """Build from exactly two of ``E`` (Pa), ``G`` (Pa) and ``nu``."""
        given = [key for key, value in (("E", E), ("G", G), ("nu", nu)) if value is not None]
        if len(given) != 2:
            raise ModelError(
                "exactly two of E, G, nu are expected, got "
                + (", ".join(given) if given else "none")
            )
        if nu is not None:
            nu = _number("nu", nu)
            if not -1.0 < nu < 0.5:
                raise ModelError(f"nu must be between -1 and 0.5, got {nu:g}")
        if E is None:
            E = 2.0 * _positive("G", G, "Pa") * (1.0 + nu)
        elif G is None:
            G = _positive("E", E, "Pa") / (2.0 * (1.0 + nu))
        return cls(name=name, E=E, G=G, rho=rho)


@dataclass(frozen=True)
class ShaftSection:
    """One cylindrical (or tubular) section of a beam body.

    Parameters
    ----------
    length
        Section length along the shaft axis (m).
    outer_diameter, inner_diameter
        Diameters (m); ``inner_diameter = 0`` is a solid section.
    material
        The section's material.
    elements
        Number of beam elements, or ``None`` for the mesher's choice.
    """

    length: float
    outer_diameter: float
    material: Material
    inner_diameter: float = 0.0
    elements: int | None = None

    def __post_init__(self):
        _positive("length", self.length, "m")
        _positive("outer_diameter", self.outer_diameter, "m")
        _non_negative("inner_diameter", self.inner_diameter, "m")
        if self.outer_diameter <= self.inner_diameter:
            raise ModelError(
                f"outer_diameter {self.outer_diameter:g} m must exceed "
                f"inner_diameter {self.inner_diameter:g} m"
            )
        if self.elements is not None and (
            isinstance(self.elements, bool)
            or not isinstance(self.elements, int)
            or self.elements < 1
        ):
            raise ModelError(f"elements must be a whole number >= 1, got {self.elements!r}")

    @property
    def area(self) -> float:
        """Cross-section area (m^2)."""
        return math.pi / 4.0 * (self.outer_diameter**2 - self.inner_diameter**2)

    @property
    def second_moment(self) -> float:
        """Second moment of area about a diameter (m^4)."""
        return math.pi / 64.0 * (self.outer_diameter**4 - self.inner_diameter**4)


@dataclass(frozen=True)
class Disk:
    """Rigid disk at an axial position.

    Parameters
    ----------
    position
        Axial coordinate (m).
    mass
        Mass (kg).
    Ip
        Polar moment of inertia about the shaft axis (kg m^2).
    Id
        Diametral moment of inertia about an axis through the centre of mass (kg m^2).
    name
        Optional label.
    """

    position: float
    mass: float
    Ip: float
    Id: float
    name: str = ""

    def __post_init__(self):
        _number("position", self.position, "m")
        _positive("mass", self.mass, "kg")
        _non_negative("Ip", self.Ip, "kg m^2")
        _non_negative("Id", self.Id, "kg m^2")

    @classmethod
    def from_geometry(
        cls,
        position: float,
        outer_diameter: float,
        inner_diameter: float,
        width: float,
        material: Material,
        name: str = "",
    ) -> Disk:
        """Disk of uniform material: mass and inertias from its dimensions (m).

        ``Ip = m (R^2 + r^2) / 2`` and ``Id = m (3 (R^2 + r^2) + w^2) / 12`` for a hollow
        cylinder of outer radius R, bore radius r and width w.
        """
        _positive("outer_diameter", outer_diameter, "m")
        _non_negative("inner_diameter", inner_diameter, "m")
        _positive("width", width, "m")
        if outer_diameter <= inner_diameter:
            raise ModelError(
                f"outer_diameter {outer_diameter:g} m must exceed "
                f"inner_diameter {inner_diameter:g} m"
            )
        r_out, r_in = outer_diameter / 2.0, inner_diameter / 2.0
        mass = material.rho * math.pi * (r_out**2 - r_in**2) * width
        polar = mass * (r_out**2 + r_in**2) / 2.0
        diametral = mass * (3.0 * (r_out**2 + r_in**2) + width**2) / 12.0
        return cls(position=position, mass=mass, Ip=polar, Id=diametral, name=name)


@dataclass(frozen=True)
class MagneticBearingLaw:
    """Active magnetic bearing with a PD controller, one axis pair (x and y alike).

    The linearised magnet force is ``f = -k_s x - k_i i`` with the control current
    ``i = K_p x + K_d w``, ``w`` the (optionally filtered) velocity
    ``w = s x / (1 + s tau)``. Schweitzer & Maslen (2009), *Magnetic Bearings*, ch. 2 and 7:

    - position stiffness ``k_s = -mu0 N^2 A_g i0^2 cos(alpha) / g0^3`` (negative),
    - current gain ``k_i = mu0 N^2 A_g i0 cos(alpha) / g0^2``,
    - equivalent stiffness ``k_eq = k_s + k_i K_p``, damping ``c_eq = k_i K_d``.

    Parameters
    ----------
    gap
        Nominal air gap g0 (m).
    bias_current
        Bias current i0 (A).
    pole_area
        Pole face area A_g (m^2).
    turns
        Coil turns N.
    pole_angle_deg
        Angle alpha of a pole to the force axis (deg).
    kp
        Proportional gain (A/m).
    kd
        Derivative gain (A s/m).
    derivative_filter_time_constant
        tau (s) of the first-order roll-off of the derivative; 0 for an ideal PD law.
    saturation_current
        Largest control current (A), used by the multibody model; ``None`` for no limit.
    """

    gap: float
    bias_current: float
    pole_area: float
    turns: float
    kp: float
    kd: float
    pole_angle_deg: float = 22.5
    derivative_filter_time_constant: float = 0.0
    saturation_current: float | None = None

    def __post_init__(self):
        _positive("gap", self.gap, "m")
        _positive("bias_current", self.bias_current, "A")
        _positive("pole_area", self.pole_area, "m^2")
        _positive("turns", self.turns)
        _non_negative("kp", self.kp, "A/m")
        _non_negative("kd", self.kd, "A s/m")
        angle = _number("pole_angle_deg", self.pole_angle_deg, "deg")
        if not 0.0 <= angle < 90.0:
            raise ModelError(f"pole_angle_deg must be in [0, 90) deg, got {angle:g} deg")
        _non_negative("derivative_filter_time_constant", self.derivative_filter_time_constant, "s")
        if self.saturation_current is not None:
            _positive("saturation_current", self.saturation_current, "A")

    @property
    def _magnet_constant(self) -> float:
        return MU_0 * self.turns**2 * self.pole_area * math.cos(math.radians(self.pole_angle_deg))

    @property
    def position_stiffness(self) -> float:
        """Negative position stiffness k_s (N/m)."""
        return -self._magnet_constant * self.bias_current**2 / self.gap**3

    @property
    def current_gain(self) -> float:
        """Force-current factor k_i (N/A)."""
        return self._magnet_constant * self.bias_current / self.gap**2

    @property
    def equivalent_stiffness(self) -> float:
        """Static stiffness k_s + k_i K_p (N/m); must be positive for a levitated rotor."""
        return self.position_stiffness + self.current_gain * self.kp

    @property
    def equivalent_damping(self) -> float:
        """Damping k_i K_d (N s/m) of the unfiltered law (low-frequency limit with a filter)."""
        return self.current_gain * self.kd

    def dynamic_stiffness(self, omega_rad_s):
        """Complex dynamic stiffness ``k_s + k_i (K_p + K_d i w / (1 + i w tau))`` (N/m)."""
        s = 1j * omega_rad_s
        tau = self.derivative_filter_time_constant
        return self.position_stiffness + self.current_gain * (self.kp + self.kd * s / (1 + s * tau))


BEARING_TYPES = ("spring", "amb", "rigid")


@dataclass(frozen=True)
class Bearing:
    """Support between a rotor node and ground.

    ``type = "spring"``: linear stiffness (N/m) and damping (N s/m) matrices
    ``[[kxx, kxy], [kyx, kyy]]``, ``[[cxx, cxy], [cyx, cyy]]``;
    ``"amb"``: an active magnetic bearing (:class:`MagneticBearingLaw`) acting alike in x and y;
    ``"rigid"``: x = y = 0 at the node (a pinned support; rotations free).
    """

    position: float
    type: str = "spring"
    kxx: float = 0.0
    kyy: float = 0.0
    kxy: float = 0.0
    kyx: float = 0.0
    cxx: float = 0.0
    cyy: float = 0.0
    cxy: float = 0.0
    cyx: float = 0.0
    amb: MagneticBearingLaw | None = None
    name: str = ""

    def __post_init__(self):
        _number("position", self.position, "m")
        if self.type not in BEARING_TYPES:
            raise ModelError(
                f"type must be one of {', '.join(BEARING_TYPES)}, got {self.type!r}"
            )
        for key, unit in (("kxx", "N/m"), ("kyy", "N/m"), ("cxx", "N s/m"), ("cyy", "N s/m")):
            _non_negative(key, getattr(self, key), unit)
        for key, unit in (("kxy", "N/m"), ("kyx", "N/m"), ("cxy", "N s/m"), ("cyx", "N s/m")):
            _number(key, getattr(self, key), unit)
        if (self.type == "amb") != (self.amb is not None):
            raise ModelError("an amb bearing needs its magnet and controller parameters")

    @property
    def stiffness_matrix(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """2x2 stiffness (N/m) on (x, y); an AMB gives its equivalent stiffness."""
        if self.amb is not None:
            k = self.amb.equivalent_stiffness
            return ((k + self.kxx, self.kxy), (self.kyx, k + self.kyy))
        return ((self.kxx, self.kxy), (self.kyx, self.kyy))

    @property
    def damping_matrix(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """2x2 damping (N s/m) on (x, y); an AMB with a filter gives none here (see assembly)."""
        if self.amb is not None and self.amb.derivative_filter_time_constant == 0.0:
            c = self.amb.equivalent_damping
            return ((c + self.cxx, self.cxy), (self.cyx, c + self.cyy))
        return ((self.cxx, self.cxy), (self.cyx, self.cyy))


@dataclass(frozen=True)
class Unbalance:
    """Eccentric mass riding with the rotor.

    Parameters
    ----------
    position
        Axial coordinate (m).
    mass_eccentricity
        Product of mass and eccentricity (kg m).
    phase_deg
        Angular position at t = 0, measured from +x towards +y (deg).
    """

    position: float
    mass_eccentricity: float
    phase_deg: float = 0.0

    def __post_init__(self):
        _number("position", self.position, "m")
        _positive("mass_eccentricity", self.mass_eccentricity, "kg m")
        _number("phase_deg", self.phase_deg, "deg")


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
    :func:`rotormbs.linear.joint.bolted_joint_stiffness`.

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

    @property
    def stiffness_matrix(self):
        """8x8 K_Eb on [shaft node, turbo node] lateral DOF (N/m, N m/rad)."""
        from ..linear.joint import bolted_joint_stiffness

        return bolted_joint_stiffness(self.k_f, self.k_q, self.inner_radius, self.outer_radius)


def _whole(name: str, value, minimum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise ModelError(f"{name} must be a whole number >= {minimum}, got {value!r}")
    return value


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

    @property
    def tip_radius(self) -> float:
        """Radius of the blade tips (m)."""
        return self.root_radius + self.length

    @property
    def mass(self) -> float:
        """Mass of the whole row (kg)."""
        return self.blades * self.material.rho * self.area * self.length


@dataclass(frozen=True)
class RotorModel:
    """A whole rotor: beam sections from z = 0, rigid disks, bearings and unbalances;
    optionally a turbo body joined to the shaft by bolted joints and carrying blade rows."""

    name: str
    shaft: tuple[ShaftSection, ...]
    disks: tuple[Disk, ...] = ()
    bearings: tuple[Bearing, ...] = ()
    unbalances: tuple[Unbalance, ...] = ()
    materials: tuple[Material, ...] = ()
    source: str = field(default="", compare=False)
    turbo: TurboBody | None = None
    joints: tuple[BoltedJoint, ...] = ()
    blade_rows: tuple[BladeRow, ...] = ()

    def __post_init__(self):
        if not self.shaft:
            raise ModelError("shaft: at least one section is expected, got none")
        for kind, items in (("disk", self.disks), ("bearing", self.bearings),
                            ("unbalance", self.unbalances)):
            for number, item in enumerate(items, start=1):
                self._check_on_shaft(f"{kind} {number}", item.position)
        if self.turbo is None:
            for kind, items in (("joint", self.joints), ("blade row", self.blade_rows)):
                if items:
                    raise ModelError(f"{kind} 1: needs a [turbo] body, the model has none")
            return
        if not self.joints:
            raise ModelError("[turbo]: needs at least one [[joint]] to the shaft, got none")
        for number, joint in enumerate(self.joints, start=1):
            item = f"joint {number}"
            self._check_on_shaft(item, joint.shaft_position)
            self.turbo.check_on_body(item, joint.turbo_position)
        for number, row in enumerate(self.blade_rows, start=1):
            item = f"blade row {number}"
            self.turbo.check_on_body(item, row.position)
            hub = self.turbo.outer_radius_at(row.position)
            if row.root_radius < hub * (1.0 - 1e-9):
                raise ModelError(
                    f"{item}: root_radius {row.root_radius:g} m is inside the turbo "
                    f"(outer radius {hub:g} m at {row.position:g} m)"
                )

    def _check_on_shaft(self, item: str, position: float) -> None:
        length = self.length
        if not -1e-12 * length <= position <= length * (1.0 + 1e-12):
            raise ModelError(
                f"{item}: position {position:g} m is off the shaft (0 to {length:g} m)"
            )

    @property
    def length(self) -> float:
        """Total shaft length (m)."""
        return math.fsum(section.length for section in self.shaft)

    @property
    def section_boundaries(self) -> tuple[float, ...]:
        """Axial coordinates of section ends, from 0 to :attr:`length` (m)."""
        z = [0.0]
        for section in self.shaft:
            z.append(z[-1] + section.length)
        return tuple(z)

    @property
    def body_names(self) -> tuple[str, ...]:
        """Names of the beam bodies: ``"shaft"`` first, then the turbo's if any."""
        return ("shaft",) if self.turbo is None else ("shaft", self.turbo.name)

    def free_free(self) -> RotorModel:
        """The same rotor without bearings (a free-free modal test)."""
        return replace(self, bearings=())


# --------------------------------------------------------------------------- loader
_TOP_KEYS = ("rotor", "materials", "shaft", "disk", "bearing", "unbalance", "turbo", "joint",
             "blade_row")
#: Tables read by other modules from the same file; the rotor loader leaves them alone.
_OTHER_TABLES = ("structure",)
_MATERIAL_KEYS = ("E", "G", "nu", "rho")
_SECTION_KEYS = ("length", "outer_diameter", "inner_diameter", "material", "elements")
_DISK_MASS_KEYS = ("position", "mass", "Ip", "Id", "name")
_DISK_GEOMETRY_KEYS = ("position", "outer_diameter", "inner_diameter", "width", "material", "name")
_BEARING_KEYS = ("position", "type", "kxx", "kyy", "kxy", "kyx", "cxx", "cyy", "cxy", "cyx", "name")
_AMB_KEYS = (
    "gap", "bias_current", "pole_area", "turns", "pole_angle_deg", "kp", "kd",
    "derivative_filter_time_constant", "saturation_current",
)
_AMB_REQUIRED = ("gap", "bias_current", "pole_area", "turns", "kp", "kd")
_UNBALANCE_KEYS = ("position", "mass_eccentricity", "phase_deg")
_TURBO_KEYS = ("name", "start", "section", "disk")
_JOINT_KEYS = ("type", "shaft_position", "turbo_position", "k_f", "k_q", "inner_radius",
               "outer_radius", "name")
_BLADE_ROW_KEYS = ("name", "position", "blades", "groups", "root_radius", "length", "width",
                   "thickness", "area", "second_moment", "material", "elements",
                   "first_angle_deg")


def _check_keys(table: Mapping, valid, required=()) -> None:
    if not isinstance(table, Mapping):
        raise ModelError(f"expected a table, got {table!r}")
    for key in table:
        if key not in valid:
            raise ModelError(f"unknown key '{key}'; valid keys: {', '.join(sorted(valid))}")
    for key in required:
        if key not in table:
            raise ModelError(f"missing field '{key}'")


def _array_of_tables(document: Mapping, key: str) -> list:
    value = document.get(key, [])
    if not isinstance(value, list):
        raise ModelError(f"'{key}' must be an array of tables ([[{key}]]), got {value!r}")
    return value


def _material(materials: Mapping[str, Material], name) -> Material:
    if name not in materials:
        known = ", ".join(sorted(materials)) or "none defined"
        raise ModelError(f"material: unknown material {name!r}; known: {known}")
    return materials[name]


def _parse_materials(document: Mapping, prefix: str) -> dict[str, Material]:
    table = document.get("materials", {})
    with _where(prefix):
        _check_keys(table, valid=table.keys())
    materials = {}
    for name, entry in table.items():
        with _where(f"{prefix}: materials.{name}"):
            _check_keys(entry, _MATERIAL_KEYS, required=("rho",))
            materials[name] = Material.from_any_two(
                name, rho=entry["rho"], E=entry.get("E"), G=entry.get("G"), nu=entry.get("nu")
            )
    return materials


def _parse_sections(entries: list, materials, prefix: str, label: str) -> tuple:
    sections = []
    for number, entry in enumerate(entries, start=1):
        with _where(f"{prefix}: {label} section {number}"):
            _check_keys(entry, _SECTION_KEYS, required=("length", "outer_diameter", "material"))
            sections.append(
                ShaftSection(
                    length=entry["length"],
                    outer_diameter=entry["outer_diameter"],
                    inner_diameter=entry.get("inner_diameter", 0.0),
                    material=_material(materials, entry["material"]),
                    elements=entry.get("elements"),
                )
            )
    return tuple(sections)


def _parse_disks(entries: list, materials, prefix: str, label: str = "disk") -> tuple:
    disks = []
    for number, entry in enumerate(entries, start=1):
        with _where(f"{prefix}: {label} {number}"):
            _check_keys(entry, set(_DISK_MASS_KEYS) | set(_DISK_GEOMETRY_KEYS),
                        required=("position",))
            if "mass" in entry and "outer_diameter" in entry:
                raise ModelError(
                    "give either mass, Ip, Id or outer_diameter, inner_diameter, width, "
                    "material, not both"
                )
            if "mass" in entry:
                _check_keys(entry, _DISK_MASS_KEYS, required=("position", "mass", "Ip", "Id"))
                disks.append(Disk(**entry))
            elif "outer_diameter" in entry:
                _check_keys(
                    entry,
                    _DISK_GEOMETRY_KEYS,
                    required=("position", "outer_diameter", "width", "material"),
                )
                disks.append(
                    Disk.from_geometry(
                        position=_number("position", entry["position"], "m"),
                        outer_diameter=entry["outer_diameter"],
                        inner_diameter=entry.get("inner_diameter", 0.0),
                        width=entry["width"],
                        material=_material(materials, entry["material"]),
                        name=entry.get("name", ""),
                    )
                )
            else:
                raise ModelError(
                    "missing field 'mass' (with Ip, Id) or 'outer_diameter' "
                    "(with width, material)"
                )
    return tuple(disks)


def _parse_bearings(entries: list, prefix: str) -> tuple:
    bearings = []
    for number, entry in enumerate(entries, start=1):
        with _where(f"{prefix}: bearing {number}"):
            kind = entry.get("type", "spring") if isinstance(entry, Mapping) else None
            if kind == "amb":
                _check_keys(
                    entry, _BEARING_KEYS + _AMB_KEYS, required=("position",) + _AMB_REQUIRED
                )
                law = MagneticBearingLaw(**{k: entry[k] for k in _AMB_KEYS if k in entry})
                rest = {k: v for k, v in entry.items() if k not in _AMB_KEYS}
                bearings.append(Bearing(amb=law, **rest))
            else:
                _check_keys(entry, _BEARING_KEYS, required=("position",))
                bearings.append(Bearing(**entry))
    return tuple(bearings)


def _parse_unbalances(entries: list, prefix: str) -> tuple:
    unbalances = []
    for number, entry in enumerate(entries, start=1):
        with _where(f"{prefix}: unbalance {number}"):
            _check_keys(entry, _UNBALANCE_KEYS, required=("position", "mass_eccentricity"))
            unbalances.append(Unbalance(**entry))
    return tuple(unbalances)


def _parse_turbo(document: Mapping, materials, prefix: str) -> TurboBody | None:
    if "turbo" not in document:
        return None
    table = document["turbo"]
    with _where(f"{prefix}: [turbo]"):
        _check_keys(table, _TURBO_KEYS, required=("start", "section"))
        section_entries = _array_of_tables(table, "section")
        disk_entries = _array_of_tables(table, "disk")
    sections = _parse_sections(section_entries, materials, prefix, "turbo")
    disks = _parse_disks(disk_entries, materials, prefix, "turbo disk")
    with _where(f"{prefix}: [turbo]"):
        return TurboBody(start=table["start"], sections=sections, disks=disks,
                         name=table.get("name", "turbo"))


def _parse_joints(entries: list, prefix: str) -> tuple:
    joints = []
    for number, entry in enumerate(entries, start=1):
        with _where(f"{prefix}: joint {number}"):
            _check_keys(entry, _JOINT_KEYS, required=(
                "type", "shaft_position", "turbo_position", "k_f", "k_q", "inner_radius",
                "outer_radius"))
            joints.append(BoltedJoint(**entry))
    return tuple(joints)


def _parse_blade_rows(entries: list, materials, prefix: str) -> tuple:
    rows = []
    for number, entry in enumerate(entries, start=1):
        with _where(f"{prefix}: blade row {number}"):
            _check_keys(entry, _BLADE_ROW_KEYS, required=(
                "position", "blades", "root_radius", "length", "material"))
            by_size = "width" in entry or "thickness" in entry
            by_property = "area" in entry or "second_moment" in entry
            if by_size and by_property:
                raise ModelError("give either width, thickness or area, second_moment, "
                                 "not both")
            if by_size:
                _check_keys(entry, _BLADE_ROW_KEYS, required=("width", "thickness"))
                width = _positive("width", entry["width"], "m")
                thickness = _positive("thickness", entry["thickness"], "m")
                area, second_moment = width * thickness, width * thickness**3 / 12.0
            elif by_property:
                _check_keys(entry, _BLADE_ROW_KEYS, required=("area", "second_moment"))
                area, second_moment = entry["area"], entry["second_moment"]
            else:
                raise ModelError("missing field 'width' (with thickness) or 'area' "
                                 "(with second_moment)")
            rows.append(BladeRow(
                position=entry["position"],
                blades=entry["blades"],
                root_radius=entry["root_radius"],
                length=entry["length"],
                area=area,
                second_moment=second_moment,
                material=_material(materials, entry["material"]),
                groups=entry.get("groups"),
                elements=entry.get("elements", 3),
                first_angle_deg=entry.get("first_angle_deg", 0.0),
                name=str(entry.get("name", f"blade row {number}")),
            ))
    return tuple(rows)


def model_from_dict(document: Mapping, source: str = "<model>") -> RotorModel:
    """Build a :class:`RotorModel` from a parsed TOML document (``source`` names it in errors)."""
    with _where(source):
        _check_keys(document, _TOP_KEYS + _OTHER_TABLES, required=("shaft",))
        rotor = document.get("rotor", {})
    with _where(f"{source}: [rotor]"):
        _check_keys(rotor, ("name",))
    materials = _parse_materials(document, source)
    with _where(source):
        shaft_entries = _array_of_tables(document, "shaft")
        disk_entries = _array_of_tables(document, "disk")
        bearing_entries = _array_of_tables(document, "bearing")
        unbalance_entries = _array_of_tables(document, "unbalance")
        joint_entries = _array_of_tables(document, "joint")
        blade_row_entries = _array_of_tables(document, "blade_row")
    shaft = _parse_sections(shaft_entries, materials, source, "shaft")
    disks = _parse_disks(disk_entries, materials, source)
    bearings = _parse_bearings(bearing_entries, source)
    unbalances = _parse_unbalances(unbalance_entries, source)
    turbo = _parse_turbo(document, materials, source)
    joints = _parse_joints(joint_entries, source)
    blade_rows = _parse_blade_rows(blade_row_entries, materials, source)
    with _where(source):
        return RotorModel(
            name=str(rotor.get("name", Path(source).stem)),
            shaft=shaft,
            disks=disks,
            bearings=bearings,
            unbalances=unbalances,
            materials=tuple(materials.values()),
            source=source,
            turbo=turbo,
            joints=joints,
            blade_rows=blade_rows,
        )


def load_model(path) -> RotorModel:
    """Load and validate a model file (TOML, SI units).

    Raises
    ------
    ModelError
        With a one-line message naming the file, the item and the field.
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise ModelError(f"{path}: cannot read model file ({err.strerror})") from None
    try:
        document = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise ModelError(f"{path}: not valid TOML: {err}") from None
    return model_from_dict(document, source=str(path))
