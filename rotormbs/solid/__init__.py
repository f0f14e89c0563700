"""Solid model of an axisymmetric body: revolved Hex8 mesh, element, assembly, node sets.

numpy and scipy only (no Exudyn): the flexible FFRF bodies of :mod:`rotormbs.mbs.bodies.ffrf`
are reduced from these matrices, and the tests hold them against scipy solutions of the
full mesh.

- :mod:`~rotormbs.solid.material`: isotropic material and its elasticity matrix;
- :mod:`~rotormbs.solid.mesh`: the structured revolved mesh (area-true ring polygons,
  square core, shared radial grid, required node planes);
- :mod:`~rotormbs.solid.hex8`: Hex8 with Wilson-Taylor incompatible modes, consistent mass;
- :mod:`~rotormbs.solid.assembly`: global sparse mass and stiffness (DOF ``3 n + k``) and
  the rigid (RBE2) interface transformation;
- :mod:`~rotormbs.solid.node_sets`: node planes, rim rings and subsets, surface triangles.
"""

from .assembly import SolidMatrices, assemble_solid, rigid_interface_transformation
from .hex8 import hex8_element_matrices
from .material import SolidMaterial
from .mesh import AxialSegment, RevolvedMesh, polygon_area_scale, revolved_hex_mesh
from .node_sets import nodes_in_plane, rim_node_subset, surface_triangles

__all__ = [
    "SolidMaterial",
    "AxialSegment",
    "RevolvedMesh",
    "SolidMatrices",
    "polygon_area_scale",
    "revolved_hex_mesh",
    "hex8_element_matrices",
    "assemble_solid",
    "nodes_in_plane",
    "rim_node_subset",
    "surface_triangles",
    "rigid_interface_transformation",
]
