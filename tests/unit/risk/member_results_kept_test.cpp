// The roll-risk member's results kept through its speed-up (issue 21: same seed, same maximum
// roll within 0.1 deg on 20 cases). The reference maxima were printed by the member as it was
// before the speed-up (commit 7835deb: one std::exp per component and station, the Smith
// table's 1 + ikYs part per component, complex arithmetic), on the same database and seeds.
// The speed-up changes only the rounding (glibc's vector exp, sin and cos within 4 ulp, sums in
// another order), which parametric roll over 600 s may amplify; 0.1 deg bounds that.
// Cases: ten members of the narrow-band head sea of c11_parametric_risk_test.cpp at 5.6 kn
// (long-crested: the Smith integrals are real), and ten of a short-crested sea 30 deg off the
// bow at 8 kn (cos-2s spreading, 20 deg: the transverse wave numbers are not zero).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "c11_assessed_ship.h"
#include "sas/risk/roll_ensemble.h"

namespace sas::risk {
namespace {

EnsembleSettings ten_members() {
  EnsembleSettings s;
  s.horizon = 600.0;
  s.time_step = 1.0;
  s.members = 10;
  return s;
}

std::vector<double> max_roll_deg(const AssessedCondition& condition) {
  const RollRisk risk = run_ensemble(testing::c11_lc1_assessed_ship(), condition, ten_members());
  std::vector<double> out;
  for (const MemberResult& m : risk.members) out.push_back(rad_to_deg(m.max_roll));
  return out;
}

// The largest change of a member's maximum roll [deg], each member printed.
double largest_change_deg(const std::vector<double>& now, const std::array<double, 10>& before) {
  double largest = 0.0;
  for (std::size_t i = 0; i < std::min(now.size(), before.size()); ++i) {
    std::printf("member %zu: %.6f deg (before %.6f)\n", i, now[i], before[i]);
    largest = std::max(largest, std::abs(now[i] - before[i]));
  }
  return largest;
}

TEST(MemberResultsKept, NarrowBandHeadSea) {
  MeasuredSea sea;
  sea.hs = 8.0;
  sea.tp = 13.0;
  sea.gamma = 7.0;
  const std::vector<double> now = max_roll_deg({sea, {0.0, kn_to_m_s(5.6)}});
  ASSERT_EQ(now.size(), 10U);
  EXPECT_LE(largest_change_deg(now, {13.052753, 8.479866, 3.046720, 14.624102, 6.212633, 2.473545,
                                     13.335115, 5.941016, 13.447610, 11.067274}),
            0.1);
}

TEST(MemberResultsKept, ShortCrestedSeaOffTheBow) {
  MeasuredSea sea;
  sea.hs = 7.0;
  sea.tp = 12.0;
  sea.direction_from = deg_to_rad(30.0);
  sea.spreading_sigma = deg_to_rad(20.0);
  const std::vector<double> now = max_roll_deg({sea, {0.0, kn_to_m_s(8.0)}});
  ASSERT_EQ(now.size(), 10U);
  EXPECT_LE(largest_change_deg(now, {7.249209, 16.452531, 18.130673, 8.729603, 5.006854, 19.140776,
                                     20.325688, 8.940796, 8.005698, 7.727632}),
            0.1);
}

}  // namespace
}  // namespace sas::risk
