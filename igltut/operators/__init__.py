"""Discrete differential geometry operators on triangle meshes (the tutorial's chapters).

Every function takes ``V`` ((n, 3) vertex positions; lists, float32 and ints
are fine) and ``F`` ((m, 3) triangle indices; int32, int64 or integer-valued
floats), checks them in :mod:`igltut._validate` before calling libigl, and
returns numpy arrays or scipy sparse matrices. One function per module, named
after it.

Any size of mesh gives the same answers, scaled: each operator runs libigl on
``V`` divided by a power of two near its size and multiplies the result back
(:func:`igltut._validate.scale_normalized`), so coordinates from 1e-150 to
1e150 work; a result that would leave float64's range, or come back as NaN
or inf where it should not, raises ``ValueError`` instead. Arguments with a
unit of length (a time step, handle positions, bone translations, a
starting uv map that keeps lengths) are divided by the same power of two;
values a result is linear in (harmonic's boundary values, LSCM's pins,
smooth_function's data) by their own. A weight with a unit of length**4
(smooth_function's ``alpha``, which balances an energy in 1 / length**2
against a data term in length**2) is converted to match, and raises when
the conversion leaves float64's range. The classes (:class:`ARAP`,
:class:`DirectDeltaMush`, :class:`HeatGeodesic`) do the same in their precomputation and in each
solve; :func:`tet_grid` takes no mesh (a box: its grid scales with it).
"""

from .ambient_occlusion import ambient_occlusion
from .arap import ARAP
from .arap_parametrization import arap_parametrization
from .average_edge_length import average_edge_length
from .biharmonic_coordinates import biharmonic_coordinates
from .boundary_facets import boundary_facets
from .boundary_loop import boundary_loop
from .bounded_biharmonic_weights import bounded_biharmonic_weights
from .corner_normals import corner_normals
from .cotangent_laplacian import cotangent_laplacian
from .decimate import decimate
from .direct_delta_mush import DirectDeltaMush
from .dual_quaternion_skinning import dual_quaternion_skinning
from .eigen_decomposition import eigen_decomposition
from .exact_geodesic import exact_geodesic
from .face_areas import face_areas
from .face_barycenters import face_barycenters
from .face_normals import face_normals
from .gaussian_curvature import gaussian_curvature
from .gradient import face_vectors, gradient
from .harmonic import harmonic
from .harmonic_parametrization import harmonic_parametrization
from .heat_geodesic import HeatGeodesic
from .internal_angles import internal_angles
from .irregular_vertices import irregular_vertices
from .isolines import Isolines, isolines
from .kelvinlet import kelvinlet
from .laplacian_from_gradient import laplacian_from_gradient
from .linear_blend_skinning import linear_blend_skinning
from .loop_subdivision import loop_subdivision
from .lscm import lscm
from .marching_cubes import marching_cubes
from .marching_tets import marching_tets
from .mass_matrix import mass_matrix
from .mean_curvature import mean_curvature
from .mean_curvature_flow import mean_curvature_flow
from .mean_curvature_normal import mean_curvature_normal
from .mesh_boolean import mesh_boolean
from .min_quad_with_fixed import min_quad_with_fixed
from .planarize_quad_mesh import planarize_quad_mesh
from .principal_curvature import PrincipalCurvature, principal_curvature
from .quad_planarity import quad_planarity
from .quadratic_program import quadratic_program
from .rigid_skinning import rigid_skinning
from .signed_distance import signed_distance
from .slim import slim
from .smooth_function import smooth_function
from .tet_grid import tet_grid
from .tetrahedralize import tetrahedralize
from .triangulate import triangulate
from .upsample import upsample
from .uv_distortion import uv_distortion
from .vertex_normals import vertex_normals
from .winding_number import winding_number

__all__ = [
    "ARAP",
    "DirectDeltaMush",
    "HeatGeodesic",
    "Isolines",
    "PrincipalCurvature",
    "ambient_occlusion",
    "arap_parametrization",
    "average_edge_length",
    "biharmonic_coordinates",
    "boundary_facets",
    "boundary_loop",
    "bounded_biharmonic_weights",
    "corner_normals",
    "cotangent_laplacian",
    "decimate",
    "dual_quaternion_skinning",
    "eigen_decomposition",
    "exact_geodesic",
    "face_areas",
    "face_barycenters",
    "face_normals",
    "face_vectors",
    "gaussian_curvature",
    "gradient",
    "harmonic",
    "harmonic_parametrization",
    "internal_angles",
    "irregular_vertices",
    "isolines",
    "kelvinlet",
    "laplacian_from_gradient",
    "linear_blend_skinning",
    "loop_subdivision",
    "lscm",
    "marching_cubes",
    "marching_tets",
    "mass_matrix",
    "mean_curvature",
    "mean_curvature_flow",
    "mean_curvature_normal",
    "mesh_boolean",
    "min_quad_with_fixed",
    "planarize_quad_mesh",
    "principal_curvature",
    "quad_planarity",
    "quadratic_program",
    "rigid_skinning",
    "signed_distance",
    "slim",
    "smooth_function",
    "tet_grid",
    "tetrahedralize",
    "triangulate",
    "upsample",
    "uv_distortion",
    "vertex_normals",
    "winding_number",
]
