"""quatregion.Rotation against scipy's Rotation, and each documented difference (docs/python.md)."""

import copy
import pickle
import warnings

import numpy as np
import pytest

import quatregion as qr
from quatregion import Rotation

SR = pytest.importorskip("scipy.spatial.transform").Rotation

SEQS = ["XYZ", "ZYX", "zxz", "xyz", "YXY", "yzx"]


def wrap(d):
    return (d + np.pi) % (2 * np.pi) - np.pi


def quats(n=500, seed=0):
    q = np.random.default_rng(seed).normal(size=(n, 4))
    # edge inputs: identity, 180-degree turns, w = 0, non-unit scale
    q[:6] = [[0, 0, 0, 1], [1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0.5, 0.5, 0.5, 0.5], [3, 0, 0, 4]]
    return q


@pytest.mark.parametrize("seq", SEQS)
def test_as_euler_equals_scipy_where_scipy_is_exact(seq):
    q = quats()
    ours = Rotation.from_quat(q).as_euler(seq)
    theirs = SR.from_quat(q).as_euler(seq)
    st = Rotation.from_quat(q).as_euler(seq, return_status=True).distance
    regular = st > 1e-7  # away from scipy's 1e-7 lock band scipy is exact
    assert np.max(np.abs(wrap(ours - theirs))[regular]) < 1e-12


def test_constructors_and_conversions_equal_scipy():
    q = quats()
    r, s = Rotation.from_quat(q), SR.from_quat(q)
    assert np.max(np.abs(r.as_quat() - s.as_quat())) < 1e-15 * 4
    assert np.max(np.abs(r.as_quat(canonical=True, scalar_first=True) - s.as_quat(canonical=True, scalar_first=True))) < 1e-15 * 4
    assert np.max(np.abs(r.as_matrix() - s.as_matrix())) < 1e-14
    assert np.max(np.abs(r.as_rotvec() - s.as_rotvec())) < 1e-13
    assert np.max(np.abs(r.as_rotvec(degrees=True) - s.as_rotvec(degrees=True))) < 1e-11
    assert np.max(np.abs(r.as_mrp() - s.as_mrp())) < 1e-13
    m = s.as_matrix()
    assert np.max(np.abs(Rotation.from_matrix(m).as_quat() - SR.from_matrix(m).as_quat())) < 1e-14
    v = s.as_rotvec()
    assert np.max(np.abs(Rotation.from_rotvec(v).as_quat() - SR.from_rotvec(v).as_quat())) < 1e-15 * 4
    p = s.as_mrp()
    assert np.max(np.abs(Rotation.from_mrp(p).as_quat() - SR.from_mrp(p).as_quat())) < 1e-14
    e = np.random.default_rng(3).uniform(-3, 3, (300, 3))
    for seq in SEQS + ["z", "xy", "ZX"]:
        a = e[:, : len(seq)]
        assert np.max(np.abs(Rotation.from_euler(seq, a).as_quat(canonical=True)
                             - SR.from_euler(seq, a).as_quat(canonical=True))) < 1e-14
    assert np.max(np.abs(Rotation.from_euler("XYZ", np.rad2deg(e), degrees=True).as_matrix()
                         - SR.from_euler("XYZ", e).as_matrix())) < 1e-13


def test_algebra_equals_scipy():
    q1, q2 = quats(200, 1), quats(200, 2)
    r1, r2, s1, s2 = Rotation.from_quat(q1), Rotation.from_quat(q2), SR.from_quat(q1), SR.from_quat(q2)
    assert np.max(np.abs((r1 * r2).as_matrix() - (s1 * s2).as_matrix())) < 1e-14
    assert np.max(np.abs(r1.inv().as_quat() - s1.inv().as_quat())) < 1e-15
    assert np.max(np.abs((r1 ** 0.3).as_matrix() - (s1 ** 0.3).as_matrix())) < 1e-12
    assert np.max(np.abs((r1 ** -1).as_quat() - (s1 ** -1).as_quat())) < 1e-15
    v = np.random.default_rng(4).normal(size=(200, 3))
    assert np.max(np.abs(r1.apply(v) - s1.apply(v))) < 1e-13
    assert np.max(np.abs(r1.apply(v, inverse=True) - s1.apply(v, inverse=True))) < 1e-13
    assert np.max(np.abs(r1[0].apply(v) - s1[0].apply(v))) < 1e-13
    assert np.max(np.abs(r1.magnitude() - s1.magnitude())) < 1e-13
    assert np.array_equal(r1.approx_equal(r1 * Rotation.from_rotvec([1e-9, 0, 0])), np.ones(200, bool))
    mr, ms = r1.mean(), s1.mean()
    assert ms.approx_equal(SR.from_quat(mr.as_quat()), atol=1e-12)
    w = np.random.default_rng(5).uniform(size=200)
    assert SR.from_quat(r1.mean(weights=w).as_quat()).approx_equal(s1.mean(weights=w), atol=1e-12)


def test_container_protocol_and_copies():
    r = Rotation.from_quat(quats(10))
    assert len(r) == 10 and not r.single and r.shape == (10,)
    assert r[3].single and r[3].shape == ()
    assert len(r[2:5]) == 3 and len(r[np.array([1, 1, 2])]) == 3 and len(r[np.arange(10) > 4]) == 5
    with pytest.raises(TypeError, match="not subscriptable"):
        r[0][0]
    with pytest.raises(TypeError, match="no len"):
        len(r[0])
    c = Rotation.concatenate([r, r[0], Rotation.identity(2)])
    assert len(c) == 13
    r2 = copy.copy(r)
    r2[1] = Rotation.identity()
    assert not np.allclose(r[1].as_quat(), r2[1].as_quat())
    for p in (pickle.loads(pickle.dumps(r)), copy.deepcopy(r)):
        assert np.array_equal(p.as_quat(), r.as_quat()) and p.shape == r.shape
    one = pickle.loads(pickle.dumps(r[4]))
    assert one.single and np.array_equal(one.as_quat(), r[4].as_quat())
    assert len(list(iter(r))) == 10
    assert Rotation.identity().single and Rotation.identity(3).shape == (3,)
    assert Rotation.identity(shape=(2, 3)).shape == (2, 3)


def test_random_matches_scipy_for_a_seed():
    close = lambda a, b: np.max(np.abs(a.as_quat() - b.as_quat())) < 1e-15  # noqa: E731
    assert close(Rotation.random(5, rng=42), SR.random(5, rng=42))
    assert close(Rotation.random(rng=np.random.default_rng(1)), SR.random(rng=np.random.default_rng(1)))
    assert close(Rotation.random(3, random_state=7), SR.random(3, random_state=7))
    assert Rotation.random(shape=(2, 2)).shape == (2, 2)


def test_nd_rotations():
    q = quats(24).reshape(2, 3, 4, 4)
    r, s = Rotation.from_quat(q), SR.from_quat(q)
    assert r.shape == (2, 3, 4)
    assert np.max(np.abs(wrap(r.as_euler("ZYX") - s.as_euler("ZYX")))) < 1e-12
    assert r.as_matrix().shape == (2, 3, 4, 3, 3)


def test_errors_like_scipy():
    with pytest.raises(ValueError, match="zero norm"):
        Rotation.from_quat([0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"shape \(\.\.\., 4\)"):
        Rotation.from_quat([1, 2, 3])
    with pytest.raises(ValueError, match="Non-positive determinant"):
        Rotation.from_matrix(np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(ValueError, match="Expected 3 axes"):
        Rotation.identity().as_euler("XY")
    with pytest.raises(ValueError, match="consecutive axes"):
        Rotation.from_euler("XXY", [1, 2, 3])
    with pytest.raises(ValueError, match="from"):
        Rotation.from_euler("XyZ", [1, 2, 3])
    with pytest.raises(ValueError, match="Cannot broadcast"):
        Rotation.random(3) * Rotation.random(2)
    with pytest.raises(ValueError, match="Cannot broadcast"):
        Rotation.random(3).apply(np.ones((2, 3)))


# --- the documented differences (docs/python.md) -----------------------------------------------


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ"])
@pytest.mark.parametrize("offset", [1e-8, 3e-8, 9e-8])
def test_difference_exact_near_gimbal_lock(seq, offset):
    """Difference 1: within 1e-7 rad of the lock scipy zeroes the third angle and loses up to
    ~1e-7 rad of rotation; quatregion keeps the rotation exact and says so per element."""
    tait = seq[0].lower() != seq[2].lower()
    e = np.array([0.4, (np.pi / 2 - offset) if tait else offset, -0.9])
    s = SR.from_euler(seq, e)
    r = Rotation.from_euler(seq, e)
    with pytest.warns(UserWarning, match="Gimbal lock"):
        theirs = s.as_euler(seq)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        res = r.as_euler(seq, return_status=True)  # exact: no angle set to zero, no warning
    assert res.status == qr.NEAR_SINGULAR and res.distance < 1e-7
    assert theirs[2] == 0.0 and res.angles[2] != 0.0
    err_ours = (SR.from_euler(seq, res.angles).inv() * s).magnitude()
    err_theirs = (SR.from_euler(seq, theirs).inv() * s).magnitude()
    assert err_ours < 1e-14 and err_theirs > 1e-9
    # scipy_compatible=True reproduces scipy's choice and its warning
    with pytest.warns(UserWarning, match="Gimbal lock"):
        compat = r.as_euler(seq, scipy_compatible=True)
    assert np.max(np.abs(wrap(compat - theirs))) < 1e-12
    res_c = r.as_euler(seq, scipy_compatible=True, return_status=True, suppress_warnings=True)
    assert res_c.status == qr.SINGULAR


def test_difference_warning_only_where_an_angle_is_set_to_zero():
    r = Rotation.from_euler("ZYX", [[0.1, np.pi / 2, 0.3], [0.1, 0.2, 0.3]])
    with pytest.warns(UserWarning, match="Gimbal lock"):
        res = r.as_euler("ZYX", return_status=True)
    assert list(res.status) == [qr.SINGULAR, qr.REGULAR]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        r.as_euler("ZYX", suppress_warnings=True)


def test_difference_half_open_range():
    """Difference 2: first/third angles in (-pi, pi] (scipy: [-pi, pi))."""
    r = Rotation.from_euler("XYZ", [np.pi, 0.2, 0.3])
    ours = r.as_euler("XYZ")
    theirs = SR.from_euler("XYZ", [np.pi, 0.2, 0.3]).as_euler("XYZ")
    assert ours[0] == pytest.approx(np.pi, abs=1e-12)
    assert theirs[0] == pytest.approx(-np.pi, abs=1e-12) or theirs[0] == pytest.approx(np.pi, abs=1e-12)
    assert np.max(np.abs(wrap(ours - theirs))) < 1e-12


def test_difference_from_euler_stores_w_nonnegative():
    """Difference 3: from_euler keeps the w >= 0 representative (scipy: the raw product)."""
    e = np.array([[3.0, 2.5, 3.0], [0.1, 0.2, 0.3]])
    ours = Rotation.from_euler("XYZ", e).as_quat()
    theirs = SR.from_euler("XYZ", e).as_quat()
    assert np.all(ours[:, 3] >= 0)
    assert theirs[0, 3] < 0  # this scipy product has w < 0
    assert np.allclose(ours, theirs * np.sign(theirs[:, 3:4]), atol=1e-15)
    assert np.allclose(Rotation.from_euler("XYZ", e).as_quat(canonical=True),
                       SR.from_euler("XYZ", e).as_quat(canonical=True), atol=1e-15)


def test_difference_not_provided():
    """Difference 4: the methods outside the issue's list are not provided."""
    for name in ("from_davenport", "as_davenport", "align_vectors", "reduce", "create_group"):
        assert not hasattr(Rotation, name)


def test_difference_float32_input_is_float64():
    """As scipy does for numpy input: Rotation stores float64 whatever the input dtype."""
    r = Rotation.from_quat(np.array([0, 0, 0, 1], np.float32))
    assert r.as_quat().dtype == np.float64


def test_large_outputs_from_the_pool_are_ordinary_arrays():
    """Outputs of 1 MiB or more live in the package's output pool (docs/python.md, Memory):
    writable, C-contiguous, 64-byte aligned numpy arrays that do not own their memory, so the
    in-place ndarray.resize refuses them (as it refuses any view); np.resize, copies and
    pickling work as usual, and the values are those of an unpooled call."""
    q = quats(100_000, 9)
    big = Rotation.from_quat(q).as_quat()
    assert not big.flags.owndata and big.base is not None
    assert big.flags.writeable and big.flags.c_contiguous and big.ctypes.data % 64 == 0
    with pytest.raises(ValueError):
        big.resize((10, 4))
    assert np.array_equal(np.resize(big, (10, 4)), big[:10])
    again = pickle.loads(pickle.dumps(big))
    assert np.array_equal(again, big)
    chunks = np.concatenate([Rotation.from_quat(q[i:i + 1000]).as_quat() for i in range(0, len(q), 1000)])
    assert np.array_equal(chunks, big)  # 32 kB outputs: np.empty, not the pool


def test_scalar_order_round_trips():
    q = quats(1000, 8)
    r = Rotation(q, normalize=False)
    assert np.array_equal(r.as_quat(), q)
    assert np.array_equal(Rotation(q, normalize=False, scalar_first=True).as_quat(scalar_first=True), q)
    u = Rotation.from_quat(q)
    assert np.max(np.abs(u.as_quat(scalar_first=True) - np.roll(u.as_quat(), 1, axis=-1))) == 0
    assert np.max(np.abs(Rotation.from_quat(np.roll(q, 1, axis=-1), scalar_first=True).as_quat() - u.as_quat())) < 1e-15


def test_from_quat_normalizes_large_arrays_and_extreme_norms():
    # The vectorised normalisation (100 000 rows) with rows whose
    # squared norm leaves the normal range (redone exactly) and both layouts.
    rng = np.random.default_rng(41)
    q = rng.normal(size=(100_000, 4))
    q[3] *= 1e-160
    q[50_000] *= 1e160
    q[99_999] = [0.0, 0.0, 5e-324, 0.0]
    ours = Rotation.from_quat(q).as_quat()
    scaled = q / np.max(np.abs(q), axis=1, keepdims=True)  # exact: what the scaling achieves
    ref = scaled / np.linalg.norm(scaled, axis=1, keepdims=True)
    assert np.max(np.abs(ours - ref)) < 1e-15
    assert np.array_equal(ours[99_999], [0.0, 0.0, 1.0, 0.0])
    normal = np.ones(len(q), bool)
    normal[[3, 50_000, 99_999]] = False
    assert np.max(np.abs(ours[normal] - SR.from_quat(q[normal]).as_quat())) < 1e-15
    chunked = np.concatenate([Rotation.from_quat(q[i:i + 999]).as_quat() for i in range(0, len(q), 999)])
    assert np.array_equal(chunked, ours)  # vector body and remainder loop agree
    first = Rotation.from_quat(np.roll(q, 1, axis=1), scalar_first=True).as_quat()
    assert np.max(np.abs(first - ours)) < 1e-15
    q[70_000] = 0.0
    with pytest.raises(ValueError, match="zero norm"):
        Rotation.from_quat(q)
