"""Discrete differential geometry operators on triangle meshes, and the tutorial's deformations.

Every function takes ``V`` ((n, 3) vertex positions; lists, float32 and ints
are fine) and ``F`` ((m, 3) triangle indices; int32, int64 or integer-valued
floats), checks them in :mod:`igltut._validate` before calling libigl, and
returns numpy arrays or scipy sparse matrices. One function per module, named
after it.
"""

from .arap import ARAP
from .average_edge_length import average_edge_length
from .cotangent_laplacian import cotangent_laplacian
from .direct_delta_mush import DirectDeltaMush
from .exact_geodesic import exact_geodesic
from .face_areas import face_areas
from .face_barycenters import face_barycenters
from .face_normals import face_normals
from .gaussian_curvature import gaussian_curvature
from .gradient import face_vectors, gradient
from .harmonic import harmonic
from .laplacian_from_gradient import laplacian_from_gradient
from .linear_blend_skinning import linear_blend_skinning
from .mass_matrix import mass_matrix
from .mean_curvature import mean_curvature
from .mean_curvature_flow import mean_curvature_flow
from .mean_curvature_normal import mean_curvature_normal
from .principal_curvature import PrincipalCurvature, principal_curvature
from .rigid_skinning import rigid_skinning
from .vertex_normals import vertex_normals

__all__ = [
    "ARAP",
    "DirectDeltaMush",
    "PrincipalCurvature",
    "average_edge_length",
    "cotangent_laplacian",
    "exact_geodesic",
    "face_areas",
    "face_barycenters",
    "face_normals",
    "face_vectors",
    "gaussian_curvature",
    "gradient",
    "harmonic",
    "laplacian_from_gradient",
    "linear_blend_skinning",
    "mass_matrix",
    "mean_curvature",
    "mean_curvature_flow",
    "mean_curvature_normal",
    "principal_curvature",
    "rigid_skinning",
    "vertex_normals",
]
