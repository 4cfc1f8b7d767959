// `shard info`: the summary of a result file and its conservation drift figures.

#include <gtest/gtest.h>

#include <sstream>

#include "result_test_support.hpp"
#include "shard/io/result_summary.hpp"
#include "shard/io/result_writer.hpp"

namespace shard {
namespace {

using testing::sample_particles;
using testing::ScratchDirectory;

Diagnostics make_diagnostics(double time, long step, double mass, double px, double scale,
                             double kinetic, double internal) {
  Diagnostics d;
  d.time = time;
  d.step = step;
  d.dt = step > 0 ? 1e-4 : 0.0;
  d.mass = mass;
  d.momentum = {px, 0.0, 0.0};
  d.momentum_scale = scale;
  d.kinetic_energy = kinetic;
  d.internal_energy = internal;
  return d;
}

DiagnosticsTable table_of(const std::vector<Diagnostics>& rows) {
  DiagnosticsTable table;
  for (const auto& c : kDiagnosticsColumns) {
    table.columns.emplace_back(c.name);
    table.units.emplace_back(c.unit);
  }
  for (const auto& d : rows)
    for (double v : diagnostics_row(d))
      table.values.push_back(v);
  table.rows = rows.size();
  return table;
}

TEST(ConservationDrift, RelativeToInitialValuesAndScales) {
  const auto drift =
      conservation_drift(table_of({make_diagnostics(0, 0, 2.0, 1.0, 10.0, 5, 15),
                                   make_diagnostics(1, 9, 2.000002, 1.001, 8.0, 4, 16.02)}));
  EXPECT_EQ(drift.rows, 2u);
  EXPECT_NEAR(drift.mass, 1e-6, 1e-12);
  EXPECT_NEAR(drift.energy, 1e-3, 1e-12);  // (20.02 - 20) / |E0| = 20
  EXPECT_DOUBLE_EQ(drift.energy_scale, 20.0);
  EXPECT_NEAR(drift.momentum[0], 1e-4, 1e-12);  // 0.001 / max momentum scale 10
  EXPECT_DOUBLE_EQ(drift.momentum_scale, 10.0);
  EXPECT_EQ(drift.momentum[1], 0.0);
  EXPECT_TRUE(drift.mass_relative && drift.energy_relative && drift.momentum_relative);
}

// A run that starts with E0 = 0 (at rest, e = 0) is measured against its kinetic energy scale.
TEST(ConservationDrift, ZeroInitialEnergyUsesKineticScale) {
  const auto drift =
      conservation_drift(table_of({make_diagnostics(0, 0, 1.0, 0.0, 0.0, 0, 0),
                                   make_diagnostics(1, 5, 1.0, 0.0, 3.0, 4, -3.99)}));
  EXPECT_DOUBLE_EQ(drift.energy_scale, 4.0);
  EXPECT_NEAR(drift.energy, 0.01 / 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(drift.momentum_scale, 3.0);
}

TEST(ConservationDrift, NothingMovingGivesAbsoluteChanges) {
  const auto drift = conservation_drift(
      table_of({make_diagnostics(0, 0, 0.0, 0, 0, 0, 0), make_diagnostics(1, 1, 0.0, 0, 0, 0, 0)}));
  EXPECT_FALSE(drift.mass_relative);
  EXPECT_FALSE(drift.energy_relative);
  EXPECT_FALSE(drift.momentum_relative);
  EXPECT_EQ(drift.energy, 0.0);
}

TEST(ResultInfo, PrintsFieldsUnitsAndDrift) {
  ScratchDirectory dir;
  const auto p = sample_particles<2>(6);
  {
    ResultWriter<2> writer(dir.path(), "run", 0.5, "Taylor bar", "case");
    TimeStepVote vote;
    vote.limit = TimeStepLimit::courant;
    vote.particle_id = 17;
    writer.write_step(p, make_diagnostics(0, 0, 2.0, 1.0, 10.0, 5, 15), vote);
    writer.write_step(p, make_diagnostics(1, 9, 2.000002, 1.001, 8.0, 4, 16.02), vote);
    writer.finish(true);
  }
  std::ostringstream out;
  print_result_info(dir.path() / "run.h5", out);
  const std::string text = out.str();
  SCOPED_TRACE(text);
  for (const char* expected : {"Taylor bar",
                               "dimension     2D",
                               "completed     yes",
                               "particles     6",
                               "output steps  2, t = 0 s to 1 s (solver steps 0 to 9)",
                               "density",
                               "[kg/m^3]",
                               "deviatoric_stress",
                               "tensor",
                               "[Pa]",
                               "velocity",
                               "[m/s]",
                               "mass",
                               "1.00e-06",
                               "total energy",
                               "1.00e-03",
                               "momentum x",
                               "1.00e-04",
                               "momentum y",
                               "courant",
                               "particle id 17"})
    EXPECT_NE(text.find(expected), std::string::npos) << "missing: " << expected;
  EXPECT_EQ(text.find("momentum z"), std::string::npos);
}

TEST(ResultInfo, IncompleteRunIsReported) {
  ScratchDirectory dir;
  const auto p = sample_particles<3>(2);
  {
    ResultWriter<3> writer(dir.path(), "run", 0.5, "", "");
    writer.write_step(p, make_diagnostics(0, 0, 1, 0, 0, 0, 1), TimeStepVote{});
    writer.finish(false);
  }
  std::ostringstream out;
  print_result_info(dir.path() / "run.h5", out);
  EXPECT_NE(out.str().find("completed     no"), std::string::npos) << out.str();
}

}  // namespace
}  // namespace shard
