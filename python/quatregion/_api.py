"""The fast functional API: numpy in, numpy out, the library's conventions (scalar first).

Every function accepts one record (a quaternion ``(4,)``, a triple ``(3,)``, a matrix
``(3, 3)``) or any stack of them (``(..., 4)`` and so on; the leading dimensions are kept).
float32 stays float32, float64 stays float64, other real inputs (integers) become float64.
C-contiguous input is read in place; other layouts are copied once to a contiguous array.
Bad elements (zero, NaN, infinite input) never raise: they get NaN angles and the
``INVALID_INPUT`` status. Bad *arguments* raise ``ValueError`` / ``TypeError`` naming the
argument. The conversions release the GIL.
"""

from __future__ import annotations

import enum
import math
import os
import warnings
from typing import Any, Callable, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core

__all__ = [
    "EulerStatus",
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
    "DEFAULT_POOL_BYTES",
    "DEFAULT_SINGULAR_THRESHOLD",
    "DEFAULT_NEAR_THRESHOLD",
    "SCIPY_SINGULAR_THRESHOLD",
]


class EulerStatus(enum.IntEnum):
    """Per-element outcome of a conversion to Euler angles (C++ ``quatregion::euler_status``)."""

    REGULAR = 0  #: away from the singularity: all three angles well determined
    NEAR_SINGULAR = 1  #: within the near threshold: rotation exact, outer angles ill-conditioned
    SINGULAR = 2  #: within the singular threshold (gimbal lock): third angle set to 0
    INVALID_INPUT = 3  #: zero, NaN or infinite input: angles are NaN


REGULAR = EulerStatus.REGULAR
NEAR_SINGULAR = EulerStatus.NEAR_SINGULAR
SINGULAR = EulerStatus.SINGULAR
INVALID_INPUT = EulerStatus.INVALID_INPUT


class MatrixStatus(enum.IntEnum):
    """What a 3x3 matrix is, as a rotation (C++ ``quatregion::matrix_status``)."""

    ROTATION = 0
    NOT_ORTHOGONAL = 1
    REFLECTION = 2
    SINGULAR = 3
    NON_FINITE = 4


class RegionStatus(enum.IntEnum):
    """Whether :func:`classify` found a region (C++ ``quatregion::region_status``)."""

    OK = 0
    ZERO_VECTOR = 1
    NON_FINITE = 2


#: Default singular threshold (rad) for float64: only exact gimbal lock (4 eps).
DEFAULT_SINGULAR_THRESHOLD: float = _core.default_singular_threshold_f64
#: Default near-singular threshold (rad) for float64.
DEFAULT_NEAR_THRESHOLD: float = _core.default_near_threshold_f64
#: scipy's gimbal-lock threshold (rad): within it scipy sets the third angle to zero.
SCIPY_SINGULAR_THRESHOLD: float = 1e-7


class EulerResult(NamedTuple):
    """Angles ``(..., 3)``, status ``(...)`` (uint8, :class:`EulerStatus`) and the distance
    (rad) of the middle angle from its singular value ``(...)`` (NaN for invalid input)."""

    angles: np.ndarray
    status: Any
    distance: Any


class MatrixReport(NamedTuple):
    """Per-matrix validation: status (:class:`MatrixStatus`), ``||R^T R - I||_F``, determinant."""

    status: Any
    orthogonality_error: Any
    determinant: Any


class RegionResult(NamedTuple):
    """Region number 1..26 (0 = none), :class:`RegionStatus` and the sign pattern ``(..., 3)``."""

    region: Any
    status: Any
    signs: np.ndarray


_F64 = np.dtype(np.float64)
_U8 = np.dtype(np.uint8)
_F32 = np.dtype(np.float32)
_SEQ_CACHE: dict = {}
# Bound once for the per-call fast paths (attribute look-ups cost as much as the conversion).
_ndarray = np.ndarray
_quat2euler_record: Callable[..., Any] = _core.quat2euler_record  # returns an EulerResult, or None
# The objects the compiled one-record paths build their results from: fresh float64 (3,) and
# (4,) arrays (a bound copy of a template: no shape or dtype parsing per call), the status
# values as numpy uint8 scalars (immutable, so shared; np.uint8(k) costs ~0.2 us) and the
# result type.
_core.init_one_record(np.zeros(3).copy, np.zeros(4).copy, tuple(np.uint8(k) for k in range(256)),
                      np.float64, EulerResult)

#: Outputs of at least this many bytes come from the compiled output pool (_empty).
_POOL_MIN_BYTES = 1 << 20
#: Default limit of the bytes the pool keeps cached (QUATREGION_POOL_BYTES overrides it).
DEFAULT_POOL_BYTES = 256 << 20


def _pool_limit_from_environment() -> int:
    text = os.environ.get("QUATREGION_POOL_BYTES")
    if text is None or text.strip() == "":
        return DEFAULT_POOL_BYTES
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        warnings.warn(f"QUATREGION_POOL_BYTES={text!r} is not a byte count (an integer >= 0); "
                      f"using the default, {DEFAULT_POOL_BYTES}", RuntimeWarning, stacklevel=2)
        return DEFAULT_POOL_BYTES
    return value


_core.set_pool_limit(_pool_limit_from_environment())


def _empty(shape: tuple, dtype: np.dtype = _F64) -> np.ndarray:
    """``np.empty(shape, dtype)`` for the package's outputs: the large ones come from the
    output pool (memory already mapped, so the conversion does not pay its page faults)."""
    nbytes = dtype.itemsize
    for d in shape:
        nbytes *= d
    if nbytes < _POOL_MIN_BYTES:
        return np.empty(shape, dtype)
    return _core.pooled_empty(shape, dtype.char)  # type: ignore[return-value]


def set_memory_pool_limit(nbytes: int) -> None:
    """Sets how many bytes of freed output arrays the package keeps mapped for reuse
    (default 256 MiB, or ``QUATREGION_POOL_BYTES``); cached blocks beyond the new limit are
    freed, oldest first, so 0 turns the pool off and frees it."""
    if isinstance(nbytes, bool) or not isinstance(nbytes, (int, np.integer)) or nbytes < 0:
        raise ValueError(f"nbytes: expected an integer >= 0, got {nbytes!r}")
    _core.set_pool_limit(int(nbytes))


def release_memory() -> int:
    """Frees the output memory the package keeps for reuse; returns the bytes freed. Arrays
    still in use keep theirs."""
    return _core.release_pool()


def parse_sequence(seq: str) -> int:
    """Index (0..23) of an Euler convention spelled as the CLI spells it.

    ``"ZYX"`` (upper case: intrinsic, moving axes), ``"zyx"`` (lower case: extrinsic, fixed
    axes), or a transforms3d code (``"rzyx"`` = ``"ZYX"``, ``"sxyz"`` = ``"xyz"``).
    Raises ``ValueError`` naming the problem (mixed case, repeated axis, ...).
    """
    try:
        return _SEQ_CACHE[seq]
    except (KeyError, TypeError):
        pass
    if not isinstance(seq, str):
        raise TypeError(f"seq: expected a string such as 'ZYX' or 'zyx', got {type(seq).__name__}")
    idx = _core.parse_sequence(seq)
    _SEQ_CACHE[seq] = idx
    return idx


def _real(x: Any, name: str) -> np.ndarray:
    """x as an ndarray of float32 or float64 (other real dtypes become float64)."""
    a = x if type(x) is np.ndarray else np.asarray(x)
    dt = a.dtype
    if dt is _F64 or dt is _F32 or dt == _F64 or dt == _F32:
        return a
    if dt.kind in "iuf":
        return a.astype(np.float64)
    raise TypeError(f"{name}: expected a real (float or integer) array, got dtype {dt}")


def _flat(a: np.ndarray, tail: Tuple[int, ...], name: str, what: str) -> Tuple[np.ndarray, tuple]:
    """(contiguous 2-D view of a's records, leading shape); ValueError on a wrong shape."""
    k = len(tail)
    if a.ndim < k or a.shape[a.ndim - k :] != tail:
        raise ValueError(f"{name}: expected {what} of shape (..., {', '.join(map(str, tail))}), got shape {a.shape}")
    if not (a.flags.c_contiguous and a.flags.aligned):
        a = np.ascontiguousarray(a)
    lead = a.shape[: a.ndim - k]
    return a.reshape(-1, math.prod(tail)), lead


def _bool(v: Any, name: str) -> bool:
    if v is True or v is False:
        return v
    if isinstance(v, (np.bool_, int)) and v in (0, 1):
        return bool(v)
    raise TypeError(f"{name}: expected True or False, got {v!r}")


def _out(out: Any, shape: tuple, dtype: np.dtype, name: str) -> np.ndarray:
    if out is None:
        return _empty(shape, dtype)
    if type(out) is not np.ndarray:
        raise TypeError(f"{name}: expected a numpy array, got {type(out).__name__}")
    if out.dtype != dtype:
        raise TypeError(f"{name}: expected dtype {dtype}, got {out.dtype}")
    if out.shape != shape:
        raise ValueError(f"{name}: expected shape {shape}, got {out.shape}")
    if not (out.flags.c_contiguous and out.flags.writeable and out.flags.aligned):
        raise ValueError(f"{name}: must be C-contiguous, aligned and writeable")
    return out


def _thresholds(dtype: np.dtype, singular_threshold: Optional[float], near_threshold: Optional[float],
                scipy_compatible: bool) -> Tuple[float, float]:
    f32 = dtype == _F32
    st = _core.default_singular_threshold_f32 if f32 else _core.default_singular_threshold_f64
    nt = _core.default_near_threshold_f32 if f32 else _core.default_near_threshold_f64
    if _bool(scipy_compatible, "scipy_compatible"):
        st = SCIPY_SINGULAR_THRESHOLD
    if singular_threshold is not None:
        st = float(singular_threshold)
        if not st >= 0.0:
            raise ValueError(f"singular_threshold: expected a number >= 0, got {singular_threshold!r}")
    if near_threshold is not None:
        nt = float(near_threshold)
        if not nt >= 0.0:
            raise ValueError(f"near_threshold: expected a number >= 0, got {near_threshold!r}")
    return st, nt


def _euler_outputs(out: Any, lead: tuple, dtype: np.dtype):
    if isinstance(out, tuple):
        if len(out) != 3:
            raise ValueError("out: expected an angles array or a tuple (angles, status, distance)")
        angles = _out(out[0], lead + (3,), dtype, "out[0] (angles)")
        status = _out(out[1], lead, np.dtype(np.uint8), "out[1] (status)")
        distance = _out(out[2], lead, dtype, "out[2] (distance)")
    else:
        angles = _out(out, lead + (3,), dtype, "out")
        status = _empty(lead, _U8)
        distance = _empty(lead, dtype)
    return angles, status, distance


def _result(angles: np.ndarray, status: np.ndarray, distance: np.ndarray, lead: tuple) -> EulerResult:
    if lead == ():
        return EulerResult(angles, status[()], distance[()])
    return EulerResult(angles, status, distance)


def quat2euler(q: Any, seq: str, *, degrees: bool = False, scalar_first: bool = True, out: Any = None,
               singular_threshold: Optional[float] = None, near_threshold: Optional[float] = None,
               scipy_compatible: bool = False) -> EulerResult:
    """Quaternions ``(..., 4)`` -> Euler angles in ``seq``, with status and distance.

    Hamilton quaternions, active rotation, scalar first by default (``scalar_first=False``
    reads ``(x, y, z, w)`` in place); they need not be unit. Angles in sequence order,
    first and third in (-pi, pi], middle in [-pi/2, pi/2] (Tait-Bryan) or [0, pi] (proper).
    The rotation is exact however close to gimbal lock; ``scipy_compatible=True`` zeroes the
    third angle within 1e-7 rad as scipy does (status ``SINGULAR``). ``out`` may be an
    angles array, or a tuple ``(angles, status, distance)``, filled in place.
    """
    if (type(q) is _ndarray and out is None and singular_threshold is None and near_threshold is None
            and scipy_compatible is False and type(seq) is str):
        # One float64 quaternion with the defaults: the per-call fast path. The compiled call
        # answers None for anything but a (4,) C-contiguous float64 array and bool flags.
        conv = _SEQ_CACHE.get(seq)
        if conv is not None:
            r = _quat2euler_record(q, conv, scalar_first, degrees, DEFAULT_SINGULAR_THRESHOLD,
                                   DEFAULT_NEAR_THRESHOLD, True)
            if r is not None:
                return r
    conv = parse_sequence(seq)
    deg = _bool(degrees, "degrees")
    sf = _bool(scalar_first, "scalar_first")
    a = _real(q, "q")
    flat, lead = _flat(a, (4,), "q", "quaternions")
    st, nt = _thresholds(flat.dtype, singular_threshold, near_threshold, scipy_compatible)
    angles, status, distance = _euler_outputs(out, lead, flat.dtype)
    _core.quat2euler(flat, conv, sf, deg, st, nt, angles.reshape(-1, 3), status.reshape(-1),
                     distance.reshape(-1))
    return _result(angles, status, distance, lead)


def euler2quat(angles: Any, seq: str, *, degrees: bool = False, scalar_first: bool = True,
               out: Any = None) -> np.ndarray:
    """Euler angles ``(..., 3)`` in ``seq`` -> unit quaternions ``(..., 4)`` with w >= 0.

    Intrinsic ``"ABC"`` is ``Q_A(a1) Q_B(a2) Q_C(a3)``; extrinsic ``"abc"`` is
    ``Q_c(a3) Q_b(a2) Q_a(a1)``. NaN or infinite angles give NaN quaternions.
    """
    conv = parse_sequence(seq)
    deg = _bool(degrees, "degrees")
    sf = _bool(scalar_first, "scalar_first")
    a = _real(angles, "angles")
    flat, lead = _flat(a, (3,), "angles", "Euler angles")
    res = _out(out, lead + (4,), flat.dtype, "out")
    _core.euler2quat(flat, conv, sf, deg, res.reshape(-1, 4))
    return res


def euler2euler(angles: Any, from_seq: str, to_seq: str, *, degrees: bool = False, out: Any = None,
                singular_threshold: Optional[float] = None, near_threshold: Optional[float] = None,
                scipy_compatible: bool = False) -> EulerResult:
    """Euler angles ``(..., 3)`` in ``from_seq`` -> the same rotations in ``to_seq``, with the
    status and distance of the output convention (exact, through the quaternion)."""
    fc = parse_sequence(from_seq)
    tc = parse_sequence(to_seq)
    deg = _bool(degrees, "degrees")
    a = _real(angles, "angles")
    flat, lead = _flat(a, (3,), "angles", "Euler angles")
    st, nt = _thresholds(flat.dtype, singular_threshold, near_threshold, scipy_compatible)
    res, status, distance = _euler_outputs(out, lead, flat.dtype)
    _core.euler2euler(flat, fc, tc, deg, st, nt, res.reshape(-1, 3), status.reshape(-1),
                      distance.reshape(-1))
    return _result(res, status, distance, lead)


def quat2matrix(q: Any, *, scalar_first: bool = True, out: Any = None) -> np.ndarray:
    """Quaternions ``(..., 4)`` (any non-zero norm) -> active rotation matrices ``(..., 3, 3)``
    (``v' = R v``). Zero or non-finite quaternions give NaN matrices."""
    sf = _bool(scalar_first, "scalar_first")
    a = _real(q, "q")
    flat, lead = _flat(a, (4,), "q", "quaternions")
    res = _out(out, lead + (3, 3), flat.dtype, "out")
    _core.quat2matrix(flat, sf, res.reshape(-1, 9))
    return res


def matrix2quat(m: Any, *, scalar_first: bool = True, normalize: bool = False, out: Any = None) -> np.ndarray:
    """Active rotation matrices ``(..., 3, 3)`` -> unit quaternions ``(..., 4)`` with w >= 0
    (Shepperd/Markley, exact at 180 degrees).

    ``normalize=True`` first replaces each matrix by its orthogonal polar factor
    ``R (R^T R)^(-1/2)`` (Perumal 2011, Eq. 10), the nearest rotation to a measured DCM;
    singular, reflecting or non-finite matrices then give NaN (see :func:`validate_matrix`).
    """
    sf = _bool(scalar_first, "scalar_first")
    a = _real(m, "m")
    flat, lead = _flat(a, (3, 3), "m", "matrices")
    res = _out(out, lead + (4,), flat.dtype, "out")
    if _bool(normalize, "normalize"):
        status = _empty((flat.shape[0],), _U8)
        _core.matrix2quat_normalized(flat, sf, res.reshape(-1, 4), status)
    else:
        _core.matrix2quat(flat, sf, res.reshape(-1, 4))
    return res


def validate_matrix(m: Any, *, tol: Optional[float] = None) -> MatrixReport:
    """Validation of each matrix as a rotation: :class:`MatrixStatus`, orthogonality error
    ``||R^T R - I||_F`` and determinant. ``tol`` defaults to 64 eps."""
    a = _real(m, "m")
    flat, lead = _flat(a, (3, 3), "m", "matrices")
    t = float(64 * np.finfo(flat.dtype).eps) if tol is None else float(tol)
    n = flat.shape[0]
    status = _empty((n,), _U8)
    orth = _empty((n,), flat.dtype)
    det = _empty((n,), flat.dtype)
    _core.validate_matrix(flat, t, status, orth, det)
    status, orth, det = status.reshape(lead), orth.reshape(lead), det.reshape(lead)
    if lead == ():
        return MatrixReport(status[()], orth[()], det[()])
    return MatrixReport(status, orth, det)


# --- the paper's regions and method -------------------------------------------------------------

_REGION_NAMES = _core.region_names()


def region_name(number: int) -> str:
    """The paper's name of region 1..26 (``"Oct(1)"`` .. ``"Axe(26)"``); ``""`` for 0."""
    n = int(number)
    if not 0 <= n <= 26:
        raise ValueError(f"number: expected a region number 0..26, got {number!r}")
    return _REGION_NAMES[n]


def classify(v: Any, *, tol: float = 0.0, relative: bool = False) -> RegionResult:
    """The paper's region (Perumal 2011, Sec. 7.1, Eq. 35) of vectors ``(..., 3)``.

    A component with ``|c| <= tol`` counts as 0 (``relative=True``: ``tol * |v|``). Returns
    region numbers 1..26 (0 where there is none: the zero vector or non-finite input, see
    the status) and the sign patterns.
    """
    a = np.ascontiguousarray(_real(v, "v"), dtype=np.float64)
    flat, lead = _flat(a, (3,), "v", "vectors")
    t = float(tol)
    if not t >= 0.0:
        raise ValueError(f"tol: expected a number >= 0, got {tol!r}")
    n = flat.shape[0]
    region = np.empty(n, np.uint8)
    status = np.empty(n, np.uint8)
    signs = np.empty((n, 3), np.int8)
    _core.classify(flat, t, _bool(relative, "relative"), region, status, signs)
    region, status, signs = region.reshape(lead), status.reshape(lead), signs.reshape(lead + (3,))
    if lead == ():
        return RegionResult(region[()], status[()], signs)
    return RegionResult(region, status, signs)


_PAPER_KINDS = {"euler": 0, "quat": 1, "vector": 2}
_PAPER_ANGLE_COLUMNS = (
    "a1_alpha", "a1_beta", "a1_gamma", "display1_alpha", "display1_beta", "display1_gamma",
    "display2_alpha", "display2_beta", "display2_gamma", "exact_yaw", "exact_pitch",
    "exact_roll", "exact_xyz_pitch", "exact_xyz_yaw", "pointing_error",
)


def paper_method(values: Any, seq: Optional[str] = None, *, input: str = "euler", degrees: bool = False,
                 preset: str = "faithful", alpha: float = 0.0) -> dict:
    """The paper's region method end to end (Perumal 2011, Secs. 6-7), one row per input.

    ``input="euler"``: ``values`` are Euler angles ``(..., 3)`` in ``seq`` (Table 1 uses
    intrinsic sequences); ``"quat"``: scalar-first quaternions ``(..., 4)``; ``"vector"``:
    visualizing vectors t' ``(..., 3)``. ``preset`` is ``"faithful"`` (reproduces Table 1) or
    ``"corrected"``. Returns a dict of 1-D numpy columns (``pandas.DataFrame(result)``):
    status, region, t', Arrangement 1 angles, Display1, t'', Display2, % difference, exact
    pointing angles, exact XYZ angles and the pointing error; angles in radians (degrees with
    ``degrees=True``), NaN where the status is not ok.
    """
    if input not in _PAPER_KINDS:
        raise ValueError(f"input: expected 'euler', 'quat' or 'vector', got {input!r}")
    kind = _PAPER_KINDS[input]
    deg = _bool(degrees, "degrees")
    if kind == 0:
        if seq is None:
            raise ValueError("seq: required for input='euler' (e.g. 'ZYX')")
        conv = parse_sequence(seq)
    else:
        conv = 0
    a = np.ascontiguousarray(_real(values, "values"), dtype=np.float64)
    flat, _ = _flat(a, (4,) if kind == 1 else (3,), "values", "inputs")
    if kind == 0 and deg:
        flat = np.deg2rad(flat)
    if not isinstance(preset, str):
        raise TypeError(f"preset: expected 'faithful' or 'corrected', got {preset!r}")
    al = float(np.deg2rad(alpha)) if deg else float(alpha)
    cols = _core.paper_method(np.ascontiguousarray(flat), kind, conv, preset, al)
    if deg:
        for k in _PAPER_ANGLE_COLUMNS:
            cols[k] = np.rad2deg(cols[k])
    return cols


class IdentifyReport(NamedTuple):
    """Result of :func:`identify`; ``candidates`` is a dict of columns, best match first."""

    status: str
    kind: str
    match_count: int
    distinct_matches: int
    structurally_ambiguous: bool
    notes: list
    candidates: dict


def identify(reference: Any, numbers: Any, *, seq: Optional[str] = None, degrees: bool = False,
             tol: float = 1e-6, try_degrees: bool = True) -> IdentifyReport:
    """Which convention did another tool use? ``reference`` is the rotation in quatregion's
    terms: a scalar-first quaternion (4 values), a row-major active matrix (9 values or 3x3),
    or Euler angles (3 values, with ``seq`` and ``degrees``); ``numbers`` are the 3, 4 or 9
    values the other tool printed. Every interpretation is listed, ranked by residual."""
    ref = np.asarray(_real(reference, "reference"), dtype=np.float64).ravel()
    num = np.asarray(_real(numbers, "numbers"), dtype=np.float64).ravel()
    if ref.size == 4:
        kind, conv = 0, 0
    elif ref.size == 9:
        kind, conv = 2, 0
    elif ref.size == 3:
        if seq is None:
            raise ValueError("seq: required when reference is three Euler angles")
        kind, conv = 1, parse_sequence(seq)
        if _bool(degrees, "degrees"):
            ref = np.deg2rad(ref)
    else:
        raise ValueError(f"reference: expected 3, 4 or 9 values, got {ref.size}")
    if num.size not in (3, 4, 9):
        raise ValueError(f"numbers: expected 3, 4 or 9 values, got {num.size}")
    t = float(tol)
    if not t >= 0.0:
        raise ValueError(f"tol: expected a number >= 0, got {tol!r}")
    d = _core.identify(ref.tolist(), kind, conv, num.tolist(), t, _bool(try_degrees, "try_degrees"))
    d["candidates"]["description"] = np.array(d["candidates"]["description"], dtype=object)
    return IdentifyReport(**d)


def _maneuver_text(maneuver: Any) -> str:
    if isinstance(maneuver, os.PathLike):
        with open(maneuver, encoding="utf-8") as f:
            return f.read()
    if isinstance(maneuver, str):
        return maneuver
    if isinstance(maneuver, (list, tuple)):
        lines = []
        for i, c in enumerate(maneuver):
            if not isinstance(c, (list, tuple)) or len(c) != 5:
                raise ValueError(f"maneuver[{i}]: expected (t_start, t_end, frame, axis, angle_deg)")
            lines.append(",".join(str(x) for x in c))
        return "\n".join(lines)
    raise TypeError("maneuver: expected maneuver text, a path, or a list of "
                    "(t_start, t_end, frame, axis, angle_deg) tuples")


def simulate(maneuver: Any, *, speed: float = 250.0, dt: float = 0.01, duration: Optional[float] = None,
             launch: Sequence[float] = (0.0, 0.0, 0.0), initial_quat: Optional[Sequence[float]] = None,
             initial_euler: Optional[Sequence[float]] = None, initial_seq: str = "ZYX",
             degrees: bool = False, integrator: str = "expmap", gain: float = 1.0) -> dict:
    """Fly a maneuver with the Sec. 8 missile model; the flight as a dict of numpy columns.

    ``maneuver``: the CLI's maneuver text (``t_start, t_end, frame, axis, angle_deg`` per line),
    a path, or a list of such 5-tuples. The initial attitude (body to inertial) is
    ``initial_quat`` (scalar first) or ``initial_euler`` in ``initial_seq`` (degrees if
    ``degrees``). Columns: step, t, x, y, z, qw, qx, qy, qz, roll, pitch, yaw (exact XYZ view,
    radians, or degrees with ``degrees=True``), status (:class:`EulerStatus`),
    singularity_distance (rad). Bad maneuvers raise ``ValueError`` naming the line.
    """
    text = _maneuver_text(maneuver)
    deg = _bool(degrees, "degrees")
    if initial_quat is not None and initial_euler is not None:
        raise ValueError("initial_quat, initial_euler: give one or neither")
    if initial_quat is not None:
        q0 = np.asarray(_real(initial_quat, "initial_quat"), dtype=np.float64)
        if q0.shape != (4,):
            raise ValueError(f"initial_quat: expected 4 values (w, x, y, z), got shape {q0.shape}")
    elif initial_euler is not None:
        q0 = euler2quat(np.asarray(_real(initial_euler, "initial_euler"), dtype=np.float64), initial_seq,
                        degrees=deg)
        if q0.shape != (4,):
            raise ValueError("initial_euler: expected 3 angles")
    else:
        q0 = np.array([1.0, 0.0, 0.0, 0.0])
    lp = np.asarray(_real(launch, "launch"), dtype=np.float64)
    if lp.shape != (3,):
        raise ValueError(f"launch: expected 3 values, got shape {lp.shape}")
    if not isinstance(integrator, str):
        raise TypeError("integrator: expected 'expmap', 'midpoint', 'rk4' or 'gain'")
    cols = _core.simulate(text, float(speed), float(dt), None if duration is None else float(duration),
                          tuple(lp.tolist()), tuple(q0.tolist()), integrator, float(gain))
    if deg:
        for k in ("roll", "pitch", "yaw"):
            cols[k] = np.rad2deg(cols[k])
    return cols


def simd_level() -> str:
    """The instruction set the batch kernels run on this CPU: avx512, avx2, sse2 or scalar."""
    return _core.simd_level()
