// The run estimate (preprocessor/run_estimate.hpp) against the model the case builder makes: the
// particle count of each body, and the memory a built and stepped Simulation holds (the growth
// of the resident set), for boxes and round shapes in 1D, 2D and 3D and every formulation.

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>

#include "geometry_test_support.hpp"
#include "shard/case/case_reader.hpp"
#include "shard/preprocessor/available_memory.hpp"
#include "shard/preprocessor/case_builder.hpp"
#include "shard/preprocessor/fill_estimate.hpp"
#include "shard/preprocessor/geometry.hpp"
#include "shard/preprocessor/memory_check.hpp"
#include "shard/preprocessor/particle_set_file.hpp"
#include "shard/preprocessor/run_estimate.hpp"
#include "shard/simulation/simulation.hpp"

namespace shard {
namespace {

/// The resident set of this process, bytes (/proc/self/statm, second field, in pages).
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  double size = 0.0, resident = 0.0;
  statm >> size >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

std::string case_text(int dimension, const std::string& formulation, double eta,
                      const std::string& material, const std::string& shape, double spacing,
                      const std::string& extra = "") {
  return "[run]\ndimension = " + std::to_string(dimension) + "\nend_time = 1e-5\nformulation = \"" +
         formulation + "\"\nsmoothing_length_factor = " + std::to_string(eta) + "\n" + extra +
         "\n[[materials]]\nname = \"solid\"\n" + material + "\n[[bodies]]\nname = \"b\"\n" +
         "material = \"solid\"\nspacing = " + std::to_string(spacing) + "\nshape = " + shape +
         "\n\n[output]\ninterval = 1e-6\n";
}

const std::string kSteel =
    "eos = \"linear\"\nstrength = \"elastic\"\nparameters = { density = 7850, "
    "linear.bulk_modulus = 160e9, elastic.shear_modulus = 80e9 }\n";

struct Measured {
  double particles = 0.0;
  double bytes = 0.0;  ///< resident growth
};

template <int Dim>
Measured measure(const CaseSpec& spec) {
  const double before = resident_bytes();
  Simulation<Dim> simulation(build_model<Dim>(spec));
  simulation.step();
  simulation.step();
  return {static_cast<double>(simulation.particles().size()), resident_bytes() - before};
}

Measured measure(const CaseSpec& spec) {
  switch (spec.run.dimension) {
    case 1:
      return measure<1>(spec);
    case 2:
      return measure<2>(spec);
    default:
      return measure<3>(spec);
  }
}

/// The estimated particles of the case's one body against the model the case builder makes.
template <int Dim>
void expect_count(const std::string& text, double tolerance) {
  const CaseSpec spec = read_case_string(text, "case.toml");
  const RunEstimate estimate = estimate_run(spec);
  const double built = static_cast<double>(build_model<Dim>(spec).particles.size());
  std::cout << "estimated " << estimate.particles << " particles, built " << built << "\n";
  EXPECT_NEAR(estimate.particles / built, 1.0, tolerance) << text;
}

TEST(RunEstimate, ParticlesOfBoxesAreExact) {
  expect_count<3>(case_text(3, "standard", 1.3, kSteel,
                            "{ type = \"box\", min = [0, 0, 0], max = [0.1, 0.05, 0.02] }", 0.003),
                  0.0);
  expect_count<2>(case_text(2, "standard", 1.3, kSteel,
                            "{ type = \"plate\", centre = [0, 0], size = [0.3, 0.1] }", 0.004),
                  0.0);
  expect_count<1>(
      case_text(1, "standard", 1.3, kSteel, "{ type = \"box\", min = [0], max = [0.1] }", 0.0007),
      0.0);
  // Stress-point: the nodes of the cells and 2^Dim stress points in each.
  expect_count<2>(case_text(2, "stress-point", 1.3, kSteel,
                            "{ type = \"box\", min = [0, 0], max = [0.1, 0.05] }", 0.002,
                            "[artificial_viscosity]\ntype = \"von-neumann-richtmyer\"\n"),
                  0.0);
}

TEST(RunEstimate, ParticlesOfRoundShapesWithinTwoPercent) {
  // Volume over the volume of a lattice point: the boundary layer the lattice cannot resolve is
  // the error (docs/preprocessor.md, "Primitive shapes": 0.1 % to 1 % at these resolutions).
  expect_count<3>(case_text(3, "standard", 1.3, kSteel,
                            "{ type = \"sphere\", centre = [0, 0, 0], radius = 0.01, fill = "
                            "\"hcp\" }",
                            0.0005),
                  0.02);
  expect_count<3>(case_text(3, "standard", 1.3, kSteel,
                            "{ type = \"cylinder\", centre = [0, 0, 0], axis = \"z\", radius = "
                            "0.01, length = 0.02, fill = \"polar\" }",
                            0.0005),
                  0.02);
  expect_count<2>(case_text(2, "standard", 1.3, kSteel,
                            "{ type = \"annulus\", centre = [0, 0], outer_radius = 0.04, "
                            "inner_radius = 0.03 }",
                            0.0005),
                  0.02);
}

TEST(RunEstimate, SymmetryPlanesKeepTheModelledSide) {
  // An eighth of a ball centred on three symmetry planes.
  std::string planes;
  for (const char* normal : {"[1, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"})
    planes += std::string("\n[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0, 0]\n") +
              "normal = " + normal + "\n";
  expect_count<3>(case_text(3, "standard", 1.3, kSteel,
                            "{ type = \"sphere\", centre = [0, 0, 0], radius = 0.01 }", 0.0005) +
                      planes,
                  0.03);
}

TEST(RunEstimate, ParticlesOfGeometryFilesFromTheirVolume) {
  // A closed STL (a box turned about z, so that its lattice is not aligned with it), filled by
  // shard fill's path (estimate_fill, then fill_shape) and as a case's file shape.
  test::ScratchDirectory dir;
  test::write_text(dir / "box.stl", test::stl_text(test::box_surface({0, 0, 0}, {1, 2, 3})));
  GeometryOptions options;
  options.placement.rotate_deg = {0.0, 0.0, 30.0};
  const Geometry geometry = load_geometry(dir / "box.stl", options);
  for (const FillMethod method : {FillMethod::lattice, FillMethod::hcp}) {
    const FillEstimate estimate = estimate_fill(geometry, method, 0.05);
    const double filled = static_cast<double>(fill_shape(geometry, method, 0.05).x.size());
    std::cout << "fill: estimated " << estimate.particles << " particles, filled " << filled
              << "\n";
    EXPECT_NEAR(estimate.particles / filled, 1.0, 0.02);
    // The bounding box's lattice points (the turned box's box is 1.73 times its volume) and
    // 80 bytes a particle.
    EXPECT_GT(estimate.bytes, 80.0 * estimate.particles);
  }
  expect_count<3>(case_text(3, "standard", 1.3, kSteel,
                            "{ type = \"file\", path = \"" + (dir / "box.stl").string() +
                                "\", rotate_deg = [0, 0, 30], fill = \"hcp\" }",
                            0.05),
                  0.02);
  // A particle set gives its own count.
  write_particle_set(dir / "box.h5", fill_shape(geometry, FillMethod::lattice, 0.05),
                     {"box.stl", "lattice", 1.0, to_string(geometry.volume_source)}, false);
  const std::string set_case =
      "[run]\ndimension = 3\nend_time = 1e-5\n\n[[materials]]\nname = \"solid\"\n" + kSteel +
      "\n[[bodies]]\nname = \"b\"\nmaterial = \"solid\"\nshape = { type = \"particles\", path = "
      "\"" +
      (dir / "box.h5").string() + "\" }\n";
  expect_count<3>(set_case, 0.0);
}

TEST(RunEstimate, FirstTimeStepIsTheCourantLimitAtRest) {
  const CaseSpec spec = read_case_string(
      case_text(3, "standard", 1.3, kSteel,
                "{ type = \"box\", min = [0, 0, 0], max = [0.01, 0.01, 0.01] }", 0.001),
      "case.toml");
  const RunEstimate estimate = estimate_run(spec);
  const Simulation<3> simulation(build_model<3>(spec));
  // c0 = sqrt((K + 4 G / 3) / rho), the longitudinal speed of the elastic solid; h = 1.3 x 1 mm.
  EXPECT_NEAR(estimate.bodies[0].sound_speed / std::sqrt((160e9 + 4.0 / 3.0 * 80e9) / 7850), 1.0,
              1e-12);
  EXPECT_NEAR(estimate.first_time_step / simulation.last_vote().dt, 1.0, 1e-12);
  EXPECT_EQ(estimate.steps, std::ceil(1e-5 / estimate.first_time_step));
  EXPECT_EQ(estimate.output_steps, 11);  // every 1e-6 s to 1e-5 s
}

/// The memory of a built and stepped Simulation (the growth of the resident set) against the
/// estimate, within `tolerance` (measured: 0.2 % to 2.5 %).
void expect_memory(const std::string& text, double tolerance) {
#if defined(__SANITIZE_ADDRESS__)
  constexpr bool kAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  constexpr bool kAddressSanitizer = true;
#else
  constexpr bool kAddressSanitizer = false;
#endif
#else
  constexpr bool kAddressSanitizer = false;
#endif
  // Under AddressSanitizer the resident set holds its shadow memory and quarantine as well.
  if (kAddressSanitizer) GTEST_SKIP() << "the resident set under AddressSanitizer is not the run's";
  const CaseSpec spec = read_case_string(text, "case.toml");
  const RunEstimate estimate = estimate_run(spec);
  const Measured measured = measure(spec);
  std::cout << spec.run.dimension << "D " << kFormulationNames.name(spec.run.formulation) << ": "
            << measured.particles << " particles (estimate " << estimate.particles << "), "
            << measured.bytes / measured.particles << " bytes a particle (estimate "
            << estimate.bytes_per_particle() << ")\n";
  EXPECT_NEAR(estimate.particles / measured.particles, 1.0, 0.02);
  EXPECT_NEAR(estimate.memory_bytes / measured.bytes, 1.0, tolerance);
}

// The calibration of kOtherBytes and kBondBytesPerNeighbour (run_estimate.cpp), one case a
// process: SHARD_ESTIMATE_CASE names a case file; prints the resident growth of its built and
// twice-stepped Simulation per particle, less the fields, and the estimate's interior neighbours.
// Run with --gtest_also_run_disabled_tests --gtest_filter=RunEstimate.DISABLED_MeasureOtherBytes.
TEST(RunEstimate, DISABLED_MeasureOtherBytes) {
  const char* path = std::getenv("SHARD_ESTIMATE_CASE");
  if (!path) GTEST_SKIP() << "SHARD_ESTIMATE_CASE names no case file";
  const CaseSpec spec = read_case_file(path);
  const Measured measured = measure(spec);
  const int dim = spec.run.dimension;
  std::printf(
      "%dD %s, eta %.2f: %.0f particles, %.1f bytes a particle besides the %.0f of the "
      "fields, %.2f interior neighbours\n",
      dim, std::string(kFormulationNames.name(spec.run.formulation)).c_str(),
      spec.run.smoothing_length_factor, measured.particles,
      measured.bytes / measured.particles - particle_field_bytes(dim), particle_field_bytes(dim),
      neighbours_per_particle(dim, spec.run.smoothing_length_factor, spec.run.neighbour_skin));
}

// Samples apart from the calibration's (boxes at eta 1.2 and 1.5): other shapes and sizes at the
// default eta 1.3. Each test is a process of its own (gtest_discover_tests), so the resident
// growth is this model's.
TEST(RunEstimate, MemoryOf3dStandardSphere) {
  expect_memory(
      case_text(3, "standard", 1.3, kSteel,
                "{ type = \"sphere\", centre = [0, 0, 0], radius = 0.01, fill = \"hcp\" }", 0.0004),
      0.1);
}

TEST(RunEstimate, MemoryOf3dTotalLagrangianCylinder) {
  expect_memory(case_text(3, "total-lagrangian", 1.3, kSteel,
                          "{ type = \"cylinder\", centre = [0, 0, 0], axis = \"z\", radius = 0.01, "
                          "length = 0.03, fill = \"polar\" }",
                          0.0006),
                0.1);
}

TEST(RunEstimate, MemoryOf2dCnsphDisc) {
  expect_memory(case_text(2, "cnsph", 1.3, kSteel,
                          "{ type = \"disc\", centre = [0, 0], radius = 0.1 }", 0.0007),
                0.1);
}

TEST(RunEstimate, MemoryOf1dMovingReferentialBar) {
  expect_memory(case_text(1, "moving-referential", 1.3, kSteel,
                          "{ type = \"box\", min = [0], max = [1] }", 1.5e-5),
                0.1);
}

TEST(RunEstimate, MemoryOf2dStandardPlateWithPairDamage) {
  // The bonds of damage: 76 bytes a neighbour more than the plate without damage.
  const std::string damage =
      "preset = \"al-6061-t6\"\n\n[materials.damage]\ncriterion = \"strain\"\nstrain = 0.1\n"
      "weibull_modulus = 8.0\nseed = 1\n";
  const CaseSpec spec =
      read_case_string(case_text(2, "standard", 1.3, damage,
                                 "{ type = \"box\", min = [0, 0], max = [1, 0.5] }", 0.004),
                       "case.toml");
  EXPECT_TRUE(estimate_run(spec).bonds);
  expect_memory(case_text(2, "standard", 1.3, damage,
                          "{ type = \"box\", min = [0, 0], max = [1, 0.5] }", 0.004),
                0.1);
}

// The result's size counts the fields [output].fields writes: a selection writes less than all,
// and adding the velocity (3 doubles) to it adds 24 bytes a particle and output step.
TEST(RunEstimate, TheOutputCountsTheSelectedFields) {
  const std::string text =
      case_text(3, "standard", 1.3, kSteel,
                "{ type = \"box\", min = [0, 0, 0], max = [0.01, 0.01, 0.01] }", 0.001);
  const auto with_fields = [&](const std::string& fields) {
    const std::string selected =
        text.substr(0, text.find("interval = 1e-6")) + "fields = " + fields + "\ninterval = 1e-6\n";
    return estimate_run(read_case_string(selected, "case.toml"));
  };
  const RunEstimate all = estimate_run(read_case_string(text, "case.toml"));
  const RunEstimate pressure = with_fields("[\"pressure\"]");
  const RunEstimate both = with_fields("[\"pressure\", \"velocity\"]");
  EXPECT_LT(pressure.output_bytes, 0.5 * all.output_bytes);
  EXPECT_GT(pressure.output_bytes, 0.0);
  EXPECT_DOUBLE_EQ(both.output_bytes - pressure.output_bytes,
                   24.0 * all.particles * all.output_steps);
  EXPECT_EQ(pressure.memory_bytes, all.memory_bytes);  // the run holds every field
}

TEST(RunEstimate, ImpossibleBoxIsRefusedFromItsEstimateAlone) {
  // 1e12 particles: a cubic metre at 0.1 mm. Had anything been allocated for them the test would
  // fail with std::bad_alloc or be killed; the estimate takes microseconds.
  const auto start = std::chrono::steady_clock::now();
  const CaseSpec spec =
      read_case_string(case_text(3, "standard", 1.3, kSteel,
                                 "{ type = \"box\", min = [0, 0, 0], max = [1, 1, 1] }", 1e-4),
                       "huge.toml");
  const RunEstimate estimate = estimate_run(spec);
  EXPECT_EQ(estimate.particles, 1e12);
  const MemoryNeed need{"the case huge.toml", estimate.particles, estimate.memory_bytes,
                        estimate.bytes_per_particle()};
  try {
    check_memory(need, 16e9);
    FAIL() << "not refused";
  } catch (const MemoryRefusal& refusal) {
    const std::string message = refusal.what();
    EXPECT_NE(message.find("the case huge.toml needs about 1.48e+03 TB of memory for 1e+12 "
                           "particles (1478 bytes a particle), more than the 16 GB available"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("--no-memory-check"), std::string::npos) << message;
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 5.0);
  // What fits, and a machine without the figure, are not refused.
  EXPECT_NO_THROW(check_memory(need, 2e15));
  EXPECT_NO_THROW(check_memory(need, std::nullopt));
}

TEST(RunEstimate, MemAvailableFromMeminfo) {
  EXPECT_EQ(parse_mem_available("MemTotal:       32594512 kB\nMemFree:         1554224 kB\n"
                                "MemAvailable:   22761516 kB\nBuffers:          512 kB\n"),
            22761516.0 * 1024.0);
  EXPECT_EQ(parse_mem_available("MemTotal:       32594512 kB\nMemFree:         1554224 kB\n"),
            std::nullopt);
  EXPECT_EQ(parse_mem_available("MemAvailable:   lots\n"), std::nullopt);
  EXPECT_EQ(parse_mem_available(""), std::nullopt);
  // This machine's (Linux) has it, and it is positive.
  const std::optional<double> here = available_memory_bytes();
  ASSERT_TRUE(here.has_value());
  EXPECT_GT(*here, 0.0);
}

TEST(RunEstimate, FormatBytes) {
  EXPECT_EQ(format_bytes(512), "512 B");
  EXPECT_EQ(format_bytes(3200), "3.2 kB");
  EXPECT_EQ(format_bytes(7.45e9), "7.45 GB");
}

// An FE body (discretisation = "fe"): its hexahedra and nodes are counted exactly (the builder's
// mesh), not as particles, and the memory of a built and stepped Simulation holding it is the
// estimate's (the per-element and per-node bytes of run_estimate.hpp) within 25 %.
TEST(RunEstimate, FeBodiesAreCountedAsElementsAndNodes) {
  std::string text =
      case_text(3, "standard", 1.3, kSteel,
                "{ type = \"box\", min = [0, 0, 0], max = [0.04, 0.04, 0.01] }", 0.0005);
  text.replace(text.find("spacing = "), 0, "discretisation = \"fe\"\n");
  const CaseSpec spec = read_case_string(text, "case.toml");
  const RunEstimate estimate = estimate_run(spec);
  const Model<3> model = build_model<3>(spec);
  ASSERT_EQ(model.fe_bodies.size(), 1u);
  EXPECT_EQ(estimate.particles, 0.0);
  EXPECT_EQ(estimate.fe_elements, static_cast<double>(model.fe_bodies[0].mesh.element_count()));
  EXPECT_EQ(estimate.fe_nodes, static_cast<double>(model.fe_bodies[0].mesh.node_count()));
  EXPECT_EQ(estimate.bodies[0].elements, 80.0 * 80.0 * 20.0);
  // The element step, 0.9 l / c with c the longitudinal speed sqrt((K + 4 G / 3) / rho).
  EXPECT_NEAR(estimate.first_time_step, 0.9 * 0.0005 / std::sqrt((160e9 + 4.0 / 3.0 * 80e9) / 7850),
              1e-3 * estimate.first_time_step);
  const double before = resident_bytes();
  Simulation<3> simulation(build_model<3>(spec));
  simulation.step();
  simulation.step();
  const double grown = resident_bytes() - before;
  std::cout << "FE box: " << estimate.fe_elements << " hexahedra, estimate "
            << estimate.memory_bytes / 1e6 << " MB, resident growth " << grown / 1e6 << " MB\n";
  EXPECT_NEAR(estimate.memory_bytes / grown, 1.0, 0.25);
}

// A 2D file (a disc of radius 0.01 m as a `.geo`) on a symmetry line through its centre: the
// estimate counts the half the builder keeps, for the lattice fill (cut at the line) and the
// relaxed one (filled on the half only), within 3 % (the half's lattice count against half the
// area over s^2, 40 spacings across). Last in the file: run before the resident-set measurements
// in one process (the binary run whole, not through ctest), its Gmsh import made three of them
// fail (their resident growth fell short of the estimate).
TEST(RunEstimate, SymmetryLinesKeepTheModelledSideOf2dFiles) {
  test::ScratchDirectory dir;
  test::write_text(dir / "disc.geo", "SetFactory(\"OpenCASCADE\");\nDisk(1) = {0, 0, 0, 0.01};\n");
  const std::string line =
      "\n[[boundaries]]\ntype = \"symmetry-plane\"\npoint = [0, 0]\nnormal = [1, 0]\n";
  for (const std::string fill : {"lattice", "relaxed"})
    expect_count<2>(case_text(2, "standard", 1.3, kSteel,
                              "{ type = \"file\", path = \"" + (dir / "disc.geo").string() +
                                  "\", fill = \"" + fill + "\" }",
                              0.0005) +
                        line,
                    0.03);
}

}  // namespace
}  // namespace shard
