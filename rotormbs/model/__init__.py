"""Rotor model: frozen, self-checking dataclasses and the TOML loader."""

from .rotor import (
    BEARING_TYPES,
    JOINT_TYPES,
    MU_0,
    Bearing,
    BladeRow,
    BoltedJoint,
    Disk,
    MagneticBearingLaw,
    Material,
    RotorModel,
    ShaftSection,
    TurboBody,
    Unbalance,
    _check_keys,
    load_model,
    model_from_dict,
)

__all__ = [
    "BEARING_TYPES",
    "JOINT_TYPES",
    "MU_0",
    "Bearing",
    "BladeRow",
    "BoltedJoint",
    "Disk",
    "MagneticBearingLaw",
    "Material",
    "RotorModel",
    "ShaftSection",
    "TurboBody",
    "Unbalance",
    "load_model",
    "model_from_dict",
]
