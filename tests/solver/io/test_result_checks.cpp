// The readers' checks (docs/results.md, "What the readers check"): a real result (the
// exploding-cylinder sample at 1 mm, with fragments), damaged in one way per test, is refused by
// ResultFile, `shard info`, `shard export` and `shard fragments` (the io functions behind them)
// with a ResultFileError that names the file and the dataset; the intact file and its copy in
// the layout of files written before checksums read the same.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "result_corruption.hpp"
#include "result_test_support.hpp"
#include "shard/case/case_reader.hpp"
#include "shard/io/csv_export.hpp"
#include "shard/io/fragment_report.hpp"
#include "shard/io/result_checks.hpp"
#include "shard/io/result_file.hpp"
#include "shard/io/result_summary.hpp"
#include "shard/io/result_writer.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/diagnostics.hpp"
#include "shard/simulation/run.hpp"
#include "support/result_refusal.hpp"
#include "support/sample_path.hpp"

namespace shard {
namespace {

using testing::ScratchDirectory;

/// The exploding cylinder at 1 mm spacing to 3 us, an output every microsecond: 452 particles
/// in two bodies, four output steps, a fragment table in each.
class DamagedResult : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory_ = new ScratchDirectory;
    CaseSpec spec =
        read_case_file(testing::sample_path("exploding-cylinder/exploding-cylinder.toml"));
    for (auto& body : spec.bodies)
      body.spacing = 1.0e-3;
    spec.run.end_time = 3.0e-6;
    spec.output.interval = 1.0e-6;
    Simulation<2> simulation(build_model<2>(spec));
    ResultWriter<2> writer(directory_->path(), "tiny", spec.output.interval, spec.title,
                           "# the exploding cylinder at 1 mm\n");
    writer.write_provenance({"0.1.0", "abc1234", "shard run tiny.toml", 2});
    std::vector<Observer<2>*> observers{&writer};
    run(simulation, std::span<Observer<2>* const>(observers));
  }
  static void TearDownTestSuite() {
    delete directory_;
    directory_ = nullptr;
  }

  /// A fresh copy of the intact result, to damage.
  std::filesystem::path copy() {
    const auto path = scratch_.path() / "result.h5";
    std::filesystem::copy_file(intact(), path, std::filesystem::copy_options::overwrite_existing);
    return path;
  }
  static std::filesystem::path intact() { return directory_->path() / "tiny.h5"; }

  static constexpr std::size_t kLast = 3;  ///< the last output step
  static constexpr std::size_t kParticles = 452;

  ScratchDirectory scratch_;
  static ScratchDirectory* directory_;
};
ScratchDirectory* DamagedResult::directory_ = nullptr;

using testing::names;
using testing::refusal;

/// Every reader behind the command line refuses `file` with a message naming `dataset`:
/// verify() (`shard info`), print_result_info, export_csv and print_fragment_report on the
/// last step, each with nothing printed or written.
void expect_commands_refuse(const std::filesystem::path& file, const std::string& dataset,
                            const std::string& what) {
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.verify(); }), file, dataset, what));
  std::ostringstream info;
  EXPECT_TRUE(names(refusal([&] { print_result_info(file, info); }), file, dataset, what));
  EXPECT_EQ(info.str(), "");
  const auto csv = file.parent_path() / "out.csv";
  EXPECT_TRUE(names(refusal([&] { export_csv(file, std::nullopt, csv); }), file, dataset, what));
  EXPECT_FALSE(std::filesystem::exists(csv));
  std::ostringstream fragments;
  EXPECT_TRUE(
      names(refusal([&] { print_fragment_report(file, {}, fragments); }), file, dataset, what));
  EXPECT_EQ(fragments.str(), "");
}

TEST_F(DamagedResult, IntactFileVerifiesWithEveryDatasetChecksummed) {
  const ResultFile file(intact());
  ASSERT_EQ(file.step_count(), kLast + 1);
  EXPECT_EQ(file.particle_count(kLast), kParticles);
  const VerifyReport report = file.verify();
  EXPECT_GT(report.datasets, 4 * 35u);
  EXPECT_EQ(report.checksummed, report.datasets);
  EXPECT_EQ(file.read_fragments(kLast).rows, 2u);
  std::ostringstream info, fragments;
  print_result_info(intact(), info);
  EXPECT_NE(info.str().find("all with Fletcher32 checksums"), std::string::npos) << info.str();
  print_fragment_report(intact(), {}, fragments);
  EXPECT_NE(fragments.str().find("2 fragments"), std::string::npos) << fragments.str();
}

// The storage that makes damage visible: a checksum on every dataset, fixed-length strings (in
// the checksummed object headers, not the unchecked global heap) under HDF5's default ASCII tag,
// which readers asking for plain C strings (this project's before checksums) can read.
TEST_F(DamagedResult, DatasetsAreChecksummedAndStringsFixedLength) {
  hdf5::ErrorSilencer silence;
  hdf5::Handle h5 =
      hdf5::checked(H5Fopen(intact().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
  for (const char* name : {"/case", "/diagnostics", "/time_step_limit", "/connectivity",
                           "/steps/000003/mass", "/steps/000003/fragments"}) {
    hdf5::Handle dataset = hdf5::open_dataset(h5.get(), name);
    EXPECT_TRUE(hdf5::has_fletcher32(dataset.get())) << name;
  }
  hdf5::Handle group = hdf5::open_group(h5.get(), "/steps/000003");
  for (const auto& [object, attribute] :
       std::vector<std::pair<hid_t, const char*>>{{h5.get(), "title"},
                                                  {h5.get(), "body_names"},
                                                  {h5.get(), "command_line"},
                                                  {group.get(), "fields"}}) {
    hdf5::Handle handle =
        hdf5::checked(H5Aopen(object, attribute, H5P_DEFAULT), H5Aclose, attribute);
    hdf5::Handle type = hdf5::checked(H5Aget_type(handle.get()), H5Tclose, attribute);
    EXPECT_EQ(H5Tis_variable_str(type.get()), 0) << attribute;
    EXPECT_EQ(H5Tget_cset(type.get()), H5T_CSET_ASCII) << attribute;
  }
}

TEST_F(DamagedResult, FlippedBytesInAFieldAreAChecksumMismatch) {
  const auto file = copy();
  testing::flip_dataset_bytes(file, "/steps/000003/mass");
  const std::string what = "the Fletcher32 checksum does not match";
  const ResultFile result(file);
  EXPECT_TRUE(
      names(refusal([&] { result.read_field(kLast, "mass"); }), file, "/steps/000003/mass", what));
  EXPECT_NO_THROW(result.read_field(kLast - 1, "mass"));  // the other steps are intact
  EXPECT_NO_THROW(result.verify(kLast - 1));
  expect_commands_refuse(file, "/steps/000003/mass", what);
}

TEST_F(DamagedResult, FlippedBytesInTheFragmentTableAreAChecksumMismatch) {
  const auto file = copy();
  testing::flip_dataset_bytes(file, "/steps/000003/fragments", 2);
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.read_fragments(kLast); }), file, "/steps/000003/fragments",
                    "Fletcher32 checksum does not match"));
  expect_commands_refuse(file, "/steps/000003/fragments", "checksum");
}

// Fletcher32 sums 16-bit words modulo 65535, so a zero word turned into 0xffff goes unseen; the
// value checks catch it here (body index 0 became 3.23786e-319).
TEST_F(DamagedResult, AnInvertedZeroWordEscapesTheChecksumButNotTheChecks) {
  const auto file = copy();
  testing::flip_dataset_bytes(file, "/steps/000003/fragments", 2, /*invert=*/true);
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.read_fragments(kLast); }), file, "/steps/000003/fragments",
                    "row 1, column body: value 3.23786e-319 is not a body index"));
}

// HDF5 reads a chunk its index does not hold as zeros, without an error: the reader asks the
// index for every chunk first.
TEST_F(DamagedResult, AChunkMissingFromItsIndexIsRefused) {
  const auto file = copy();
  testing::drop_chunks(file, "/steps/000003/specific_internal_energy_rate");
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.read_field(kLast, "specific_internal_energy_rate"); }),
                    file, "/steps/000003/specific_internal_energy_rate",
                    "the chunk at (0) is missing from the dataset's chunk index"));
  expect_commands_refuse(file, "/steps/000003/specific_internal_energy_rate",
                         "is missing from the dataset's chunk index");
}

TEST_F(DamagedResult, FlippedBytesInTheDiagnosticsAreAChecksumMismatch) {
  const auto file = copy();
  testing::flip_dataset_bytes(file, "/diagnostics", 4);
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.read_diagnostics(); }), file, "/diagnostics",
                    "Fletcher32 checksum does not match"));
  std::ostringstream info;
  EXPECT_TRUE(names(refusal([&] { print_result_info(file, info, /*verify=*/false); }), file,
                    "/diagnostics", "checksum"));
}

TEST_F(DamagedResult, AFlippedHeaderByteIsAMetadataChecksumMismatch) {
  const auto file = copy();
  testing::flip_header_byte(file, "/steps/000003/density");
  const ResultFile result(file);
  EXPECT_TRUE(
      names(refusal([&] { result.fields(kLast); }), file, "/steps/000003/density", "checksum"));
  expect_commands_refuse(file, "/steps/000003/density", "checksum");
}

// A damaged group is refused, never read as absent (here: as a result without output steps).
TEST_F(DamagedResult, ADamagedStepsGroupIsNotReadAsNoSteps) {
  const auto file = copy();
  testing::flip_header_byte(file, "/steps");
  EXPECT_TRUE(names(refusal([&] { ResultFile{file}; }), file, "/steps/000000",
                    "the metadata checksum does not match"));
}

TEST_F(DamagedResult, ATruncatedFileIsRefusedWhenOpened) {
  const auto file = copy();
  testing::truncate_file(file, 0.6);
  const std::string message = refusal([&] { ResultFile{file}; });
  EXPECT_TRUE(names(message, file, "/", "truncated file")) << message;
}

TEST_F(DamagedResult, ADatasetOfTheWrongSizeIsRefused) {
  const auto file = copy();
  testing::shorten_dataset(file, "/steps/000003/density", 4);
  const std::string what = "448 values, the step has 452 particles";
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.fields(kLast); }), file, "/steps/000003/density", what));
  EXPECT_TRUE(names(refusal([&] { result.read_field(kLast, "density"); }), file,
                    "/steps/000003/density", what));
  expect_commands_refuse(file, "/steps/000003/density", what);
}

TEST_F(DamagedResult, AVectorOfTheWrongShapeIsRefused) {
  const auto file = copy();
  testing::shorten_dataset(file, "/steps/000003/velocity3", 1);
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.read_field(kLast, "velocity3"); }), file,
                    "/steps/000003/velocity3", "451 rows (shape (451, 3)), the step has 452"));
}

TEST_F(DamagedResult, ABodyIndexOutOfRangeIsRefused) {
  const auto file = copy();
  testing::set_value(file, "/steps/000003/body", 12, 7);
  const std::string what =
      "value 7 at particle index 12 is not a body index (the file names 2 bodies)";
  const ResultFile result(file);
  EXPECT_TRUE(
      names(refusal([&] { result.read_field(kLast, "body"); }), file, "/steps/000003/body", what));
  expect_commands_refuse(file, "/steps/000003/body", what);
}

TEST_F(DamagedResult, AMaterialIndexOutOfRangeIsRefused) {
  const auto file = copy();
  testing::set_value(file, "/steps/000003/material", 0, -1);
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.read_field(kLast, "material"); }), file,
                    "/steps/000003/material",
                    "value -1 at particle index 0 is not a material index (the file names 2"));
}

TEST_F(DamagedResult, ANanMassIsRefused) {
  const auto file = copy();
  testing::set_value(file, "/steps/000003/mass", 5, std::numeric_limits<double>::quiet_NaN());
  const std::string what = "value nan at particle index 5: masses must be finite and positive";
  const ResultFile result(file);
  EXPECT_TRUE(
      names(refusal([&] { result.read_field(kLast, "mass"); }), file, "/steps/000003/mass", what));
  expect_commands_refuse(file, "/steps/000003/mass", what);
}

TEST_F(DamagedResult, AFragmentIndexOutOfRangeIsRefused) {
  const auto file = copy();
  testing::set_value(file, "/steps/000003/fragment", 3, 2);
  expect_commands_refuse(file, "/steps/000003/fragment",
                         "value 2 at particle index 3 is not a fragment index (the step's "
                         "fragment table has 2 rows)");
}

TEST_F(DamagedResult, ANegativeFragmentMassIsRefused) {
  const auto file = copy();
  testing::set_value(file, "/steps/000003/fragments", 1 * 10 + 2, -6.85e143);
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.read_fragments(kLast); }), file, "/steps/000003/fragments",
                    "row 1, column mass: value -6.85e+143: fragment masses must be positive"));
  expect_commands_refuse(file, "/steps/000003/fragments", "row 1, column mass");
}

TEST_F(DamagedResult, FragmentParticleCountsMustCoverTheStep) {
  const auto file = copy();
  testing::set_value(file, "/steps/000003/fragments", 0 * 10 + 1, 100);
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.read_fragments(kLast); }), file, "/steps/000003/fragments",
                    "the fragments' particle counts sum to 414, the step has 452 particles"));
}

TEST_F(DamagedResult, AMissingFieldIsRefused) {
  const auto file = copy();
  testing::remove_link(file, "/steps/000003/id");
  expect_commands_refuse(file, "/steps/000003/id",
                         "listed in the step's fields, but the step has no such dataset");
}

TEST_F(DamagedResult, ANonFiniteDiagnosticsTimeIsRefused) {
  const auto file = copy();
  testing::set_value(file, "/diagnostics", 2 * kDiagnosticsColumns.size() + 1,
                     std::numeric_limits<double>::infinity());
  const ResultFile result(file);
  EXPECT_TRUE(names(refusal([&] { result.read_diagnostics(); }), file, "/diagnostics",
                    "row 2, column time: value inf: must be finite and >= 0"));
}

TEST_F(DamagedResult, StepAttributesOutOfOrderOrImpossibleAreRefused) {
  const auto file = copy();
  {
    hdf5::ErrorSilencer silence;
    hdf5::Handle h5 =
        hdf5::checked(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open");
    hdf5::Handle group = hdf5::open_group(h5.get(), "/steps/000002");
    hdf5::write_attribute(group.get(), "time", -1.0);
  }
  EXPECT_TRUE(names(refusal([&] { ResultFile{file}; }), file, "/steps/000002",
                    "is before the previous step's"));
  {
    hdf5::ErrorSilencer silence;
    hdf5::Handle h5 =
        hdf5::checked(H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open");
    hdf5::Handle group = hdf5::open_group(h5.get(), "/steps/000002");
    hdf5::write_attribute(group.get(), "time", 2.0e-6);
    hdf5::Handle last = hdf5::open_group(h5.get(), "/steps/000001");
    hdf5::write_attribute(last.get(), "particle_count", std::int64_t{1} << 40);
  }
  EXPECT_TRUE(names(refusal([&] { ResultFile{file}; }), file, "/steps/000001",
                    "attribute particle_count is 1099511627776, impossible in a file of"));
}

TEST_F(DamagedResult, ProvenanceAndEndTimeAreRecorded) {
  const ResultFile file(intact());
  EXPECT_EQ(file.provenance().version, "0.1.0");
  EXPECT_EQ(file.provenance().commit, "abc1234");
  EXPECT_EQ(file.provenance().command_line, "shard run tiny.toml");
  EXPECT_EQ(file.provenance().threads, 2);
  EXPECT_EQ(file.case_text(), "# the exploding cylinder at 1 mm\n");
  // UTC, ISO 8601, and the end no earlier than the start.
  ASSERT_EQ(file.created().size(), 20u);
  ASSERT_EQ(file.finished().size(), 20u);
  EXPECT_EQ(file.finished().back(), 'Z');
  EXPECT_LE(file.created(), file.finished());
  std::ostringstream info;
  print_result_info(intact(), info);
  for (const char* expected :
       {"shard         0.1.0, commit abc1234", "command line  shard run tiny.toml",
        "threads       2", "started       ", "finished      ", "case file     1 lines"})
    EXPECT_NE(info.str().find(expected), std::string::npos) << "missing: " << expected;
  std::ostringstream text;
  print_case_text(intact(), text);
  EXPECT_EQ(text.str(), "# the exploding cylinder at 1 mm\n");
}

// Files written before checksums (the earliest HDF5 format, contiguous datasets,
// variable-length strings) are refused before HDF5 reads them: nothing in them tells damage from
// data, and HDF5 1.10 segfaults on some of their damages. The refusal says where the case file
// is, to run it again. HDF5's h5repack --latest, which writes a superblock of the format with
// checksums, is no conversion: its copies keep their version 1 object headers (no checksums),
// and they are refused as such.
TEST_F(DamagedResult, FilesWithoutChecksumsAreRefused) {
  const auto legacy = scratch_.path() / "legacy.h5";
  testing::write_legacy_copy(intact(), legacy);
  {
    hdf5::ErrorSilencer silence;
    hdf5::Handle h5 =
        hdf5::checked(H5Fopen(legacy.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open");
    hdf5::Handle mass = hdf5::open_dataset(h5.get(), "/steps/000003/mass");
    EXPECT_FALSE(hdf5::has_fletcher32(mass.get()));
  }
  const std::string refused = refusal([&] { ResultFile{legacy}; });
  EXPECT_TRUE(
      names(refused, legacy, "superblock", "the file is in the HDF5 format without checksums"))
      << refused;
  EXPECT_NE(refused.find("Run the case again: the case file is the file's dataset /case"),
            std::string::npos)
      << refused;
  EXPECT_FALSE(ResultFile::is_result_file(legacy));
  std::ostringstream info;
  EXPECT_THROW(print_result_info(legacy, info), std::runtime_error);
}

// The pure checks, with the messages they give.
TEST(ResultChecks, ShapesValuesAndBrokenBonds) {
  const result_checks::Where where{"r.h5", "/steps/000001/x"};
  const std::vector<std::size_t> vector_shape{4, 3}, expected{4, 2};
  EXPECT_TRUE(names(
      refusal([&] { result_checks::check_shape(where, vector_shape, expected, "a 2D vector"); }),
      "r.h5", "/steps/000001/x", "shape (4, 3), a 2D vector has shape (4, 2)"));
  const std::vector<double> ids{0, 1, 2.5};
  EXPECT_TRUE(names(refusal([&] {
                      result_checks::check_values(where, ids, result_checks::ValueRule::particle_id,
                                                  0, "an id");
                    }),
                    "r.h5", "/steps/000001/x", "value 2.5 at particle index 2"));
  const std::vector<double> step_ids{4, 9, 2};
  const std::vector<std::int64_t> good{2, 9, 4, 9}, unknown{2, 5}, reversed{9, 4};
  EXPECT_NO_THROW(result_checks::check_broken_bonds(where, good, step_ids));
  EXPECT_TRUE(names(refusal([&] { result_checks::check_broken_bonds(where, unknown, step_ids); }),
                    "r.h5", "/steps/000001/x",
                    "row 0: (2, 5): 5 is not the id of a particle of the step"));
  EXPECT_TRUE(names(refusal([&] { result_checks::check_broken_bonds(where, reversed, step_ids); }),
                    "r.h5", "/steps/000001/x", "the smaller id must come first"));
}

}  // namespace
}  // namespace shard
