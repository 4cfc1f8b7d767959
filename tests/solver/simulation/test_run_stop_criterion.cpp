// [run].stop_when in a run (simulation/broken_bonds_settled.hpp, Simulation::finished, the run
// loop): the 1D copper spall of samples/spall-1d at a coarse spacing breaks its bonds at the spall
// plane within a microsecond and then no more; with the criterion the run ends, completed, a
// window after the last break and long before its end_time, and says so; a run restored from a
// state saved while the bonds were breaking ends at the same step with the same state; a run of
// the same case whose bonds never break (a slow flyer) runs to end_time and says why.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "shard/case/case_reader.hpp"
#include "shard/damage/pair_damage.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/run.hpp"

namespace shard {
namespace {

constexpr double kEndTime = 2.0e-5;  // s, the cap (end_time of the case)
constexpr double kWindow = 5.0e-7;   // s, stop_when.broken_bonds_settled of the case

/// The spall sample at 0.1 mm (60 particles) with the flyer at `speed` and the criterion: the
/// case tests/support/spall-stop-when.toml, which the CLI test shares.
std::string spall_case(double speed = 100.0) {
  std::ifstream in(std::filesystem::path(SHARD_DEFAULT_SOURCE_DIR) / "tests" / "support" /
                   "spall-stop-when.toml");
  std::ostringstream text;
  text << in.rdbuf();
  std::string toml = text.str();
  const std::string flyer = "\nvelocity = [100.0]";  // the line, not the comment
  const std::size_t at = toml.find(flyer);
  if (at == std::string::npos) throw std::runtime_error("spall-stop-when.toml has no " + flyer);
  std::ostringstream velocity;
  velocity << "\nvelocity = [" << speed << "]";
  return toml.replace(at, flyer.size(), velocity.str());
}

Simulation<1> make_simulation(const std::string& text) {
  return Simulation<1>(build_model<1>(read_case_string(text, "spall.toml")));
}

StateArchive state_of(const Simulation<1>& simulation) {
  StateArchive archive;
  simulation.save_state(archive);
  return archive;
}

long broken(const Simulation<1>& simulation) {
  return static_cast<long>(simulation.package<PairDamage<1>>().broken_bond_count());
}

TEST(RunStopCriterion, EndsAWindowAfterTheLastBrokenBondAndSaysSo) {
  Simulation<1> simulation = make_simulation(spall_case());
  // The time of the last step in which a bond broke, followed step by step.
  double last_break = 0.0;
  long count = broken(simulation);
  while (!simulation.finished()) {
    simulation.step();
    if (broken(simulation) != count) {
      count = broken(simulation);
      last_break = simulation.time();
    }
  }
  ASSERT_GT(count, 0) << "the spall broke no bond";
  EXPECT_LT(simulation.time(), 0.5 * kEndTime);
  // The first step end at least a window after the last break.
  EXPECT_GE(simulation.time() - last_break, kWindow);
  EXPECT_LT(simulation.time() - last_break - simulation.last_vote().dt, kWindow);
  ASSERT_TRUE(simulation.stop_criterion().has_value());
  EXPECT_TRUE(simulation.stop_criterion()->met());
  EXPECT_EQ(simulation.stop_criterion()->broken(), count);
  EXPECT_EQ(simulation.stop_criterion()->last_break_time(), last_break);

  // The run loop: completed (exit code 0), with the criterion's text as its reason.
  Simulation<1> again = make_simulation(spall_case());
  const RunOutcome outcome = run(again, std::span<Observer<1>* const>());
  EXPECT_EQ(outcome.status, RunStatus::completed);
  EXPECT_EQ(outcome.exit_code(), 0);
  EXPECT_EQ(outcome.status_text(), "completed");
  EXPECT_EQ(again.step_index(), simulation.step_index());
  EXPECT_EQ(outcome.reason.rfind("no new broken bonds for 5e-07 s at t = ", 0), 0u)
      << outcome.reason;
  EXPECT_NE(outcome.reason.find(std::to_string(count) + " bonds broken"), std::string::npos)
      << outcome.reason;
  EXPECT_NE(outcome.reason.find("criterion [run].stop_when"), std::string::npos);
}

TEST(RunStopCriterion, EndsAtTheSameStepAfterARestartFromTheBreaking) {
  Simulation<1> whole = make_simulation(spall_case());
  // Save the state at the first step end after the first break: the window's history matters.
  StateArchive saved;
  long saved_step = -1;
  while (!whole.finished()) {
    whole.step();
    if (saved_step < 0 && broken(whole) > 0) {
      saved = state_of(whole);
      saved_step = whole.step_index();
    }
  }
  ASSERT_GT(saved_step, 0);
  ASSERT_LT(saved_step, whole.step_index() - 10);
  Simulation<1> restarted = make_simulation(spall_case());
  restarted.restore_state(saved);
  EXPECT_FALSE(restarted.finished());
  while (!restarted.finished())
    restarted.step();
  EXPECT_EQ(restarted.step_index(), whole.step_index());
  EXPECT_EQ(restarted.time(), whole.time());
  EXPECT_EQ(restarted.end_reason(), whole.end_reason());
  EXPECT_TRUE(state_of(restarted) == state_of(whole));
  // A state saved after the end restores as ended.
  Simulation<1> ended = make_simulation(spall_case());
  ended.restore_state(state_of(whole));
  EXPECT_TRUE(ended.finished());
}

TEST(RunStopCriterion, ARunWhoseBondsNeverBreakRunsToEndTimeAndSaysWhy) {
  Simulation<1> simulation = make_simulation(spall_case(5.0));  // far below the spall strength
  const RunOutcome outcome = run(simulation, std::span<Observer<1>* const>());
  EXPECT_EQ(outcome.status, RunStatus::completed);
  EXPECT_EQ(broken(simulation), 0);
  EXPECT_DOUBLE_EQ(simulation.time(), kEndTime);
  EXPECT_EQ(outcome.reason,
            "end time reached; the criterion [run].stop_when was not met: no bond broke");
}

}  // namespace
}  // namespace shard
