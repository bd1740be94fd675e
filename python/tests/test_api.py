"""The functional API against scipy, the committed mpmath reference, and bad input."""

import csv
import pathlib
import pickle
import threading

import numpy as np
import pytest

import quatregion as qr

sp = pytest.importorskip("scipy.spatial.transform")
SR = sp.Rotation

REPO = pathlib.Path(__file__).resolve().parents[2]
REFERENCE = REPO / "tests" / "data" / "euler_reference.csv"

CONVENTIONS = [a + b + c for a in "XYZ" for b in "XYZ" for c in "XYZ" if a != b and b != c]
CONVENTIONS += [s.lower() for s in CONVENTIONS]
assert len(CONVENTIONS) == 24


def wrap(d):
    """Angle differences modulo 2 pi, in [-pi, pi]."""
    return (d + np.pi) % (2 * np.pi) - np.pi


def rotation_angle(q1_wxyz, q2_wxyz):
    """Angle (rad) between rotations given as (..., 4) scalar-first quaternions."""
    a = q1_wxyz / np.linalg.norm(q1_wxyz, axis=-1, keepdims=True)
    b = q2_wxyz / np.linalg.norm(q2_wxyz, axis=-1, keepdims=True)
    d = np.abs(np.sum(a * b, axis=-1)).clip(0, 1)
    return 2 * np.arccos(d)


def random_quats(n, seed=0):
    return np.random.default_rng(seed).normal(size=(n, 4))


# --- the 24 conventions, both ways, against scipy -------------------------------------------


@pytest.mark.parametrize("seq", CONVENTIONS)
def test_quat2euler_matches_scipy(seq):
    q = random_quats(2000, seed=hash(seq) % 1000)
    r = qr.quat2euler(q, seq)
    ref = SR.from_quat(q, scalar_first=True).as_euler(seq)
    assert np.all(r.status == qr.REGULAR) or np.all(r.status <= qr.NEAR_SINGULAR)
    assert np.max(np.abs(wrap(r.angles - ref))) < 1e-12
    # ranges
    assert np.all(r.angles[:, [0, 2]] > -np.pi) and np.all(r.angles[:, [0, 2]] <= np.pi)
    if seq[0].lower() != seq[2].lower():
        assert np.all(np.abs(r.angles[:, 1]) <= np.pi / 2)
    else:
        assert np.all((r.angles[:, 1] >= 0) & (r.angles[:, 1] <= np.pi))


@pytest.mark.parametrize("seq", CONVENTIONS)
def test_euler2quat_matches_scipy(seq):
    rng = np.random.default_rng(7)
    e = rng.uniform(-4, 4, size=(2000, 3))
    q = qr.euler2quat(e, seq)
    ref = SR.from_euler(seq, e).as_quat(canonical=True, scalar_first=True)
    assert np.max(np.abs(q - ref)) < 1e-14
    assert np.all(q[:, 0] >= 0)
    q_last = qr.euler2quat(e, seq, scalar_first=False)
    assert np.array_equal(q_last, np.roll(q, -1, axis=1))
    qd = qr.euler2quat(np.rad2deg(e), seq, degrees=True)
    assert np.max(np.abs(qd - q)) < 1e-13


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "zxz", "YXY"])
def test_scalar_last_and_degrees(seq):
    q = random_quats(1000, 3)
    a = qr.quat2euler(q, seq)
    b = qr.quat2euler(np.roll(q, -1, axis=1), seq, scalar_first=False)
    assert np.array_equal(a.angles, b.angles) and np.array_equal(a.status, b.status)
    c = qr.quat2euler(q, seq, degrees=True)
    assert np.max(np.abs(c.angles - np.rad2deg(a.angles))) < 1e-12
    ref = SR.from_quat(np.roll(q, -1, axis=1)).as_euler(seq, degrees=True)
    assert np.max(np.abs((c.angles - ref + 180) % 360 - 180)) < 1e-10


def test_scalar_last_sizes():
    # Scalar last is read in place by the kernels (quaternion_xyzw spans): every register
    # tail (partial lanes) and the scalar-first numbers bit for bit.
    for n in (1, 7, 8, 9, 255, 256, 257, 513, 1000):
        q = random_quats(n, n)
        a = qr.quat2euler(q, "ZXY")
        b = qr.quat2euler(np.ascontiguousarray(np.roll(q, -1, axis=1)), "ZXY", scalar_first=False)
        assert np.array_equal(a.angles, b.angles)


def test_euler2euler_matches_scipy():
    rng = np.random.default_rng(11)
    e = rng.uniform(-3, 3, size=(500, 3))
    for f, t in [("ZYX", "xyz"), ("zxz", "XYZ"), ("yzy", "ZXZ")]:
        r = qr.euler2euler(e, f, t)
        ref = SR.from_euler(f, e).as_euler(t)
        assert np.max(np.abs(wrap(r.angles - ref))) < 1e-12
        rd = qr.euler2euler(np.rad2deg(e), f, t, degrees=True)
        assert np.max(np.abs(rd.angles - np.rad2deg(r.angles))) < 1e-9


def test_matrices_match_scipy():
    q = random_quats(3000, 5)
    m = qr.quat2matrix(q)
    assert m.shape == (3000, 3, 3)
    assert np.max(np.abs(m - SR.from_quat(q, scalar_first=True).as_matrix())) < 1e-15 * 8
    back = qr.matrix2quat(m)
    ref = SR.from_matrix(m).as_quat(canonical=True, scalar_first=True)
    assert np.max(np.abs(back - ref)) < 1e-15 * 8
    assert np.all(back[:, 0] >= 0)
    # 180 degree rotations (w = 0): Shepperd's branches stay exact
    q180 = np.array([[0.0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, 0.6, 0.8, 0]])
    assert np.max(rotation_angle(qr.matrix2quat(qr.quat2matrix(q180)), q180)) < 1e-7
    assert np.max(np.abs(qr.matrix2quat(qr.quat2matrix(q180)) - q180)) < 1e-15
    assert np.array_equal(qr.matrix2quat(m, scalar_first=False), np.roll(back, -1, axis=1))
    assert np.array_equal(qr.quat2matrix(np.roll(q, -1, axis=1), scalar_first=False), m)


def test_matrix2quat_normalize_eq10():
    q = random_quats(100, 9)
    m = qr.quat2matrix(q)
    noisy = m + np.random.default_rng(1).normal(scale=1e-4, size=m.shape)
    u, _, vt = np.linalg.svd(noisy)
    polar = u @ vt
    got = qr.matrix2quat(noisy, normalize=True)
    assert np.max(rotation_angle(got, qr.matrix2quat(polar))) < 1e-7
    rep = qr.validate_matrix(noisy)
    assert np.all(rep.status == qr.MatrixStatus.NOT_ORTHOGONAL)
    refl = np.diag([1.0, 1.0, -1.0])
    assert np.all(np.isnan(qr.matrix2quat(refl, normalize=True)))
    assert qr.validate_matrix(refl).status == qr.MatrixStatus.REFLECTION


# --- the mpmath reference --------------------------------------------------------------------


def _reference_rows():
    with open(REFERENCE) as f:
        lines = [ln for ln in f if not ln.startswith("#")]
    return list(csv.DictReader(lines))


@pytest.mark.skipif(not REFERENCE.exists(), reason="needs the repository's tests/data")
def test_against_mpmath_reference():
    rows = _reference_rows()
    assert len(rows) > 5000
    by_conv = {}
    for r in rows:
        by_conv.setdefault(r["convention"], []).append(r)
    assert set(by_conv) == set(CONVENTIONS)
    for conv, rs in by_conv.items():
        q = np.array([[float(r[k]) for k in ("qw", "qx", "qy", "qz")] for r in rs])
        ref = np.array([[float(r[k]) for k in ("a1", "a2", "a3")] for r in rs])
        near = np.array([r["near_singular"] == "1" for r in rs])
        got = qr.quat2euler(q, conv)
        err = np.abs(wrap(got.angles - ref))
        assert np.max(err[~near]) < 1e-13, conv
        # every row, near-singular included: the rotation is exact
        back = qr.euler2quat(got.angles, conv)
        assert np.max(rotation_angle(back, q)) < 1e-7, conv
        assert np.max(rotation_angle(qr.euler2quat(ref, conv), back)) < 1e-7, conv
        # float32 keeps float32 and is accurate to float32
        g32 = qr.quat2euler(q.astype(np.float32), conv)
        assert g32.angles.dtype == np.float32
        b32 = qr.euler2quat(g32.angles.astype(np.float64), conv)
        assert np.max(rotation_angle(b32, q)) < 2e-3


# --- near the singularity --------------------------------------------------------------------


@pytest.mark.parametrize("seq", ["ZYX", "xyz", "ZXZ", "yxy"])
@pytest.mark.parametrize("offset", [0.0, 1e-15, 1e-12, 1e-9, 1e-8, 1e-7, 1e-6])
def test_near_singular_rotation_exact(seq, offset):
    tait = seq[0].lower() != seq[2].lower()
    mid = (np.pi / 2 - offset) if tait else offset
    e = np.array([[0.3, mid, -0.7], [-2.0, -mid if tait else np.pi - offset, 1.1]])
    q = qr.euler2quat(e, seq)
    r = qr.quat2euler(q, seq)
    back = qr.euler2quat(r.angles, seq)
    assert np.max(rotation_angle(back, q)) < 1e-7  # arccos limits this check's resolution
    m1, m2 = qr.quat2matrix(back), qr.quat2matrix(q)
    assert np.max(np.abs(m1 - m2)) < 1e-12
    if offset == 0.0:
        assert np.all(r.status == qr.SINGULAR)
        assert np.all(r.angles[:, 2] == 0.0)
    elif offset < 1e-6:
        assert np.all(r.status == qr.NEAR_SINGULAR)
    assert np.all(r.distance >= 0)
    sc = qr.quat2euler(q, seq, scipy_compatible=True)
    ref = SR.from_quat(q, scalar_first=True).as_euler(seq, suppress_warnings=True)
    if offset < 1e-7 * 0.5 or offset > 1e-7 * 2:
        assert np.max(np.abs(wrap(sc.angles - ref))) < 1e-7


# --- invalid elements ------------------------------------------------------------------------


def test_invalid_elements_are_nan_with_status():
    q = np.array([[0.0, 0, 0, 0], [np.nan, 0, 0, 1], [np.inf, 0, 0, 0], [1, 0, 0, 0], [1e-300, 0, 0, 0],
                  [1e300, 1e300, 0, 0]])
    r = qr.quat2euler(q, "XYZ")
    assert list(r.status[:3]) == [qr.INVALID_INPUT] * 3
    assert np.all(np.isnan(r.angles[:3])) and np.all(np.isnan(r.distance[:3]))
    assert np.all(np.isfinite(r.angles[3:])) and np.all(r.status[3:] != qr.INVALID_INPUT)
    assert np.max(np.abs(r.angles[5] - [np.pi / 2, 0, 0])) < 1e-15
    rl = qr.quat2euler(np.roll(q, -1, axis=1), "XYZ", scalar_first=False)
    assert np.array_equal(rl.status, r.status)
    m = qr.quat2matrix(q)
    assert np.all(np.isnan(m[:3])) and np.all(np.isfinite(m[3:]))
    ee = qr.euler2euler(np.array([[np.nan, 0, 0], [0.1, 0.2, 0.3]]), "XYZ", "zyx")
    assert ee.status[0] == qr.INVALID_INPUT and np.all(np.isnan(ee.angles[0]))
    assert np.all(np.isnan(qr.euler2quat(np.array([np.inf, 0, 0]), "XYZ")))


# --- shapes, dtypes, strides, out= -------------------------------------------------------------


def test_shapes_are_kept():
    q = random_quats(24).reshape(2, 3, 4, 4)
    r = qr.quat2euler(q, "ZYX")
    assert r.angles.shape == (2, 3, 4, 3) and r.status.shape == (2, 3, 4) and r.distance.shape == (2, 3, 4)
    flat = qr.quat2euler(q.reshape(-1, 4), "ZYX")
    assert np.array_equal(r.angles.reshape(-1, 3), flat.angles)
    one = qr.quat2euler(q[0, 0, 0], "ZYX")
    assert one.angles.shape == (3,) and np.ndim(one.status) == 0 and np.ndim(one.distance) == 0
    assert np.array_equal(one.angles, flat.angles[0])
    one32 = qr.quat2euler(q[0, 0, 0].astype(np.float32), "ZYX")
    assert one32.angles.dtype == np.float32 and one32.angles.shape == (3,)
    assert qr.quat2matrix(q).shape == (2, 3, 4, 3, 3)
    assert qr.matrix2quat(qr.quat2matrix(q)).shape == (2, 3, 4, 4)
    assert qr.euler2quat(r.angles, "ZYX").shape == (2, 3, 4, 4)
    assert qr.quat2euler(np.empty((0, 4)), "ZYX").angles.shape == (0, 3)
    assert qr.quat2euler([1, 0, 0, 0], "ZYX").angles.dtype == np.float64  # list of ints


def test_dtypes():
    q = random_quats(50)
    assert qr.quat2euler(q.astype(np.float32), "XYZ").angles.dtype == np.float32
    assert qr.quat2euler(q.astype(np.float32), "XYZ").distance.dtype == np.float32
    assert qr.quat2euler(q, "XYZ").angles.dtype == np.float64
    ints = np.array([[1, 2, 3, 4]], dtype=np.int32)
    r = qr.quat2euler(ints, "XYZ")
    assert r.angles.dtype == np.float64
    assert np.array_equal(r.angles, qr.quat2euler(ints.astype(np.float64), "XYZ").angles)
    assert qr.quat2euler(q.astype(np.float16), "XYZ").angles.dtype == np.float64
    assert qr.euler2quat(np.zeros((3, 3), np.float32), "XYZ").dtype == np.float32
    assert qr.quat2matrix(q.astype(np.float32)).dtype == np.float32
    assert qr.matrix2quat(np.eye(3, dtype=np.float32)).dtype == np.float32
    f32 = qr.quat2euler(q.astype(np.float32), "XYZ").angles
    assert np.max(np.abs(wrap(f32 - qr.quat2euler(q, "XYZ").angles))) < 1e-4


def test_strided_and_fortran_input():
    big = random_quats(400).reshape(100, 16)
    view = big[:, 4:8]  # non-contiguous rows
    assert not view.flags.c_contiguous
    r = qr.quat2euler(view, "ZYX")
    assert np.array_equal(r.angles, qr.quat2euler(np.ascontiguousarray(view), "ZYX").angles)
    f = np.asfortranarray(random_quats(64))
    assert np.array_equal(qr.quat2euler(f, "xyz").angles, qr.quat2euler(np.ascontiguousarray(f), "xyz").angles)
    rev = random_quats(30)[::-1]
    assert np.array_equal(qr.quat2matrix(rev), qr.quat2matrix(rev.copy()))
    mt = np.swapaxes(qr.quat2matrix(random_quats(20)), 1, 2)  # transposed view
    assert np.array_equal(qr.matrix2quat(mt), qr.matrix2quat(mt.copy()))
    scalar_last_view = big[:, 8:12]
    assert np.array_equal(qr.quat2euler(scalar_last_view, "ZYX", scalar_first=False).angles,
                          qr.quat2euler(scalar_last_view.copy(), "ZYX", scalar_first=False).angles)


def test_out_is_filled_in_place():
    q = random_quats(100)
    out = np.empty((100, 3))
    r = qr.quat2euler(q, "ZYX", out=out)
    assert r.angles is out
    assert np.array_equal(out, qr.quat2euler(q, "ZYX").angles)
    st = np.empty(100, np.uint8)
    di = np.empty(100)
    r2 = qr.quat2euler(q, "ZYX", out=(out, st, di))
    assert r2.status is st and r2.distance is di
    qo = np.empty((100, 4))
    assert qr.euler2quat(out, "ZYX", out=qo) is qo
    mo = np.empty((100, 3, 3))
    assert qr.quat2matrix(q, out=mo) is mo
    assert qr.matrix2quat(mo, out=qo) is qo
    with pytest.raises(ValueError, match="out"):
        qr.quat2euler(q, "ZYX", out=np.empty((99, 3)))
    with pytest.raises(TypeError, match="out"):
        qr.quat2euler(q, "ZYX", out=np.empty((100, 3), np.float32))
    with pytest.raises(ValueError, match="out"):
        qr.quat2euler(q, "ZYX", out=np.empty((3, 100)).T)


# --- bad arguments ---------------------------------------------------------------------------


@pytest.mark.parametrize("bad", ["ZyX", "XXY", "XY", "ABC", "", "XYZW", "qxyz"])
def test_bad_sequence_raises_value_error(bad):
    with pytest.raises(ValueError, match="seq"):
        qr.quat2euler(random_quats(2), bad)
    with pytest.raises(ValueError, match="seq"):
        qr.euler2quat(np.zeros(3), bad)


def test_sequence_spellings():
    assert qr.parse_sequence("rzyx") == qr.parse_sequence("ZYX")
    assert qr.parse_sequence("sxyz") == qr.parse_sequence("xyz")
    q = random_quats(10)
    assert np.array_equal(qr.quat2euler(q, "rzyx").angles, qr.quat2euler(q, "ZYX").angles)
    with pytest.raises(TypeError, match="seq"):
        qr.quat2euler(q, 3)


def test_bad_arguments():
    with pytest.raises(ValueError, match=r"q: expected quaternions of shape \(\.\.\., 4\)"):
        qr.quat2euler(np.zeros((5, 3)), "ZYX")
    with pytest.raises(ValueError, match="angles"):
        qr.euler2quat(np.zeros((5, 4)), "ZYX")
    with pytest.raises(ValueError, match="m"):
        qr.matrix2quat(np.zeros((5, 3, 4)))
    with pytest.raises(TypeError, match="q: expected a real"):
        qr.quat2euler(np.zeros((5, 4), complex), "ZYX")
    with pytest.raises(TypeError, match="q: expected a real"):
        qr.quat2euler(np.array([[1, 0, 0, object()]], dtype=object), "ZYX")
    with pytest.raises(TypeError, match="q: expected a real"):
        qr.quat2euler(np.array(["1", "0", "0", "0"]), "ZYX")
    with pytest.raises(TypeError, match="degrees"):
        qr.quat2euler(random_quats(2), "ZYX", degrees="yes")
    with pytest.raises(TypeError, match="scalar_first"):
        qr.quat2euler(random_quats(2), "ZYX", scalar_first=None)
    with pytest.raises(ValueError, match="singular_threshold"):
        qr.quat2euler(random_quats(2), "ZYX", singular_threshold=-1)
    with pytest.raises(ValueError):
        qr.quat2euler(5.0, "ZYX")


# --- threads ---------------------------------------------------------------------------------


def test_many_threads_at_once():
    # The 3.6 MB matrices and 1.2 MB angles are output-pool arrays (>= 1 MiB): eight threads
    # take and give back its blocks at once. Each thread converts its own quaternions and
    # holds both results while it checks them, so two results sharing a block would show.
    qs = [random_quats(50000, 21 + k) for k in range(8)]
    expect = [qr.quat2euler(q, "ZYX").angles for q in qs]
    expect_m = [qr.quat2matrix(q) for q in qs]
    errors = []

    def work(k):
        q = qs[k]
        try:
            for _ in range(5):
                angles = qr.quat2euler(q, "ZYX").angles
                m = qr.quat2matrix(q)
                qr.quat2euler(np.roll(q, 1, axis=1), "xyz", scalar_first=False)
                if not np.array_equal(angles, expect[k]):
                    errors.append("euler")
                if not np.array_equal(m, expect_m[k]):
                    errors.append("matrix")
        except Exception as e:  # pragma: no cover - reported below
            errors.append(repr(e))

    threads = [threading.Thread(target=work, args=(k,)) for k in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []


# --- regions, the paper's method, identify, simulate -------------------------------------------


def test_classify():
    r = qr.classify(np.array([[1.0, -1, -1], [0, 0, 1], [0, 0, 0], [np.nan, 0, 0], [1e-12, 0, 1]]))
    assert list(r.region) == [1, 21, 0, 0, 12]
    assert list(r.status) == [qr.RegionStatus.OK, 0, qr.RegionStatus.ZERO_VECTOR, qr.RegionStatus.NON_FINITE, 0]
    assert qr.classify(np.array([1e-12, 0, 1]), tol=1e-9).region == 21
    assert qr.region_name(1) == "Oct(1)" and qr.region_name(26).startswith("Axe")
    assert list(r.signs[0]) == [1, -1, -1]


def test_paper_method_table1_row():
    cols = qr.paper_method(np.array([[0.0, 0.0, 0.0], [30.0, 20.0, 10.0]]), "ZYX", degrees=True)
    assert cols["region"][0] == 23  # t' = (2, 0, 0): the +X half-axis
    assert set(cols) >= {"status", "region", "a1_beta", "display2_gamma", "pointing_error"}
    assert all(len(v) == 2 for v in cols.values())
    v = qr.paper_method(np.array([[0.0, 0.0, 0.0]]), input="vector")
    assert v["status"][0] != 0 and np.isnan(v["a1_beta"][0])
    with pytest.raises(ValueError, match="preset"):
        qr.paper_method(np.zeros((1, 3)), "ZYX", preset="nope")


def test_identify():
    q = qr.euler2quat(np.array([0.3, 0.2, 0.1]), "ZYX")
    printed = np.roll(q, -1)  # a scalar-last tool
    rep = qr.identify(q, printed)
    assert rep.status == "matched" and rep.match_count >= 1
    assert "last" in rep.candidates["description"][0].lower() or "xyzw" in rep.candidates["description"][0].lower()
    with pytest.raises(ValueError, match="numbers"):
        qr.identify(q, [1.0, 2.0])


def test_simulate_columns():
    cols = qr.simulate("0,2,inertial,z,90\n", dt=1.0)
    assert len(cols["t"]) == 4 and list(cols["t"]) == [0.0, 1.0, 2.0, 3.0]
    assert abs(np.rad2deg(cols["yaw"][-1]) - 90) < 1e-9
    assert set(cols) >= {"x", "y", "z", "qw", "roll", "pitch", "status"}
    with pytest.raises(ValueError, match="line 2"):
        qr.simulate("0,1,body,x,10\n0,1,sideways,x,10\n")


def test_results_pickle():
    r = qr.quat2euler(random_quats(5), "ZYX")
    r2 = pickle.loads(pickle.dumps(r))
    assert np.array_equal(r2.angles, r.angles)
    assert pickle.loads(pickle.dumps(qr.EulerStatus.SINGULAR)) is qr.EulerStatus.SINGULAR


def test_large_arrays_threaded_both_layouts():
    # 150 000 records: past two threads' worth (2 x 32768), so the calls are split over the
    # batch thread pool; the numbers equal chunked (serial) calls bit for bit, in both layouts,
    # with invalid rows (zero, NaN, inf) in the middle of a span.
    q = random_quats(150_000, 33)
    q[[5, 70_000, 149_999]] = [[0, 0, 0, 0], [np.nan, 0, 0, 1], [np.inf, 0, 0, 0]]
    ql = np.ascontiguousarray(np.roll(q, -1, axis=1))
    e = np.random.default_rng(34).uniform(-3, 3, size=(150_000, 3))
    chunks = range(0, len(q), 10_000)

    def serial(f, x):
        return np.concatenate([f(x[i:i + 10_000]) for i in chunks])

    big = qr.quat2matrix(q)
    assert np.array_equal(big, serial(qr.quat2matrix, q), equal_nan=True)
    assert np.array_equal(qr.quat2matrix(ql, scalar_first=False), big, equal_nan=True)
    assert np.all(np.isnan(big[[5, 70_000, 149_999]]))
    ok = np.ones(len(q), bool)
    ok[[5, 70_000, 149_999]] = False
    assert np.max(np.abs(big[ok] - SR.from_quat(q[ok], scalar_first=True).as_matrix())) < 1e-14
    r = qr.quat2euler(ql, "zyz", scalar_first=False)
    assert np.array_equal(r.angles, qr.quat2euler(q, "zyz").angles, equal_nan=True)
    assert np.array_equal(r.status, qr.quat2euler(q, "zyz").status)
    assert np.all(r.status[~ok] == qr.INVALID_INPUT) and np.all(np.isnan(r.angles[~ok]))
    qe = qr.euler2quat(e, "YZX", scalar_first=False)
    assert np.array_equal(qe, serial(lambda x: qr.euler2quat(x, "YZX", scalar_first=False), e))
    assert np.array_equal(qe, np.roll(qr.euler2quat(e, "YZX"), -1, axis=1))
    m = big[ok]
    back = qr.matrix2quat(m)
    assert np.array_equal(back, serial(qr.matrix2quat, m))
    assert np.array_equal(qr.matrix2quat(m, scalar_first=False), np.roll(back, -1, axis=1))
    assert np.max(np.abs(back - SR.from_matrix(m).as_quat(canonical=True, scalar_first=True))) < 1e-14
    # Rotation's layout passes (from_quat's normalisation, as_quat's reordering) and
    # as_matrix are threaded too: equal to chunked calls bit for bit.
    rot = qr.Rotation.from_quat(ql[ok])
    assert np.array_equal(rot.as_quat(), serial(lambda x: qr.Rotation.from_quat(x).as_quat(), ql[ok]))
    assert np.array_equal(rot.as_matrix(),
                          serial(lambda x: qr.Rotation.from_quat(x).as_matrix(), ql[ok]))
    assert np.array_equal(rot.as_quat(scalar_first=True), rot.as_quat()[:, [3, 0, 1, 2]])
