// The tally of what set the time step (monitoring/time_step_tally.hpp): counts per criterion and
// the summary line of `shard run`, each criterion by its share, the largest first.

#include "shard/monitoring/time_step_tally.hpp"

#include <gtest/gtest.h>

namespace shard {
namespace {

TEST(TimeStepTally, SummaryGivesEachLimitsShareLargestFirst) {
  TimeStepTally tally;
  EXPECT_EQ(tally.summary(), "none");
  for (int k = 0; k < 6; ++k)
    tally.count(TimeStepLimit::hourglass);
  for (int k = 0; k < 3; ++k)
    tally.count(TimeStepLimit::courant);
  tally.count(TimeStepLimit::end_time);
  EXPECT_EQ(tally.total(), 10);
  EXPECT_EQ(tally.steps(TimeStepLimit::hourglass), 6);
  EXPECT_EQ(tally.steps(TimeStepLimit::contact), 0);
  EXPECT_EQ(tally.summary(), "hourglass 6 (60 %), courant 3 (30 %), end-time 1 (10 %)");
}

TEST(TimeStepTally, TiesKeepTheOrderOfTheCriteria) {
  TimeStepTally tally;
  tally.count(TimeStepLimit::contact);
  tally.count(TimeStepLimit::force);
  tally.count(TimeStepLimit::courant);
  EXPECT_EQ(tally.summary(), "courant 1 (33.3 %), force 1 (33.3 %), contact 1 (33.3 %)");
}

TEST(TimeStepTally, APackagesOwnLimitCountsUnderItsName) {
  // TimeStepLimit is open: a package votes with a name of its own, which the tally counts after
  // the vote's own criteria in ties.
  const TimeStepLimit element_size{"element-size"};
  TimeStepTally tally;
  tally.count(element_size);
  tally.count(element_size);
  tally.count(TimeStepLimit::growth);
  tally.count(TimeStepLimit::growth);
  EXPECT_EQ(tally.steps(element_size), 2);
  EXPECT_EQ(tally.steps(TimeStepLimit{"element-size"}), 2);
  EXPECT_EQ(tally.summary(), "growth 2 (50 %), element-size 2 (50 %)");
}

}  // namespace
}  // namespace shard
