// Reading the FE parts of a result (docs/results.md, "FE parts") through ResultFile: the mesh of
// a part, the fields of a step's part and their values, from a real result (a steel FE box
// stretched radially, beside an SPH block, written by ResultWriter), and the refusals of a file
// damaged in one way per test (a node index out of range, a field of the wrong shape, a zero
// mass, flipped bytes), each naming the file and the dataset.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "result_corruption.hpp"
#include "result_test_support.hpp"
#include "shard/case/case_reader.hpp"
#include "shard/io/result_file.hpp"
#include "shard/io/result_writer.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/simulation/run.hpp"
#include "support/result_refusal.hpp"

namespace shard {
namespace {

using testing::ScratchDirectory;

/// A steel box of 4 x 2 x 2 mm meshed with 1 mm hexahedra (4 x 2 x 2 = 16 elements, 5 x 3 x 3 =
/// 45 nodes), stretched by a radial velocity, and a small SPH block away from it; outputs at 0,
/// 1 and 2 us.
constexpr char kCase[] = R"(
title = "FE box"
[run]
dimension = 3
end_time = 2e-6
[[materials]]
name = "steel"
eos = "linear"
strength = "von-mises"
parameters = { density = 7850, linear.bulk_modulus = 1.75e11, von_mises.shear_modulus = 8.077e10, von_mises.yield_stress = 5.0e8, von_mises.hardening_modulus = 1.0e9 }
[[bodies]]
name = "box"
material = "steel"
discretisation = "fe"
shape = { type = "box", min = [0.0, 0.0, 0.0], max = [0.004, 0.002, 0.002] }
spacing = 0.001
velocity_profile = { type = "radial", centre = [0.002, -0.05, 0.0], axis = "z", amplitude = 1.0 }
[[bodies]]
name = "block"
material = "steel"
shape = { type = "box", min = [-0.01, 0.0, 0.0], max = [-0.008, 0.002, 0.002] }
spacing = 0.001
[output]
interval = 1e-6
name = "fe"
)";

constexpr std::size_t kNodes = 45, kElements = 16, kLast = 2;
constexpr double kMass = 7850.0 * 0.004 * 0.002 * 0.002;

class FeResult : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    directory_ = new ScratchDirectory;
    const CaseSpec spec = read_case_string(kCase, "fe.toml");
    Simulation<3> simulation(build_model<3>(spec));
    ResultWriter<3> writer(directory_->path(), "fe", spec.output.interval, spec.title, kCase);
    std::vector<Observer<3>*> observers{&writer};
    run(simulation, std::span<Observer<3>* const>(observers));
  }
  static void TearDownTestSuite() {
    delete directory_;
    directory_ = nullptr;
  }
  static std::filesystem::path intact() { return directory_->path() / "fe.h5"; }
  /// A fresh copy of the intact result, to damage.
  std::filesystem::path copy() {
    const auto path = scratch_.path() / "result.h5";
    std::filesystem::copy_file(intact(), path, std::filesystem::copy_options::overwrite_existing);
    return path;
  }

  ScratchDirectory scratch_;
  static ScratchDirectory* directory_;
};
ScratchDirectory* FeResult::directory_ = nullptr;

using testing::names;
using testing::refusal;

const ResultField* find(const std::vector<ResultField>& fields, const std::string& name) {
  for (const ResultField& field : fields)
    if (field.name == name) return &field;
  return nullptr;
}

TEST_F(FeResult, TheMeshHasTheBoxsNodesAndHexahedra) {
  const ResultFile file(intact());
  ASSERT_EQ(file.fe_parts().size(), 1u);
  EXPECT_EQ(file.fe_parts()[0].name, "box");
  const ResultFeMesh mesh = file.read_fe_mesh("box");
  EXPECT_EQ(mesh.nodes, kNodes);
  EXPECT_EQ(mesh.elements, kElements);
  ASSERT_EQ(mesh.reference_positions.size(), 3 * kNodes);
  ASSERT_EQ(mesh.hexahedra.size(), 8 * kElements);
  const double box_max[3] = {0.004, 0.002, 0.002};
  for (std::size_t n = 0; n < kNodes; ++n)
    for (int d = 0; d < 3; ++d) {
      EXPECT_GE(mesh.reference_positions[3 * n + d], -1e-15);
      EXPECT_LE(mesh.reference_positions[3 * n + d], box_max[d] + 1e-15);
    }
  // Every node is used, and each hexahedron has eight distinct nodes.
  std::vector<int> used(kNodes, 0);
  for (std::size_t k = 0; k < kElements; ++k) {
    std::vector<std::int64_t> nodes(mesh.hexahedra.begin() + 8 * k,
                                    mesh.hexahedra.begin() + 8 * k + 8);
    for (std::int64_t n : nodes)
      used[static_cast<std::size_t>(n)] = 1;
    std::sort(nodes.begin(), nodes.end());
    EXPECT_EQ(std::unique(nodes.begin(), nodes.end()), nodes.end()) << "hexahedron " << k;
  }
  EXPECT_EQ(std::accumulate(used.begin(), used.end(), 0), static_cast<int>(kNodes));
  EXPECT_THROW(file.read_fe_mesh("block"), std::out_of_range);  // an SPH body, not an FE part
}

TEST_F(FeResult, TheFieldsOfAStepArePerNodeAndPerElementWithTheirUnits) {
  const ResultFile file(intact());
  ASSERT_EQ(file.step_count(), kLast + 1);
  const std::vector<ResultField> nodes = file.fe_fields(kLast, "box", FeCentre::nodes);
  const std::vector<ResultField> elements = file.fe_fields(kLast, "box", FeCentre::elements);
  for (const auto& [name, unit, rank] :
       std::vector<std::tuple<std::string, std::string, FieldRank>>{
           {"position", "m", FieldRank::vector},
           {"displacement", "m", FieldRank::vector},
           {"velocity", "m/s", FieldRank::vector},
           {"mass", "kg", FieldRank::scalar}}) {
    const ResultField* field = find(nodes, name);
    ASSERT_NE(field, nullptr) << name;
    EXPECT_EQ(field->unit, unit) << name;
    EXPECT_EQ(field->rank, rank) << name;
  }
  for (const auto& [name, unit, rank] :
       std::vector<std::tuple<std::string, std::string, FieldRank>>{
           {"stress", "Pa", FieldRank::tensor},
           {"von_mises_stress", "Pa", FieldRank::scalar},
           {"density", "kg/m^3", FieldRank::scalar}}) {
    const ResultField* field = find(elements, name);
    ASSERT_NE(field, nullptr) << name;
    EXPECT_EQ(field->unit, unit) << name;
    EXPECT_EQ(field->rank, rank) << name;
  }
  EXPECT_EQ(find(nodes, "stress"), nullptr);
  EXPECT_EQ(find(elements, "velocity"), nullptr);
}

TEST_F(FeResult, TheValuesAreTheMotionOfTheBox) {
  const ResultFile file(intact());
  const ResultFeMesh mesh = file.read_fe_mesh("box");
  double largest_displacement = 0.0;
  for (std::size_t step = 0; step <= kLast; ++step) {
    const FieldData x = file.read_fe_field(step, "box", FeCentre::nodes, "position");
    const FieldData u = file.read_fe_field(step, "box", FeCentre::nodes, "displacement");
    ASSERT_EQ(x.shape, (std::vector<std::size_t>{kNodes, 3}));
    ASSERT_EQ(u.shape, (std::vector<std::size_t>{kNodes, 3}));
    // x = X + u, to round-off of the positions.
    double largest = 0.0;
    for (std::size_t i = 0; i < 3 * kNodes; ++i) {
      EXPECT_NEAR(x.values[i], mesh.reference_positions[i] + u.values[i], 1e-17);
      largest = std::max(largest, std::abs(u.values[i]));
    }
    if (step == 0) {
      EXPECT_EQ(largest, 0.0);
    }
    largest_displacement = std::max(largest_displacement, largest);
    // The lumped masses (nodes) and the element masses both sum to the box's rho V.
    for (const FeCentre centre : {FeCentre::nodes, FeCentre::elements}) {
      const FieldData m = file.read_fe_field(step, "box", centre, "mass");
      ASSERT_EQ(m.shape.size(), 1u);
      EXPECT_EQ(m.shape[0], centre == FeCentre::nodes ? kNodes : kElements);
      EXPECT_NEAR(std::accumulate(m.values.begin(), m.values.end(), 0.0), kMass, 1e-12 * kMass);
    }
    const FieldData stress = file.read_fe_field(step, "box", FeCentre::elements, "stress");
    EXPECT_EQ(stress.shape, (std::vector<std::size_t>{kElements, 3, 3}));
  }
  // About 1 m/s over 2 us at the far corners.
  EXPECT_GT(largest_displacement, 1e-7);
  EXPECT_LT(largest_displacement, 1e-5);
  EXPECT_THROW(file.read_fe_field(kLast, "box", FeCentre::nodes, "stress"), std::out_of_range);
  EXPECT_THROW(file.read_fe_field(kLast, "plate", FeCentre::nodes, "position"), std::out_of_range);
  EXPECT_THROW(file.read_fe_field(kLast + 1, "box", FeCentre::nodes, "position"),
               std::out_of_range);
  const VerifyReport report = file.verify();
  EXPECT_EQ(report.checksummed, report.datasets);
}

TEST_F(FeResult, ANodeIndexOutOfRangeIsRefused) {
  const auto path = copy();
  testing::set_value(path, "/fe_parts/box/hexahedra", 13, static_cast<double>(kNodes));
  const ResultFile file(path);
  const std::string what = "node index 45 of hexahedron 1 is not in [0, 45)";
  EXPECT_TRUE(
      names(refusal([&] { file.read_fe_mesh("box"); }), path, "/fe_parts/box/hexahedra", what));
  EXPECT_TRUE(names(refusal([&] { file.verify(); }), path, "/fe_parts/box/hexahedra", what));
  const auto negative = scratch_.path() / "negative.h5";
  std::filesystem::copy_file(intact(), negative);
  testing::set_value(negative, "/fe_parts/box/hexahedra", 0, -1.0);
  EXPECT_TRUE(names(refusal([&] { ResultFile(negative).read_fe_mesh("box"); }), negative,
                    "/fe_parts/box/hexahedra", "node index -1 of hexahedron 0 is not in [0, 45)"));
}

TEST_F(FeResult, AFieldOfTheWrongShapeIsRefused) {
  const auto path = copy();
  testing::shorten_dataset(path, "/steps/000001/fe/box/nodes/displacement", 1);
  testing::shorten_dataset(path, "/steps/000002/fe/box/elements/von_mises_stress", 2);
  const ResultFile file(path);
  const std::string displacement = "/steps/000001/fe/box/nodes/displacement";
  EXPECT_TRUE(names(refusal([&] { file.fe_fields(1, "box", FeCentre::nodes); }), path, displacement,
                    "shape (44, 3), a vector field has (45, 3): FE part box has 45 nodes"));
  EXPECT_TRUE(names(refusal([&] { file.read_fe_field(1, "box", FeCentre::nodes, "position"); }),
                    path, displacement, "shape (44, 3)"));
  EXPECT_TRUE(names(refusal([&] { file.verify(1); }), path, displacement, "shape (44, 3)"));
  const std::string stress = "/steps/000002/fe/box/elements/von_mises_stress";
  EXPECT_TRUE(
      names(refusal([&] { file.read_fe_field(2, "box", FeCentre::elements, "von_mises_stress"); }),
            path, stress, "shape (14,), a scalar field has (16,): FE part box has 16 elements"));
  EXPECT_NO_THROW(file.read_fe_field(0, "box", FeCentre::nodes, "displacement"));
  EXPECT_NO_THROW(file.verify(0));
}

TEST_F(FeResult, AZeroMassAndFlippedBytesAreRefused) {
  const auto path = copy();
  testing::set_value(path, "/steps/000001/fe/box/nodes/mass", 7, 0.0);
  testing::flip_dataset_bytes(path, "/steps/000002/fe/box/elements/stress");
  const ResultFile file(path);
  EXPECT_TRUE(names(refusal([&] { file.read_fe_field(1, "box", FeCentre::nodes, "mass"); }), path,
                    "/steps/000001/fe/box/nodes/mass",
                    "value 0 at node index 7: masses must be finite and positive"));
  EXPECT_TRUE(names(refusal([&] { file.read_fe_field(2, "box", FeCentre::elements, "stress"); }),
                    path, "/steps/000002/fe/box/elements/stress",
                    "the Fletcher32 checksum does not match"));
  EXPECT_TRUE(names(refusal([&] { file.verify(2); }), path, "/steps/000002/fe/box/elements/stress",
                    "Fletcher32"));
}

}  // namespace
}  // namespace shard
