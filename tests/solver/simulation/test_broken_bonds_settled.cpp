// The stop criterion on broken bonds (simulation/broken_bonds_settled.hpp) on synthetic
// histories of the broken-bond count, one record per step end: a breaking that settles, one that
// never starts, one that keeps going slowly, one that starts late; the fraction f; the bonds of
// initial cracks; the state through a save and restore.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>

#include "shard/simulation/broken_bonds_settled.hpp"

namespace shard {
namespace {

constexpr double kStep = 1e-7;  // s, the synthetic runs' step
/// s, the window: not a whole number of steps, so that no step end falls on a window's edge
/// (where rounding would decide).
constexpr double kWindow = 2.05e-6;

/// The time of the first step end (steps of kStep up to end) at which the criterion is met for
/// the broken-bond count broken(t), or none.
std::optional<double> end_of(BrokenBondsSettled criterion,
                             const std::function<std::int64_t(double)>& broken, double end) {
  for (long k = 1; k * kStep <= end * (1 + 1e-12); ++k) {
    const double t = static_cast<double>(k) * kStep;
    if (criterion.record(t, broken(t))) return t;
  }
  return std::nullopt;
}

/// A count that grows by 100 bonds a microsecond from 1 us to 4 us, then stays.
std::int64_t settling(double t) {
  return static_cast<std::int64_t>(std::round(100e6 * std::clamp(t - 1e-6, 0.0, 3e-6)));
}

TEST(BrokenBondsSettled, EndsAWindowAfterTheLastBreak) {
  const BrokenBondsSettled criterion({kWindow, 0.0}, 0);
  const auto end = end_of(criterion, settling, 2e-5);
  ASSERT_TRUE(end.has_value());
  // The last bond breaks in the step ending at 4 us; no bond breaks in (t - w, t] first at the
  // step end 6.1 us.
  EXPECT_NEAR(*end, 6.1e-6, 1e-12);
}

TEST(BrokenBondsSettled, ItsStateAtTheEndSaysWhy) {
  BrokenBondsSettled criterion({kWindow, 0.0}, 0);
  for (long k = 1; k <= 61; ++k)
    criterion.record(k * kStep, settling(k * kStep));
  ASSERT_TRUE(criterion.met());
  EXPECT_EQ(criterion.broken(), 300);
  EXPECT_EQ(criterion.new_in_window(), 0);
  EXPECT_NEAR(criterion.last_break_time(), 4e-6, 1e-12);
  EXPECT_EQ(
      criterion.describe(),
      "no new broken bonds for 2.05e-06 s at t = 6.1e-06 s (300 bonds broken, the last at t = "
      "4e-06 s; criterion [run].stop_when)");
}

TEST(BrokenBondsSettled, ARunThatNeverBreaksIsNotEnded) {
  BrokenBondsSettled criterion({kWindow, 0.0}, 0);
  EXPECT_FALSE(end_of(
      criterion, [](double) { return std::int64_t{0}; }, 2e-5));
  for (long k = 1; k <= 200; ++k)
    criterion.record(k * kStep, 0);
  EXPECT_FALSE(criterion.met());
  EXPECT_EQ(criterion.describe(), "the criterion [run].stop_when was not met: no bond broke");
}

TEST(BrokenBondsSettled, TheBondsOfInitialCracksAreNotBreaking) {
  // 50 bonds broken from the start (initial cracks), none in the run: not met.
  EXPECT_FALSE(end_of(
      BrokenBondsSettled({kWindow, 0.0}, 50), [](double) { return std::int64_t{50}; }, 2e-5));
  // The same with the settling history on top: as without the cracks.
  const auto end = end_of(
      BrokenBondsSettled({kWindow, 0.0}, 50), [](double t) { return 50 + settling(t); }, 2e-5);
  ASSERT_TRUE(end.has_value());
  EXPECT_NEAR(*end, 6.1e-6, 1e-12);
}

/// A count that grows by one bond every 1.5 us from 1 us on (1000 bonds broken by then).
std::int64_t trickling(double t) {
  if (t < 1e-6) return 0;
  return 1000 + static_cast<std::int64_t>(std::floor((t - 1e-6) / 1.5e-6 + 1e-9));
}

TEST(BrokenBondsSettled, KeepsGoingWhileBondsBreakAndSaysSo) {
  BrokenBondsSettled criterion({kWindow, 0.0}, 0);
  // One bond within every window of 2.05 us: never met with f = 0.
  EXPECT_FALSE(end_of(criterion, trickling, 3e-5));
  for (long k = 1; k <= 300; ++k)
    criterion.record(k * kStep, trickling(k * kStep));
  EXPECT_FALSE(criterion.met());
  EXPECT_GE(criterion.new_in_window(), 1);
  EXPECT_LE(criterion.new_in_window(), 2);
  EXPECT_NE(criterion.describe().find("was not met: "), std::string::npos) << criterion.describe();
  EXPECT_NE(criterion.describe().find("broken bonds broke in the last 2.05e-06 s"),
            std::string::npos)
      << criterion.describe();
}

TEST(BrokenBondsSettled, AFractionLetsATrickleEndTheRun) {
  // f = 0.01: a new bond or two in 2.05 us out of more than 1000 are fewer than 1 %; the first
  // window that starts after the burst of 1000 at 1 us ends it, at the step end 3.1 us.
  const auto end = end_of(BrokenBondsSettled({kWindow, 0.01}, 0), trickling, 3e-5);
  ASSERT_TRUE(end.has_value());
  EXPECT_NEAR(*end, 3.1e-6, 1e-12);
  // f too small for the trickle: not met.
  EXPECT_FALSE(end_of(BrokenBondsSettled({kWindow, 1e-4}, 0), trickling, 3e-5));
}

TEST(BrokenBondsSettled, ALateBreakingEndsAWindowAfterIt) {
  // Nothing for 10 us, then one burst at 10 us: the long quiet start does not end the run.
  const auto late = [](double t) { return std::int64_t{t >= 1e-5 - 1e-12 ? 40 : 0}; };
  const auto end = end_of(BrokenBondsSettled({kWindow, 0.0}, 0), late, 2e-5);
  ASSERT_TRUE(end.has_value());
  EXPECT_NEAR(*end, 1.21e-5, 1e-12);
}

TEST(BrokenBondsSettled, OnceMetItStaysMet) {
  BrokenBondsSettled criterion({1e-6, 0.0}, 0);
  criterion.record(1e-6, 5);
  EXPECT_FALSE(criterion.record(1.5e-6, 5));
  EXPECT_TRUE(criterion.record(2.5e-6, 5));
  EXPECT_TRUE(criterion.record(3e-6, 9));
}

TEST(BrokenBondsSettled, ARestoredStateEndsWhereTheWholeHistoryDoes) {
  BrokenBondsSettled whole({kWindow, 0.01}, 3);
  BrokenBondsSettled first({kWindow, 0.01}, 3);
  const auto broken = [](double t) { return 3 + trickling(t) / 2 + settling(t); };
  long k = 1;
  for (; k <= 25; ++k) {
    whole.record(k * kStep, broken(k * kStep));
    first.record(k * kStep, broken(k * kStep));
  }
  StateArchive archive;
  first.save_state(archive, "stop_when/");
  BrokenBondsSettled restored({kWindow, 0.01}, 0);  // the initial count comes from the state
  restored.restore_state(archive, "stop_when/");
  for (; k <= 300 && !whole.met(); ++k) {
    const bool met = whole.record(k * kStep, broken(k * kStep));
    EXPECT_EQ(restored.record(k * kStep, broken(k * kStep)), met) << "step " << k;
  }
  EXPECT_TRUE(whole.met());
  EXPECT_EQ(restored.describe(), whole.describe());
  StateArchive empty;
  EXPECT_THROW(restored.restore_state(empty, "stop_when/"), StateArchiveError);
}

}  // namespace
}  // namespace shard
