"""quatregion for Python: rotations in 3-D at SIMD speed, exact at gimbal lock.

- The fast functional API (scalar-first quaternions, the library's conventions):
  :func:`quat2euler`, :func:`euler2quat`, :func:`euler2euler`, :func:`quat2matrix`,
  :func:`matrix2quat`, :func:`validate_matrix`, plus the paper's :func:`classify`,
  :func:`paper_method`, and :func:`identify`, :func:`simulate`.
- :class:`Rotation`: a drop-in for ``scipy.spatial.transform.Rotation``.

See docs/python.md for the conventions and every intended difference from scipy.
"""

from ._api import (
    DEFAULT_NEAR_THRESHOLD,
    DEFAULT_SINGULAR_THRESHOLD,
    INVALID_INPUT,
    NEAR_SINGULAR,
    REGULAR,
    SCIPY_SINGULAR_THRESHOLD,
    SINGULAR,
    EulerResult,
    EulerStatus,
    IdentifyReport,
    MatrixReport,
    MatrixStatus,
    RegionResult,
    RegionStatus,
    classify,
    euler2euler,
    euler2quat,
    identify,
    matrix2quat,
    paper_method,
    parse_sequence,
    quat2euler,
    quat2matrix,
    region_name,
    release_memory,
    set_memory_pool_limit,
    simd_level,
    simulate,
    validate_matrix,
)
from ._core import version as __version__
from ._rotation import Rotation

Status = EulerStatus

__all__ = [
    "Rotation",
    "EulerStatus",
    "Status",
    "REGULAR",
    "NEAR_SINGULAR",
    "SINGULAR",
    "INVALID_INPUT",
    "MatrixStatus",
    "RegionStatus",
    "EulerResult",
    "MatrixReport",
    "RegionResult",
    "IdentifyReport",
    "parse_sequence",
    "quat2euler",
    "euler2quat",
    "euler2euler",
    "quat2matrix",
    "matrix2quat",
    "validate_matrix",
    "classify",
    "region_name",
    "paper_method",
    "identify",
    "simulate",
    "simd_level",
    "set_memory_pool_limit",
    "release_memory",
    "DEFAULT_SINGULAR_THRESHOLD",
    "DEFAULT_NEAR_THRESHOLD",
    "SCIPY_SINGULAR_THRESHOLD",
]
