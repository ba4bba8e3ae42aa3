"""Discrete differential geometry operators on triangle meshes (chapters 1, 5 and 6 of the tutorial).

Every function takes ``V`` ((n, 3) vertex positions; lists, float32 and ints
are fine) and ``F`` ((m, 3) triangle indices; int32, int64 or integer-valued
floats), checks them in :mod:`igltut._validate` before calling libigl, and
returns numpy arrays or scipy sparse matrices. One function per module, named
after it.
"""

from .ambient_occlusion import ambient_occlusion
from .average_edge_length import average_edge_length
from .cotangent_laplacian import cotangent_laplacian
from .exact_geodesic import exact_geodesic
from .face_areas import face_areas
from .face_barycenters import face_barycenters
from .face_normals import face_normals
from .gaussian_curvature import gaussian_curvature
from .gradient import face_vectors, gradient
from .internal_angles import internal_angles
from .irregular_vertices import irregular_vertices
from .isolines import Isolines, isolines
from .laplacian_from_gradient import laplacian_from_gradient
from .loop_subdivision import loop_subdivision
from .marching_tets import marching_tets
from .mass_matrix import mass_matrix
from .mean_curvature import mean_curvature
from .mean_curvature_flow import mean_curvature_flow
from .mean_curvature_normal import mean_curvature_normal
from .principal_curvature import PrincipalCurvature, principal_curvature
from .smooth_function import smooth_function
from .tet_grid import tet_grid
from .upsample import upsample
from .vertex_normals import vertex_normals

__all__ = [
    "Isolines",
    "PrincipalCurvature",
    "ambient_occlusion",
    "average_edge_length",
    "cotangent_laplacian",
    "exact_geodesic",
    "face_areas",
    "face_barycenters",
    "face_normals",
    "face_vectors",
    "gaussian_curvature",
    "gradient",
    "internal_angles",
    "irregular_vertices",
    "isolines",
    "laplacian_from_gradient",
    "loop_subdivision",
    "marching_tets",
    "mass_matrix",
    "mean_curvature",
    "mean_curvature_flow",
    "mean_curvature_normal",
    "principal_curvature",
    "smooth_function",
    "tet_grid",
    "upsample",
    "vertex_normals",
]
