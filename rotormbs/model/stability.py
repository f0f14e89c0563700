"""The ``[stability]`` table of a model file: the aerodynamic data of the level-1 stability
screening (format: ``docs/report.md``).

The table holds data and checks only; the anticipated cross-coupling computed from it is
in :mod:`rotormbs.report.api684`. Every problem is a :class:`~rotormbs.errors.ModelError`
naming the file, the item and the field. The rotor loader leaves the table alone.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from ..errors import ModelError
from .reader import read_toml
from .validators import _check_keys, _number, _positive, _where

MACHINE_TYPES = ("compressor", "turbine")
_STABILITY_KEYS = ("machine", "speed_rpm", "stage")
_STAGE_KEYS = ("name", "position", "power", "diameter", "height", "suction_density",
               "discharge_density")


@dataclass(frozen=True)
class Stage:
    """One impeller (compressor) or blade row (turbine) of the level-1 screening.

    Parameters
    ----------
    power
        Rated power of the stage (W).
    diameter
        Impeller diameter D_c (compressor) or blade pitch diameter D_t (turbine) (m).
    height
        Narrower of the diffuser and impeller discharge widths H_c (compressor) or
        effective blade height H_t (turbine) (m).
    suction_density, discharge_density
        Gas densities at the stage's suction and discharge (kg/m^3); compressors only.
    position
        Axial position (m) on the shaft where the stage's cross-coupling acts, or ``None``
        (all stages then act at mid-span between the bearings).
    name
        Optional label.
    """

    power: float
    diameter: float
    height: float
    suction_density: float | None = None
    discharge_density: float | None = None
    position: float | None = None
    name: str = ""

    def __post_init__(self):
        _positive("power", self.power, "W")
        _positive("diameter", self.diameter, "m")
        _positive("height", self.height, "m")
        if (self.suction_density is None) != (self.discharge_density is None):
            raise ModelError("give both suction_density and discharge_density, or neither")
        if self.suction_density is not None:
            _positive("suction_density", self.suction_density, "kg/m^3")
            _positive("discharge_density", self.discharge_density, "kg/m^3")
        if self.position is not None:
            _number("position", self.position, "m")

    @property
    def density_ratio(self) -> float:
        """Discharge over suction density (1 when no densities are given)."""
        if self.suction_density is None:
            return 1.0
        return self.discharge_density / self.suction_density


@dataclass(frozen=True)
class StabilityInputs:
    """Aerodynamic data of the level-1 screening.

    Parameters
    ----------
    machine
        ``"compressor"`` or ``"turbine"``.
    stages
        The impellers or blade rows.
    speed_rpm
        Operating speed (rpm) of the rated powers, or ``None`` for the maximum continuous
        speed of the report.
    """

    machine: str
    stages: tuple[Stage, ...]
    speed_rpm: float | None = None

    def __post_init__(self):
        if self.machine not in MACHINE_TYPES:
            raise ModelError(
                f"machine must be one of {', '.join(MACHINE_TYPES)}, got {self.machine!r}"
            )
        if not self.stages:
            raise ModelError("at least one [[stability.stage]] is expected, got none")
        if self.speed_rpm is not None:
            _positive("speed_rpm", self.speed_rpm, "rpm")
        if self.machine == "turbine":
            for number, stage in enumerate(self.stages, start=1):
                if stage.suction_density is not None:
                    raise ModelError(f"stage {number}: a turbine stage takes no gas "
                                     "densities (the Wachel turbine form has no density ratio)")
        placed = [stage.position is not None for stage in self.stages]
        if any(placed) and not all(placed):
            raise ModelError("give a position to every stage or to none")


def stability_from_dict(document: Mapping, source: str = "<model>") -> StabilityInputs | None:
    """The ``[stability]`` table of a parsed model document, or ``None`` if it has none."""
    if "stability" not in document:
        return None
    table = document["stability"]
    prefix = f"{source}: [stability]"
    with _where(prefix):
        _check_keys(table, _STABILITY_KEYS, required=("machine", "stage"))
        entries = table["stage"]
        if not isinstance(entries, list):
            raise ModelError(f"'stage' must be an array of tables ([[stability.stage]]), "
                             f"got {entries!r}")
    stages = []
    for number, entry in enumerate(entries, start=1):
        with _where(f"{prefix} stage {number}"):
            _check_keys(entry, _STAGE_KEYS, required=("power", "diameter", "height"))
            stages.append(Stage(**entry))
    with _where(prefix):
        return StabilityInputs(machine=table["machine"], stages=tuple(stages),
                               speed_rpm=table.get("speed_rpm"))


def load_stability(path) -> StabilityInputs | None:
    """The ``[stability]`` table of a model file (TOML), or ``None`` if it has none."""
    return stability_from_dict(read_toml(path), source=str(Path(path)))
