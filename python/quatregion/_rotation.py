"""quatregion.Rotation: a drop-in for scipy.spatial.transform.Rotation (scipy >= 1.14).

Same constructors, defaults and semantics as scipy's class (checked against scipy's own test
suite, see python/tests/test_scipy_suite.py); the conversions run on quatregion's SIMD
kernels. The intended differences are listed in docs/python.md, each with a test:
 - as_euler keeps the rotation exact near gimbal lock (scipy sets the third angle to zero
   within 1e-7 rad); ``scipy_compatible=True`` reproduces scipy, ``return_status=True``
   gives per-element statuses; the warning is issued only where an angle is set to zero;
 - as_euler's first and third angles are in (-pi, pi] (scipy: [-pi, pi));
 - from_euler stores the w >= 0 representative of each rotation (as_quat(canonical=True)
   is the same as scipy's);
 - not provided: from_davenport/as_davenport, align_vectors, reduce, create_group.
Rotations are stored as unit quaternions scalar first (w, x, y, z), float64, any leading
shape, so that the kernels read them in place (as_quat returns scipy's (x, y, z, w) order).
"""

from __future__ import annotations

import re
import warnings
from typing import Any, Callable, Iterable, Iterator, Optional, Tuple, Union

import numpy as np

from . import _core
from ._api import EulerResult, EulerStatus, SCIPY_SINGULAR_THRESHOLD, DEFAULT_NEAR_THRESHOLD, DEFAULT_SINGULAR_THRESHOLD, parse_sequence
from ._api import _empty, _U8

__all__ = ["Rotation"]

# Bound once for the per-call fast paths.
_ndarray = np.ndarray
# Typed for mypy (the stub says object): an array, or a result tuple; None for the general path.
_normalize_record: Callable[..., Any] = _core.normalize_record
_quat2euler_record: Callable[..., Any] = _core.quat2euler_record
# As a plain int: comparing numpy uint8 values with the IntEnum member costs ~3.5-5 us more.
_SINGULAR = int(EulerStatus.SINGULAR)

_GIMBAL_WARNING = ("Gimbal lock detected. Setting third angle to zero since it is not possible "
                   "to uniquely determine all angles.")


def _f64(x: Any, name: str) -> np.ndarray:
    a = np.asarray(x)
    if a.dtype.kind not in "fiub":
        raise TypeError(f"{name}: expected a real array, got dtype {a.dtype}")
    return a.astype(np.float64, copy=False)


def _flat(a: np.ndarray, k: int) -> np.ndarray:
    return np.ascontiguousarray(a).reshape(-1, k)


def _normalized(q: np.ndarray, scalar_last: bool) -> np.ndarray:
    """Unit quaternions, scalar first; scalar_last input is reordered in the same pass."""
    flat = _flat(q, 4)
    out = _empty(flat.shape)
    if _core.normalize_quat(flat, scalar_last, out):
        if np.any(np.all(flat == 0.0, axis=1)):
            raise ValueError("Found zero norm quaternions in `quat`.")
    return out.reshape(q.shape)


def _compose(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Hamilton product p q of (w, x, y, z) quaternions (q first, then p), broadcasting."""
    pw, px, py, pz = p[..., 0], p[..., 1], p[..., 2], p[..., 3]
    qw, qx, qy, qz = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack([
        pw * qw - px * qx - py * qy - pz * qz,
        pw * qx + qw * px + (py * qz - pz * qy),
        pw * qy + qw * py + (pz * qx - px * qz),
        pw * qz + qw * pz + (px * qy - py * qx),
    ], axis=-1)


def _canonical(q: np.ndarray) -> np.ndarray:
    """The w >= 0 form (w == 0: first non-zero of x, y, z positive), as scipy's canonical."""
    w, x, y = q[..., 0], q[..., 1], q[..., 2]
    mask = (w < 0) | ((w == 0) & (x < 0)) | ((w == 0) & (x == 0) & (y < 0)) | \
        ((w == 0) & (x == 0) & (y == 0) & (q[..., 3] < 0))
    return np.where(mask[..., None], -q, q)



def _rotvec_to_quat(rotvec: np.ndarray) -> np.ndarray:
    angle = np.linalg.norm(rotvec, axis=-1, keepdims=True)
    small = angle <= 1e-3
    a2 = angle * angle
    small_scale = 0.5 - a2 / 48 + a2 * a2 / 3840
    with np.errstate(invalid="ignore", divide="ignore"):
        large_scale = np.sin(angle / 2) / (angle + small)
    scale = np.where(small, small_scale, large_scale)
    return np.concatenate([np.cos(angle / 2), rotvec * scale], axis=-1)


def _quat_to_rotvec(quat: np.ndarray, degrees: bool) -> np.ndarray:
    q = _canonical(quat)
    ax = np.linalg.norm(q[..., 1:], axis=-1, keepdims=True)
    angle = 2 * np.arctan2(ax, q[..., 0:1])
    small = angle <= 1e-3
    a2 = angle * angle
    small_scale = 2 + a2 / 12 + 7 * a2 * a2 / 2880
    with np.errstate(invalid="ignore", divide="ignore"):
        large_scale = angle / (np.sin(angle / 2) + small)
    scale = np.where(small, small_scale, large_scale)
    if degrees:
        scale = np.rad2deg(scale)
    return scale * q[..., 1:]


def _check_seq(seq: Any, max_len: int) -> Tuple[str, bool]:
    if not isinstance(seq, str):
        raise TypeError(f"seq: expected a string such as 'XYZ' or 'xyz', got {type(seq).__name__}")
    n = len(seq)
    if max_len == 3 and n != 3 and not (1 <= n <= 3):
        raise ValueError(f"Expected axis specification to be a non-empty string of up to 3 characters, got {seq}")
    intrinsic = re.match(r"^[XYZ]{1,3}$", seq) is not None
    extrinsic = re.match(r"^[xyz]{1,3}$", seq) is not None
    if not (intrinsic or extrinsic):
        raise ValueError("Expected axes from `seq` to be from ['x', 'y', 'z'] or ['X', 'Y', 'Z'], "
                         f"got {seq}")
    if any(seq[i] == seq[i + 1] for i in range(n - 1)):
        raise ValueError(f"Expected consecutive axes to be different, got {seq}")
    return seq, intrinsic


def _pad_sequence(seq: str) -> str:
    """A 3-axis sequence whose first len(seq) axes are seq (the rest get angle 0)."""
    s = seq
    upper = seq.isupper()
    while len(s) < 3:
        last = s[-1].lower()
        nxt = next(c for c in "xyz" if c != last)
        s += nxt.upper() if upper else nxt
    return s


_EULER_SEQ: dict = {}


def _shape(shape: Any) -> tuple:
    if isinstance(shape, (int, np.integer)) and not isinstance(shape, (bool, np.bool_)):
        return (int(shape),)
    if isinstance(shape, tuple) and all(isinstance(s, (int, np.integer)) and not isinstance(s, bool)
                                        for s in shape):
        return tuple(int(s) for s in shape)
    raise ValueError(f"`shape` must be an int or a tuple of ints, got {shape!r}.")


class Rotation:
    """A rotation, or a stack of rotations, in 3-D (scipy's interface, quatregion's kernels)."""

    __slots__ = ("_quat", "_single")

    def __init__(self, quat: Any, normalize: bool = True, copy: bool = True, scalar_first: bool = False):
        if type(quat) is _ndarray and normalize:
            # One float64 quaternion: the per-call fast path (compiled; None for anything
            # else, and for a zero or badly scaled norm, which the general path handles).
            q1 = _normalize_record(quat, scalar_first)
            if q1 is not None:
                self._quat = q1
                self._single = True
                return
        q = _f64(quat, "quat")
        if q.ndim == 0 or q.shape[-1] != 4:
            raise ValueError(f"Expected `quat` to have shape (..., 4), got {q.shape}.")
        if normalize:
            q = _normalized(q, not scalar_first)
        elif not scalar_first:
            flat = _flat(q, 4)
            out = _empty(flat.shape)
            _core.reorder_quat(flat, False, out)  # a copy, scalar first
            q = out.reshape(q.shape)
        elif copy:
            q = np.array(q, copy=True)
        self._quat = q
        self._single = q.ndim == 1

    @classmethod
    def _from_raw(cls, quat: np.ndarray) -> "Rotation":
        r = cls.__new__(cls)
        r._quat = quat
        r._single = quat.ndim == 1
        return r

    # --- constructors -------------------------------------------------------------------------

    @staticmethod
    def from_quat(quat: Any, *, scalar_first: bool = False) -> "Rotation":
        """From quaternions (x, y, z, w) (``scalar_first=True``: (w, x, y, z)), normalised."""
        if type(quat) is _ndarray:  # one float64 quaternion: the per-call fast path
            q1 = _normalize_record(quat, scalar_first)
            if q1 is not None:
                return Rotation._from_raw(q1)
        return Rotation(quat, normalize=True, scalar_first=scalar_first)

    @staticmethod
    def from_matrix(matrix: Any, *, assume_valid: bool = False) -> "Rotation":
        """From active rotation matrices (..., 3, 3); non-orthogonal ones are replaced by the
        nearest rotation (polar factor, Eq. 10), a non-positive determinant raises."""
        m = _f64(matrix, "matrix")
        if m.ndim < 2 or m.shape[-2:] != (3, 3):
            raise ValueError(f"Expected `matrix` to have shape (..., 3, 3), got {m.shape}")
        lead = m.shape[:-2]
        flat = _flat(m, 9)
        out = _empty((flat.shape[0], 4))
        bad = _core.from_matrix_scipy(flat, bool(assume_valid), out)
        if bad >= 0:
            raise ValueError("Non-positive determinant (left-handed or null coordinate frame) in "
                             f"rotation matrix {bad}: {flat[bad].reshape(3, 3)}.")
        return Rotation._from_raw(out.reshape(lead + (4,)))

    @staticmethod
    def from_rotvec(rotvec: Any, degrees: bool = False) -> "Rotation":
        """From rotation vectors (axis times angle, radians or degrees)."""
        v = _f64(rotvec, "rotvec")
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected `rot_vec` to have shape (..., 3), got {v.shape}")
        if degrees:
            v = np.deg2rad(v)
        return Rotation._from_raw(_rotvec_to_quat(v))

    @staticmethod
    def from_euler(seq: str, angles: Any, degrees: bool = False) -> "Rotation":
        """From Euler angles: upper case = intrinsic, lower case = extrinsic, 1 to 3 axes."""
        seq, _ = _check_seq(seq, 3)
        a = np.atleast_1d(_f64(angles, "angles"))
        n = len(seq)
        if a.shape[-1] != n:
            raise ValueError("Expected last dimension of `angles` to match number of sequence axes "
                             f"specified, got {a.shape[-1]}.")
        if n < 3:
            pad = np.zeros(a.shape[:-1] + (3,))
            pad[..., :n] = a
            a, seq = pad, _pad_sequence(seq)
        lead = a.shape[:-1]
        flat = _flat(a, 3)
        out = _empty((flat.shape[0], 4))
        _core.euler2quat(flat, parse_sequence(seq), True, bool(degrees), out)
        return Rotation._from_raw(out.reshape(lead + (4,)))

    @staticmethod
    def from_mrp(mrp: Any) -> "Rotation":
        """From Modified Rodrigues Parameters."""
        p = _f64(mrp, "mrp")
        if p.ndim == 0 or p.shape[-1] != 3:
            raise ValueError(f"Expected `mrp` to have shape (..., 3), got {p.shape}")
        s = np.sum(p * p, axis=-1, keepdims=True) + 1
        q = np.concatenate([2 - s, 2 * p], axis=-1) / s
        return Rotation._from_raw(q)

    @staticmethod
    def identity(num: Optional[int] = None, *, shape: Any = None) -> "Rotation":
        """The identity rotation (``num`` or ``shape`` of them)."""
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` or `shape` can be specified.")
        if num is not None:
            shp: tuple = (int(num),)
        elif shape is not None:
            shp = _shape(shape)
        else:
            shp = ()
        q = np.zeros(shp + (4,))
        q[..., 0] = 1.0
        return Rotation._from_raw(q)

    @staticmethod
    def random(num: Optional[int] = None, rng: Any = None, *, shape: Any = None,
               random_state: Any = None) -> "Rotation":
        """Uniformly distributed random rotations; ``rng`` a seed or numpy Generator
        (``random_state=``: the legacy RandomState semantics), as in scipy."""
        if num is not None and shape is not None:
            raise ValueError("Only one of `num` or `shape` can be specified.")
        if random_state is not None:
            if rng is not None:
                raise ValueError("Only one of `rng` or `random_state` can be specified.")
            if isinstance(random_state, (np.random.RandomState, np.random.Generator)):
                gen: Any = random_state
            else:
                gen = np.random.RandomState(random_state)
        else:
            gen = np.random.default_rng(rng)
        if num is not None:
            size: tuple = (int(num), 4)
        elif shape is not None:
            size = _shape(shape) + (4,)
        else:
            size = (4,)
        return Rotation(gen.normal(size=size), normalize=True, copy=False)

    @staticmethod
    def concatenate(rotations: Union["Rotation", Iterable["Rotation"]]) -> "Rotation":
        """One Rotation of all the given ones, in order."""
        if isinstance(rotations, Rotation):
            return Rotation(rotations.as_quat(), normalize=False, copy=True)
        rots = list(rotations)
        if not all(isinstance(x, Rotation) for x in rots):
            raise TypeError("input must contain Rotation objects only")
        quats = np.concatenate([np.atleast_2d(x._quat) for x in rots])
        return Rotation._from_raw(quats)

    # --- conversions ----------------------------------------------------------------------------

    def as_quat(self, canonical: bool = False, *, scalar_first: bool = False) -> np.ndarray:
        """Unit quaternions (x, y, z, w) (``scalar_first=True``: (w, x, y, z)); ``canonical``
        gives the w >= 0 form."""
        q = self._quat
        if canonical:
            q = _canonical(q)
        if scalar_first:
            return np.array(q, copy=True)
        flat = _flat(q, 4)
        out = _empty(flat.shape)
        _core.reorder_quat(flat, True, out)
        return out.reshape(q.shape)

    def as_matrix(self) -> np.ndarray:
        """Active rotation matrices (..., 3, 3)."""
        lead = self._quat.shape[:-1]
        flat = _flat(self._quat, 4)
        out = _empty((flat.shape[0], 9))
        _core.quat2matrix(flat, True, out)
        return out.reshape(lead + (3, 3))

    def as_rotvec(self, degrees: bool = False) -> np.ndarray:
        """Rotation vectors (axis times angle, angle in [0, pi])."""
        return _quat_to_rotvec(self._quat, bool(degrees))

    def as_mrp(self) -> np.ndarray:
        """Modified Rodrigues Parameters (the ones of the rotation with angle <= pi)."""
        q = self._quat
        sign = np.where(q[..., 0:1] < 0, -1.0, 1.0)
        return sign * q[..., 1:] / (1.0 + sign * q[..., 0:1])

    def as_euler(self, seq: str, degrees: bool = False, *, suppress_warnings: bool = False,
                 return_status: bool = False, scipy_compatible: bool = False) -> Any:
        """Euler angles in ``seq`` (upper case intrinsic, lower case extrinsic).

        Exact however near gimbal lock: only at exact lock (within 4 eps) is the third angle
        set to 0 (with scipy's warning). ``scipy_compatible=True`` zeroes it within 1e-7 rad,
        as scipy does. ``return_status=True`` returns an :class:`EulerResult` (angles,
        per-element status, distance to the singularity) instead of the angles alone.
        """
        conv = _EULER_SEQ.get(seq) if type(seq) is str else None
        if conv is None:
            if not isinstance(seq, str) or len(seq) != 3:
                raise ValueError(f"Expected 3 axes, got {seq}.")
            _check_seq(seq, 3)
            conv = _EULER_SEQ[seq] = parse_sequence(seq)
        st = SCIPY_SINGULAR_THRESHOLD if scipy_compatible else DEFAULT_SINGULAR_THRESHOLD
        if self._single:
            deg = degrees if degrees is False or degrees is True else bool(degrees)
            r = _quat2euler_record(self._quat, conv, True, deg, st, DEFAULT_NEAR_THRESHOLD,
                                   return_status)
            # r: an EulerResult with return_status, else (angles, status); None: not a
            # C-contiguous float64 record (the general path below).
            if r is not None:
                if r[1] == _SINGULAR and not suppress_warnings:
                    warnings.warn(_GIMBAL_WARNING, UserWarning, stacklevel=2)
                return r if return_status else r[0]
        lead = self._quat.shape[:-1]
        flat = _flat(self._quat, 4)
        n = flat.shape[0]
        angles = _empty(lead + (3,))
        status = _empty(lead, _U8)
        dist = _empty(lead) if return_status else np.empty((0,))  # empty: the kernel skips it
        _core.quat2euler(flat, conv, True, bool(degrees), st, DEFAULT_NEAR_THRESHOLD,
                         angles.reshape(n, 3), status.reshape(n), dist.reshape(-1))
        if not suppress_warnings and n and (status == _SINGULAR).any():
            warnings.warn(_GIMBAL_WARNING, UserWarning, stacklevel=2)
        if return_status:
            if lead == ():
                return EulerResult(angles, status[()], dist[()])
            return EulerResult(angles, status, dist)
        return angles

    # --- algebra --------------------------------------------------------------------------------

    def inv(self) -> "Rotation":
        """The inverse rotation(s)."""
        q = np.array(self._quat, copy=True)
        q[..., 1:] *= -1
        return Rotation._from_raw(q)

    def __mul__(self, other: "Rotation") -> "Rotation":
        """Composition: ``(p * q).apply(v) == p.apply(q.apply(v))``, broadcasting."""
        if not isinstance(other, Rotation):
            return NotImplemented
        try:
            np.broadcast_shapes(self._quat.shape, other._quat.shape)
        except ValueError:
            raise ValueError(f"Cannot broadcast {self._quat.shape[:-1]} rotations in first to "
                             f"{other._quat.shape[:-1]} rotations in second object.") from None
        return Rotation(_compose(self._quat, other._quat), normalize=True, copy=False, scalar_first=True)

    def __pow__(self, n: Any, modulus: None = None) -> "Rotation":
        """The rotation(s) applied n times (n real: the angle scaled by n)."""
        if modulus is not None:
            raise NotImplementedError("modulus not supported")
        if isinstance(n, np.ndarray):
            if n.shape == (1,):
                n = n[0]
            elif n.ndim != 0:
                raise ValueError("Array exponent must be a scalar")
        if n == 0:
            return Rotation.identity(shape=self._quat.shape[:-1])
        if n == -1:
            return self.inv()
        if n == 1:
            return Rotation._from_raw(np.array(self._quat, copy=True))
        return Rotation._from_raw(_rotvec_to_quat(float(n) * _quat_to_rotvec(self._quat, False)))

    def apply(self, vectors: Any, inverse: bool = False) -> np.ndarray:
        """Rotate vectors (..., 3); ``inverse=True`` applies the inverse rotation(s)."""
        v = _f64(vectors, "vectors")
        if v.ndim == 0 or v.shape[-1] != 3:
            raise ValueError(f"Expected input of shape (..., 3), got {v.shape}.")
        single_vector = v.ndim == 1
        v2 = np.atleast_2d(v)
        mat = self.as_matrix()
        if self._single:
            mat = mat[None]
        pts = v2[..., None]
        try:
            np.broadcast_shapes(mat.shape, pts.shape)
        except ValueError:
            nq = 1 if self._single else self._quat.shape[0]
            nv = 1 if single_vector else v2.shape[0]
            if self._quat.ndim <= 2 and v2.ndim <= 2:
                raise ValueError(f"Cannot broadcast {nq} rotations to {nv} vectors.") from None
            raise ValueError(f"Cannot broadcast {self._quat.shape[:-1]} rotations to "
                             f"{v2.shape[:-1]} vectors.") from None
        if inverse:
            res = (np.swapaxes(mat, -1, -2) @ pts)[..., 0]
        else:
            res = (mat @ pts)[..., 0]
        if self._single and single_vector:
            return res[0]
        return res

    def magnitude(self) -> Any:
        """Rotation angle(s) in [0, pi] (radians)."""
        q = self._quat
        m = 2 * np.arctan2(np.linalg.norm(q[..., 1:], axis=-1), np.abs(q[..., 0]))
        return m[()] if self._single else m

    def approx_equal(self, other: "Rotation", atol: Optional[float] = None, degrees: bool = False) -> Any:
        """Whether each rotation is within ``atol`` (default 1e-8 rad) of the other's."""
        if atol is None:
            if degrees:
                warnings.warn("atol must be set to use the degrees flag, defaulting to 1e-8 radians.",
                              stacklevel=2)
            atol = 1e-8
        elif degrees:
            atol = np.deg2rad(atol)
        try:
            np.broadcast_shapes(self._quat.shape, other._quat.shape)
        except ValueError:
            raise ValueError(f"Expected broadcastable shapes in both rotations, got "
                             f"{self._quat.shape[:-1]} rotations in first and "
                             f"{other._quat.shape[:-1]} rotations in second object.") from None
        d = _compose(other._quat, self.inv()._quat)
        ang = 2 * np.arctan2(np.linalg.norm(d[..., 1:], axis=-1), np.abs(d[..., 0]))
        res = ang < atol
        return res[()] if res.ndim == 0 else res

    def mean(self, weights: Any = None, axis: Any = None) -> "Rotation":
        """The chordal L2 mean (Markley et al. 2007): the dominant eigenvector of sum w q q^T."""
        quat = np.atleast_2d(self._quat)
        if quat.shape[0] == 0:
            raise ValueError("Mean of an empty rotation set is undefined.")
        nd = quat.ndim - 1
        all_axes = tuple(range(nd))
        if axis is None:
            ax: tuple = all_axes
        elif isinstance(axis, (int, np.integer)):
            ax = (int(axis),)
        elif isinstance(axis, tuple):
            ax = axis
        else:
            raise ValueError("`axis` must be None, int, or tuple of ints.")
        if ax != () and (min(ax) < -nd or max(ax) > nd - 1):
            raise ValueError(f"axis {ax} is out of bounds for rotation with shape {quat.shape[:-1]}.")
        ax = tuple(sorted(set(x % nd for x in ax)))
        qe = quat[..., None, :]
        if weights is None:
            k = np.swapaxes(qe, -1, -2) @ qe
        else:
            w = np.asarray(weights, dtype=np.float64)
            if np.any(w < 0):
                raise ValueError("`weights` must be non-negative.")
            try:
                np.broadcast_shapes(quat.shape[:-1], w.shape)
            except ValueError:
                raise ValueError("Expected `weights` to be broadcastable to rotation shape, got shape "
                                 f"{w.shape} for {quat.shape[:-1]} rotations.") from None
            k = np.swapaxes(w[..., None, None] * qe, -1, -2) @ qe
        keep = tuple(i for i in all_axes if i not in ax)
        kr = np.moveaxis(k, keep + ax, all_axes)
        kr = np.mean(kr.reshape(kr.shape[: len(keep)] + (-1, 4, 4)), axis=-3)
        _, v = np.linalg.eigh(kr)
        return Rotation._from_raw(np.ascontiguousarray(v[..., -1]))

    # --- container protocol -------------------------------------------------------------------

    @property
    def single(self) -> bool:
        """Whether this is one rotation (not a stack)."""
        return self._single

    @property
    def shape(self) -> Tuple[int, ...]:
        """The leading shape of the stack (() for a single rotation)."""
        return tuple(self._quat.shape[:-1])

    def __len__(self) -> int:
        if self._single:
            raise TypeError("Single rotation has no len().")
        return int(self._quat.shape[0])

    def __bool__(self) -> bool:
        return True

    def __getitem__(self, indexer: Any) -> "Rotation":
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        if isinstance(indexer, np.ndarray) and indexer.dtype == np.bool_:
            return Rotation._from_raw(self._quat[indexer])
        if isinstance(indexer, np.ndarray) and np.issubdtype(indexer.dtype, np.integer):
            if self._quat.shape[0] == 0:
                raise IndexError("cannot do a non-empty take from an empty axes.")
            return Rotation._from_raw(np.take(self._quat, indexer, axis=0))
        return Rotation._from_raw(np.array(self._quat[indexer, ...], copy=True))

    def __setitem__(self, indexer: Any, value: "Rotation") -> None:
        if self._single:
            raise TypeError("Single rotation is not subscriptable.")
        if not isinstance(value, Rotation):
            raise TypeError("value must be a Rotation object")
        self._quat[indexer, ...] = value._quat

    def __iter__(self) -> Iterator["Rotation"]:
        if self._single:
            raise TypeError("Single rotation is not iterable.")
        for i in range(self._quat.shape[0]):
            yield Rotation._from_raw(np.array(self._quat[i, ...], copy=True))

    def __getstate__(self) -> Tuple[np.ndarray, bool]:
        return (self._quat, self._single)

    def __setstate__(self, state: Tuple[np.ndarray, bool]) -> None:
        quat, single = state
        self._quat = np.array(quat, dtype=np.float64, copy=True)
        self._single = bool(single) and self._quat.ndim == 1

    def __copy__(self) -> "Rotation":
        return Rotation._from_raw(np.array(self._quat, copy=True))

    def __deepcopy__(self, memo: Any) -> "Rotation":
        return self.__copy__()

    def __repr__(self) -> str:
        m = f"{self.as_matrix()!r}".splitlines()
        m[1:] = [" " * 21 + line for line in m[1:]]
        return "Rotation.from_matrix(" + "\n".join(m) + ")"
