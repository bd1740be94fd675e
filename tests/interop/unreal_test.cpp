// Tests for include/quatregion/interop/unreal.hpp. Unreal cannot run here: FRotator::Quaternion's
// published formula is the recipe; the tests check it against the independent statement that an
// FRotator in FRD is aerospace ZYX (yaw, pitch, roll), the documented senses (positive yaw turns
// right, positive pitch raises the nose, positive roll lowers the right wing) and the handedness
// change.
#include <array>
#include <cmath>
#include <quatregion/interop.hpp>
#include <random>
#include <vector>

#include "support/approx.hpp"
#include "support/catch.hpp"
#include "support/random.hpp"
#include "support/recipes.hpp"

using namespace quatregion;
using namespace quatregion::interop;
using namespace quatregion::test;

TEST_CASE("Unreal FRotator: Pitch, Yaw, Roll in degrees; in FRD it is aerospace ZYX", "[unreal]") {
  const vector3<double> forward(1, 0, 0), right(0, 1, 0), up(0, 0, 1);  // Unreal's axes
  // Yaw +90: forward -> right. Pitch +90: forward -> up. Roll +90: right -> down.
  CHECK((rotate(interop::unreal::rotator_to_quaternion(0.0, 90.0, 0.0), forward) - right).norm() <
        1e-15);
  CHECK((rotate(interop::unreal::rotator_to_quaternion(90.0, 0.0, 0.0), forward) - up).norm() <
        1e-15);
  CHECK((rotate(interop::unreal::rotator_to_quaternion(0.0, 0.0, 90.0), right) + up).norm() <
        1e-15);
  auto g = make_engine(94);
  std::uniform_real_distribution<double> u(-180, 180);
  for (int n = 0; n < 300; ++n) {
    const double p = u(g) / 2, y = u(g), r = u(g);
    const quaterniond qu = interop::unreal::rotator_to_quaternion(p, y, r);
    const quaterniond frd =
        to_quaternion(euler_angles<double>{deg_to_rad(y), deg_to_rad(p), deg_to_rad(r)},
                      interop::unreal::frd_convention);
    CHECK(same_rotation(interop::unreal::to_frd(qu), frd, 1e-15));
    // The handedness change is consistent for vectors, and its own inverse.
    const vector3<double> v(0.4, -0.2, 1.3);
    CHECK((interop::unreal::vector_to_frd(rotate(qu, v)) -
           rotate(interop::unreal::to_frd(qu), interop::unreal::vector_to_frd(v)))
              .norm() < 1e-14);
    CHECK(same_rotation(interop::unreal::from_frd(interop::unreal::to_frd(qu)), qu, 1e-15));
    const auto back = interop::unreal::rotator_from_frd(interop::unreal::to_frd(qu));
    // Yaw and roll are recovered to the quaternion's rounding divided by the distance to the
    // lock (pitch +-90), as the library's accuracy contract says: a pitch within 1e-3 degree
    // of the lock (|cos| ~ 2e-5) may move them by ~1e-11 rad.
    const double outer_tol = 1e-10 + 1e-13 / std::cos(deg_to_rad(p));
    INFO("pitch " << p << " yaw " << y << " roll " << r);
    CHECK(std::fabs(back.pitch - p) < 1e-10);
    CHECK(std::fabs(back.yaw - y) < outer_tol);
    CHECK(std::fabs(back.roll - r) < outer_tol);
  }
  // Windings are reduced exactly (fmod) before the half angle.
  CHECK(same_rotation(interop::unreal::rotator_to_quaternion(30.0, 720.0 + 45.0, -360.0),
                      interop::unreal::rotator_to_quaternion(30.0, 45.0, 0.0), 1e-15));
}
