"""Coupled structure–rotor modal synthesis (seed 000, the "STROM" method).

The modes of a supporting structure, computed with every rotor attached as a rigid lump
(:mod:`rotormbs.linear.structure`), are coupled directly with each rotor's free-free
flexible modes; the steady-state harmonic response gives the load in a structure member.
The equations, and the findings on the printed ones, are in
:mod:`~rotormbs.linear.coupling.synthesis`.

Modules:

- :mod:`~rotormbs.linear.coupling.rotor`: a rotor's free-free modes, its rigid-body
  transformation and its spinning disks;
- :mod:`~rotormbs.linear.coupling.harmonic`: Rayleigh damping, harmonic response, member
  loads;
- :mod:`~rotormbs.linear.coupling.synthesis`: the synthesised equations (:func:`couple`);
- :mod:`~rotormbs.linear.coupling.direct`: the same system in physical coordinates
  (:func:`assemble_direct`), the reference of the synthesis;
- :mod:`~rotormbs.linear.coupling.study`: the seed's four studies and the convergence study;
- :mod:`~rotormbs.linear.coupling.reader`: a model file with a ``[structure]`` table.
"""

from .direct import DirectSystem, assemble_direct
from .harmonic import MemberLoad, RayleighDamping
from .reader import CouplingInput, load_coupling_input
from .rotor import (
    SPIN_AXES,
    SPIN_SKEW,
    RotorModes,
    centre_of_mass,
    check_free_free,
    rigid_body_matrix,
    rotor_free_modes,
)
from .study import (
    CouplingStudy,
    convergence_study,
    coupled_natural_frequencies,
    coupling_study,
    default_mode_counts,
    relative_error,
    structure_modes_for,
)
from .synthesis import CoupledSystem, couple

__all__ = [
    "SPIN_AXES",
    "SPIN_SKEW",
    "CoupledSystem",
    "CouplingInput",
    "CouplingStudy",
    "DirectSystem",
    "MemberLoad",
    "RayleighDamping",
    "RotorModes",
    "assemble_direct",
    "centre_of_mass",
    "check_free_free",
    "convergence_study",
    "couple",
    "coupled_natural_frequencies",
    "coupling_study",
    "default_mode_counts",
    "load_coupling_input",
    "relative_error",
    "rigid_body_matrix",
    "rotor_free_modes",
    "structure_modes_for",
]
