"""The one-record fast paths (quat2euler, Rotation.from_quat / as_euler on one quaternion) give
exactly what the general path gives, and fall back to it for every other input; the output
pool reuses freed blocks, never one an array (or a view of it) still uses."""

import gc
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest

import quatregion as qr
from quatregion import _core

CONVENTIONS = [a + b + c for a in "XYZ" for b in "XYZ" for c in "XYZ" if a != b and b != c]
CONVENTIONS += [s.lower() for s in CONVENTIONS]


def general_one(q, seq, **kw):
    """The general path on one record: a (1, 4) stack, its first row and scalars."""
    r = qr.quat2euler(q[None, :], seq, **kw)
    return r.angles[0], r.status[0], r.distance[0]


@pytest.mark.parametrize("seq", CONVENTIONS)
def test_one_record_equals_general_path(seq):
    rng = np.random.default_rng(71)
    qs = list(rng.normal(size=(40, 4)))
    # At and near gimbal lock for the convention (middle angle at its singular values), a
    # non-unit norm, and the invalid ones.
    for mid in (0.0, np.pi / 2, np.pi, -np.pi / 2, np.pi / 2 - 1e-9):
        qs.append(qr.euler2quat(np.array([0.3, mid, -0.2]), seq) * 3.0)
    qs += [np.zeros(4), np.array([np.nan, 0, 0, 1.0]), np.array([np.inf, 0, 0, 0.0])]
    for q in qs:
        for sf in (True, False):
            for deg in (True, False):
                one = qr.quat2euler(q, seq, scalar_first=sf, degrees=deg)
                assert type(one) is qr.EulerResult
                a, st, d = general_one(q, seq, scalar_first=sf, degrees=deg)
                assert one.angles.shape == (3,) and one.angles.dtype == np.float64
                assert np.array_equal(one.angles, a, equal_nan=True)
                assert type(one.status) is np.uint8 and one.status == st
                assert type(one.distance) is np.float64
                assert np.array_equal(one.distance, d, equal_nan=True)
                one.angles[0] = 99.0  # a fresh array every call, writable
                assert qr.quat2euler(q, seq, scalar_first=sf, degrees=deg).angles[0] != 99.0


def test_one_record_other_inputs_take_the_general_path():
    q8 = np.random.default_rng(72).normal(size=8)
    strided = q8[::2]  # (4,), not contiguous
    assert not strided.flags.c_contiguous
    ref = general_one(np.ascontiguousarray(strided), "XYZ")
    assert np.array_equal(qr.quat2euler(strided, "XYZ").angles, ref[0])
    f32 = strided.astype(np.float32)
    r32 = qr.quat2euler(f32, "XYZ")
    assert r32.angles.dtype == np.float32  # float32 stays float32 (the general path)
    big_endian = np.ascontiguousarray(strided).astype(">f8")
    assert np.array_equal(qr.quat2euler(big_endian, "XYZ").angles, ref[0])
    assert np.array_equal(qr.quat2euler(strided.tolist(), "XYZ").angles, ref[0])
    assert np.array_equal(qr.quat2euler(np.ascontiguousarray(strided), "XYZ", degrees=np.True_).angles,
                          np.rad2deg(ref[0]))
    # Flags that are not bools go to the general path, which words the error.
    with pytest.raises(TypeError, match="degrees"):
        qr.quat2euler(np.ascontiguousarray(strided), "XYZ", degrees="yes")
    with pytest.raises(ValueError, match="seq"):
        qr.quat2euler(np.ascontiguousarray(strided), "XYZZ")
    with pytest.raises(ValueError):
        qr.quat2euler(np.zeros(5), "XYZ")


@pytest.mark.filterwarnings("ignore:Gimbal lock")
def test_rotation_one_record_equals_stack():
    rng = np.random.default_rng(73)
    for q in list(rng.normal(size=(30, 4))) + [np.array([0, 0, 0, 1e-170]), np.array([1e200, 0, 2e200, 0])]:
        for sf in (False, True):
            one = qr.Rotation.from_quat(q, scalar_first=sf)
            stack = qr.Rotation.from_quat(q[None, :], scalar_first=sf)
            assert one.single and not stack.single
            assert np.array_equal(one.as_quat(), stack.as_quat()[0])
            for seq in ("ZYX", "zxz"):
                assert np.array_equal(one.as_euler(seq), stack.as_euler(seq)[0])
                r1 = one.as_euler(seq, degrees=True, return_status=True)
                rs = stack.as_euler(seq, degrees=True, return_status=True)
                assert type(r1) is qr.EulerResult
                assert np.array_equal(r1.angles, rs.angles[0]) and r1.status == rs.status[0]
                assert np.array_equal(r1.distance, rs.distance[0])
    with pytest.raises(ValueError, match="zero norm"):
        qr.Rotation.from_quat(np.zeros(4))
    # Exact gimbal lock on one record: scipy's warning, as for a stack.
    lock = qr.Rotation.from_euler("ZYX", [0.3, np.pi / 2, 0.0])
    with pytest.warns(UserWarning, match="Gimbal lock"):
        lock.as_euler("ZYX")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        lock.as_euler("ZYX", suppress_warnings=True)
        assert lock.as_euler("ZYX", return_status=True, suppress_warnings=True).status == qr.SINGULAR


# --- the output pool ----------------------------------------------------------------------------


def test_pool_reuses_freed_blocks_and_results_are_unchanged():
    qr.release_memory()
    q = np.random.default_rng(74).normal(size=(100_000, 4))  # outputs of 1.2-3.6 MB: pooled
    a = qr.quat2matrix(q)
    ref = a.copy()
    assert _core.pool_cached_bytes() == 0
    del a
    gc.collect()
    cached = _core.pool_cached_bytes()
    assert cached >= ref.nbytes
    b = qr.quat2matrix(q)  # takes the cached block
    assert _core.pool_cached_bytes() < cached
    assert np.array_equal(b, ref)
    assert b.flags.c_contiguous and b.flags.writeable and b.flags.aligned
    assert b.ctypes.data % 64 == 0
    # The same numbers with the pool off.
    qr.set_memory_pool_limit(0)
    try:
        assert _core.pool_cached_bytes() == 0
        assert np.array_equal(qr.quat2matrix(q), ref)
    finally:
        qr.set_memory_pool_limit(qr._api._pool_limit_from_environment())


def test_pool_never_hands_out_memory_still_in_use():
    qr.release_memory()
    q = np.random.default_rng(75).normal(size=(200_000, 4))
    a = qr.euler2quat(q[:, :3], "XYZ")
    view = a[10:20]  # keeps a's block alive
    keep = view.copy()
    del a
    gc.collect()
    assert _core.pool_cached_bytes() == 0
    for _ in range(3):
        qr.euler2quat(q[:, 1:], "zyx")  # same size: must not reuse the viewed block
    assert np.array_equal(view, keep)
    del view
    gc.collect()
    assert _core.pool_cached_bytes() > 0
    assert qr.release_memory() > 0 and _core.pool_cached_bytes() == 0


def test_pool_limit_is_respected():
    q = np.random.default_rng(76).normal(size=(150_000, 4))
    qr.set_memory_pool_limit(4 << 20)
    try:
        arrays = [qr.quat2matrix(q) for _ in range(3)]  # 5.4 MB each: over the limit
        del arrays
        gc.collect()
        assert _core.pool_cached_bytes() == 0
        small = [qr.euler2quat(q[:, :3], "XYZ") for _ in range(3)]  # 4.8 MB each... also over
        del small
        smaller = [qr.quat2euler(q[:50_000], "XYZ") for _ in range(3)]  # 1.2 MB angles
        del smaller
        gc.collect()
        cached = _core.pool_cached_bytes()
        assert 0 < cached <= 4 << 20
        # Lowering the limit frees what is cached beyond it, oldest block first.
        qr.set_memory_pool_limit(cached - 1)
        assert 0 < _core.pool_cached_bytes() < cached
        assert _core.pool_limit() == cached - 1
    finally:
        qr.set_memory_pool_limit(qr._api._pool_limit_from_environment())
    with pytest.raises(ValueError, match="nbytes"):
        qr.set_memory_pool_limit(-1)
    with pytest.raises(ValueError, match="nbytes"):
        qr.set_memory_pool_limit(1.5)


@pytest.mark.parametrize("value, cached", [("0", False), ("not-a-number", True)])
def test_pool_environment_variable(value, cached):
    code = ("import gc, warnings, numpy as np, quatregion as qr\n"
            "from quatregion import _core\n"
            "a = qr.quat2matrix(np.ones((100_000, 4)))\n"
            "del a; gc.collect()\n"
            "print(_core.pool_limit(), _core.pool_cached_bytes() > 0)\n")
    env = dict(os.environ, QUATREGION_POOL_BYTES=value)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    limit, has = r.stdout.split()
    assert (has == "True") == cached
    if cached:
        assert int(limit) == qr._api.DEFAULT_POOL_BYTES
        assert "QUATREGION_POOL_BYTES" in r.stderr  # the warning names the variable
    else:
        assert int(limit) == 0
