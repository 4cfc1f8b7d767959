// `shard export --csv`: header, one row per particle, exact values, step range and overwrite.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "result_test_support.hpp"
#include "shard/io/csv_export.hpp"
#include "shard/io/result_writer.hpp"

namespace shard {
namespace {

using testing::sample_particles;
using testing::ScratchDirectory;

std::vector<std::vector<std::string>> read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    std::string cell;
    while (std::getline(cells_in, cell, ','))
      cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

template <int Dim>
std::filesystem::path write_result(const ScratchDirectory& dir, std::size_t n,
                                   std::vector<Particles<Dim>>& steps) {
  ResultWriter<Dim> writer(dir.path(), "run", 0.1, "csv", "");
  for (int s = 0; s < 2; ++s) {
    steps.push_back(sample_particles<Dim>(n, 0.25 * s));
    Diagnostics d = measure_diagnostics(steps.back());
    d.time = 0.1 * s;
    d.step = s;
    writer.write_step(steps.back(), d, TimeStepVote{});
  }
  writer.finish(true);
  return writer.h5_path();
}

TEST(CsvExport, HeaderRowsAndValues2D) {
  ScratchDirectory dir;
  std::vector<Particles<2>> steps;
  const auto h5 = write_result<2>(dir, 5, steps);
  const auto csv = dir.path() / "last.csv";
  export_csv(h5, std::nullopt, csv);

  const auto rows = read_csv(csv);
  ASSERT_EQ(rows.size(), 6u);  // header + 5 particles
  const std::vector<std::string> header{"x[m]",
                                        "y[m]",
                                        "vx[m/s]",
                                        "vy[m/s]",
                                        "m[kg/m]",  // per metre of thickness in 2D
                                        "rho[kg/m^3]",
                                        "p[Pa]",
                                        "e[J/kg]",
                                        "h[m]",
                                        "c[m/s]",
                                        "body",
                                        "material",
                                        "id",
                                        "density_rate[kg/(m^3 s)]",
                                        "specific_internal_energy_rate[W/kg]",
                                        "artificial_viscous_pressure[Pa]",
                                        "equivalent_plastic_strain",
                                        "plastic_strain_rate[1/s]",
                                        "temperature[K]",
                                        "von_mises_stress[Pa]",
                                        "failure_damage",
                                        "tensile_damage",
                                        "activated_flaws",
                                        "lighting_time[s]",
                                        "detonation_velocity[m/s]",
                                        "burn_fraction",
                                        "smoothing_length_rate[m/s]",
                                        "continuum",
                                        "constraint",
                                        "stress_point"};
  EXPECT_EQ(rows[0], header);
  const Particles<2>& p = steps.back();  // nullopt: the last step
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), header.size());
    const std::vector<double> expected{p.x[i][0],
                                       p.x[i][1],
                                       p.v[i][0],
                                       p.v[i][1],
                                       p.m[i],
                                       p.rho[i],
                                       p.p[i],
                                       p.e[i],
                                       p.h[i],
                                       p.c[i],
                                       static_cast<double>(p.body[i]),
                                       static_cast<double>(p.material[i]),
                                       static_cast<double>(p.id[i]),
                                       p.drho[i],
                                       p.de[i],
                                       p.q[i],
                                       p.eps_p[i],
                                       p.eps_p_rate[i],
                                       p.T[i],
                                       p.sigma_eq[i],
                                       p.D_f[i],
                                       p.D_t[i],
                                       static_cast<double>(p.flaws_active[i]),
                                       p.lighting_time[i],
                                       p.detonation_velocity[i],
                                       p.burn_fraction[i],
                                       p.dh[i],
                                       static_cast<double>(p.continuum[i]),
                                       static_cast<double>(p.constraint[i]),
                                       static_cast<double>(p.stress_point[i])};
    for (std::size_t c = 0; c < header.size(); ++c)
      EXPECT_EQ(std::stod(row[c]), expected[c]) << header[c] << " of particle " << i;
  }
  EXPECT_EQ(rows[1][10].find('.'), std::string::npos) << "integers print without a fraction";
}

TEST(CsvExport, ColumnsFollowTheDimension) {
  {
    ScratchDirectory dir;
    std::vector<Particles<1>> steps;
    const auto h5 = write_result<1>(dir, 3, steps);
    export_csv(h5, 0, dir.path() / "one.csv");
    const auto rows = read_csv(dir.path() / "one.csv");
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(std::vector<std::string>(rows[0].begin(), rows[0].begin() + 3),
              (std::vector<std::string>{"x[m]", "vx[m/s]", "m[kg/m^2]"}));  // per m^2 in 1D
    EXPECT_EQ(std::stod(rows[1][0]), steps[0].x[0][0]);                     // step 0, not the last
  }
  {
    ScratchDirectory dir;
    std::vector<Particles<3>> steps;
    const auto h5 = write_result<3>(dir, 2, steps);
    export_csv(h5, 1, dir.path() / "three.csv");
    const auto rows = read_csv(dir.path() / "three.csv");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(std::vector<std::string>(rows[0].begin(), rows[0].begin() + 7),
              (std::vector<std::string>{"x[m]", "y[m]", "z[m]", "vx[m/s]", "vy[m/s]", "vz[m/s]",
                                        "m[kg]"}));
    EXPECT_EQ(std::stod(rows[2][5]), steps[1].v[1][2]);
  }
}

TEST(CsvExport, StepOutOfRangeGivesTheValidRange) {
  ScratchDirectory dir;
  std::vector<Particles<2>> steps;
  const auto h5 = write_result<2>(dir, 2, steps);
  for (long bad : {2L, -1L}) {
    try {
      export_csv(h5, bad, dir.path() / "bad.csv");
      FAIL() << "step " << bad << " was accepted";
    } catch (const std::out_of_range& error) {
      EXPECT_NE(std::string(error.what()).find("0..1"), std::string::npos) << error.what();
    }
  }
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad.csv"));
}

TEST(CsvExport, RefusesToOverwriteUnlessAsked) {
  ScratchDirectory dir;
  std::vector<Particles<2>> steps;
  const auto h5 = write_result<2>(dir, 2, steps);
  const auto csv = dir.path() / "out.csv";
  {
    std::ofstream existing(csv);
    existing << "keep me\n";
  }
  try {
    export_csv(h5, std::nullopt, csv);
    FAIL() << "overwrote an existing CSV";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(csv.string()), std::string::npos) << error.what();
  }
  EXPECT_EQ(read_csv(csv).size(), 1u);
  export_csv(h5, std::nullopt, csv, /*overwrite=*/true);
  EXPECT_EQ(read_csv(csv).size(), 3u);
}

}  // namespace
}  // namespace shard
