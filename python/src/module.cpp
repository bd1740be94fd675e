// quatregion._core: the array kernels behind the Python package (python/quatregion).
//
// Every function here takes C-contiguous, aligned arrays of one real dtype (float32 or
// float64) that the Python layer (python/quatregion/_api.py) has already checked and shaped:
// records are rows of a 2-D array, (n, 4) quaternions, (n, 3) angles, (n, 9) row-major
// matrices; outputs are passed in (so `out=` arrays are filled in place) and written here with
// the GIL released. Nothing throws for a bad element: statuses are data, as in the library.
//
// Both quaternion layouts go straight through the batch API (include/quatregion/batch.hpp):
// scalar-first records as spans of quaternion<T>, scalar-last (x, y, z, w) records as spans
// of batch::quaternion_xyzw<T>, read and written in numpy's memory with no reordering copy.
// What the batch API does not take directly is handled in cache-resident blocks:
//  - degrees: blocks of kBlock angle triples converted to radians in a stack buffer;
//  - a numpy (3, 3) matrix is row-major; read as the library's column-major matrix3 it is the
//    transpose M^T, whose quaternion is the conjugate of M's (the Shepperd/Markley branch of
//    rotation_matrix.hpp picks the same branch for M^T, and negated differences are exact),
//    so matrix -> quaternion conjugates each L2-resident block of results in place (keeping
//    the w >= 0 canonical form).
// Large spans of the batch API's calls (and of matrix2quat's blocks) are split over the batch
// thread pool (batch/threads.hpp: QUATREGION_NUM_THREADS, else every core), and so are this
// file's own memory-bound passes (quat2matrix, reorder, normalise): see quat2matrix.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/string_view.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <atomic>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <new>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <quatregion/batch.hpp>
#include <quatregion/euler_angles.hpp>
#include <quatregion/euler_sequence.hpp>
#include <quatregion/interop/identify.hpp>
#include <quatregion/io/maneuver_text.hpp>
#include <quatregion/kinematics/missile.hpp>
#include <quatregion/paper/method.hpp>
#include <quatregion/paper/region.hpp>
#include <quatregion/rotation_matrix.hpp>
#include <quatregion/types.hpp>
#include <quatregion/version.hpp>

namespace nb = nanobind;
using namespace nb::literals;

namespace qr = quatregion;

namespace {

constexpr std::size_t kBlock = 256;

/// Batch calls below two threads' worth of records run serially inside the library anyway
/// (batch_parallel); saying so up front (a thread_limit of 1) skips its thread-count query,
/// whose std::thread::hardware_concurrency() reads /sys on every call in libstdc++ (~2 us
/// measured, the whole budget of a one-quaternion call).
class serial_if_small {
 public:
  explicit serial_if_small(std::size_t n) noexcept {
    if (n < 2 * qr::batch::parallel_min_elements) {
      limit_.emplace(1U);
    }
  }

 private:
  std::optional<qr::batch::thread_limit> limit_;
};

template <class T>
using cin = nb::ndarray<const T, nb::ndim<2>, nb::c_contig, nb::device::cpu>;
template <class T>
using cout2 = nb::ndarray<T, nb::ndim<2>, nb::c_contig, nb::device::cpu>;
template <class T>
using cout1 = nb::ndarray<T, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

template <class T>
void check_cols(const char* name, std::size_t cols, std::size_t expected) {
  if (cols != expected) {
    throw nb::value_error((std::string(name) + ": expected " + std::to_string(expected) +
                           " columns, got " + std::to_string(cols))
                              .c_str());
  }
}

void check_rows(const char* name, std::size_t rows, std::size_t n) {
  if (rows != n) {
    throw nb::value_error((std::string(name) + ": expected " + std::to_string(n) +
                           " records, got " + std::to_string(rows))
                              .c_str());
  }
}

qr::euler_convention convention_at(int index) {
  if (index < 0 || index >= static_cast<int>(qr::all_conventions.size())) {
    throw nb::value_error("convention index out of range");
  }
  return qr::all_conventions[static_cast<std::size_t>(index)];
}

/// Index (0..23) of a convention in all_conventions.
int convention_index(qr::euler_convention c) {
  for (std::size_t i = 0; i < qr::all_conventions.size(); ++i) {
    if (qr::all_conventions[i] == c) {
      return static_cast<int>(i);
    }
  }
  return -1;
}

template <class T>
constexpr T kRad2Deg = T(180) / std::numbers::pi_v<T>;
template <class T>
constexpr T kDeg2Rad = std::numbers::pi_v<T> / T(180);

template <class T>
inline qr::quaternion<T> load_quat(const T* p, bool scalar_first) noexcept {
  return scalar_first ? qr::quaternion<T>::wxyz(p[0], p[1], p[2], p[3])
                      : qr::quaternion<T>::wxyz(p[3], p[0], p[1], p[2]);
}

template <class T>
inline void store_quat(T* p, const qr::quaternion<T>& q, bool scalar_first) noexcept {
  if (scalar_first) {
    p[0] = q.w;
    p[1] = q.x;
    p[2] = q.y;
    p[3] = q.z;
  } else {
    p[0] = q.x;
    p[1] = q.y;
    p[2] = q.z;
    p[3] = q.w;
  }
}

/// After a to_euler/convert block: invalid rows get NaN angles (the library writes zeros, which
/// would look like data in numpy), and degrees are applied while the block is in L1.
template <class T>
inline void finish_euler_block(T* angles, const qr::euler_status* st, T* dist, std::size_t m,
                               bool degrees) noexcept {
  constexpr T nan = std::numeric_limits<T>::quiet_NaN();
  if (degrees) {
    for (std::size_t i = 0; i < 3 * m; ++i) {
      angles[i] *= kRad2Deg<T>;
    }
  }
  for (std::size_t i = 0; i < m; ++i) {
    if (st[i] == qr::euler_status::invalid_input) {
      angles[3 * i] = nan;
      angles[3 * i + 1] = nan;
      angles[3 * i + 2] = nan;
      if (dist != nullptr) {
        dist[i] = nan;
      }
    }
  }
}

template <class T>
void quat2euler(cin<T> q, int conv_index, bool scalar_first, bool degrees, T singular_threshold,
                T near_threshold, cout2<T> angles, cout1<std::uint8_t> status, cout1<T> distance) {
  const std::size_t n = q.shape(0);
  check_cols<T>("q", q.shape(1), 4);
  check_cols<T>("out", angles.shape(1), 3);
  check_rows("out", angles.shape(0), n);
  check_rows("status", status.shape(0), n);
  // An empty distance array: not wanted (Rotation.as_euler), not written.
  const bool want_distance = distance.shape(0) != 0 || n == 0;
  if (want_distance) {
    check_rows("distance", distance.shape(0), n);
  }
  const qr::euler_convention conv = convention_at(conv_index);
  qr::euler_options<T> opt;
  opt.singular_threshold = singular_threshold;
  opt.near_threshold = near_threshold;
  const T* in = q.data();
  T* a = angles.data();
  auto* st = reinterpret_cast<qr::euler_status*>(status.data());
  T* di = want_distance ? distance.data() : nullptr;
  auto dspan = [&](std::size_t off, std::size_t m) {
    return di == nullptr ? std::span<T>() : std::span<T>(di + off, m);
  };
  auto dptr = [&](std::size_t off) { return di == nullptr ? nullptr : di + off; };
  nb::gil_scoped_release release;
  const serial_if_small serial(n);
  // In place in both layouts: the batch API reads (w, x, y, z) records, or (x, y, z, w)
  // records through its quaternion_xyzw overload, straight from numpy's memory. One call
  // over the whole array (threaded, batch/threads.hpp), then a pass over the 1-byte statuses
  // for the rare invalid rows (and the degrees scaling).
  const std::span<qr::euler_angles<T>> aspan(reinterpret_cast<qr::euler_angles<T>*>(a), n);
  const std::span<qr::euler_status> sspan(st, n);
  if (scalar_first) {
    qr::batch::to_euler(
        std::span<const qr::quaternion<T>>(reinterpret_cast<const qr::quaternion<T>*>(in), n),
        conv, aspan, sspan, dspan(0, n), opt);
  } else {
    using qxyzw = qr::batch::quaternion_xyzw<T>;
    qr::batch::to_euler(std::span<const qxyzw>(reinterpret_cast<const qxyzw*>(in), n), conv,
                        aspan, sspan, dspan(0, n), opt);
  }
  for (std::size_t off = 0; off < n; off += kBlock * 16) {
    const std::size_t m = std::min(kBlock * 16, n - off);
    finish_euler_block(a + 3 * off, st + off, dptr(off), m, degrees);
  }
}

template <class T>
void euler2quat(cin<T> e, int conv_index, bool scalar_first, bool degrees, cout2<T> out) {
  const std::size_t n = e.shape(0);
  check_cols<T>("angles", e.shape(1), 3);
  check_cols<T>("out", out.shape(1), 4);
  check_rows("out", out.shape(0), n);
  const qr::euler_convention conv = convention_at(conv_index);
  const T* in = e.data();
  T* o = out.data();
  nb::gil_scoped_release release;
  const serial_if_small serial(n);
  using qxyzw = qr::batch::quaternion_xyzw<T>;
  if (!degrees) {
    // Radians: the batch API writes either layout straight into numpy's memory.
    const std::span<const qr::euler_angles<T>> es(
        reinterpret_cast<const qr::euler_angles<T>*>(in), n);
    if (scalar_first) {
      qr::batch::to_quaternion(es, conv,
                               std::span<qr::quaternion<T>>(reinterpret_cast<qr::quaternion<T>*>(o), n));
    } else {
      qr::batch::to_quaternion(es, conv, std::span<qxyzw>(reinterpret_cast<qxyzw*>(o), n));
    }
    return;
  }
  // Degrees: one L1-resident block of angles converted to radians at a time.
  alignas(64) qr::euler_angles<T> ebuf[kBlock];
  for (std::size_t off = 0; off < n; off += kBlock) {
    const std::size_t m = std::min(kBlock, n - off);
    const qr::euler_angles<T>* src = reinterpret_cast<const qr::euler_angles<T>*>(in + 3 * off);
    for (std::size_t i = 0; i < m; ++i) {
      ebuf[i] = {src[i].first * kDeg2Rad<T>, src[i].second * kDeg2Rad<T>,
                 src[i].third * kDeg2Rad<T>};
    }
    const std::span<const qr::euler_angles<T>> es(ebuf, m);
    if (scalar_first) {
      qr::batch::to_quaternion(
          es, conv, std::span<qr::quaternion<T>>(reinterpret_cast<qr::quaternion<T>*>(o + 4 * off), m));
    } else {
      qr::batch::to_quaternion(es, conv,
                               std::span<qxyzw>(reinterpret_cast<qxyzw*>(o + 4 * off), m));
    }
  }
}

template <class T>
void euler2euler(cin<T> e, int from_index, int to_index, bool degrees, T singular_threshold,
                 T near_threshold, cout2<T> angles, cout1<std::uint8_t> status, cout1<T> distance) {
  const std::size_t n = e.shape(0);
  check_cols<T>("angles", e.shape(1), 3);
  check_cols<T>("out", angles.shape(1), 3);
  check_rows("out", angles.shape(0), n);
  check_rows("status", status.shape(0), n);
  check_rows("distance", distance.shape(0), n);
  const qr::euler_convention from = convention_at(from_index);
  const qr::euler_convention to = convention_at(to_index);
  qr::euler_options<T> opt;
  opt.singular_threshold = singular_threshold;
  opt.near_threshold = near_threshold;
  const T* in = e.data();
  T* a = angles.data();
  auto* st = reinterpret_cast<qr::euler_status*>(status.data());
  T* di = distance.data();
  nb::gil_scoped_release release;
  const serial_if_small serial(n);
  alignas(64) qr::euler_angles<T> ebuf[kBlock];
  for (std::size_t off = 0; off < n; off += kBlock) {
    const std::size_t m = std::min(kBlock, n - off);
    const qr::euler_angles<T>* src = reinterpret_cast<const qr::euler_angles<T>*>(in + 3 * off);
    if (degrees) {
      for (std::size_t i = 0; i < m; ++i) {
        ebuf[i] = {src[i].first * kDeg2Rad<T>, src[i].second * kDeg2Rad<T>,
                   src[i].third * kDeg2Rad<T>};
      }
      src = ebuf;
    }
    qr::batch::convert(std::span<const qr::euler_angles<T>>(src, m), from, to,
                       std::span<qr::euler_angles<T>>(
                           reinterpret_cast<qr::euler_angles<T>*>(a + 3 * off), m),
                       std::span<qr::euler_status>(st + off, m), std::span<T>(di + off, m), opt);
    finish_euler_block(a + 3 * off, st + off, di + off, m, degrees);
  }
}

/// One row-major active matrix of q (rotation_matrix.hpp to_matrix, Eq. 30 with 2/|q|^2).
/// Zero or non-finite q gives NaN entries; |q|^2 outside the normal range is rescaled exactly.
template <class T>
inline void quat_to_rowmajor(qr::quaternion<T> q, T* r) noexcept {
  T n2 = qr::squared_norm(q);
  if (!(n2 >= qr::detail::norm_floor<T> && n2 <= qr::detail::norm_ceiling<T>)) {
    const T mx = std::fmax(std::fmax(std::fabs(q.w), std::fabs(q.x)),
                           std::fmax(std::fabs(q.y), std::fabs(q.z)));
    if (!qr::is_finite(q) || !(mx > T(0))) {
      std::fill(r, r + 9, std::numeric_limits<T>::quiet_NaN());
      return;
    }
    int e = 0;
    static_cast<void>(std::frexp(mx, &e));
    q = qr::quaternion<T>::wxyz(std::ldexp(q.w, -e), std::ldexp(q.x, -e), std::ldexp(q.y, -e),
                                std::ldexp(q.z, -e));
    n2 = qr::squared_norm(q);
  }
  const T s = T(2) / n2;
  const T w = q.w, x = q.x, y = q.y, z = q.z;
  const T xx = s * x * x, yy = s * y * y, zz = s * z * z;
  const T xy = s * x * y, xz = s * x * z, yz = s * y * z;
  const T wx = s * w * x, wy = s * w * y, wz = s * w * z;
  r[0] = T(1) - (yy + zz);
  r[1] = xy - wz;
  r[2] = xz + wy;
  r[3] = xy + wz;
  r[4] = T(1) - (xx + zz);
  r[5] = yz - wx;
  r[6] = xz - wy;
  r[7] = yz + wx;
  r[8] = T(1) - (xx + yy);
}

template <class T>
void quat2matrix(cin<T> q, bool scalar_first, cout2<T> out) {
  const std::size_t n = q.shape(0);
  check_cols<T>("q", q.shape(1), 4);
  check_cols<T>("out", out.shape(1), 9);
  check_rows("out", out.shape(0), n);
  const T* in = q.data();
  T* o = out.data();
  nb::gil_scoped_release release;
  const std::size_t w0 = scalar_first ? 0 : 3, x0 = scalar_first ? 1 : 0;
  // Both layouts read in place. Ordinary stores, not non-temporal ones: the output is written
  // right after the kernel has zeroed its fresh pages, so the lines are still in cache
  // (measured on the benchmark machine: movnti stores were 1.3x slower, fresh or reused
  // output); the batch kernel's column-major to_matrix plus a transposing pass was no faster
  // than this loop. Threaded for large spans (batch_parallel): much of the time of a fresh
  // output is the kernel zeroing its pages at the first write, and two threads fault in
  // disjoint halves in parallel (numpy madvises large arrays for huge pages). On the quiet
  // benchmark machine a fresh 10^6-matrix output went from 15.6 ms serial to 12.3 ms; when
  // the second core is busy, the pool's caller takes the half that no worker has claimed.
  const serial_if_small serial(n);
  qr::detail::batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
    for (std::size_t i = b; i < e; ++i) {
      const T* p = in + 4 * i;
      quat_to_rowmajor(qr::quaternion<T>::wxyz(p[w0], p[x0], p[x0 + 1], p[x0 + 2]), o + 9 * i);
    }
  });
}

/// Reorders quaternion records: (w, x, y, z) -> (x, y, z, w) (`to_scalar_last`) or back.
/// One loop per direction with constant positions (the compiler vectorises the shuffle).
/// Threaded for large spans, like quat2matrix (see there).
template <class T>
void reorder_quat(cin<T> q, bool to_scalar_last, cout2<T> out) {
  const std::size_t n = q.shape(0);
  check_cols<T>("q", q.shape(1), 4);
  check_cols<T>("out", out.shape(1), 4);
  check_rows("out", out.shape(0), n);
  const T* in = q.data();
  T* o = out.data();
  nb::gil_scoped_release release;
  const serial_if_small serial(n);
  qr::detail::batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
    const T* __restrict src = in;
    T* __restrict dst = o;
    if (to_scalar_last) {
      for (std::size_t i = b; i < e; ++i) {
        dst[4 * i] = src[4 * i + 1];
        dst[4 * i + 1] = src[4 * i + 2];
        dst[4 * i + 2] = src[4 * i + 3];
        dst[4 * i + 3] = src[4 * i];
      }
    } else {
      for (std::size_t i = b; i < e; ++i) {
        dst[4 * i] = src[4 * i + 3];
        dst[4 * i + 1] = src[4 * i];
        dst[4 * i + 2] = src[4 * i + 1];
        dst[4 * i + 3] = src[4 * i + 2];
      }
    }
  });
}

template <class T>
void matrix2quat(cin<T> m, bool scalar_first, cout2<T> out) {
  const std::size_t n = m.shape(0);
  check_cols<T>("matrix", m.shape(1), 9);
  check_cols<T>("out", out.shape(1), 4);
  check_rows("out", out.shape(0), n);
  const T* in = m.data();
  T* o = out.data();
  nb::gil_scoped_release release;
  const serial_if_small serial(n);
  // The batch kernel writes straight into numpy's memory in either layout (quaternion_xyzw
  // for scalar last), one L2-resident block at a time, and the block is conjugated in place
  // while it is still in cache: row-major M read as column-major is M^T, whose quaternion is
  // r = canonical(conj(q)) (see the file comment); conj(r) is canonical(q) unless w == 0,
  // where r itself is. Blocks are spread over threads like the batch API's own spans.
  constexpr std::size_t kMatBlock = 4 * kBlock;
  const std::size_t w0 = scalar_first ? 0 : 3, x0 = scalar_first ? 1 : 0;
  using qxyzw = qr::batch::quaternion_xyzw<T>;
  qr::detail::batch_parallel(n, [&](std::size_t b, std::size_t e) noexcept {
    for (std::size_t off = b; off < e; off += kMatBlock) {
      const std::size_t cnt = std::min(kMatBlock, e - off);
      const std::span<const qr::matrix3<T>> ms(
          reinterpret_cast<const qr::matrix3<T>*>(in + 9 * off), cnt);
      T* dst = o + 4 * off;
      if (scalar_first) {
        qr::batch::to_quaternion(
            ms, std::span<qr::quaternion<T>>(reinterpret_cast<qr::quaternion<T>*>(dst), cnt));
      } else {
        qr::batch::to_quaternion(ms, std::span<qxyzw>(reinterpret_cast<qxyzw*>(dst), cnt));
      }
      for (std::size_t i = 0; i < cnt; ++i) {
        T* r = dst + 4 * i;
        if (r[w0] != T(0)) {
          r[x0] = -r[x0];
          r[x0 + 1] = -r[x0 + 1];
          r[x0 + 2] = -r[x0 + 2];
        }
      }
    }
  });
}

/// Eq. 10 first (the orthogonal polar factor), then the quaternion; a singular, reflecting or
/// non-finite matrix gives NaN and its status (rotation_matrix.hpp matrix_status).
template <class T>
void matrix2quat_normalized(cin<T> m, bool scalar_first, cout2<T> out, cout1<std::uint8_t> status) {
  const std::size_t n = m.shape(0);
  check_cols<T>("matrix", m.shape(1), 9);
  check_cols<T>("out", out.shape(1), 4);
  check_rows("out", out.shape(0), n);
  check_rows("status", status.shape(0), n);
  const T* in = m.data();
  T* o = out.data();
  std::uint8_t* st = status.data();
  nb::gil_scoped_release release;
  for (std::size_t i = 0; i < n; ++i) {
    qr::matrix3<T> mm;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        mm(r, c) = in[9 * i + 3 * static_cast<std::size_t>(r) + static_cast<std::size_t>(c)];
      }
    }
    const qr::normalized_dcm_result<T> res = qr::normalized_dcm(mm);
    st[i] = static_cast<std::uint8_t>(res.input.status);
    if (!res.ok()) {
      std::fill(o + 4 * i, o + 4 * i + 4, std::numeric_limits<T>::quiet_NaN());
      continue;
    }
    store_quat(o + 4 * i, qr::to_quaternion(res.matrix), scalar_first);
  }
}

/// Rotation.from_matrix with scipy's semantics: a matrix whose determinant is <= 0 stops the
/// call (its index is returned, else -1); a matrix that is not orthogonal by scipy's test
/// (every entry of M M^T within 1e-12 + 1e-5 |I| of I) is replaced by its polar factor
/// (Eq. 10, = U V^T of the SVD, what scipy uses); then the quaternion, written (w, x, y, z).
/// Non-finite matrices give NaN.
template <class T>
std::ptrdiff_t from_matrix_scipy(cin<T> m, bool assume_valid, cout2<T> out) {
  const std::size_t n = m.shape(0);
  check_cols<T>("matrix", m.shape(1), 9);
  check_cols<T>("out", out.shape(1), 4);
  check_rows("out", out.shape(0), n);
  const T* in = m.data();
  T* o = out.data();
  nb::gil_scoped_release release;
  for (std::size_t i = 0; i < n; ++i) {
    qr::matrix3<T> mm;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        mm(r, c) = in[9 * i + 3 * static_cast<std::size_t>(r) + static_cast<std::size_t>(c)];
      }
    }
    if (!mm.allFinite()) {
      std::fill(o + 4 * i, o + 4 * i + 4, std::numeric_limits<T>::quiet_NaN());
      continue;
    }
    if (!assume_valid) {
      if (!(mm.determinant() > T(0))) {
        return static_cast<std::ptrdiff_t>(i);
      }
      const qr::matrix3<T> g = mm * mm.transpose();
      bool orthogonal = true;
      for (int r = 0; r < 3 && orthogonal; ++r) {
        for (int c = 0; c < 3; ++c) {
          const T e = r == c ? T(1) : T(0);
          if (!(std::fabs(g(r, c) - e) <= T(1e-12) + T(1e-5) * e)) {
            orthogonal = false;
            break;
          }
        }
      }
      if (!orthogonal) {
        mm = qr::normalized_dcm(mm).matrix;
      }
    }
    // scipy's sign: the component its branch computes from a square root (that of the
    // largest of m00, m11, m22, trace, the first on ties) is positive.
    qr::quaternion<T> q = qr::to_quaternion(mm);
    const T tr = mm(0, 0) + mm(1, 1) + mm(2, 2);
    const T cand[4] = {mm(0, 0), mm(1, 1), mm(2, 2), tr};
    int k = 0;
    for (int j = 1; j < 4; ++j) {
      if (cand[j] > cand[k]) {
        k = j;
      }
    }
    const T lead = k == 0 ? q.x : k == 1 ? q.y : k == 2 ? q.z : q.w;
    if (lead < T(0)) {
      q = -q;
    }
    store_quat(o + 4 * i, q, true);
  }
  return -1;
}

/// Validation report of each matrix: status, orthogonality error, determinant.
template <class T>
void validate_matrix(cin<T> m, T tol, cout1<std::uint8_t> status, cout1<T> orth, cout1<T> det) {
  const std::size_t n = m.shape(0);
  check_cols<T>("matrix", m.shape(1), 9);
  check_rows("status", status.shape(0), n);
  const T* in = m.data();
  nb::gil_scoped_release release;
  for (std::size_t i = 0; i < n; ++i) {
    qr::matrix3<T> mm;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        mm(r, c) = in[9 * i + 3 * static_cast<std::size_t>(r) + static_cast<std::size_t>(c)];
      }
    }
    const qr::matrix_report<T> rep = qr::validate(mm, tol);
    status.data()[i] = static_cast<std::uint8_t>(rep.status);
    orth.data()[i] = rep.orthogonality_error;
    det.data()[i] = rep.determinant;
  }
}

/// Unit quaternions of the rows (for Rotation.from_quat): returns the number of rows that are
/// zero or not finite (their output is NaN). from_scalar_last: (x, y, z, w) records are
/// written as (w, x, y, z) in the same pass (Rotation stores scalar first).
/// One quaternion's unit form, exact for every finite non-zero input (the squared norm of
/// the input scaled by a power of two when it would overflow or underflow); returns false
/// (and writes NaN) for zero or non-finite input.
template <class T>
inline bool normalize_one_exact(const T* src, T* dst, bool from_scalar_last) noexcept {
  const T a = src[0], b = src[1], c = src[2], d = src[3];
  const T mx = std::fmax(std::fmax(std::fabs(a), std::fabs(b)), std::fmax(std::fabs(c), std::fabs(d)));
  if (!(mx > T(0)) || !qr::detail::finite_bits(a) || !qr::detail::finite_bits(b) ||
      !qr::detail::finite_bits(c) || !qr::detail::finite_bits(d)) {
    std::fill(dst, dst + 4, std::numeric_limits<T>::quiet_NaN());
    return false;
  }
  int e = 0;
  static_cast<void>(std::frexp(mx, &e));
  const T sa = std::ldexp(a, -e), sb = std::ldexp(b, -e), sc = std::ldexp(c, -e),
          sd = std::ldexp(d, -e);
  const T s = T(1) / std::sqrt(sa * sa + sb * sb + sc * sc + sd * sd);
  const T r[4] = {sa * s, sb * s, sc * s, sd * s};
  if (from_scalar_last) {  // (x, y, z, w) in, (w, x, y, z) out
    dst[0] = r[3];
    dst[1] = r[0];
    dst[2] = r[1];
    dst[3] = r[2];
  } else {
    std::copy(r, r + 4, dst);
  }
  return true;
}

/// The branch-free body of normalize_quat over [b, e): the compiler vectorises it (sqrt and
/// division on whole registers; -fno-math-errno), one clone per instruction set below.
template <bool ScalarLast, class T>
[[gnu::always_inline]] inline std::size_t normalize_loop(const T* __restrict in, T* __restrict o,
                                                         std::size_t b, std::size_t e) noexcept {
  // Reading positions: scalar last (x, y, z, w) is written (w, x, y, z) in the same pass.
  constexpr std::size_t p0 = ScalarLast ? 3 : 0, p1 = ScalarLast ? 0 : 1;
  std::size_t abnormal = 0;
  for (std::size_t i = b; i < e; ++i) {
    const T* src = in + 4 * i;
    const T n2 = src[0] * src[0] + src[1] * src[1] + src[2] * src[2] + src[3] * src[3];
    const T s = T(1) / std::sqrt(n2);
    T* dst = o + 4 * i;
    dst[0] = src[p0] * s;
    dst[1] = src[p1] * s;
    dst[2] = src[p1 + 1] * s;
    dst[3] = src[p1 + 2] * s;
    // `&`, not `&&`: no control flow in the loop, so that it vectorises.
    abnormal += static_cast<std::size_t>(
        !((n2 >= qr::detail::norm_floor<T>) & (n2 <= qr::detail::norm_ceiling<T>)));
  }
  return abnormal;
}

template <class T>
[[gnu::always_inline]] inline std::size_t normalize_range(const T* in, T* o, std::size_t b,
                                                          std::size_t e,
                                                          bool from_scalar_last) noexcept {
  return from_scalar_last ? normalize_loop<true>(in, o, b, e) : normalize_loop<false>(in, o, b, e);
}

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#  define QUATREGION_PY_CLONES [[gnu::target_clones("avx512f", "avx2", "default")]]
#else
#  define QUATREGION_PY_CLONES
#endif
QUATREGION_PY_CLONES std::size_t normalize_range_d(const double* in, double* o, std::size_t b,
                                                   std::size_t e, bool sl) noexcept {
  return normalize_range(in, o, b, e, sl);
}
QUATREGION_PY_CLONES std::size_t normalize_range_f(const float* in, float* o, std::size_t b,
                                                   std::size_t e, bool sl) noexcept {
  return normalize_range(in, o, b, e, sl);
}

/// Unit quaternions of the rows (for Rotation.from_quat): returns the number of rows that are
/// zero or not finite (their output is NaN). from_scalar_last: (x, y, z, w) records are
/// written as (w, x, y, z) in the same pass (Rotation stores scalar first). One vectorised
/// pass; rows whose squared norm leaves the normal range (rare) are redone exactly.
template <class T>
std::size_t normalize_quat(cin<T> q, bool from_scalar_last, cout2<T> out) {
  const std::size_t n = q.shape(0);
  check_cols<T>("q", q.shape(1), 4);
  check_cols<T>("out", out.shape(1), 4);
  check_rows("out", out.shape(0), n);
  const T* in = q.data();
  T* o = out.data();
  std::atomic<std::size_t> bad{0};
  nb::gil_scoped_release release;
  // One vectorised pass, memory-bound; threaded like quat2matrix.
  const serial_if_small serial(n);
  const auto run = [&](std::size_t b, std::size_t e) noexcept {
    std::size_t abnormal = 0;
    if constexpr (sizeof(T) == 8) {
      abnormal = normalize_range_d(in, o, b, e, from_scalar_last);
    } else {
      abnormal = normalize_range_f(in, o, b, e, from_scalar_last);
    }
    if (abnormal == 0) {
      return;
    }
    std::size_t local_bad = 0;
    for (std::size_t i = b; i < e; ++i) {
      const T* src = in + 4 * i;
      const T n2 = src[0] * src[0] + src[1] * src[1] + src[2] * src[2] + src[3] * src[3];
      if (!(n2 >= qr::detail::norm_floor<T> && n2 <= qr::detail::norm_ceiling<T>)) {
        local_bad += normalize_one_exact(src, o + 4 * i, from_scalar_last) ? 0 : 1;
      }
    }
    bad.fetch_add(local_bad, std::memory_order_relaxed);
  };
  qr::detail::batch_parallel(n, run);
  return bad.load();
}

// --- the one-record fast paths ----------------------------------------------------------
//
// A call on one quaternion costs what the interpreter spends around it, not the conversion
// (~50 ns): the functions below take the numpy array itself (read through the buffer
// protocol, no nanobind array machinery), build their numpy results from objects the
// Python layer registers once (init_one_record), and answer None whenever the input is
// anything but the one plain case, so that the caller takes its general path (which checks
// everything and words the errors). References held here are never released: they live as
// long as the interpreter, and releasing them at exit would run after numpy is gone.

struct one_record_objects {
  PyObject* new_array3 = nullptr;      // a bound `copy` of a float64 (3,) array
  PyObject* new_array4 = nullptr;      // a bound `copy` of a float64 (4,) array
  PyObject* status_scalars = nullptr;  // tuple: np.uint8(k) for k in 0..255
  PyObject* float64 = nullptr;         // the np.float64 type
  PyObject* euler_result = nullptr;    // quatregion.EulerResult (a NamedTuple: a tuple subtype)
};
one_record_objects g_one;

void init_one_record(nb::handle new_array3, nb::handle new_array4, nb::handle status_scalars,
                     nb::handle float64, nb::handle euler_result) {
  if (!PyTuple_Check(status_scalars.ptr()) || PyTuple_GET_SIZE(status_scalars.ptr()) != 256) {
    throw nb::type_error("init_one_record: status_scalars must be a tuple of 256 scalars");
  }
  if (!PyType_Check(euler_result.ptr()) ||
      !PyType_IsSubtype(reinterpret_cast<PyTypeObject*>(euler_result.ptr()), &PyTuple_Type)) {
    throw nb::type_error("init_one_record: euler_result must be a tuple subtype");
  }
  g_one = {new_array3.inc_ref().ptr(), new_array4.inc_ref().ptr(),
           status_scalars.inc_ref().ptr(), float64.inc_ref().ptr(),
           euler_result.inc_ref().ptr()};
}

/// An instance of the registered EulerResult holding the three fields (what
/// tuple.__new__(EulerResult, fields) does, without building the argument tuples).
nb::object euler_result_of(nb::object angles, nb::object status, nb::object distance) {
  auto* type = reinterpret_cast<PyTypeObject*>(g_one.euler_result);
  PyObject* r = type->tp_alloc(type, 3);
  if (r == nullptr) {
    throw nb::python_error();
  }
  PyTuple_SET_ITEM(r, 0, angles.release().ptr());
  PyTuple_SET_ITEM(r, 1, status.release().ptr());
  PyTuple_SET_ITEM(r, 2, distance.release().ptr());
  return nb::steal(r);
}

/// The n doubles of a 1-D C-contiguous float64 array of n elements, or false (no error set).
bool read_f64_record(PyObject* o, double* out, Py_ssize_t n) {
  Py_buffer view;
  if (PyObject_GetBuffer(o, &view, PyBUF_C_CONTIGUOUS | PyBUF_FORMAT) != 0) {
    PyErr_Clear();
    return false;
  }
  const bool ok = view.ndim == 1 && view.shape != nullptr && view.shape[0] == n &&
                  view.itemsize == 8 && view.format != nullptr && view.format[0] == 'd' &&
                  view.format[1] == '\0';
  if (ok) {
    std::memcpy(out, view.buf, static_cast<std::size_t>(n) * sizeof(double));
  }
  PyBuffer_Release(&view);
  return ok;
}

/// A fresh float64 array of n (3 or 4) holding `values`.
nb::object new_f64_record(PyObject* maker, const double* values, Py_ssize_t n) {
  nb::object arr = nb::steal(PyObject_CallNoArgs(maker));
  if (!arr.is_valid()) {
    throw nb::python_error();
  }
  Py_buffer view;
  if (PyObject_GetBuffer(arr.ptr(), &view, PyBUF_C_CONTIGUOUS | PyBUF_WRITABLE) != 0) {
    throw nb::python_error();
  }
  const bool ok = view.len == n * static_cast<Py_ssize_t>(sizeof(double));
  if (ok) {
    std::memcpy(view.buf, values, static_cast<std::size_t>(n) * sizeof(double));
  }
  PyBuffer_Release(&view);
  if (!ok) {
    throw nb::type_error("init_one_record: the registered array makers have the wrong size");
  }
  return arr;
}

bool is_bool(nb::handle h) noexcept { return h.ptr() == Py_True || h.ptr() == Py_False; }

/// One float64 quaternion (a numpy (4,) array) -> with `full`, an EulerResult (angles (3,)
/// array, status as np.uint8, distance as np.float64: what the general path returns for one
/// record); without, (angles, status as int). None if q, or a flag, is not the plain case.
nb::object quat2euler_record(nb::handle q, int conv_index, nb::handle scalar_first,
                             nb::handle degrees, double singular_threshold,
                             double near_threshold, bool full) {
  if (g_one.new_array3 == nullptr) {
    throw nb::type_error("quat2euler_record: init_one_record was not called");
  }
  double in[4];
  if (!is_bool(scalar_first) || !is_bool(degrees) || !read_f64_record(q.ptr(), in, 4)) {
    return nb::none();
  }
  const qr::euler_convention conv = convention_at(conv_index);
  qr::euler_options<double> opt;
  opt.singular_threshold = singular_threshold;
  opt.near_threshold = near_threshold;
  const qr::quaternion<double> qq = load_quat(in, scalar_first.ptr() == Py_True);
  qr::euler_angles<double> e;
  qr::euler_status st{};
  double dist{};
  const qr::batch::thread_limit serial(1);  // see serial_if_small
  qr::batch::to_euler(std::span<const qr::quaternion<double>>(&qq, 1), conv,
                      std::span<qr::euler_angles<double>>(&e, 1),
                      std::span<qr::euler_status>(&st, 1), std::span<double>(&dist, 1), opt);
  double angles[3] = {e.first, e.second, e.third};
  finish_euler_block(angles, &st, &dist, 1, degrees.ptr() == Py_True);
  nb::object arr = new_f64_record(g_one.new_array3, angles, 3);
  const auto code = static_cast<Py_ssize_t>(st);
  if (!full) {
    return nb::make_tuple(arr, static_cast<int>(code));
  }
  nb::object status = nb::borrow(PyTuple_GET_ITEM(g_one.status_scalars, code));
  nb::object d = nb::steal(PyFloat_FromDouble(dist));
  nb::object dist_scalar = nb::steal(PyObject_CallOneArg(g_one.float64, d.ptr()));
  if (!dist_scalar.is_valid()) {
    throw nb::python_error();
  }
  return euler_result_of(std::move(arr), std::move(status), std::move(dist_scalar));
}

/// One float64 quaternion (a numpy (4,) array, scalar first or last) -> the unit quaternion,
/// scalar first, as a fresh (4,) array (Rotation's one-record constructor). None if q is not
/// the plain case, or its squared norm is zero, non-finite or not normal (the general path
/// rescales those, and raises for zero).
nb::object normalize_record(nb::handle q, nb::handle scalar_first) {
  if (g_one.new_array4 == nullptr) {
    throw nb::type_error("normalize_record: init_one_record was not called");
  }
  double in[4];
  if (!is_bool(scalar_first) || !read_f64_record(q.ptr(), in, 4)) {
    return nb::none();
  }
  // The batch path's own loop (normalize_quat), so that one record and a stack of them
  // give the same bits; it counts a squared norm outside the normal range as abnormal.
  double out[4];
  if (normalize_range(in, out, 0, 1, scalar_first.ptr() == Py_False) != 0) {
    return nb::none();
  }
  return new_f64_record(g_one.new_array4, out, 4);
}

// --- sequences ----------------------------------------------------------------------------

/// Index of a convention spelled as the CLI spells it: "ZYX" (intrinsic), "zyx" (extrinsic)
/// or a transforms3d code ("rzyx", "sxyz"); ValueError naming the problem otherwise.
int parse_sequence(std::string_view s) {
  qr::convention_parse_result r = qr::parse_convention(s);
  if (!r && s.size() == 4 && (s[0] == 's' || s[0] == 'r')) {
    r = qr::parse_axes_code(s);
  }
  if (!r) {
    std::string msg = "seq \"" + std::string(s) + "\": " + std::string(qr::message(r.status()));
    if (s.size() != 3) {
      msg += " (or a transforms3d code such as sxyz / rzyx)";
    }
    throw nb::value_error(msg.c_str());
  }
  return convention_index(*r);
}

std::string sequence_string(int index) { return qr::to_string(convention_at(index)); }
std::string sequence_axes_code(int index) { return qr::to_axes_code(convention_at(index)); }

// --- the output pool ----------------------------------------------------------------------
//
// A fresh output of 10^6 records is tens of megabytes of memory the kernel has never mapped
// for this process: the first write of every page faults, and on a virtual machine that
// costs more than the conversion (7,800 faults, ~12 ms, for one (10^6, 4) float64 array
// measured here; with numpy's transparent huge pages, up to 30 ms of compaction). The large
// outputs of the package (quatregion._api / _rotation: _empty) therefore come from this
// pool: a block freed by numpy (the array's owner capsule) is kept, mapped, for the next
// output of about its size, up to a limit of cached bytes (QUATREGION_POOL_BYTES, read by
// the package; 0 turns the pool off; quatregion.release_memory() frees what is cached).
// Only the blocks no array uses are cached; an array keeps its block as long as it, or any
// view of it, lives. Blocks are 64-byte aligned (a cache line; numpy asks for 16).

class block_pool {
 public:
  static constexpr std::size_t granule = std::size_t{1} << 16;  // sizes rounded up to 64 KiB

  struct block {
    void* data;
    std::size_t bytes;
  };

  /// A block of at least `bytes`: a cached one no more than a quarter larger, else a new one.
  block take(std::size_t bytes) {
    const std::size_t want = round_up(bytes);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      std::size_t best = cached_.size();
      for (std::size_t i = 0; i < cached_.size(); ++i) {
        const std::size_t b = cached_[i].bytes;
        if (b >= want && b - want <= want / 4 &&
            (best == cached_.size() || b < cached_[best].bytes)) {
          best = i;
        }
      }
      if (best != cached_.size()) {
        const block found = cached_[best];
        cached_.erase(cached_.begin() + static_cast<std::ptrdiff_t>(best));
        cached_bytes_ -= found.bytes;
        return found;
      }
    }
    void* p = std::aligned_alloc(64, want);
    if (p == nullptr) {
      throw std::bad_alloc();
    }
    return {p, want};
  }

  /// Back from an array that no longer needs it: cached (oldest blocks freed first to stay
  /// under the limit), or freed if it alone is over the limit.
  void give(block b) noexcept {
    std::vector<void*> to_free;
    bool free_b = true;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (b.bytes <= limit_) {
        trim_locked(limit_ - b.bytes, to_free);
        try {
          cached_.push_back(b);
          cached_bytes_ += b.bytes;
          free_b = false;
        } catch (...) {  // no memory for the list: the block is freed instead
        }
      }
    }
    if (free_b) {
      std::free(b.data);
    }
    for (void* p : to_free) {
      std::free(p);
    }
  }

  /// Frees every cached block; returns the bytes freed.
  std::size_t release() noexcept {
    std::vector<block> blocks;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      blocks.swap(cached_);
      cached_bytes_ = 0;
    }
    std::size_t freed = 0;
    for (const block& b : blocks) {
      freed += b.bytes;
      std::free(b.data);
    }
    return freed;
  }

  /// A new cap; cached blocks beyond it are freed, oldest first (0: all of them).
  void set_limit(std::size_t bytes) noexcept {
    std::vector<void*> to_free;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      limit_ = bytes;
      trim_locked(bytes, to_free);
    }
    for (void* p : to_free) {
      std::free(p);
    }
  }

  [[nodiscard]] std::size_t limit() noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    return limit_;
  }

  [[nodiscard]] std::size_t cached_bytes() noexcept {
    const std::lock_guard<std::mutex> lock(mutex_);
    return cached_bytes_;
  }

 private:
  static std::size_t round_up(std::size_t bytes) {
    if (bytes > std::numeric_limits<std::size_t>::max() - granule) {
      throw std::bad_alloc();
    }
    return (bytes + granule - 1) / granule * granule;
  }

  /// Under the lock: moves the oldest cached blocks to `to_free` until at most `bytes` stay
  /// cached. If the list cannot grow (no memory), they stay cached, over the cap, for now.
  void trim_locked(std::size_t bytes, std::vector<void*>& to_free) noexcept {
    std::size_t k = 0;
    std::size_t kept = cached_bytes_;
    while (kept > bytes && k < cached_.size()) {
      kept -= cached_[k].bytes;
      ++k;
    }
    if (k == 0) {
      return;
    }
    try {
      to_free.reserve(to_free.size() + k);
    } catch (...) {
      return;
    }
    for (std::size_t i = 0; i < k; ++i) {
      to_free.push_back(cached_[i].data);
    }
    cached_.erase(cached_.begin(), cached_.begin() + static_cast<std::ptrdiff_t>(k));
    cached_bytes_ = kept;
  }

  std::mutex mutex_;
  std::vector<block> cached_;
  std::size_t cached_bytes_ = 0;
  std::size_t limit_ = 0;
};

/// The process's pool. Never destroyed: arrays freed during interpreter shutdown still give
/// their blocks back to it.
block_pool& output_pool() {
  static auto* pool = new block_pool();  // NOLINT(cppcoreguidelines-owning-memory)
  return *pool;
}

template <class T>
nb::object pooled_array(const std::vector<std::size_t>& shape) {
  std::size_t count = 1;
  for (const std::size_t d : shape) {
    if (d != 0 && count > std::numeric_limits<std::size_t>::max() / sizeof(T) / d) {
      throw std::bad_alloc();
    }
    count *= d;
  }
  auto* b = new block_pool::block(output_pool().take(std::max<std::size_t>(count, 1) * sizeof(T)));
  nb::capsule owner(b, [](void* x) noexcept {
    auto* blk = static_cast<block_pool::block*>(x);
    output_pool().give(*blk);
    delete blk;
  });
  return nb::ndarray<nb::numpy, T>(b->data, shape.size(), shape.data(), owner).cast();
}

/// An uninitialised C-contiguous array of `shape` and dtype `code` ('d', 'f' or 'B') whose
/// memory comes from the output pool (np.empty's contract, pooled).
nb::object pooled_empty(const std::vector<std::size_t>& shape, char code) {
  switch (code) {
    case 'd':
      return pooled_array<double>(shape);
    case 'f':
      return pooled_array<float>(shape);
    case 'B':
      return pooled_array<std::uint8_t>(shape);
    default:
      throw nb::type_error("pooled_empty: dtype code must be 'd', 'f' or 'B'");
  }
}

// --- regions and the paper's method ---------------------------------------------------------

template <class T>
nb::ndarray<nb::numpy, T, nb::ndim<1>> to_numpy(std::vector<T>&& v) {
  auto* p = new std::vector<T>(std::move(v));
  nb::capsule owner(p, [](void* x) noexcept { delete static_cast<std::vector<T>*>(x); });
  const std::size_t shape[1] = {p->size()};
  return nb::ndarray<nb::numpy, T, nb::ndim<1>>(p->data(), 1, shape, owner);
}

void classify(cin<double> v, double tol, bool relative, cout1<std::uint8_t> region,
              cout1<std::uint8_t> status, cout2<std::int8_t> signs) {
  const std::size_t n = v.shape(0);
  check_cols<double>("v", v.shape(1), 3);
  check_rows("region", region.shape(0), n);
  const double* in = v.data();
  nb::gil_scoped_release release;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d x(in[3 * i], in[3 * i + 1], in[3 * i + 2]);
    const qr::region_result r = relative ? qr::classify_relative(x, tol) : qr::classify(x, tol);
    region.data()[i] = r.ok() ? static_cast<std::uint8_t>(qr::number(r.value)) : 0;
    status.data()[i] = static_cast<std::uint8_t>(r.status);
    for (std::size_t k = 0; k < 3; ++k) {
      signs.data()[3 * i + k] = static_cast<std::int8_t>(r.sign[k]);
    }
  }
}

std::vector<std::string> region_names() {
  std::vector<std::string> out;
  out.emplace_back("");
  for (qr::region r : qr::all_regions) {
    out.emplace_back(qr::to_string(r));
  }
  return out;
}

qr::paper_options<double> paper_preset(std::string_view preset) {
  if (preset == "faithful") {
    return qr::paper_options<double>::faithful();
  }
  if (preset == "corrected") {
    return qr::paper_options<double>::corrected();
  }
  throw nb::value_error(("preset \"" + std::string(preset) + "\": expected \"faithful\" or \"corrected\"").c_str());
}

/// The paper's method (Perumal 2011, Secs. 6-7, paper_method.hpp) for n inputs: kind 0 = Euler
/// angles (radians) in `conv_index`, 1 = scalar-first quaternions, 2 = visualizing vectors t'.
nb::dict paper_method(cin<double> x, int kind, int conv_index, std::string_view preset,
                      double alpha) {
  const std::size_t n = x.shape(0);
  const std::size_t cols = kind == 1 ? 4 : 3;
  check_cols<double>("input", x.shape(1), cols);
  const qr::paper_options<double> opt = paper_preset(preset);
  const qr::euler_convention conv = kind == 0 ? convention_at(conv_index) : qr::euler_convention{};
  std::vector<std::uint8_t> status(n), region(n);
  std::vector<double> tp[3], a1[3], d1[3], d2[3], pct[3], exact[3], tpp[3];
  std::vector<double> yaw(n), pitch(n), perr(n);
  std::vector<std::uint8_t> switched(n);
  for (auto* group : {tp, a1, d1, d2, pct, exact, tpp}) {
    for (int k = 0; k < 3; ++k) {
      group[k].resize(n);
    }
  }
  const double* in = x.data();
  {
    nb::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      const double* r = in + cols * i;
      qr::paper_report<double> rep;
      if (kind == 0) {
        rep = qr::run_paper_method(qr::euler_angles<double>{r[0], r[1], r[2]}, conv, opt,
                                   Eigen::Vector3d(2, 0, 0), alpha);
      } else if (kind == 1) {
        rep = qr::run_paper_method(qr::quaternion<double>::wxyz(r[0], r[1], r[2], r[3]), opt,
                                   Eigen::Vector3d(2, 0, 0), alpha);
      } else {
        rep = qr::run_paper_method_vector(Eigen::Vector3d(r[0], r[1], r[2]), opt, alpha);
      }
      const double nan = std::numeric_limits<double>::quiet_NaN();
      status[i] = static_cast<std::uint8_t>(rep.status);
      region[i] = rep.region.ok() ? static_cast<std::uint8_t>(qr::number(rep.region.value)) : 0;
      const bool ok = rep.ok();
      const std::array<double, 3> a1v{rep.arrangement1.angles.alpha, rep.arrangement1.angles.beta,
                                      rep.arrangement1.angles.gamma};
      const std::array<double, 3> d1v{rep.display1.angles.alpha, rep.display1.angles.beta,
                                      rep.display1.angles.gamma};
      const std::array<double, 3> d2v{rep.display2.angles.alpha, rep.display2.angles.beta,
                                      rep.display2.angles.gamma};
      const std::array<double, 3> pv{rep.percent_difference.alpha, rep.percent_difference.beta,
                                     rep.percent_difference.gamma};
      const bool ex = ok && rep.has_rotation;
      for (int k = 0; k < 3; ++k) {
        tp[k][i] = rep.status == qr::paper_status::non_finite ? nan : rep.t_prime[k];
        a1[k][i] = ok ? a1v[static_cast<std::size_t>(k)] : nan;
        d1[k][i] = ok ? d1v[static_cast<std::size_t>(k)] : nan;
        d2[k][i] = ok ? d2v[static_cast<std::size_t>(k)] : nan;
        pct[k][i] = ok ? pv[static_cast<std::size_t>(k)] : nan;
        tpp[k][i] = ok ? rep.t_double_prime[k] : nan;
        exact[k][i] = ex ? rep.exact_xyz.angles[static_cast<std::size_t>(k)] : nan;
      }
      yaw[i] = ok ? rep.exact_pointing.yaw : nan;
      pitch[i] = ok ? rep.exact_pointing.pitch : nan;
      perr[i] = ok ? rep.pointing_error : nan;
      switched[i] = ok && rep.arrangement1.switched ? 1 : 0;
    }
  }
  nb::dict d;
  d["status"] = to_numpy(std::move(status));
  d["region"] = to_numpy(std::move(region));
  const char* axes[3] = {"x", "y", "z"};
  const char* ang[3] = {"alpha", "beta", "gamma"};
  for (int k = 0; k < 3; ++k) {
    d[(std::string("t_prime_") + axes[k]).c_str()] = to_numpy(std::move(tp[k]));
  }
  for (int k = 0; k < 3; ++k) {
    d[(std::string("a1_") + ang[k]).c_str()] = to_numpy(std::move(a1[k]));
  }
  d["a1_switched"] = to_numpy(std::move(switched));
  for (int k = 0; k < 3; ++k) {
    d[(std::string("display1_") + ang[k]).c_str()] = to_numpy(std::move(d1[k]));
  }
  for (int k = 0; k < 3; ++k) {
    d[(std::string("t_double_prime_") + axes[k]).c_str()] = to_numpy(std::move(tpp[k]));
  }
  for (int k = 0; k < 3; ++k) {
    d[(std::string("display2_") + ang[k]).c_str()] = to_numpy(std::move(d2[k]));
  }
  for (int k = 0; k < 3; ++k) {
    d[(std::string("percent_difference_") + ang[k]).c_str()] = to_numpy(std::move(pct[k]));
  }
  d["exact_yaw"] = to_numpy(std::move(yaw));
  d["exact_pitch"] = to_numpy(std::move(pitch));
  const char* rpy[3] = {"exact_roll", "exact_xyz_pitch", "exact_xyz_yaw"};
  for (int k = 0; k < 3; ++k) {
    d[rpy[k]] = to_numpy(std::move(exact[k]));
  }
  d["pointing_error"] = to_numpy(std::move(perr));
  return d;
}

// --- identify ---------------------------------------------------------------------------------

/// identify() returns codes and numbers (no English): the binding, a front like the CLI, writes
/// the description of each reading (in the CLI's words, src/cli/cmd_identify.cpp) and gives the
/// notes as their code names.
std::string describe_candidate(const qr::identify_candidate<double>& c) {
  switch (c.kind) {
    case qr::number_kind::quaternion: {
      std::string d =
          c.algebra == qr::quaternion_algebra::hamilton ? "Hamilton (ij = k), " : "JPL (ij = -k), ";
      d += c.order == qr::scalar_position::first ? "w-first (w, x, y, z), " : "w-last (x, y, z, w), ";
      if (c.algebra == qr::quaternion_algebra::hamilton) {
        d += c.sense == qr::rotation_sense::active ? "active (v' = q v q*)"
                                                   : "passive (the conjugate: v' = q* v q)";
      } else {
        d += c.sense == qr::rotation_sense::active ? "active (C(q) = R)"
                                                   : "passive (C(q) = R^T: global-to-local)";
      }
      return d;
    }
    case qr::number_kind::euler_angles: {
      std::string d = c.convention.intrinsic() ? "intrinsic " : "extrinsic ";
      d += qr::to_string(c.convention) + " (axes code '" + qr::to_axes_code(c.convention) + "'), ";
      d += std::string(qr::to_string(c.sense)) + ", " + std::string(qr::to_string(c.unit));
      if (c.order_of_angles == qr::angle_order::by_axis) {
        d += ", angles by axis (x, y, z)";
      }
      return d;
    }
    case qr::number_kind::matrix:
      return std::string(qr::to_string(c.layout)) + ", " + std::string(qr::to_string(c.sense)) +
             (c.sense == qr::rotation_sense::active ? " (v' = M v)" : " (DCM: M = R^T)");
  }
  return "unknown";
}

/// A note's code as an identifier ("quaternion_twins", "no_match", ...).
std::string note_code_name(qr::identify_note_code c) {
  switch (c) {
    case qr::identify_note_code::no_match: return "no_match";
    case qr::identify_note_code::several_conventions: return "several_conventions";
    case qr::identify_note_code::quaternion_twins: return "quaternion_twins";
    case qr::identify_note_code::matrix_twins: return "matrix_twins";
    case qr::identify_note_code::sign_flipped: return "sign_flipped";
    case qr::identify_note_code::non_canonical_angles: return "non_canonical_angles";
    case qr::identify_note_code::nearest_rotation: return "nearest_rotation";
    case qr::identify_note_code::not_a_rotation: return "not_a_rotation";
    case qr::identify_note_code::bad_count: return "bad_count";
    case qr::identify_note_code::zero_quaternion: return "zero_quaternion";
    case qr::identify_note_code::reference_not_a_rotation: return "reference_not_a_rotation";
    case qr::identify_note_code::several_tools: return "several_tools";
    case qr::identify_note_code::left_handed_tool: return "left_handed_tool";
  }
  return "unknown";
}

/// identify(): reference as a scalar-first quaternion (kind 0), Euler angles in a convention
/// (kind 1, radians) or a row-major matrix (kind 2); numbers: 3, 4 or 9 printed values.
nb::dict identify(std::vector<double> reference, int ref_kind, int conv_index,
                  std::vector<double> numbers, double tol, bool try_degrees) {
  qr::identify_options<double> opt;
  opt.tolerance = tol;
  opt.try_degrees = try_degrees;
  qr::identify_report<double> rep;
  {
    nb::gil_scoped_release release;
    const std::span<const double> num(numbers);
    if (ref_kind == 0) {
      rep = qr::identify(qr::quaternion<double>::wxyz(reference[0], reference[1], reference[2],
                                                      reference[3]),
                         num, opt);
    } else if (ref_kind == 1) {
      rep = qr::identify(qr::euler_angles<double>{reference[0], reference[1], reference[2]},
                         qr::all_conventions[static_cast<std::size_t>(conv_index)], num, opt);
    } else {
      qr::matrix3<double> m;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) {
          m(r, c) = reference[static_cast<std::size_t>(3 * r + c)];
        }
      }
      rep = qr::identify(m, num, opt);
    }
  }
  const std::size_t n = rep.candidates.size();
  std::vector<std::string> desc(n);
  std::vector<double> ares(n), cres(n);
  std::vector<std::uint8_t> matches(n), flipped(n), canon(n);
  std::vector<int> eq(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& c = rep.candidates[i];
    desc[i] = describe_candidate(c);
    ares[i] = c.angle_residual;
    cres[i] = c.component_residual;
    matches[i] = c.matches ? 1 : 0;
    flipped[i] = c.sign_flipped ? 1 : 0;
    canon[i] = c.canonical_angles ? 1 : 0;
    eq[i] = c.equivalence_class;
  }
  nb::dict cand;
  cand["description"] = nb::cast(desc);
  cand["matches"] = to_numpy(std::move(matches));
  cand["angle_residual"] = to_numpy(std::move(ares));
  cand["component_residual"] = to_numpy(std::move(cres));
  cand["sign_flipped"] = to_numpy(std::move(flipped));
  cand["canonical_angles"] = to_numpy(std::move(canon));
  cand["equivalence_class"] = to_numpy(std::move(eq));
  nb::dict d;
  d["status"] = std::string(qr::to_string(rep.status));
  d["kind"] = std::string(qr::to_string(rep.kind));
  d["match_count"] = rep.match_count;
  d["distinct_matches"] = rep.distinct_matches;
  d["structurally_ambiguous"] = rep.structurally_ambiguous;
  std::vector<std::string> notes;
  for (const auto& note : rep.notes) {
    notes.push_back(note_code_name(note.code));
  }
  d["notes"] = nb::cast(notes);
  d["candidates"] = cand;
  return d;
}

// --- the missile simulator ----------------------------------------------------------------------

nb::dict simulate(std::string_view maneuver, double speed, double dt, std::optional<double> duration,
                  std::array<double, 3> launch, std::array<double, 4> initial_wxyz,
                  std::string_view integrator_name, double gain) {
  const qr::maneuver_parse_result<double> parsed = qr::parse_maneuvers<double>(maneuver);
  if (parsed.error) {
    throw nb::value_error(("maneuver: " + qr::to_string(*parsed.error)).c_str());
  }
  qr::missile_config<double> cfg;
  cfg.speed = speed;
  cfg.dt = dt;
  cfg.duration = duration;
  cfg.launch_position = Eigen::Vector3d(launch[0], launch[1], launch[2]);
  cfg.initial_attitude =
      qr::quaternion<double>::wxyz(initial_wxyz[0], initial_wxyz[1], initial_wxyz[2], initial_wxyz[3]);
  bool found = false;
  for (qr::integrator m : {qr::integrator::expmap, qr::integrator::midpoint, qr::integrator::rk4,
                           qr::integrator::gain}) {
    if (qr::to_string(m) == integrator_name) {
      cfg.integration.method = m;
      found = true;
    }
  }
  if (!found) {
    throw nb::value_error(("integrator \"" + std::string(integrator_name) +
                           "\": expected expmap, midpoint, rk4 or gain")
                              .c_str());
  }
  cfg.integration.gain = gain;
  std::vector<std::uint64_t> step;
  std::vector<double> t, px, py, pz, qw, qx, qy, qz, roll, pitch, yaw, dist;
  std::vector<std::uint8_t> status;
  qr::simulate_result res;
  {
    nb::gil_scoped_release release;
    res = qr::simulate(parsed.commands, cfg, [&](const qr::flight_row<double>& r) {
      step.push_back(r.step);
      t.push_back(r.t);
      px.push_back(r.position.x());
      py.push_back(r.position.y());
      pz.push_back(r.position.z());
      qw.push_back(r.attitude.w);
      qx.push_back(r.attitude.x);
      qy.push_back(r.attitude.y);
      qz.push_back(r.attitude.z);
      roll.push_back(r.roll);
      pitch.push_back(r.pitch);
      yaw.push_back(r.yaw);
      status.push_back(static_cast<std::uint8_t>(r.status));
      dist.push_back(r.singularity_distance);
    });
  }
  if (res.status != qr::simulate_status::ok) {
    throw nb::value_error(("simulate: " + std::string(qr::to_string(res.status))).c_str());
  }
  nb::dict d;
  d["step"] = to_numpy(std::move(step));
  d["t"] = to_numpy(std::move(t));
  d["x"] = to_numpy(std::move(px));
  d["y"] = to_numpy(std::move(py));
  d["z"] = to_numpy(std::move(pz));
  d["qw"] = to_numpy(std::move(qw));
  d["qx"] = to_numpy(std::move(qx));
  d["qy"] = to_numpy(std::move(qy));
  d["qz"] = to_numpy(std::move(qz));
  d["roll"] = to_numpy(std::move(roll));
  d["pitch"] = to_numpy(std::move(pitch));
  d["yaw"] = to_numpy(std::move(yaw));
  d["status"] = to_numpy(std::move(status));
  d["singularity_distance"] = to_numpy(std::move(dist));
  return d;
}

template <class T>
void bind_typed(nb::module_& m) {
  m.def("quat2euler", &quat2euler<T>, "q"_a.noconvert(), "conv"_a, "scalar_first"_a, "degrees"_a,
        "singular_threshold"_a, "near_threshold"_a, "angles"_a.noconvert(), "status"_a.noconvert(),
        "distance"_a.noconvert());
  m.def("euler2quat", &euler2quat<T>, "angles"_a.noconvert(), "conv"_a, "scalar_first"_a,
        "degrees"_a, "out"_a.noconvert());
  m.def("euler2euler", &euler2euler<T>, "angles"_a.noconvert(), "from_conv"_a, "to_conv"_a,
        "degrees"_a, "singular_threshold"_a, "near_threshold"_a, "out"_a.noconvert(),
        "status"_a.noconvert(), "distance"_a.noconvert());
  m.def("quat2matrix", &quat2matrix<T>, "q"_a.noconvert(), "scalar_first"_a, "out"_a.noconvert());
  m.def("matrix2quat", &matrix2quat<T>, "matrix"_a.noconvert(), "scalar_first"_a,
        "out"_a.noconvert());
  m.def("matrix2quat_normalized", &matrix2quat_normalized<T>, "matrix"_a.noconvert(),
        "scalar_first"_a, "out"_a.noconvert(), "status"_a.noconvert());
  m.def("validate_matrix", &validate_matrix<T>, "matrix"_a.noconvert(), "tol"_a,
        "status"_a.noconvert(), "orthogonality_error"_a.noconvert(), "determinant"_a.noconvert());
  m.def("normalize_quat", &normalize_quat<T>, "q"_a.noconvert(), "from_scalar_last"_a,
        "out"_a.noconvert());
  m.def("reorder_quat", &reorder_quat<T>, "q"_a.noconvert(), "to_scalar_last"_a,
        "out"_a.noconvert());
  m.def("from_matrix_scipy", &from_matrix_scipy<T>, "matrix"_a.noconvert(), "assume_valid"_a,
        "out"_a.noconvert());
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "quatregion's compiled kernels (use the quatregion package, not this module)";
  bind_typed<double>(m);
  bind_typed<float>(m);
  m.def("init_one_record", &init_one_record, "new_array3"_a, "new_array4"_a, "status_scalars"_a,
        "float64"_a, "euler_result"_a);
  m.def("quat2euler_record", &quat2euler_record, "q"_a, "conv"_a, "scalar_first"_a, "degrees"_a,
        "singular_threshold"_a, "near_threshold"_a, "full"_a);
  m.def("normalize_record", &normalize_record, "q"_a, "scalar_first"_a);
  m.def("pooled_empty", &pooled_empty, "shape"_a, "code"_a);
  m.def("set_pool_limit", [](std::size_t bytes) { output_pool().set_limit(bytes); }, "bytes"_a);
  m.def("pool_limit", [] { return output_pool().limit(); });
  m.def("pool_cached_bytes", [] { return output_pool().cached_bytes(); });
  m.def("release_pool", [] { return output_pool().release(); });
  m.def("parse_sequence", &parse_sequence, "seq"_a);
  m.def("sequence_string", &sequence_string, "conv"_a);
  m.def("sequence_axes_code", &sequence_axes_code, "conv"_a);
  m.def("classify", &classify, "v"_a.noconvert(), "tol"_a, "relative"_a, "region"_a.noconvert(),
        "status"_a.noconvert(), "signs"_a.noconvert());
  m.def("region_names", &region_names);
  m.def("paper_method", &paper_method, "x"_a.noconvert(), "kind"_a, "conv"_a, "preset"_a,
        "alpha"_a);
  m.def("identify", &identify, "reference"_a, "ref_kind"_a, "conv"_a, "numbers"_a, "tol"_a,
        "try_degrees"_a);
  m.def("simulate", &simulate, "maneuver"_a, "speed"_a, "dt"_a, "duration"_a.none(), "launch"_a,
        "initial_wxyz"_a, "integrator"_a, "gain"_a);
  m.def("simd_level", [] { return std::string(qr::batch::to_string(qr::batch::resolved_level())); });
  m.attr("version") = QUATREGION_VERSION_STRING;
  m.attr("default_singular_threshold_f64") = qr::default_singular_threshold<double>;
  m.attr("default_near_threshold_f64") = qr::default_near_threshold<double>;
  m.attr("default_singular_threshold_f32") = static_cast<double>(qr::default_singular_threshold<float>);
  m.attr("default_near_threshold_f32") = static_cast<double>(qr::default_near_threshold<float>);
}
