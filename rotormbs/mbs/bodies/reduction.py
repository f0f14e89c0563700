r"""Hurty--Craig--Bampton reduction of a revolved mesh and its ObjectFFRFreducedOrder.

The mesh and its mass and stiffness come from :mod:`rotormbs.solid`. They are handed to
Exudyn's ``FEMinterface``, reduced with Hurty--Craig--Bampton modes whose boundaries are
rigid (RBE2) interface node sets at chosen axial planes (bearings, joints), and turned into
an ``ObjectFFRFreducedOrder`` whose floating frame is a ``NodeRigidBodyEP`` node.

Why these choices (measured on Exudyn 1.13.6, see ``docs/notes/ffrf.md``):

- Euler parameters, not Rxyz, for the frame: with ``NodeRigidBodyRxyz`` the C++ object gives
  a wrong whirl response once the spinning frame tilts.
- ``MarkerSuperElementRigid`` / ``MarkerSuperElementPosition`` on a few rim nodes of an
  interface, not on all of them: the marker cost grows with its node count, and a symmetric
  subset of a ring moves like the whole interface (the static modes move it rigidly; the
  eigenmodes deform it, in patterns a symmetric subset averages out).

Axes: shaft axis :math:`z`, spin about :math:`+z` (see :mod:`rotormbs.linear.dofs`).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import exudyn as exu
import exudyn.itemInterface as items
import numpy as np
import scipy.sparse as sp
from exudyn.FEM import FEMinterface, HCBstaticModeSelection, ObjectFFRFreducedOrderInterface

from rotormbs.errors import ModelError
from rotormbs.solid import (
    RevolvedMesh,
    SolidMatrices,
    nodes_in_plane,
    rim_node_subset,
    surface_triangles,
)

__all__ = [
    "ReducedShaft",
    "FlexibleBody",
    "reduce_shaft",
    "add_flexible_body",
    "add_interface_marker",
]


@dataclass(frozen=True, eq=False)
class ReducedShaft:
    """A meshed shaft reduced with Hurty--Craig--Bampton modes.

    Attributes
    ----------
    mesh : RevolvedMesh
        The mesh the modes live on.
    fem : exudyn.FEM.FEMinterface
        Nodes, mass, stiffness, surface and the mode basis (``fem.modeBasis``).
    interface_planes : tuple of float
        Axial positions (m) of the RBE2 interfaces, the first one being the reference
        interface whose six rigid modes are left to the floating frame.
    interface_nodes : tuple of int arrays
        All mesh nodes of each interface.
    interface_radius : float or None
        Nominal radius (m) of the interface rings when one radius serves all planes, None
        for whole node planes or radii that differ from plane to plane.
    fixed_interface_frequencies_hz : ndarray
        Eigenfrequencies (Hz) of the body with all interfaces held rigidly fixed (the
        eigen-mode part of the HCB basis).
    interface_radii : tuple of (float or None)
        Nominal ring radius (m) of every interface, None for a whole node plane.
    attached_points : tuple of int arrays
        For every interface, the FEM node numbers of the point masses attached rigidly to
        it (numbered after the mesh nodes; empty without attached masses).
    """

    mesh: RevolvedMesh
    fem: FEMinterface
    interface_planes: tuple[float, ...]
    interface_nodes: tuple[np.ndarray, ...]
    interface_radius: float | None
    fixed_interface_frequencies_hz: np.ndarray
    interface_radii: tuple[float | None, ...] = ()
    attached_points: tuple[np.ndarray, ...] = ()

    def ring_radius(self, z: float) -> float | None:
        """Nominal ring radius (m) of the interface at plane ``z`` (None: whole plane)."""
        index = int(np.argmin(np.abs(np.asarray(self.interface_planes) - z)))
        if abs(self.interface_planes[index] - z) > 1e-9 * max(1.0, abs(z)):
            raise ModelError(f"interface plane z = {z} m: not an interface of the reduction; "
                             f"interfaces at {list(self.interface_planes)} m")
        return self.interface_radii[index]

    @property
    def number_of_modes(self) -> int:
        """Number of flexible (modal) coordinates: static interface modes + eigenmodes."""
        return self.fem.modeBasis["matrix"].shape[1]


@dataclass(frozen=True)
class FlexibleBody:
    """Indices of one ObjectFFRFreducedOrder in a MainSystem.

    Attributes
    ----------
    reduced : ReducedShaft
        The reduction it was built from.
    reference_node : exudyn NodeIndex
        The ``NodeRigidBodyEP`` floating-frame node (3 positions + 4 Euler parameters).
    modal_node : exudyn NodeIndex
        The ``NodeGenericODE2`` with the modal coordinates.
    body : exudyn ObjectIndex
        The ``ObjectFFRFreducedOrder``.
    """

    reduced: ReducedShaft
    reference_node: object
    modal_node: object
    body: object


def _interface_nodes(mesh: RevolvedMesh, z: float, radius: float | None) -> np.ndarray:
    if radius is None:
        return nodes_in_plane(mesh, z)
    return nodes_in_plane(mesh, z, radius)


# Extra eigenmodes computed beyond the request, to find where a degenerate group ends.
_EXTRA_EIGENMODES = 4


def _keep_whole_groups(fem: FEMinterface, number_of_static_modes: int, requested: int) -> None:
    """Sort the eigenmodes of an HCB basis and keep at least ``requested`` of them, up to
    the end of the last degenerate group (pairs of an axisymmetric body, or more)."""
    basis = fem.modeBasis["matrix"]
    eigenvalues = np.asarray(fem.eigenValues, dtype=float)
    order = np.argsort(eigenvalues)
    eigenvalues = eigenvalues[order]
    keep = requested
    while 0 < keep < len(eigenvalues) and (
        eigenvalues[keep] - eigenvalues[keep - 1] <= 1e-6 * eigenvalues[keep]
    ):
        keep += 1
    if keep == len(eigenvalues) and requested > 0:
        raise ModelError(
            f"reduce_shaft: number_of_eigenmodes {requested}: the modes around it are "
            f"degenerate beyond {_EXTRA_EIGENMODES} extra modes; ask for a different number"
        )
    static = basis[:, :number_of_static_modes]
    eigen = basis[:, number_of_static_modes:][:, order[:keep]]
    fem.modeBasis = {"matrix": np.hstack([static, eigen]), "type": fem.modeBasis["type"]}
    fem.eigenValues = eigenvalues[:keep]


def reduce_shaft(
    mesh: RevolvedMesh,
    matrices: SolidMatrices,
    interface_planes: Sequence[float],
    number_of_eigenmodes: int,
    *,
    interface_radius: float | Sequence[float | None] | None = None,
    attached_masses: Sequence[tuple[int, np.ndarray, np.ndarray]] = (),
) -> ReducedShaft:
    """Hurty--Craig--Bampton reduction with rigid (RBE2) interfaces at axial planes.

    Parameters
    ----------
    mesh : RevolvedMesh
        The mesh; every interface plane must be one of its node planes.
    matrices : SolidMatrices
        Mass (kg) and stiffness (N/m) of the mesh.
    interface_planes : sequence of float
        Axial positions (m) of the interfaces, at least one. Each gives six static modes
        except the first, whose rigid motion the floating frame carries.
    number_of_eigenmodes : int
        Fixed-interface eigenmodes added to the static modes; more are kept when the
        last one belongs to a degenerate group (the pairs of an axisymmetric body).
    interface_radius : float, optional
        Nominal radius (m) of the ring used as interface; default: all nodes of the plane.
        The rigid (RBE2) interface stiffens the body a little, the more the larger it is:
        free-free, the second bending pair came out +0.09 % with whole planes and +0.01 %
        with the innermost ring (``mesh.ring_radii[0]``), see ``docs/notes/ffrf.md``.
        A sequence gives one radius (or None) per interface plane.
    attached_masses : sequence of (interface index, positions, masses)
        Point masses (kg) at positions (m, shape (k, 3), mesh coordinates) carried rigidly
        by an interface: they join its RBE2 node set with zero weight (the interface
        centre stays the ring's centre) and enter the mass matrix as lumped masses. A
        rigid disk is a set of such points with its mass and inertia; being ordinary
        (isotropic) nodal masses, they take part in every inertia term of the floating
        frame formulation exactly like the mesh's own mass, gyroscopic coupling included,
        with no extra coordinate or constraint.

    Returns
    -------
    ReducedShaft
    """
    if len(interface_planes) == 0:
        raise ModelError("reduce_shaft: interface_planes: expected at least one plane, got none")
    if number_of_eigenmodes < 0:
        raise ModelError(
            f"reduce_shaft: number_of_eigenmodes must be >= 0, got {number_of_eigenmodes}"
        )
    if interface_radius is None or isinstance(interface_radius, int | float):
        radii = (interface_radius,) * len(interface_planes)
    else:
        radii = tuple(interface_radius)
        if len(radii) != len(interface_planes):
            raise ModelError(
                f"reduce_shaft: interface_radius: expected one radius per interface plane "
                f"({len(interface_planes)}), got {len(radii)}"
            )
    radii = tuple(None if r is None else float(r) for r in radii)
    positions = [np.array(mesh.nodes, dtype=float)]
    lumped = []
    attached = [[] for _ in interface_planes]
    next_node = len(mesh.nodes)
    for index, points, masses in attached_masses:
        points = np.atleast_2d(np.asarray(points, dtype=float))
        masses = np.atleast_1d(np.asarray(masses, dtype=float))
        if not 0 <= index < len(interface_planes) or points.shape != (len(masses), 3) or (
            np.any(masses <= 0.0)
        ):
            raise ModelError(
                f"reduce_shaft: attached_masses: expected (interface index below "
                f"{len(interface_planes)}, positions (k, 3), k positive masses), got index "
                f"{index}, positions {points.shape}, masses {masses.shape}"
            )
        positions.append(points)
        lumped.append(masses)
        attached[index].extend(range(next_node, next_node + len(masses)))
        next_node += len(masses)
    n_extra = next_node - len(mesh.nodes)
    mass, stiffness = matrices.mass.tocsr(), matrices.stiffness.tocsr()
    if n_extra:
        extra_mass = np.repeat(np.concatenate(lumped), 3)
        mass = sp.block_diag([mass, sp.diags(extra_mass)], format="csr")
        stiffness = sp.block_diag([stiffness, sp.csr_matrix((3 * n_extra, 3 * n_extra))],
                                  format="csr")
    fem = FEMinterface()
    fem.nodes = {"Position": np.concatenate(positions)}
    fem.elements = [{"Name": "revolvedHex8", "Hex8": np.array(mesh.elements)}]
    fem.massMatrix = mass
    fem.stiffnessMatrix = stiffness
    # Own vectorised surface: FEMinterface.VolumeToSurfaceElements loops in Python.
    fem.surface = [{"Name": "meshSurface", "Trigs": surface_triangles(mesh)}]
    fem.metaData = {"source": "rotormbs.solid.revolved_hex_mesh"}

    interface_nodes = tuple(_interface_nodes(mesh, z, r) for z, r in zip(interface_planes, radii,
                                                                         strict=True))
    # Uniform weights: every interface set is mirror-symmetric, so its mean is on the axis;
    # attached points get zero weight so that they do not move the interface centre.
    boundary = [np.concatenate([nodes, np.array(extra, dtype=int)])
                for nodes, extra in zip(interface_nodes, attached, strict=True)]
    weights = [np.concatenate([np.full(len(nodes), 1.0 / len(nodes)), np.zeros(len(extra))])
               for nodes, extra in zip(interface_nodes, attached, strict=True)]
    # More eigenmodes than asked: the body is axisymmetric, and a basis that holds only one
    # mode of a degenerate pair breaks the symmetry (splits the pair's frequencies).
    fem.ComputeHurtyCraigBamptonModes(
        boundaryNodesList=[list(map(int, nodes)) for nodes in boundary],
        nEigenModes=int(number_of_eigenmodes) + _EXTRA_EIGENMODES,
        useSparseSolver=True,
        computationMode=HCBstaticModeSelection.RBE2,
        boundaryNodesWeights=weights,
        excludeRigidBodyMotion=True,
        timerTreshold=10**12,  # (sic, Exudyn's name) no timing lines on stdout
    )
    _keep_whole_groups(fem, 6 * (len(interface_nodes) - 1), int(number_of_eigenmodes))
    return ReducedShaft(
        mesh=mesh,
        fem=fem,
        interface_planes=tuple(float(z) for z in interface_planes),
        interface_nodes=interface_nodes,
        interface_radius=radii[0] if len(set(radii)) == 1 else None,
        fixed_interface_frequencies_hz=np.asarray(fem.GetEigenFrequenciesHz()),
        interface_radii=radii,
        attached_points=tuple(np.array(extra, dtype=int) for extra in attached),
    )


def add_flexible_body(
    mbs,
    reduced: ReducedShaft,
    *,
    position: Sequence[float] = (0.0, 0.0, 0.0),
    velocity: Sequence[float] = (0.0, 0.0, 0.0),
    angular_velocity: Sequence[float] = (0.0, 0.0, 0.0),
    mass_proportional_damping: float = 0.0,
    stiffness_proportional_damping: float = 0.0,
    name: str = "shaft",
) -> FlexibleBody:
    """Add the reduced shaft as an ObjectFFRFreducedOrder with a Euler-parameter frame.

    Parameters
    ----------
    mbs : exudyn.MainSystem
        The system to add to.
    reduced : ReducedShaft
        Output of :func:`reduce_shaft`.
    position : sequence of 3 float
        Reference position of the frame (m); the mesh coordinates are relative to it.
    velocity : sequence of 3 float
        Initial frame velocity (m/s).
    angular_velocity : sequence of 3 float
        Initial angular velocity (rad/s), global axes; ``(0, 0, Omega)`` to start spinning.
    mass_proportional_damping, stiffness_proportional_damping : float
        Rayleigh factors (1/s and s) on the modal coordinates only.
    name : str
        Object name; the nodes get ``NodeRigidBody:<name>`` and ``NodeGeneric:<name>``.

    Returns
    -------
    FlexibleBody
    """
    for label, vector in (("position", position), ("velocity", velocity),
                          ("angular_velocity", angular_velocity)):
        if len(vector) != 3:
            raise ModelError(f"add_flexible_body: {label}: expected 3 values, got {len(vector)}")
    interface = ObjectFFRFreducedOrderInterface(
        reduced.fem, rigidBodyNodeType=exu.NodeType.RotationEulerParameters
    )
    added = interface.AddObjectFFRFreducedOrder(
        mbs,
        positionRef=list(map(float, position)),
        initialVelocity=list(map(float, velocity)),
        initialAngularVelocity=list(map(float, angular_velocity)),
        massProportionalDamping=float(mass_proportional_damping),
        stiffnessProportionalDamping=float(stiffness_proportional_damping),
        name=name,
    )
    return FlexibleBody(
        reduced=reduced,
        reference_node=added["nRigidBody"],
        modal_node=added["nGenericODE2"],
        body=added["oFFRFreducedOrder"],
    )


def add_interface_marker(
    mbs,
    body: FlexibleBody,
    z: float,
    *,
    radius: float | None = None,
    node_count: int = 4,
    rigid: bool = True,
    offset: Sequence[float] = (0.0, 0.0, 0.0),
    rotation=None,
):
    """Marker on a few rim nodes of the body at plane ``z``.

    Parameters
    ----------
    mbs : exudyn.MainSystem
    body : FlexibleBody
    z : float
        Axial position (m) of a node plane, normally an HCB interface plane.
    radius : float, optional
        Nominal ring radius (m); default: the interface ring of the reduction if it has
        one, else the outer radius of the body at ``z``. On a ring of an RBE2 interface
        the marker moves exactly like the whole interface.
    node_count : int
        Number of equally spaced ring nodes the marker uses (a multiple of 4 keeps the
        marker centre on the axis). At an RBE2 interface 4 nodes move exactly like all.
    rigid : bool
        ``MarkerSuperElementRigid`` (position and orientation, default) or
        ``MarkerSuperElementPosition``.
    offset, rotation : optional
        Of a rigid marker: its point (m) and frame (3x3) relative to the frame the nodes
        give (body axes at the ring centre). On an RBE2 interface this is the interface's
        rigid motion carried to that point.

    Returns
    -------
    exudyn MarkerIndex
    """
    mesh = body.reduced.mesh
    if radius is None:
        radius = body.reduced.interface_radius
    if radius is None:
        in_plane = nodes_in_plane(mesh, z)
        radius = float(mesh.ring_radii[mesh.node_ring[in_plane].max()])
    subset = [int(n) for n in rim_node_subset(mesh, z, radius, node_count)]
    weights = np.full(len(subset), 1.0 / len(subset))
    if rigid:
        frame = np.eye(3) if rotation is None else np.asarray(rotation, dtype=float)
        return mbs.AddMarker(items.MarkerSuperElementRigid(
            bodyNumber=body.body, meshNodeNumbers=subset, weightingFactors=weights,
            localHT=exu.HT(rotation=frame, translation=[float(v) for v in offset])))
    return mbs.AddMarker(items.MarkerSuperElementPosition(
        bodyNumber=body.body, meshNodeNumbers=subset, weightingFactors=weights))
