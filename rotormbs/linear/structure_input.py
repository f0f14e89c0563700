"""The ``[structure]`` table of a model file and the tabulated-modes JSON file.

Formats in ``docs/coupling.md``. :func:`load_structure` gives a
:class:`~rotormbs.linear.structure.LumpedStructure` (or, when the table names a
``modes_file``, tabulated :class:`~rotormbs.linear.structure_modes.StructureModes`) and the
:class:`CouplingSettings` of the analysis; every problem is a
:class:`~rotormbs.errors.ModelError` naming the file, the item and the field.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import ModelError
from ..model.reader import read_text_file, read_toml
from ..model.validators import _check_keys, _non_negative, _number
from .structure import RIGID_DOF_NAMES, Joint, LumpedStructure, Spring
from .structure_modes import StructureModes

_STRUCTURE_KEYS = (
    "name", "joint", "spring", "modes_file", "member", "force_position", "structure_modes",
    "rotor_modes", "damping_ratio", "damping_band_hz", "spin_axis", "spinning_disks",
)
_JOINT_KEYS = ("name", "mass", "fixed", "rotor_position")
_SPRING_KEYS = ("name", "joints", "kx", "ky")


@dataclass(frozen=True)
class CouplingSettings:
    """Analysis choices read from the ``[structure]`` table (defaults in brackets).

    Parameters
    ----------
    member
        Spring whose load is reported.
    force_position
        Axial position (m) on the rotor of the unit lateral and vertical forces.
    structure_modes, rotor_modes
        Numbers of modes kept (``None``: all).
    damping_ratio
        Target damping ratio of the Rayleigh damping [0.02].
    damping_band_hz
        The two frequencies (Hz) where the Rayleigh damping has exactly ``damping_ratio``.
    spin_axis
        ``"reference"`` (seed 000: spin vector along the rotor's rigid-body reference axis)
        or ``"local"`` (spin about each disk's own deflected axis) ["reference"].
    spinning_disks
        Names of the rotor's disks whose gyroscopic moments count (seed 000: the fan);
        ``None``: all disks.
    """

    member: str
    force_position: float
    structure_modes: int | None = None
    rotor_modes: int | None = None
    damping_ratio: float = 0.02
    damping_band_hz: tuple[float, float] = (1.0, 20.0)
    spin_axis: str = "reference"
    spinning_disks: tuple[str, ...] | None = None


def _where(prefix: str, func, *args, **kwargs):
    try:
        return func(*args, **kwargs)
    except ModelError as err:
        raise ModelError(f"{prefix}: {err}") from None


def _array(table: Mapping, key: str) -> list:
    value = table.get(key, [])
    if not isinstance(value, list):
        raise ModelError(f"'{key}' must be an array of tables ([[structure.{key}]]), "
                         f"got {value!r}")
    return value


def _parse_joint(entry) -> Joint:
    _check_keys(entry, _JOINT_KEYS, required=("name",))
    return Joint(
        name=entry["name"],
        mass=entry.get("mass", 0.0),
        fixed=entry.get("fixed", False),
        rotor_position=entry.get("rotor_position"),
    )


def _parse_spring(entry) -> Spring:
    _check_keys(entry, _SPRING_KEYS, required=("name", "joints"))
    joints = entry["joints"]
    if isinstance(joints, list):
        joints = tuple(joints)
    return Spring(name=entry["name"], joints=joints, kx=entry.get("kx", 0.0),
                  ky=entry.get("ky", 0.0))


def _parse_settings(table: Mapping) -> CouplingSettings:
    for key in ("member", "force_position"):
        if key not in table:
            raise ModelError(f"missing field '{key}'")
    member = table["member"]
    if not isinstance(member, str):
        raise ModelError(f"member must be a spring name, got {member!r}")
    counts = {}
    for key in ("structure_modes", "rotor_modes"):
        value = table.get(key)
        if value is not None and (isinstance(value, bool) or not isinstance(value, int)
                                  or value < 0 or (key == "structure_modes" and value == 0)):
            raise ModelError(f"{key} must be a whole number >= "
                             f"{1 if key == 'structure_modes' else 0}, got {value!r}")
        counts[key] = value
    ratio = _non_negative("damping_ratio", table.get("damping_ratio", 0.02), "-")
    band = table.get("damping_band_hz", [1.0, 20.0])
    if (not isinstance(band, list) or len(band) != 2
            or not 0 < _number("damping_band_hz", band[0], "Hz")
            < _number("damping_band_hz", band[1], "Hz")):
        raise ModelError(f"damping_band_hz must be [LOW, HIGH] with 0 < LOW < HIGH (Hz), "
                         f"got {band!r}")
    spin_axis = table.get("spin_axis", "reference")
    if spin_axis not in ("reference", "local"):
        raise ModelError(f"spin_axis must be 'reference' or 'local', got {spin_axis!r}")
    spinning = table.get("spinning_disks")
    if spinning is not None and (not isinstance(spinning, list)
                                 or not all(isinstance(n, str) for n in spinning)):
        raise ModelError(f"spinning_disks must be a list of disk names, got {spinning!r}")
    return CouplingSettings(
        spinning_disks=None if spinning is None else tuple(spinning),
        member=member,
        force_position=_number("force_position", table["force_position"], "m"),
        structure_modes=counts["structure_modes"],
        rotor_modes=counts["rotor_modes"],
        damping_ratio=ratio,
        damping_band_hz=(float(band[0]), float(band[1])),
        spin_axis=spin_axis,
    )


def structure_from_dict(document: Mapping, source: str = "<model>"):
    """Read the ``[structure]`` table of a parsed model file.

    Returns
    -------
    (LumpedStructure | StructureModes, CouplingSettings)
        A lumped model, or tabulated modes when the table names a ``modes_file`` (read
        relative to the model file's folder).
    """
    prefix = f"{source}: structure"
    table = document.get("structure")
    if table is None:
        raise ModelError(f"{source}: no [structure] table; the coupling needs one")
    _where(prefix, _check_keys, table, _STRUCTURE_KEYS)
    settings = _where(prefix, _parse_settings, table)
    if "modes_file" in table:
        for key in ("joint", "spring"):
            if key in table:
                raise ModelError(f"{prefix}: give either modes_file or [[structure.{key}]] "
                                 "items, not both")
        path = Path(source).parent / str(table["modes_file"])
        return load_structure_modes(path), settings
    joints = tuple(
        _where(f"{prefix}: joint {n}", _parse_joint, entry)
        for n, entry in enumerate(_where(prefix, _array, table, "joint"), start=1)
    )
    springs = tuple(
        _where(f"{prefix}: spring {n}", _parse_spring, entry)
        for n, entry in enumerate(_where(prefix, _array, table, "spring"), start=1)
    )
    structure = _where(prefix, LumpedStructure, name=str(table.get("name", "structure")),
                       joints=joints, springs=springs, source=source)
    _where(prefix, structure.spring, settings.member)
    return structure, settings


def load_structure(path):
    """Read the ``[structure]`` table of a model file (TOML).

    Returns ``(structure, settings)`` as :func:`structure_from_dict`.
    """
    return structure_from_dict(read_toml(path), source=str(Path(path)))


def _vector(name: str, value, length: int | None = None) -> np.ndarray:
    if not isinstance(value, list) or not all(
        isinstance(v, int | float) and not isinstance(v, bool) for v in value
    ):
        raise ModelError(f"{name} must be a list of numbers, got {value!r}")
    array = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(array)):
        raise ModelError(f"{name} must be finite")
    if length is not None and len(array) != length:
        raise ModelError(f"{name} has {len(array)} values, expected {length} (one per mode)")
    return array


def structure_modes_from_dict(data: Mapping, source: str = "<modes>") -> StructureModes:
    """Tabulated structure modes from a parsed JSON document (format in docs/coupling.md)."""
    _where(source, _check_keys, data,
           ("name", "frequencies_hz", "generalised_masses_kg", "joints", "rotors",
            "interface", "springs"),
           required=("frequencies_hz", "generalised_masses_kg", "rotors", "interface",
                     "springs"))
    frequencies = _where(source, _vector, "frequencies_hz", data["frequencies_hz"])
    n = len(frequencies)
    if n == 0 or np.any(frequencies <= 0) or np.any(np.diff(frequencies) < 0):
        raise ModelError(f"{source}: frequencies_hz must be positive and ascending")
    masses = _where(source, _vector, "generalised_masses_kg", data["generalised_masses_kg"], n)
    names, shapes = [], []
    joints = data.get("joints", {})
    if not isinstance(joints, Mapping):
        raise ModelError(f"{source}: joints must be a table of joint name -> {{x, y}}")
    for name, entry in joints.items():
        where = f"{source}: joint {name!r}"
        _where(where, _check_keys, entry, ("x", "y"), required=("x", "y"))
        names.append(name)
        shapes.append([_where(where, _vector, d, entry[d], n) for d in ("x", "y")])
    rotors = data["rotors"]
    if not isinstance(rotors, list) or not rotors:
        raise ModelError(f"{source}: rotors must be a non-empty list")
    references, rigid = [], []
    for number, entry in enumerate(rotors, start=1):
        where = f"{source}: rotor {number}"
        _where(where, _check_keys, entry, ("reference_position_m",) + RIGID_DOF_NAMES,
               required=("reference_position_m",) + RIGID_DOF_NAMES)
        references.append(_where(where, _number, "reference_position_m",
                                 entry["reference_position_m"], "m"))
        rigid.append([_where(where, _vector, d, entry[d], n) for d in RIGID_DOF_NAMES])
    interface = []
    for number, entry in enumerate(_where(source, _array, data, "interface"), start=1):
        where = f"{source}: interface {number}"
        _where(where, _check_keys, entry, ("joint", "rotor", "rotor_position_m"),
               required=("joint", "rotor_position_m"))
        interface.append(_where(where, Joint, name=entry["joint"],
                                rotor_position=entry["rotor_position_m"],
                                rotor=entry.get("rotor", 0)))
    springs = tuple(
        _where(f"{source}: spring {number}", _parse_spring, entry)
        for number, entry in enumerate(_where(source, _array, data, "springs"), start=1)
    )
    return _where(
        source, StructureModes,
        frequencies_rad_s=2.0 * np.pi * frequencies,
        generalised_masses=masses,
        joint_names=tuple(names),
        joint_shapes=np.asarray(shapes, dtype=float).reshape(len(names), 2, n),
        rigid_body_shapes=np.asarray(rigid, dtype=float),
        rotor_reference_positions=np.asarray(references),
        interface=tuple(interface),
        springs=springs,
        name=str(data.get("name", Path(source).stem)),
    )


def load_structure_modes(path) -> StructureModes:
    """Read a tabulated-modes JSON file (format in ``docs/coupling.md``)."""
    path = Path(path)
    text = read_text_file(path, "structure modes file")
    try:
        data = json.loads(text)
    except json.JSONDecodeError as err:
        raise ModelError(f"{path}: not valid JSON: {err}") from None
    return structure_modes_from_dict(data, source=str(path))
