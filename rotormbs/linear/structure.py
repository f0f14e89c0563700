r"""Supporting structure for the structure–rotor modal synthesis (seed 000, "STROM").

A structure is given either as a small lumped spring–mass model (the ``[structure]`` table
of a model file, :class:`LumpedStructure`) or as tabulated modes in a JSON file (both read
by :mod:`rotormbs.linear.structure_input`). Both become
:class:`~rotormbs.linear.structure_modes.StructureModes`: the modes of the structure *with
each rotor attached as a rigid mass lump* (seed 000, eq. 1, 11, 19, 29), plus the local
support springs that tie the interface joints to the rest of the structure (eq. 18).

Joints move in the rotor's lateral plane: two translations ``(x, y)`` (m), the axes of
:mod:`rotormbs.linear.dofs` (x lateral, y vertical, shaft axis z). A joint is

- *free* (it carries a lumped mass, kg),
- *fixed* (ground), or
- an *interface* joint: it sits on rotor ``rotor`` at axial position ``rotor_position`` (m)
  and moves with the rotor there (seed 000 eq. 20, :math:`u^I = \eta^{(I)}`); its mass, if
  any, belongs to the rotor, so it must have none.

A spring joins two joints (or a joint and ground) with stiffnesses ``kx``, ``ky`` (N/m); its
*member load* is ``(kx (x_a - x_b), ky (y_a - y_b))`` (N), ``a`` the first joint named.
Springs that touch an interface joint form the support stiffness blocks :math:`k^{II}` and
:math:`k^{AI}`; the joints they reach are the adjacent joints :math:`u^A`.

Rigid rotor lump
----------------
Rotor ``r`` is represented in the structure model by its rigid-body motion about a
reference point on its axis at :math:`z_O` (its centre of mass):
:math:`u^R = (x_O, y_O, r_x, r_y)` (m, m, rad, rad). A point at axial position :math:`z` of
the rigid rotor moves by

.. math::

    x = x_O + (z - z_O)\,r_y, \qquad y = y_O - (z - z_O)\,r_x

(the slopes of :mod:`rotormbs.linear.dofs`); :func:`rigid_body_rows` is this matrix
:math:`A` of seed 000 eq. (2).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import ModelError
from ..model.validators import _non_negative, _number

#: Number of rigid-body DOF of a rotor in the lateral model: x_O, y_O, r_x, r_y.
RIGID_DOFS = 4
RIGID_DOF_NAMES = ("x", "y", "rx", "ry")
GROUND = "ground"


def rigid_body_rows(position: float, reference_position: float) -> np.ndarray:
    """Rows of the rigid-body transformation A (seed 000 eq. 2) at an axial position (m).

    Returns the 4x4 map from :math:`u^R = (x_O, y_O, r_x, r_y)` at the reference point
    ``reference_position`` (m) to the beam-node DOF ``(x, y, r_x, r_y)`` at ``position``.
    """
    arm = float(position) - float(reference_position)
    rows = np.eye(RIGID_DOFS)
    rows[0, 3] = arm  # x = x_O + (z - z_O) r_y
    rows[1, 2] = -arm  # y = y_O - (z - z_O) r_x
    return rows


@dataclass(frozen=True)
class Joint:
    """A structure joint in the lateral plane.

    Parameters
    ----------
    name
        Unique label (``"ground"`` is reserved).
    mass
        Lumped mass (kg), acting in x and y; zero for fixed and interface joints.
    fixed
        True for a grounded joint.
    rotor_position
        Axial position (m) on the rotor where an interface joint is attached; ``None`` for
        a structure joint.
    rotor
        Index of the rotor it is attached to (0 for the first), for interface joints.
    """

    name: str
    mass: float = 0.0
    fixed: bool = False
    rotor_position: float | None = None
    rotor: int = 0

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ModelError(f"name must be a non-empty string, got {self.name!r}")
        if self.name == GROUND:
            raise ModelError(f"name {GROUND!r} is reserved for the fixed frame")
        _non_negative("mass", self.mass, "kg")
        if not isinstance(self.fixed, bool):
            raise ModelError(f"fixed must be true or false, got {self.fixed!r}")
        if self.rotor_position is not None:
            _number("rotor_position", self.rotor_position, "m")
            if self.fixed:
                raise ModelError("a joint attached to the rotor (rotor_position) cannot be fixed")
            if self.mass > 0.0:
                raise ModelError(
                    f"mass {self.mass:g} kg on an interface joint: its mass belongs to the "
                    "rotor model, give it there (a disk) or on an adjacent joint"
                )
        if isinstance(self.rotor, bool) or not isinstance(self.rotor, int) or self.rotor < 0:
            raise ModelError(f"rotor must be a whole number >= 0, got {self.rotor!r}")
        if not self.fixed and self.rotor_position is None and self.mass <= 0.0:
            raise ModelError(
                "mass must be positive for a joint that is neither fixed nor attached to the "
                f"rotor, got {self.mass:g} kg"
            )

    @property
    def is_interface(self) -> bool:
        """True if the joint moves with a rotor (u^I)."""
        return self.rotor_position is not None


@dataclass(frozen=True)
class Spring:
    """A translational spring (structural member) between two joints.

    Parameters
    ----------
    name
        Unique label, used to pick the member whose load is reported.
    joints
        ``(a, b)`` joint names; ``b = "ground"`` ties ``a`` to the fixed frame.
    kx, ky
        Stiffness in x and y (N/m).
    """

    name: str
    joints: tuple[str, str]
    kx: float = 0.0
    ky: float = 0.0

    def __post_init__(self):
        if not isinstance(self.name, str) or not self.name:
            raise ModelError(f"name must be a non-empty string, got {self.name!r}")
        if (not isinstance(self.joints, tuple) or len(self.joints) != 2
                or not all(isinstance(j, str) for j in self.joints)):
            raise ModelError(f"joints must be two joint names, got {self.joints!r}")
        if self.joints[0] == self.joints[1]:
            raise ModelError(f"joints must differ, got {self.joints[0]!r} twice")
        _non_negative("kx", self.kx, "N/m")
        _non_negative("ky", self.ky, "N/m")
        if self.kx == 0.0 and self.ky == 0.0:
            raise ModelError("kx and ky are both zero: the spring does nothing")

    @property
    def stiffness(self) -> np.ndarray:
        """2x2 stiffness diag(kx, ky) (N/m)."""
        return np.diag([self.kx, self.ky])


@dataclass(frozen=True)
class LumpedStructure:
    """A lumped spring–mass structure that carries one or more rotors.

    Parameters
    ----------
    name
        Label for plots and reports.
    joints
        The joints (:class:`Joint`).
    springs
        The springs (:class:`Spring`).
    source
        Where it was read from (for messages).
    """

    name: str
    joints: tuple[Joint, ...]
    springs: tuple[Spring, ...]
    source: str = field(default="", compare=False)

    def __post_init__(self):
        names = [joint.name for joint in self.joints]
        for number, joint in enumerate(self.joints, start=1):
            if names.index(joint.name) != number - 1:
                raise ModelError(f"joint {number}: name {joint.name!r} is used twice")
        spring_names = [spring.name for spring in self.springs]
        for number, spring in enumerate(self.springs, start=1):
            if spring_names.index(spring.name) != number - 1:
                raise ModelError(f"spring {number}: name {spring.name!r} is used twice")
            for end in spring.joints:
                if end != GROUND and end not in names:
                    raise ModelError(
                        f"spring {number}: joints: unknown joint {end!r}; known: "
                        f"{', '.join(names + [GROUND])}"
                    )
        if not self.interface_joints:
            raise ModelError("no joint is attached to the rotor (give one a rotor_position)")
        rotors = sorted({joint.rotor for joint in self.interface_joints})
        if rotors != list(range(len(rotors))):
            raise ModelError(f"interface joints name rotors {rotors}; expected 0, 1, ... in turn")

    @property
    def interface_joints(self) -> tuple[Joint, ...]:
        """Joints attached to a rotor (u^I), in the order given."""
        return tuple(joint for joint in self.joints if joint.is_interface)

    @property
    def free_joints(self) -> tuple[Joint, ...]:
        """Joints with their own DOF (mass, not fixed, not on a rotor)."""
        return tuple(j for j in self.joints if not j.fixed and not j.is_interface)

    @property
    def n_rotors(self) -> int:
        """Number of rotors carried."""
        return 1 + max(joint.rotor for joint in self.interface_joints)

    def joint(self, name: str) -> Joint:
        """The joint called ``name``."""
        for joint in self.joints:
            if joint.name == name:
                return joint
        raise ModelError(f"unknown joint {name!r}; known: "
                         f"{', '.join(j.name for j in self.joints)}")

    def spring(self, name: str) -> Spring:
        """The spring called ``name``."""
        for spring in self.springs:
            if spring.name == name:
                return spring
        raise ModelError(f"unknown spring {name!r}; known: "
                         f"{', '.join(s.name for s in self.springs)}")
