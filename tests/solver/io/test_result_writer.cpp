// The result writer and reader: every field and unit through the file, the documented tensor
// layout, the diagnostics table, output timing in a real run, overwrite protection, XDMF sidecar.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "result_test_support.hpp"
#include "shard/core/extent_units.hpp"
#include "shard/io/result_file.hpp"
#include "shard/io/result_writer.hpp"
#include "shard/simulation/run.hpp"

namespace shard {
namespace {

using testing::sample_integer;
using testing::sample_particles;
using testing::sample_value;
using testing::ScratchDirectory;

template <int Dim>
Diagnostics diagnostics_at(const Particles<Dim>& p, double time, long step) {
  Diagnostics d = measure_diagnostics(p);
  d.time = time;
  d.step = step;
  d.dt = step > 0 ? 1e-3 : 0.0;
  return d;
}

TimeStepVote courant_vote(std::int64_t id) {
  TimeStepVote vote;
  vote.dt = 1e-3;
  vote.limit = TimeStepLimit::courant;
  vote.particle_id = id;
  return vote;
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

template <class T>
class ResultRoundTrip : public ::testing::Test {};
template <int D>
struct DimTag {
  static constexpr int value = D;
};
using Dimensions = ::testing::Types<DimTag<1>, DimTag<2>, DimTag<3>>;
TYPED_TEST_SUITE(ResultRoundTrip, Dimensions);

// Every field of every step comes back with its value, unit, symbol, description and rank.
TYPED_TEST(ResultRoundTrip, EveryFieldValueAndUnit) {
  constexpr int Dim = TypeParam::value;
  ScratchDirectory dir;
  const std::size_t n = 7;
  const std::vector<double> shifts{0.0, 0.25};
  {
    ResultWriter<Dim> writer(dir.path(), "run", 0.1, "round trip", "[case]\ntitle = \"x\"\n");
    for (std::size_t s = 0; s < shifts.size(); ++s) {
      const auto p = sample_particles<Dim>(n, shifts[s]);
      writer.write_step(p, diagnostics_at(p, 0.1 * static_cast<double>(s), 10 * s),
                        courant_vote(3));
    }
    writer.finish(true);
  }

  const ResultFile file(dir.path() / "run.h5");
  EXPECT_EQ(file.dimension(), Dim);
  EXPECT_EQ(file.format_version(), 1);
  EXPECT_EQ(file.title(), "round trip");
  EXPECT_EQ(file.case_text(), "[case]\ntitle = \"x\"\n");
  EXPECT_TRUE(file.completed());
  EXPECT_DOUBLE_EQ(file.output_interval(), 0.1);
  EXPECT_FALSE(file.created().empty());
  ASSERT_EQ(file.step_count(), shifts.size());

  for (std::size_t s = 0; s < shifts.size(); ++s) {
    EXPECT_DOUBLE_EQ(file.time(s), 0.1 * static_cast<double>(s));
    EXPECT_EQ(file.solver_step(s), static_cast<long>(10 * s));
    EXPECT_EQ(file.particle_count(s), n);
    const auto fields = file.fields(s);
    std::vector<FieldInfo> declared;
    Particles<Dim> probe;
    probe.for_each_field([&](const FieldInfo& info, const auto&) { declared.push_back(info); });
    ASSERT_EQ(fields.size(), declared.size());
    for (std::size_t f = 0; f < declared.size(); ++f) {
      const FieldInfo& info = declared[f];
      const int fi = static_cast<int>(f);
      SCOPED_TRACE(std::string(info.name));
      EXPECT_EQ(fields[f].name, info.name);
      // The declared 3D unit in the model's dimension: mass per metre of thickness in 2D.
      EXPECT_EQ(fields[f].unit, unit_in_dimension(info.unit, Dim));
      if (info.name == fields::mass.name) {
        EXPECT_EQ(fields[f].unit, Dim == 3 ? "kg" : (Dim == 2 ? "kg/m" : "kg/m^2"));
      }
      EXPECT_EQ(fields[f].symbol, info.symbol);
      EXPECT_EQ(fields[f].description, info.description);
      EXPECT_EQ(fields[f].rank, info.rank);

      const FieldData data = file.read_field(s, info.name);
      ASSERT_FALSE(data.shape.empty());
      EXPECT_EQ(data.shape[0], n);
      // The file says which fields are integers (body, material, continuum, constraint,
      // stress_point, id): the reader's flag must match the solver's array type.
      bool declared_integer = false;
      probe.for_each_field([&](const FieldInfo& other, const auto& array) {
        using T = typename std::decay_t<decltype(array)>::value_type;
        if (other.name == info.name) declared_integer = std::is_integral_v<T>;
      });
      const bool integer = fields[f].integer;
      EXPECT_EQ(integer, declared_integer);
      for (std::size_t i = 0; i < n; ++i) {
        if (info.rank == FieldRank::scalar) {
          ASSERT_EQ(data.shape.size(), 1u);
          const double expected = integer ? static_cast<double>(sample_integer(fi, i))
                                          : sample_value(fi, i) + shifts[s];
          EXPECT_EQ(data.values[i], expected);
        } else if (info.rank == FieldRank::vector) {
          ASSERT_EQ(data.shape, (std::vector<std::size_t>{n, static_cast<std::size_t>(Dim)}));
          for (int d = 0; d < Dim; ++d)
            EXPECT_EQ(data.values[i * Dim + d], sample_value(fi, i, d) + shifts[s]);
        } else {
          ASSERT_EQ(data.shape, (std::vector<std::size_t>{n, static_cast<std::size_t>(Dim),
                                                          static_cast<std::size_t>(Dim)}));
          for (int r = 0; r < Dim; ++r)
            for (int c = 0; c < Dim; ++c)
              EXPECT_EQ(data.values[(i * Dim + r) * Dim + c],
                        sample_value(fi, i, r, c) + shifts[s]);
        }
      }
    }
  }
}

// position3 and the padded vector copies hold the components, then zeros.
TYPED_TEST(ResultRoundTrip, PaddedThreeComponentCopies) {
  constexpr int Dim = TypeParam::value;
  ScratchDirectory dir;
  const auto p = sample_particles<Dim>(4);
  {
    ResultWriter<Dim> writer(dir.path(), "run", 0.0, "padded", "");
    writer.write_step(p, diagnostics_at(p, 0.0, 0), courant_vote(1));
    writer.finish(true);
  }
  const ResultFile file(dir.path() / "run.h5");
  for (const auto& [name, field] :
       std::vector<std::pair<std::string, const std::vector<Vec<Dim>>*>>{{"position3", &p.x},
                                                                         {"velocity3", &p.v}}) {
    SCOPED_TRACE(name);
    const FieldData data = file.read_field(0, name);
    ASSERT_EQ(data.shape, (std::vector<std::size_t>{4, 3}));
    for (std::size_t i = 0; i < 4; ++i)
      for (int d = 0; d < 3; ++d)
        EXPECT_EQ(data.values[i * 3 + d], d < Dim ? (*field)[i][d] : 0.0);
  }
  EXPECT_TRUE(file.has_dataset(0, "acceleration3"));
  EXPECT_FALSE(file.has_dataset(0, "density3"));
  EXPECT_THROW(file.read_field(0, "no_such_field"), std::out_of_range);
  EXPECT_THROW(file.read_field(1, "density"), std::out_of_range);
}

// Tensors are stored row-major: (i, r, c) is component (r, c), whatever Eigen's column-major
// memory order is.
TEST(ResultTensor, StoredRowMajor) {
  ScratchDirectory dir;
  Particles<2> p;
  p.resize(2);
  p.S[0] << 1.0, 2.0,  // row 0: S_xx = 1, S_xy = 2
      3.0, 4.0;        // row 1: S_yx = 3, S_yy = 4
  p.S[1] = p.S[0].transpose();
  {
    ResultWriter<2> writer(dir.path(), "tensor", 0.0, "tensor", "");
    writer.write_step(p, diagnostics_at(p, 0.0, 0), courant_vote(0));
    writer.finish(true);
  }
  const FieldData S = ResultFile(dir.path() / "tensor.h5").read_field(0, "deviatoric_stress");
  EXPECT_EQ(S.values, (std::vector<double>{1, 2, 3, 4, 1, 3, 2, 4}));
}

// Each output step appends one diagnostics row and one time-step limit.
TEST(ResultDiagnostics, RowsAppendedWithColumnsUnitsAndLimits) {
  ScratchDirectory dir;
  std::vector<std::array<double, kDiagnosticsColumns.size()>> expected;
  {
    ResultWriter<3> writer(dir.path(), "diag", 1.0, "diagnostics", "");
    for (int s = 0; s < 3; ++s) {
      const auto p = sample_particles<3>(5, 0.5 * s);
      const auto d = diagnostics_at(p, 1.0 * s, 4 * s);
      expected.push_back(diagnostics_row(d));
      TimeStepVote vote = courant_vote(40 + s);
      if (s == 2) vote.limit = TimeStepLimit::end_time;
      writer.write_step(p, d, vote);
    }
    writer.finish(true);
  }
  const DiagnosticsTable table = ResultFile(dir.path() / "diag.h5").read_diagnostics();
  ASSERT_EQ(table.rows, 3u);
  ASSERT_EQ(table.columns.size(), kDiagnosticsColumns.size());
  for (std::size_t c = 0; c < kDiagnosticsColumns.size(); ++c) {
    EXPECT_EQ(table.columns[c], kDiagnosticsColumns[c].name);
    EXPECT_EQ(table.units[c], kDiagnosticsColumns[c].unit);
  }
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < kDiagnosticsColumns.size(); ++c)
      EXPECT_EQ(table.at(r, c), expected[r][c]) << "row " << r << " column " << table.columns[c];
  EXPECT_EQ(table.limit_reasons, (std::vector<std::string>{"courant", "courant", "end-time"}));
  EXPECT_EQ(table.limit_particle_ids, (std::vector<std::int64_t>{40, 41, -1}));
  EXPECT_EQ(table.column("potential_energy"), 10u);
  EXPECT_EQ(table.column("total_energy"), 11u);
  EXPECT_THROW(table.column("nonsense"), std::out_of_range);
}

// A 2D model is a slice of unit thickness: its masses, momenta and energies are per metre.
TEST(ResultDiagnostics, UnitsFollowTheDimension) {
  ScratchDirectory dir;
  {
    ResultWriter<2> writer(dir.path(), "slice", 1.0, "2D diagnostics", "");
    const auto p = sample_particles<2>(5, 0.0);
    writer.write_step(p, diagnostics_at(p, 0.0, 0), courant_vote(1));
    writer.finish(true);
  }
  const DiagnosticsTable table = ResultFile(dir.path() / "slice.h5").read_diagnostics();
  EXPECT_EQ(table.units[table.column("time")], "s");
  EXPECT_EQ(table.units[table.column("mass")], "kg/m");
  EXPECT_EQ(table.units[table.column("momentum_x")], "N s/m");
  EXPECT_EQ(table.units[table.column("momentum_scale")], "N s/m");
  EXPECT_EQ(table.units[table.column("kinetic_energy")], "J/m");
  EXPECT_EQ(table.units[table.column("total_energy")], "J/m");
}

TEST(ResultWriterFile, RefusesToOverwriteUnlessAsked) {
  ScratchDirectory dir;
  const auto p = sample_particles<2>(3);
  {
    ResultWriter<2> writer(dir.path(), "run", 0.0, "first", "");
    writer.write_step(p, diagnostics_at(p, 0.0, 0), courant_vote(0));
    writer.finish(true);
  }
  try {
    ResultWriter<2> again(dir.path(), "run", 0.0, "second", "");
    FAIL() << "a second writer overwrote run.h5";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find((dir.path() / "run.h5").string()), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(ResultFile(dir.path() / "run.h5").title(), "first");  // untouched
  {
    ResultWriter<2> replace(dir.path(), "run", 0.0, "second", "", /*overwrite=*/true);
    replace.finish(true);
  }
  const ResultFile replaced(dir.path() / "run.h5");
  EXPECT_EQ(replaced.title(), "second");
  EXPECT_EQ(replaced.step_count(), 0u);
}

// A step whose particle count differs from the first gets its own connectivity.
TEST(ResultWriterFile, ChangingParticleCountGetsItsOwnConnectivity) {
  ScratchDirectory dir;
  const auto p3 = sample_particles<2>(3);
  const auto p5 = sample_particles<2>(5);
  ResultWriter<2> writer(dir.path(), "run", 0.0, "", "");
  writer.write_step(p3, diagnostics_at(p3, 0.0, 0), courant_vote(0));
  writer.write_step(p5, diagnostics_at(p5, 1.0, 1), courant_vote(0));
  writer.finish(true);
  const ResultFile file(writer.h5_path());
  EXPECT_EQ(file.particle_count(0), 3u);
  EXPECT_EQ(file.particle_count(1), 5u);
  EXPECT_FALSE(file.has_dataset(0, "connectivity"));
  EXPECT_EQ(file.read_field(1, "connectivity").values, (std::vector<double>{0, 1, 2, 3, 4}));
  const std::string xdmf = read_text(writer.xdmf_path());
  EXPECT_NE(xdmf.find("run.h5:/connectivity<"), std::string::npos);
  EXPECT_NE(xdmf.find("run.h5:/steps/000001/connectivity<"), std::string::npos);
}

TEST(ResultWriterFile, RejectsBadArguments) {
  ScratchDirectory dir;
  EXPECT_THROW(ResultWriter<2>(dir.path(), "", 0.0, "", ""), std::invalid_argument);
  EXPECT_THROW(ResultWriter<2>(dir.path(), "run", -1.0, "", ""), std::invalid_argument);
}

TEST(ResultWriterFile, WriteAfterFinishIsALogicError) {
  ScratchDirectory dir;
  const auto p = sample_particles<1>(2);
  ResultWriter<1> writer(dir.path(), "run", 0.0, "", "");
  writer.finish(true);
  EXPECT_THROW(writer.write_step(p, diagnostics_at(p, 0.0, 0), courant_vote(0)), std::logic_error);
}

TEST(ResultFileOpen, RefusesMissingAndForeignFiles) {
  ScratchDirectory dir;
  EXPECT_THROW(ResultFile(dir.path() / "missing.h5"), std::runtime_error);
  {
    std::ofstream text(dir.path() / "text.h5");
    text << "not HDF5\n";
  }
  EXPECT_THROW(ResultFile(dir.path() / "text.h5"), std::runtime_error);
  // A foreign HDF5 file in the checksummed format (as results are written) is refused by its
  // root attribute; one in HDF5's default format, without checksums, by its superblock, before
  // HDF5 reads anything of it (as a result written before checksums would be, with the advice).
  const auto foreign = [&](const char* name, hid_t access) {
    H5Fclose(H5Fcreate((dir.path() / name).c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access));
    try {
      ResultFile file(dir.path() / name);
      ADD_FAILURE() << "opened a foreign HDF5 file";
      return std::string();
    } catch (const std::runtime_error& error) {
      return std::string(error.what());
    }
  };
  const hid_t checksummed = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_libver_bounds(checksummed, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  const std::string other = foreign("other.h5", checksummed);
  H5Pclose(checksummed);
  EXPECT_NE(other.find("is not a shard-result file"), std::string::npos) << other;
  const std::string older = foreign("older.h5", H5P_DEFAULT);
  EXPECT_NE(older.find("older.h5: superblock: the file is in the HDF5 format without checksums"),
            std::string::npos)
      << older;
  EXPECT_NE(older.find("Run the case again"), std::string::npos) << older;
}

/// Records the time after every step, to predict the writer's output times independently.
template <int Dim>
class TimeProbe final : public Observer<Dim> {
 public:
  void on_start(const Simulation<Dim>& s) override { times.push_back(s.time()); }
  void on_step(const Simulation<Dim>& s) override { times.push_back(s.time()); }
  std::vector<double> times;
};

// A real run: output at t = 0, at the first step reaching each multiple of the interval, and at
// the end; the file is marked completed; the sidecar lists every step.
TEST(ResultWriterRun, OutputsAtStartIntervalsAndEnd) {
  ScratchDirectory dir;
  const double interval = 0.1, end_time = 0.4;
  Simulation<2> simulation(testing::tiny_gas_model<2>(4, end_time));
  ResultWriter<2> writer(dir.path(), "gas", interval, "tiny gas block", "case text");
  TimeProbe<2> probe;
  std::vector<Observer<2>*> observers{&writer, &probe};
  run(simulation, std::span<Observer<2>* const>(observers));

  std::vector<double> expected{probe.times.front()};
  for (int m = 1; m * interval < end_time * (1 - 1e-12); ++m)
    for (double t : probe.times)
      if (t >= m * interval * (1 - 1e-9)) {
        if (t > expected.back()) expected.push_back(t);
        break;
      }
  if (probe.times.back() > expected.back()) expected.push_back(probe.times.back());
  ASSERT_GT(probe.times.size(), expected.size()) << "the run should take more steps than outputs";

  const ResultFile file(writer.h5_path());
  EXPECT_TRUE(file.completed());
  EXPECT_EQ(file.times(), expected);
  EXPECT_NEAR(file.times().back(), end_time, 1e-12);
  EXPECT_EQ(file.solver_step(file.step_count() - 1), simulation.step_index());
  EXPECT_EQ(file.read_diagnostics().rows, file.step_count());
  EXPECT_EQ(file.body_names(), std::vector<std::string>{"block"});
  EXPECT_EQ(file.material_names(), std::vector<std::string>{"gas"});

  const std::string xdmf = read_text(writer.xdmf_path());
  EXPECT_NE(xdmf.find("CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_NE(xdmf.find("TopologyType=\"Polyvertex\""), std::string::npos);
  EXPECT_NE(xdmf.find("Name=\"density [kg/m^3]\""), std::string::npos);
  EXPECT_NE(xdmf.find("gas.h5:/connectivity"), std::string::npos);
  std::size_t grids = 0;
  for (auto at = xdmf.find("GridType=\"Uniform\""); at != std::string::npos;
       at = xdmf.find("GridType=\"Uniform\"", at + 1))
    ++grids;
  EXPECT_EQ(grids, file.step_count());
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "gas.xdmf.tmp"));
}

// Interval 0: the first and the last state only.
TEST(ResultWriterRun, IntervalZeroWritesFirstAndLast) {
  ScratchDirectory dir;
  Simulation<1> simulation(testing::tiny_gas_model<1>(8, 0.05));
  ResultWriter<1> writer(dir.path(), "gas", 0.0, "", "");
  std::vector<Observer<1>*> observers{&writer};
  run(simulation, std::span<Observer<1>* const>(observers));
  const ResultFile file(writer.h5_path());
  ASSERT_EQ(file.step_count(), 2u);
  EXPECT_EQ(file.time(0), 0.0);
  EXPECT_NEAR(file.time(1), 0.05, 1e-12);
  EXPECT_GT(simulation.step_index(), 1);
}

// A diagnostics interval finer than the output interval: a row at the first step reaching each
// of its multiples and at every output step (one row where both fall on the same step), in
// time order; the output steps are those the output interval alone gives.
TEST(ResultWriterRun, ADiagnosticsIntervalAddsRowsBetweenTheOutputSteps) {
  ScratchDirectory dir;
  const double interval = 0.1, diagnostics = 0.025, end_time = 0.4;
  Simulation<2> simulation(testing::tiny_gas_model<2>(4, end_time));
  ResultWriter<2> writer(dir.path(), "gas", interval, "", "");
  writer.set_diagnostics_interval(diagnostics);
  TimeProbe<2> probe;
  std::vector<Observer<2>*> observers{&writer, &probe};
  run(simulation, std::span<Observer<2>* const>(observers));

  // The first step reaching each multiple of either interval, and the start and the end.
  const auto reaching = [&](double spacing) {
    std::vector<double> times{probe.times.front()};
    for (int m = 1; m * spacing < end_time * (1 - 1e-12); ++m)
      for (double t : probe.times)
        if (t >= m * spacing * (1 - 1e-9)) {
          if (t > times.back()) times.push_back(t);
          break;
        }
    if (probe.times.back() > times.back()) times.push_back(probe.times.back());
    return times;
  };
  std::vector<double> rows = reaching(diagnostics);
  for (double t : reaching(interval))
    if (std::find(rows.begin(), rows.end(), t) == rows.end()) rows.push_back(t);
  std::sort(rows.begin(), rows.end());

  const ResultFile file(writer.h5_path());
  EXPECT_EQ(file.times(), reaching(interval));
  const DiagnosticsTable table = file.read_diagnostics();
  ASSERT_EQ(table.rows, rows.size());
  EXPECT_GT(table.rows, file.step_count() + 5);
  for (std::size_t r = 0; r < table.rows; ++r)
    EXPECT_EQ(table.at(r, table.column("time")), rows[r]) << "row " << r;
  EXPECT_EQ(table.limit_reasons.size(), table.rows);
  // Every output step has its row, matched by the solver step.
  for (std::size_t k = 0; k < file.step_count(); ++k) {
    const auto step = static_cast<double>(file.solver_step(k));
    std::size_t matches = 0;
    for (std::size_t r = 0; r < table.rows; ++r)
      matches += table.at(r, table.column("step")) == step;
    EXPECT_EQ(matches, 1u) << "output step " << k;
  }
  EXPECT_THROW(writer.set_diagnostics_interval(0.0), std::invalid_argument);
}

// A field selection writes the selected fields and the ones every result has, nothing else; the
// available fields are those a full output step writes.
TEST(ResultWriterRun, ASelectionWritesItsFieldsAndTheOnesEveryResultHas) {
  ScratchDirectory dir;
  Simulation<2> simulation(testing::tiny_gas_model<2>(4, 0.02));
  const std::vector<std::string> available = ResultWriter<2>::available_fields(simulation);
  ResultWriter<2> full(dir.path(), "full", 0.0, "", "");
  full.write_step(simulation.particles(), simulation.diagnostics(), simulation.last_vote(),
                  simulation.packages());
  full.finish(true);
  std::vector<std::string> written;
  for (const auto& field : ResultFile(full.h5_path()).fields(0))
    written.push_back(field.name);
  EXPECT_EQ(written, available);

  ResultWriter<2> some(dir.path(), "some", 0.0, "", "");
  some.select_fields({"pressure", "velocity"});
  std::vector<Observer<2>*> observers{&some};
  run(simulation, std::span<Observer<2>* const>(observers));
  const ResultFile file(some.h5_path());
  ASSERT_EQ(file.step_count(), 2u);
  std::vector<std::string> selected;
  for (const auto& field : file.fields(1))
    selected.push_back(field.name);
  // In the fields' order: the particles' declarations (position first).
  std::vector<std::string> expected;
  for (const std::string& name : available)
    if (name == "pressure" || name == "velocity" ||
        std::find(std::begin(kAlwaysWrittenFields), std::end(kAlwaysWrittenFields), name) !=
            std::end(kAlwaysWrittenFields))
      expected.push_back(name);
  EXPECT_EQ(selected, expected);
  EXPECT_LT(selected.size(), available.size());
  EXPECT_EQ(file.read_field(1, "pressure").values.size(), simulation.particles().size());
  EXPECT_FALSE(file.has_dataset(1, "density"));
  const std::string xdmf = read_text(some.xdmf_path());
  EXPECT_EQ(xdmf.find("Name=\"density"), std::string::npos);
  EXPECT_NE(xdmf.find("Name=\"pressure"), std::string::npos);
}

// A run that stops on an error keeps the last state and is marked completed = 0.
TEST(ResultWriterRun, FailedRunKeepsLastStateAndIsMarkedIncomplete) {
  ScratchDirectory dir;
  Simulation<3> simulation(testing::tiny_gas_model<3>(3, 1.0));
  ResultWriter<3> writer(dir.path(), "gas", 10.0, "", "");
  writer.on_start(simulation);
  for (int k = 0; k < 3; ++k) {
    simulation.step();
    writer.on_step(simulation);
  }
  writer.on_finish(simulation, RunOutcome{RunStatus::failed, "a test failure", 0});
  const ResultFile file(writer.h5_path());
  EXPECT_FALSE(file.completed());
  ASSERT_EQ(file.step_count(), 2u);
  EXPECT_EQ(file.solver_step(1), 3);
  EXPECT_DOUBLE_EQ(file.time(1), simulation.time());
}

// A writer destroyed without finish (a crash path) leaves a readable file, completed = 0.
TEST(ResultWriterRun, UnfinishedFileIsReadable) {
  ScratchDirectory dir;
  const auto p = sample_particles<2>(3);
  {
    ResultWriter<2> writer(dir.path(), "run", 0.0, "", "");
    writer.write_step(p, diagnostics_at(p, 0.0, 0), courant_vote(0));
  }
  const ResultFile file(dir.path() / "run.h5");
  EXPECT_FALSE(file.completed());
  EXPECT_EQ(file.status(), "running");  // a killed run's file
  EXPECT_EQ(file.step_count(), 1u);
  EXPECT_TRUE(file.body_names().empty());  // write_step alone records no names
}

// The root attribute status records how the run ended: completed, or stopped by a guard with its
// diagnosis and the faulty state as the last output step.
TEST(ResultWriterRun, TheStatusRecordsHowTheRunEnded) {
  ScratchDirectory dir;
  {
    Simulation<2> simulation(testing::tiny_gas_model<2>(4, 0.05));
    ResultWriter<2> writer(dir.path(), "done", 0.0, "", "");
    std::vector<Observer<2>*> observers{&writer};
    EXPECT_TRUE(run(simulation, std::span<Observer<2>* const>(observers)).completed());
    const ResultFile file(writer.h5_path());
    EXPECT_EQ(file.status(), "completed");
    EXPECT_TRUE(file.completed());
  }
  auto model = testing::tiny_gas_model<2>(4, 0.05);
  model.particles.e[3] = -1.0;  // outside the ideal gas's domain (e >= 0)
  Simulation<2> simulation(std::move(model));
  ResultWriter<2> writer(dir.path(), "stopped", 0.0, "", "");
  std::vector<Observer<2>*> observers{&writer};
  const RunOutcome outcome = run(simulation, std::span<Observer<2>* const>(observers));
  EXPECT_EQ(outcome.status, RunStatus::stopped_by_guard);
  const ResultFile file(writer.h5_path());
  EXPECT_FALSE(file.completed());
  EXPECT_EQ(file.status(), outcome.status_text());
  EXPECT_EQ(file.status().rfind("stopped by a guard: internal energy outside the equation of "
                                "state's domain: at step 0, t = 0 s; particle id ",
                                0),
            0u)
      << file.status();
  EXPECT_EQ(file.step_count(), 1u);  // the state at t = 0 is the faulty one
}

}  // namespace
}  // namespace shard
