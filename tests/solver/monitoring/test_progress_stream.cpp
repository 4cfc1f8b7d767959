// The JSON Lines progress stream (monitoring/progress_stream.hpp, docs/progress-stream.md) of a
// real run of a tiny gas block: every line parses back, the events come in the documented order
// (start, steps, outputs after their flush, checkpoints, finish), and each step event carries the
// simulation's own step, time, time step and diagnostics.

#include "shard/monitoring/progress_stream.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../io/result_test_support.hpp"
#include "shard/io/result_file.hpp"
#include "shard/simulation/run.hpp"

namespace shard {
namespace {

using nlohmann::json;
using testing::ScratchDirectory;
using testing::tiny_gas_model;

/// Every line of `text`, parsed; a line that is not one JSON object fails the test.
std::vector<json> parse_lines(const std::string& text) {
  std::vector<json> events;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    json event = json::parse(line, nullptr, /*allow_exceptions=*/false);
    EXPECT_TRUE(event.is_object()) << "not a JSON object: " << line;
    events.push_back(std::move(event));
  }
  EXPECT_EQ(text.empty() ? '\n' : text.back(), '\n') << "the last line is not complete";
  return events;
}

/// What the simulation was after each step the observers saw (and at the start).
struct StepRecord {
  long step;
  double t;
  double dt;
  Diagnostics diagnostics;
};
template <int Dim>
class StepProbe final : public Observer<Dim> {
 public:
  void on_start(const Simulation<Dim>& s) override { record(s); }
  void on_step(const Simulation<Dim>& s) override { record(s); }
  std::vector<StepRecord> records;

 private:
  void record(const Simulation<Dim>& s) {
    records.push_back(
        {s.step_index(), s.time(), s.step_index() > 0 ? s.last_vote().dt : 0.0, s.diagnostics()});
  }
};

std::vector<json> of_event(const std::vector<json>& events, const std::string& name) {
  std::vector<json> found;
  for (const json& event : events)
    if (event.at("event") == name) found.push_back(event);
  return found;
}

// A completed 2D run with a step event at every step (interval 0), three output steps and
// checkpoints.
TEST(ProgressStream, ACompletedRunInTheDocumentedOrder) {
  ScratchDirectory dir;
  const double end_time = 0.4;
  Simulation<2> simulation(tiny_gas_model<2>(4, end_time));
  ResultWriter<2> writer(dir.path(), "tiny", end_time / 4, "tiny gas block", "");
  CheckpointWriter<2> checkpoints(dir.path() / "tiny.checkpoint.h5", "", end_time / 2, false,
                                  writer, StateArchive{});
  StepProbe<2> probe;
  std::ostringstream out;
  ProgressStream<2> stream(out, 0.0,
                           {"cases/tiny.toml", writer.h5_path(), {}, simulation.diagnostics()},
                           &writer, &checkpoints);
  stream.warn("a warning before the start");
  std::vector<Observer<2>*> observers{&writer, &checkpoints, &probe, &stream};
  const RunOutcome outcome = run(simulation, std::span<Observer<2>* const>(observers));
  ASSERT_TRUE(outcome.completed());
  EXPECT_TRUE(stream.finished());

  const std::vector<json> events = parse_lines(out.str());
  ASSERT_GE(events.size(), 4u);
  const json& start = events.front();
  EXPECT_EQ(start.at("event"), "start");
  EXPECT_EQ(start.at("version"), 1);
  EXPECT_EQ(start.at("case"), "cases/tiny.toml");
  EXPECT_EQ(start.at("title"), "tiny gas block");
  EXPECT_EQ(start.at("dimension"), 2);
  EXPECT_EQ(start.at("formulation"), "standard");
  EXPECT_EQ(start.at("particles"), 16);
  ASSERT_EQ(start.at("bodies").size(), 1u);
  EXPECT_EQ(start.at("bodies")[0].at("name"), "block");
  EXPECT_EQ(start.at("bodies")[0].at("particles"), 16);
  EXPECT_EQ(start.at("bodies")[0].at("material"), "gas");
  EXPECT_EQ(start.at("end_time").get<double>(), end_time);
  EXPECT_EQ(start.at("result"), writer.h5_path().string());
  EXPECT_TRUE(start.at("restart_of").is_null());
  EXPECT_EQ(start.at("step"), 0);
  EXPECT_EQ(start.at("units").at("energy"), "J/m");  // 2D: per metre of thickness
  EXPECT_EQ(start.at("units").at("force"), "N/m");
  EXPECT_EQ(events[1].at("event"), "warning");
  EXPECT_EQ(events[1].at("message"), "a warning before the start");

  const json& finish = events.back();
  EXPECT_EQ(finish.at("event"), "finish");
  EXPECT_EQ(finish.at("status"), "completed");
  EXPECT_EQ(finish.at("exit_code"), 0);
  EXPECT_EQ(finish.at("steps"), simulation.step_index());
  EXPECT_EQ(finish.at("t").get<double>(), simulation.time());
  EXPECT_EQ(finish.at("output_steps"), writer.steps_written());
  EXPECT_EQ(finish.at("result"), writer.h5_path().string());
  EXPECT_GE(finish.at("wall").get<double>(), 0.0);
  EXPECT_EQ(of_event(events, "start").size(), 1u);
  EXPECT_EQ(of_event(events, "finish").size(), 1u);

  // One step event per step the observers saw, with the simulation's values.
  const std::vector<json> steps = of_event(events, "step");
  ASSERT_EQ(steps.size(), probe.records.size());
  const Diagnostics& initial = probe.records.front().diagnostics;
  const double scale = initial.kinetic_energy + std::abs(initial.internal_energy) +
                       std::abs(initial.potential_energy);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const json& step = steps[k];
    const StepRecord& record = probe.records[k];
    EXPECT_EQ(step.at("step"), record.step);
    EXPECT_EQ(step.at("t").get<double>(), record.t);
    EXPECT_EQ(step.at("dt").get<double>(), record.dt);
    EXPECT_DOUBLE_EQ(step.at("fraction").get<double>(), record.t / end_time);
    const json& energy = step.at("energy");
    EXPECT_EQ(energy.at("kinetic").get<double>(), record.diagnostics.kinetic_energy);
    EXPECT_EQ(energy.at("internal").get<double>(), record.diagnostics.internal_energy);
    EXPECT_EQ(energy.at("total").get<double>(), record.diagnostics.total_energy());
    EXPECT_EQ(energy.at("contact").get<double>(), 0.0);        // no contact in the model
    EXPECT_EQ(energy.at("boundary_work").get<double>(), 0.0);  // no wall either
    EXPECT_DOUBLE_EQ(energy.at("relative_error").get<double>(),
                     (record.diagnostics.total_energy() - initial.total_energy()) / scale);
    ASSERT_EQ(step.at("momentum").size(), 2u);
    EXPECT_EQ(step.at("momentum")[0].get<double>(), record.diagnostics.momentum[0]);
    EXPECT_EQ(step.at("momentum")[1].get<double>(), record.diagnostics.momentum[1]);
    EXPECT_TRUE(step.at("contact_force").is_null());  // no contact, no wall
    EXPECT_TRUE(step.at("limiter").is_string());
    if (k == 0) EXPECT_TRUE(step.at("eta").is_null());
  }
  EXPECT_GT(probe.records.back().step, 10);
  EXPECT_EQ(steps.back().at("eta").get<double>(), 0.0);

  // Outputs: each one numbered in turn, after the step event of the step that wrote it, and
  // already in the file (the writer wrote and flushed it before the event).
  const std::vector<json> outputs = of_event(events, "output");
  ASSERT_EQ(outputs.size(), writer.steps_written());
  ASSERT_GE(outputs.size(), 3u);
  long last_step_event = -1;
  std::size_t output_index = 0;
  for (const json& event : events) {
    if (event.at("event") == "step") last_step_event = event.at("step").get<long>();
    if (event.at("event") != "output") continue;
    EXPECT_EQ(event.at("output_step"), output_index++);
    EXPECT_EQ(event.at("step").get<long>(), last_step_event);
    EXPECT_EQ(event.at("result"), writer.h5_path().string());
  }
  EXPECT_EQ(outputs.back().at("step"), simulation.step_index());

  const std::vector<json> written = of_event(events, "checkpoint");
  ASSERT_GE(checkpoints.count(), 2u);
  EXPECT_EQ(written.size(), checkpoints.count());
  EXPECT_EQ(written.back().at("step"), simulation.step_index());
  EXPECT_EQ(written.back().at("path"), checkpoints.path().string());

  // Each output event names the output step the file holds at its step and time: the event
  // came in the same call as the write, not later.
  const ResultFile file(writer.h5_path());
  ASSERT_EQ(file.step_count(), outputs.size());
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    EXPECT_EQ(outputs[k].at("step").get<long>(), file.solver_step(k));
    EXPECT_EQ(outputs[k].at("t").get<double>(), file.time(k));
  }
}

// With a long interval, step events at the first and the last step only; in 3D the momentum
// has three entries and the units are those of 3D.
TEST(ProgressStream, StepEventsAtTheStartTheIntervalAndTheEnd) {
  Simulation<3> simulation(tiny_gas_model<3>(3, 0.4));
  std::ostringstream out;
  ProgressStream<3> stream(out, 1e9, {"tiny.toml", "tiny.h5", {}, std::nullopt}, nullptr, nullptr);
  std::vector<Observer<3>*> observers{&stream};
  run(simulation, std::span<Observer<3>* const>(observers));
  const std::vector<json> events = parse_lines(out.str());
  ASSERT_EQ(events.size(), 4u);
  EXPECT_EQ(events[0].at("event"), "start");
  EXPECT_EQ(events[0].at("units").at("energy"), "J");
  EXPECT_EQ(events[1].at("event"), "step");
  EXPECT_EQ(events[1].at("step"), 0);
  EXPECT_EQ(events[2].at("event"), "step");
  EXPECT_EQ(events[2].at("step"), simulation.step_index());
  EXPECT_EQ(events[2].at("momentum").size(), 3u);
  EXPECT_EQ(events[3].at("event"), "finish");
  EXPECT_TRUE(events[3].at("output_steps").is_null());  // no result writer
}

// An interrupt before the first step: the finish event says so, with the signal's exit code.
TEST(ProgressStream, AnInterruptedRunFinishesWithItsStatusAndExitCode) {
  Simulation<1> simulation(tiny_gas_model<1>(8, 0.01));
  std::ostringstream out;
  ProgressStream<1> stream(out, 0.0, {"tiny.toml", "tiny.h5", {}, std::nullopt}, nullptr, nullptr);
  std::vector<Observer<1>*> observers{&stream};
  volatile std::sig_atomic_t interrupt = SIGINT;
  run(simulation, std::span<Observer<1>* const>(observers), &interrupt);
  const std::vector<json> events = parse_lines(out.str());
  ASSERT_EQ(events.size(), 3u);  // start, step 0, finish
  EXPECT_EQ(events[0].at("units").at("momentum"), "N s/m^2");
  EXPECT_EQ(events[2].at("event"), "finish");
  EXPECT_EQ(events[2].at("status"), "interrupted: SIGINT");
  EXPECT_EQ(events[2].at("exit_code"), 130);
  EXPECT_EQ(events[2].at("steps"), 0);
}

// The error event: one line, its message and exit code.
TEST(ProgressStream, TheErrorEventIsOneLine) {
  std::ostringstream out;
  write_progress_error(out, "case.toml:3:1: run.end_time: must be > 0", 2);
  const std::vector<json> events = parse_lines(out.str());
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].at("event"), "error");
  EXPECT_EQ(events[0].at("message"), "case.toml:3:1: run.end_time: must be > 0");
  EXPECT_EQ(events[0].at("exit_code"), 2);
}

}  // namespace
}  // namespace shard
