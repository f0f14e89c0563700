"""Choices of the multibody model: body formulations, drive, mesh and reduction sizes."""

from __future__ import annotations

from dataclasses import dataclass, replace

from ..errors import AnalysisError

#: Drives: prescribed speed, or motor torque from a speed controller.
DRIVES = ("speed", "torque")

#: Formulations of the shaft and the turbo body.
BODY_FORMULATIONS = ("ffrf", "beam")

#: Rigid-body nodes of the geometrically exact beams (shaft, turbo, blade rows).
BEAM_NODES = ("euler", "lie_group")


def default_beam_nodes(model) -> str:
    """The beam nodes of ``model``'s multibody runs when the options leave them open:
    ``"lie_group"``, except ``"euler"`` for rotors with journal bearings (their full Newton
    at 1e-9 and the film's start at equilibrium are measured on Euler parameters only).

    Measured (``docs/notes/rotation_parametrisation.md``, section 5): on the pump
    (``models/mstmp.toml``) from 30,000 to 36,000 rpm at the README run-up's step (40 us),
    against a 1/160-revolution reference, Lie-group nodes with their run-up settings
    (spectral radius 0.9, the blades' turned start of Newton, modified Newton with a
    Jacobian every step at 1e-7) are off by -1.6e-3 in the peak orbit and -1.6e-2 in the
    peak blade-tip flap, where Euler parameters with theirs (0.5, full Newton) are off by
    -1.8e-2 and -3.1e-2 (``benchmarks/bench_runup.py``'s pump case, idle: 56.7 steps/s on
    Lie-group nodes against 24.5 on Euler parameters); the balanced pump started at 36,000
    rpm stays centred to 3e-13 m (Euler parameters 6.5e-10 m). On the bladeless beam
    rotors (``docs/notes/runup_time_split.md``, "Lie-group nodes for the beam rotors"):
    the Friswell, Jeffcott and AMB rotor run-ups' peak orbits are -1.3e-3, -3.2e-3 and
    -3.7e-3 off their step-converged values against -2.1e-3, -4.7e-3 and -4.8e-3 on Euler
    parameters, in 2.9-3.2 Newton iterations per step against 7.0-7.6.
    """
    return "euler" if model.has_journal_bearings else "lie_group"


def resolved_options(options, model) -> MultibodyOptions:
    """``options`` (default :class:`MultibodyOptions`) with what they leave open chosen
    for ``model`` (:meth:`MultibodyOptions.for_model`): what a build of ``model`` uses."""
    return (options or MultibodyOptions()).for_model(model)


@dataclass(frozen=True)
class MultibodyOptions:
    """Choices of the multibody model.

    Parameters
    ----------
    shaft, turbo
        Formulation of the shaft and of the turbo body: ``"beam"`` (geometrically exact
        beam elements on the linear model's nodes) or ``"ffrf"`` (a flexible body of a
        revolved Hex8 mesh, reduced by Hurty--Craig--Bampton modes, on a floating frame).
        ``docs/multibody.md`` says which to use when, with measured accuracy and cost.
        Blade rows are always geometrically exact beams, clamped to the turbo body
        whichever its formulation.
    axial_stiffness
        Axial spring (N/m) at the first bearing; default: 10x the largest lateral bearing
        stiffness (the linear model has no axial DOF).
    drive_frequency_hz
        Natural frequency of the rotor's polar inertia on the torsional drive spring (Hz);
        high enough to sit above the lateral modes of interest.
    drive_damping_ratio
        Damping ratio of that drive mode.
    drive
        ``"speed"``: the speed is prescribed (stiff torsional drive whose angle and speed
        set points follow the profile); ``"torque"``: a motor whose torque follows a
        proportional speed controller, T = K (Omega_ref - Omega) with
        K = J_p 2 pi f_c, so the spin lags a ramp of acceleration a by a / (2 pi f_c).
    speed_controller_bandwidth_hz
        f_c of the ``"torque"`` drive (Hz).
    beam_subdivisions
        Geometrically exact elements per element of the linear model's mesh. Exudyn's
        two-node beam interpolates linearly, so it needs finer elements than the linear
        model's cubic Timoshenko element for the same accuracy.
    ffrf_circumferential_divisions
        Cells around the circumference of an FFRF mesh (a multiple of 4, >= 8).
    ffrf_axial_element_size
        Largest axial element length of an FFRF mesh (m); default: the body's length / 120.
    ffrf_eigenmodes
        Fixed-interface eigenmodes of the HCB basis (more are kept to finish a degenerate
        pair); six static modes per interface come on top, except the reference one.
    ffrf_stiffness_damping
        Stiffness-proportional damping (s) on the FFRF modal coordinates (rotating,
        internal damping; 0 like the linear model).
    blade_subdivisions
        Geometrically exact elements per element of a blade row (``elements`` in the
        model file), for the same reason as ``beam_subdivisions``. Measured on the pump
        model at rest, coupled blade-row modes vs the linear model: +0.9 % with 1,
        +0.15 % with 2 (the default), -0.06 % with 4.
    beam_nodes
        Rigid-body nodes of every geometrically exact beam (beam shaft, beam turbo, blade
        rows): ``"euler"`` (``NodeRigidBodyEP``, Euler parameters) or ``"lie_group"``
        (``NodeRigidBodyRotVecLG``, a rotation vector that generalised-alpha updates on the
        rotation group, with the kinematic relations that
        :func:`~rotormbs.mbs.settings.simulation_settings` sets). Generalised-alpha damps
        the Euler parameters' swing at half the spin, so a freely spinning rotor on
        ``"euler"`` nodes loses spin and the step's stability limit is low; on
        ``"lie_group"`` nodes it keeps its angular momentum to round-off
        (``docs/notes/rotation_parametrisation.md``). An FFRF body's floating frame stays
        on Euler parameters either way (``docs/multibody.md``), the sleeves on Rxyz nodes.
        None (the default) chooses per model (:meth:`for_model`, :func:`default_beam_nodes`).
    """

    axial_stiffness: float | None = None
    drive_frequency_hz: float = 400.0
    drive_damping_ratio: float = 0.7
    drive: str = "speed"
    speed_controller_bandwidth_hz: float = 5.0
    beam_subdivisions: int = 4
    shaft: str = "beam"
    turbo: str = "beam"
    ffrf_circumferential_divisions: int = 16
    ffrf_axial_element_size: float | None = None
    ffrf_eigenmodes: int = 12
    ffrf_stiffness_damping: float = 0.0
    blade_subdivisions: int = 2
    beam_nodes: str | None = None

    def __post_init__(self):
        if self.drive not in DRIVES:
            raise AnalysisError(f"multibody options: drive must be one of "
                                f"{', '.join(DRIVES)}, got {self.drive!r}")
        if not self.speed_controller_bandwidth_hz > 0:
            raise AnalysisError("multibody options: speed_controller_bandwidth_hz must be "
                                f"positive, got {self.speed_controller_bandwidth_hz:g} Hz")
        for name in ("shaft", "turbo"):
            if getattr(self, name) not in BODY_FORMULATIONS:
                raise AnalysisError(f"multibody options: {name} must be one of "
                                    f"{', '.join(BODY_FORMULATIONS)}, got "
                                    f"{getattr(self, name)!r}")
        if self.beam_nodes is not None and self.beam_nodes not in BEAM_NODES:
            raise AnalysisError(f"multibody options: beam_nodes must be one of "
                                f"{', '.join(BEAM_NODES)}, got {self.beam_nodes!r}")
        for name in ("beam_subdivisions", "blade_subdivisions"):
            value = getattr(self, name)
            if not (isinstance(value, int) and value >= 1):
                raise AnalysisError(f"multibody options: {name} must be a whole number "
                                    f">= 1, got {value!r}")

    def for_model(self, model) -> MultibodyOptions:
        """These options with ``beam_nodes`` chosen for ``model`` where it is None
        (:func:`default_beam_nodes`)."""
        if self.beam_nodes is not None:
            return self
        return replace(self, beam_nodes=default_beam_nodes(model))

    @property
    def lie_group_beams(self) -> bool:
        """Every rotor body a geometrically exact beam on Lie-group nodes (no FFRF body,
        whose floating frame is an Euler-parameter node):
        :func:`~rotormbs.mbs.settings.runup_spectral_radius` and the step limit
        (:func:`~rotormbs.mbs.settings.largest_rotation_per_step`) go by it."""
        return self.beam_nodes == "lie_group" and self.shaft == "beam" and self.turbo == "beam"

    def formulation(self, body: str) -> str:
        """Formulation of the body called ``body`` (``"shaft"`` or the turbo's name)."""
        return self.shaft if body == "shaft" else self.turbo
