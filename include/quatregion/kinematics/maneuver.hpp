/// @file kinematics/maneuver.hpp
/// Maneuver commands (Perumal 2011, Sec. 8: rotations about body or inertial axes over a time
/// interval) and the piecewise-constant rate schedule they define, a rate_model. Reading them
/// from text is io/maneuver_text.hpp.
/// IWYU pragma: private, include <quatregion/kinematics.hpp>
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numbers>
#include <quatregion/concepts.hpp>
#include <quatregion/constants.hpp>
#include <quatregion/euler_sequence.hpp>
#include <quatregion/kinematics/rates.hpp>
#include <quatregion/quaternion.hpp>
#include <quatregion/types.hpp>
#include <string_view>
#include <utility>
#include <vector>

namespace quatregion {

namespace detail::compensated {

/// An unevaluated sum hi + lo (|lo| <= ulp(hi) / 2 after add()): the error-free sums and
/// products that command_schedule and body_roll_sum carry their cancelling parts in.
template <real_scalar T>
struct pair {
  T hi{0};
  T lo{0};
};
/// s + err == a + b exactly (Knuth's two-sum; err is the rounding error of a + b).
template <real_scalar T>
[[nodiscard]] pair<T> two_sum(T a, T b) noexcept {
  const T s = a + b;
  const T bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}
/// p + err == a * b exactly (fma).
template <real_scalar T>
[[nodiscard]] pair<T> two_prod(T a, T b) noexcept {
  const T p = a * b;
  return {p, std::fma(a, b, -p)};
}
template <real_scalar T>
[[nodiscard]] pair<T> negate(const pair<T>& a) noexcept {
  return {-a.hi, -a.lo};
}
template <real_scalar T>
[[nodiscard]] pair<T> add(const pair<T>& a, const pair<T>& b) noexcept {
  const pair<T> s = two_sum(a.hi, b.hi);
  return two_sum(s.hi, s.lo + (a.lo + b.lo));
}

}  // namespace detail::compensated

// --- commands -----------------------------------------------------------------------------------

/// The frame a rotation command is about: the moving body axes or the fixed inertial axes.
enum class command_frame : std::uint8_t { body, inertial };

/// "body" or "inertial".
[[nodiscard]] constexpr std::string_view to_string(command_frame f) noexcept {
  return f == command_frame::body ? "body" : "inertial";
}

/// One maneuver command: turn by `angle` (radians; maneuver files give degrees) about `axis`
/// of `frame`, spread at a constant rate over [t_start, t_end] (seconds); t_start == t_end is
/// an instantaneous increment. The paper's four commands are body x and inertial X, Y, Z.
template <real_scalar T>
struct maneuver_command {
  T t_start{0};
  T t_end{0};
  command_frame frame{command_frame::body};
  quatregion::axis axis{quatregion::axis::x};
  T angle{0};

  [[nodiscard]] constexpr bool instantaneous() const noexcept { return t_end == t_start; }
  /// From a file-style record with the angle in degrees.
  [[nodiscard]] static constexpr maneuver_command from_degrees(T t0, T t1, command_frame f,
                                                               quatregion::axis a,
                                                               T angle_deg) noexcept {
    return {t0, t1, f, a, deg_to_rad(angle_deg)};
  }
};

// --- the rate schedule
// ----------------------------------------------------------------------------

/// Piecewise-constant rates and instantaneous increments built from commands. A rate_model:
/// `schedule(t, q)` returns the rates acting on the segment that contains t.
template <real_scalar T>
class command_schedule {
 public:
  command_schedule() = default;

  /// @pre every command has finite times with 0 <= t_start <= t_end and a finite angle
  /// (see `valid`).
  explicit command_schedule(const std::vector<maneuver_command<T>>& cmds) {
    for (const auto& c : cmds) {
      breakpoints_.push_back(c.t_start);
      breakpoints_.push_back(c.t_end);
    }
    std::sort(breakpoints_.begin(), breakpoints_.end());
    std::vector<T> merged;
    for (T b : breakpoints_) {
      if (merged.empty() || b - merged.back() > time_tolerance(b)) {
        merged.push_back(b);
      }
    }
    breakpoints_ = std::move(merged);
    const std::size_t nb = breakpoints_.size();
    rates_.assign(nb, angular_rates<T>{});
    impulses_.assign(nb, {});
    // O(n log n): each spread command adds its rate where it starts and takes it back where it
    // ends (a difference array over the breakpoints), then one sweep sums them. The running sums
    // are compensated (Neumaier), and so are the deltas of commands that share a breakpoint
    // (their rounding errors go into `low`), and a component with no command active is exactly
    // 0, so the rates are those of summing the active commands directly, without residues in
    // between.
    struct delta {
      T rate[2][3]{};
      T low[2][3]{};
      int count[2][3]{};
    };
    const auto neumaier = [](T& sum, T& comp, T x) noexcept {
      const detail::compensated::pair<T> s = detail::compensated::two_sum(sum, x);
      sum = s.hi;
      comp += s.lo;
    };
    std::vector<delta> d(nb + 1);
    for (const auto& c : cmds) {
      const std::size_t i0 = index_of(c.t_start);
      const std::size_t i1 = index_of(c.t_end);
      if (i0 == i1) {  // instantaneous (or shorter than the time tolerance)
        impulses_[i0].push_back(c);
        continue;
      }
      const T rate = c.angle / (c.t_end - c.t_start);
      const int f = c.frame == command_frame::body ? 0 : 1;
      const int a = static_cast<int>(c.axis);
      if (a < 0 || a > 2) {
        continue;  // not a valid axis (valid() refuses it)
      }
      neumaier(d[i0].rate[f][a], d[i0].low[f][a], rate);
      neumaier(d[i1].rate[f][a], d[i1].low[f][a], -rate);
      ++d[i0].count[f][a];
      --d[i1].count[f][a];
    }
    T sum[2][3]{};
    T comp[2][3]{};
    int active[2][3]{};
    for (std::size_t i = 0; i < nb; ++i) {
      for (int f = 0; f < 2; ++f) {
        for (int a = 0; a < 3; ++a) {
          active[f][a] += d[i].count[f][a];
          if (active[f][a] == 0) {
            sum[f][a] = T(0);
            comp[f][a] = T(0);
            continue;
          }
          neumaier(sum[f][a], comp[f][a], d[i].rate[f][a]);
          comp[f][a] += d[i].low[f][a];
        }
      }
      for (int a = 0; a < 3; ++a) {
        rates_[i].body.value[a] = active[0][a] == 0 ? T(0) : sum[0][a] + comp[0][a];
        rates_[i].inertial.value[a] = active[1][a] == 0 ? T(0) : sum[1][a] + comp[1][a];
      }
    }
  }

  /// True if the commands can be scheduled: finite, 0 <= t_start <= t_end, and `frame` and
  /// `axis` hold one of their enumerators (an out-of-range axis would index past a 3-vector).
  [[nodiscard]] static bool valid(const std::vector<maneuver_command<T>>& cmds) noexcept {
    return std::all_of(cmds.begin(), cmds.end(), [](const maneuver_command<T>& c) {
      return std::isfinite(c.t_start) && std::isfinite(c.t_end) && std::isfinite(c.angle) &&
             c.t_start >= T(0) && c.t_end >= c.t_start && static_cast<unsigned>(c.axis) <= 2U &&
             (c.frame == command_frame::body || c.frame == command_frame::inertial);
    });
  }

  /// Two times closer than this count as equal (a few ulps of t).
  [[nodiscard]] static T time_tolerance(T t) noexcept {
    return T(16) * std::numeric_limits<T>::epsilon() * std::fmax(T(1), std::fabs(t));
  }

  /// Sorted, merged command boundaries.
  [[nodiscard]] const std::vector<T>& breakpoints() const noexcept { return breakpoints_; }
  /// Rates on [breakpoints()[i], breakpoints()[i + 1]) (zero after the last).
  [[nodiscard]] const angular_rates<T>& rates_after(std::size_t i) const noexcept {
    return rates_[i];
  }
  /// Instantaneous increments at breakpoints()[i], in input order.
  [[nodiscard]] const std::vector<maneuver_command<T>>& impulses_at(std::size_t i) const noexcept {
    return impulses_[i];
  }

  /// The rates acting at time t (right-continuous; zero before the first command).
  [[nodiscard]] angular_rates<T> operator()(T t, const quaternion<T>& /*q*/) const noexcept {
    const auto it =
        std::upper_bound(breakpoints_.begin(), breakpoints_.end(), t + time_tolerance(t));
    if (it == breakpoints_.begin()) {
      return {};
    }
    return rates_[static_cast<std::size_t>(it - breakpoints_.begin()) - 1];
  }

  /// Applies one increment: body q <- q Q_axis(angle); inertial q <- Q_axis(angle) q.
  [[nodiscard]] static quaternion<T> apply(const quaternion<T>& q,
                                           const maneuver_command<T>& c) noexcept {
    const quaternion<T> r = elementary_quaternion(static_cast<int>(c.axis), c.angle);
    return c.frame == command_frame::body ? q * r : r * q;
  }

 private:
  [[nodiscard]] std::size_t index_of(T t) const noexcept {
    // The merged breakpoint within tolerance of t (t is one of the inputs, so it exists).
    const auto it =
        std::lower_bound(breakpoints_.begin(), breakpoints_.end(), t - time_tolerance(t));
    return static_cast<std::size_t>(it - breakpoints_.begin());
  }

  std::vector<T> breakpoints_;
  std::vector<angular_rates<T>> rates_;
  std::vector<std::vector<maneuver_command<T>>> impulses_;
};

// --- the paper's pass-through roll
// -----------------------------------------------------------------

/// The paper's alpha along a flight (Perumal 2011, Sec. 7: Arrangement 1 passes the roll
/// through, "alpha = alpha"): the running sum of the body-x commands up to time t, a spread
/// command contributing in proportion to its elapsed time (angle * (t - t_start) /
/// (t_end - t_start)), an instantaneous one fully from its time on; wrapped to (-pi, pi].
/// `at(t)` costs O(log n): prefix sums over the commands sorted by start and by end. The
/// running commands' share is t * sum(rate) - sum(rate * t_start) over prefix differences, in
/// which a short command's large rate cancels: the sums, the products and that difference are
/// carried as unevaluated pairs hi + lo (error-free two-sum and fma two-product), so the result
/// is within a few ulp of the direct per-command formula instead of ~eps * rate * t off.
template <real_scalar T>
class body_roll_sum {
 public:
  body_roll_sum() = default;

  /// @pre the commands are valid (command_schedule::valid).
  explicit body_roll_sum(const std::vector<maneuver_command<T>>& cmds) {
    for (const auto& c : cmds) {
      if (c.frame != command_frame::body || c.axis != quatregion::axis::x) {
        continue;
      }
      const T tol = command_schedule<T>::time_tolerance(c.t_start);
      if (c.instantaneous() || c.t_end - c.t_start <= tol) {
        steps_.push_back({c.t_start, c.angle});
      } else {
        const T rate = c.angle / (c.t_end - c.t_start);
        const pair rate_t0 = detail::compensated::two_prod(rate, c.t_start);
        starts_.push_back({c.t_start, rate, rate_t0});
        ends_.push_back({c.t_end, rate, rate_t0, c.angle});
      }
    }
    auto by_time = [](const auto& a, const auto& b) { return a.t < b.t; };
    std::sort(steps_.begin(), steps_.end(), by_time);
    std::sort(starts_.begin(), starts_.end(), by_time);
    std::sort(ends_.begin(), ends_.end(), by_time);
    prefix(
        steps_, [](auto& e) -> auto& { return e.sum_angle; },
        [](const auto& e) { return e.angle; });
    prefix_pairs(starts_);
    prefix_pairs(ends_);
    prefix(
        ends_, [](auto& e) -> auto& { return e.sum_angle; }, [](const auto& e) { return e.angle; });
  }

  /// The unwrapped sum at time t (radians).
  [[nodiscard]] T unwrapped(T t) const noexcept {
    const T tol = command_schedule<T>::time_tolerance(t);
    T sum = T(0);
    // Instantaneous commands at or before t (within the time tolerance).
    const std::size_t ns = count_le(steps_, t + tol);
    if (ns > 0) {
      sum += steps_[ns - 1].sum_angle;
    }
    // Spread commands: the finished ones (t_end <= t) fully, the running ones (t_start < t <
    // t_end) in proportion: sum of rate * (t - t_start) = t * sum(rate) - sum(rate * t_start).
    const std::size_t n_started = count_le(starts_, t);
    const std::size_t n_ended = count_le(ends_, t);
    if (n_ended > 0) {
      sum += ends_[n_ended - 1].sum_angle;
    }
    if (n_started > n_ended) {
      const pair zero{};
      const pair& s_rate = n_started > 0 ? starts_[n_started - 1].sum_rate : zero;
      const pair& s_rate_t0 = n_started > 0 ? starts_[n_started - 1].sum_rate_t0 : zero;
      const pair& e_rate = n_ended > 0 ? ends_[n_ended - 1].sum_rate : zero;
      const pair& e_rate_t0 = n_ended > 0 ? ends_[n_ended - 1].sum_rate_t0 : zero;
      const pair rate = add(s_rate, negate(e_rate));
      const pair rate_t0 = add(s_rate_t0, negate(e_rate_t0));
      // t * rate as a pair: the exact product of the high part plus t times the low part.
      pair t_rate = detail::compensated::two_prod(t, rate.hi);
      t_rate.lo += t * rate.lo;
      const pair running = add(t_rate, negate(rate_t0));
      sum += running.hi + running.lo;
    }
    return sum;
  }

  /// The sum at time t, wrapped to (-pi, pi].
  [[nodiscard]] T at(T t) const noexcept {
    const T w = std::remainder(unwrapped(t), T(2) * std::numbers::pi_v<T>);
    return w <= -std::numbers::pi_v<T> ? w + T(2) * std::numbers::pi_v<T> : w;
  }

 private:
  struct step_entry {
    T t;
    T angle;
    T sum_angle{0};
  };
  // add() and negate() of pairs are found by argument-dependent lookup (detail::compensated).
  using pair = detail::compensated::pair<T>;

  struct start_entry {
    T t;
    T rate;
    pair rate_t0;
    pair sum_rate{};
    pair sum_rate_t0{};
  };
  struct end_entry {
    T t;
    T rate;
    pair rate_t0;
    T angle;
    pair sum_rate{};
    pair sum_rate_t0{};
    T sum_angle{0};
  };

  template <class V>
  static void prefix_pairs(V& v) noexcept {
    pair rate{};
    pair rate_t0{};
    for (auto& e : v) {
      rate = add(rate, pair{e.rate, T(0)});
      rate_t0 = add(rate_t0, e.rate_t0);
      e.sum_rate = rate;
      e.sum_rate_t0 = rate_t0;
    }
  }

  template <class V, class Dst, class Src>
  static void prefix(V& v, Dst dst, Src src) noexcept {
    T acc = T(0);
    for (auto& e : v) {
      acc += src(e);
      dst(e) = acc;
    }
  }
  template <class V>
  [[nodiscard]] static std::size_t count_le(const V& v, T t) noexcept {
    return static_cast<std::size_t>(
        std::upper_bound(v.begin(), v.end(), t, [](T x, const auto& e) { return x < e.t; }) -
        v.begin());
  }

  std::vector<step_entry> steps_;
  std::vector<start_entry> starts_;
  std::vector<end_entry> ends_;
};

}  // namespace quatregion
