// The pinch's corrective submovement (models/users/pinch.h, corrected_error_m): the reach's
// endpoint error left after a second movement of the error's length is the error scaled by its
// length over the primary movement's (Meyer et al. 1988: endpoint SD ∝ distance / duration).
#include <gtest/gtest.h>

#include "models/users/pinch.h"

namespace tactus::users {
namespace {

TEST(PinchCorrection, TheErrorLeftIsTheErrorScaledByItsLengthOverTheApproach) {
  // 5 mm off (3, 0, 4) after a 50 mm approach: 10 % of it is left, 0.5 mm along the same line.
  const Eigen::Vector3d e(0.003, 0, 0.004);
  const Eigen::Vector3d left = corrected_error_m(e, 0.05);
  EXPECT_NEAR(left.x(), 0.0003, 1e-15);
  EXPECT_NEAR(left.y(), 0, 1e-15);
  EXPECT_NEAR(left.z(), 0.0004, 1e-15);
  // Twice the error leaves four times as much: the correction's own spread grows with its
  // length.
  EXPECT_NEAR(corrected_error_m(2 * e, 0.05).norm(), 4 * left.norm(), 1e-15);
}

TEST(PinchCorrection, NoErrorNeedsNoCorrectionAndAnErrorAsLongAsTheApproachStays) {
  EXPECT_EQ(corrected_error_m(Eigen::Vector3d::Zero(), 0.05), Eigen::Vector3d::Zero());
  const Eigen::Vector3d far(0, 0.06, 0);
  EXPECT_EQ(corrected_error_m(far, 0.05), far);
  EXPECT_EQ(corrected_error_m(Eigen::Vector3d(0.05, 0, 0), 0.05), Eigen::Vector3d(0.05, 0, 0));
}

}  // namespace
}  // namespace tactus::users
