#include "shard/io/fragment_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <stdexcept>
#include <string>
#include <vector>

#include "shard/damage/mott_fit.hpp"
#include "shard/io/result_file.hpp"

namespace shard {

namespace {
std::size_t resolve_step(const ResultFile& file, std::optional<long> step) {
  const std::size_t count = file.step_count();
  if (count == 0) throw std::out_of_range(file.path().string() + " has no output step");
  if (!step) return count - 1;
  if (*step < 0 || static_cast<std::size_t>(*step) >= count)
    throw std::out_of_range("output step " + std::to_string(*step) + " is not in " +
                            file.path().string() + " (it has steps 0 to " +
                            std::to_string(count - 1) + ")");
  return static_cast<std::size_t>(*step);
}
}  // namespace

void print_fragment_report(const std::filesystem::path& h5, const FragmentReportOptions& options,
                           std::ostream& out) {
  const ResultFile file(h5);
  const std::size_t step = resolve_step(file, options.step);
  const DiagnosticsTable table = file.read_fragments(step);
  if (table.columns.empty())
    throw std::runtime_error(h5.string() + ": output step " + std::to_string(step) +
                             " has no fragment table (the run had no material with pair damage)");
  const int dim = file.dimension();
  const std::size_t body = table.column("body"), count = table.column("particle_count"),
                    mass = table.column("mass"), radius = table.column("radius_of_gyration");
  const std::size_t centroid = table.column("centroid.x"), velocity = table.column("velocity.x");
  const std::string mass_unit = table.units[mass];

  const FieldData particle_mass = file.read_field(step, "mass");
  const double particles_total =
      std::accumulate(particle_mass.values.begin(), particle_mass.values.end(), 0.0);
  double fragments_total = 0.0;
  for (std::size_t r = 0; r < table.rows; ++r)
    fragments_total += table.at(r, mass);

  const auto old_flags = out.flags();
  const auto old_precision = out.precision();
  out << "fragments of " << h5.string() << ", output step " << step
      << " (t = " << std::setprecision(6) << file.time(step) << " s)\n";
  out << "  " << table.rows << " fragments, mass " << std::setprecision(10) << fragments_total
      << ' ' << mass_unit << " (the particles': " << particles_total << ' ' << mass_unit
      << ", relative difference " << std::setprecision(3)
      << (particles_total > 0 ? (fragments_total - particles_total) / particles_total : 0.0)
      << ")\n";
  // The fragments the listing covers (every one, or the body's) and their mass, which the mass
  // fractions below are of.
  const auto listed_row = [&](std::size_t r) {
    return !options.body || table.at(r, body) == static_cast<double>(*options.body);
  };
  std::size_t listed = 0;
  double covered = options.body ? 0.0 : particles_total;
  for (std::size_t r = 0; r < table.rows; ++r)
    if (listed_row(r)) {
      ++listed;
      if (options.body) covered += table.at(r, mass);
    }
  if (options.body)
    out << "  " << listed << " of them of body " << *options.body << ", mass "
        << std::setprecision(10) << covered << ' ' << mass_unit << '\n';
  const char* axes[] = {"x", "y", "z"};
  out << "  " << std::setw(6) << "rank" << std::setw(6) << "body" << std::setw(10) << "particles"
      << std::setw(13) << std::string("mass[").append(mass_unit).append("]");
  for (int d = 0; d < dim; ++d)
    out << std::setw(13) << std::string(axes[d]).append("[m]");
  for (int d = 0; d < dim; ++d)
    out << std::setw(12) << std::string("v").append(axes[d]).append("[m/s]");
  out << std::setw(12) << "|v|[m/s]" << std::setw(13) << "radius[m]" << '\n';
  const std::size_t shown = options.rows == 0 ? listed : std::min(options.rows, listed);
  out << std::setprecision(5);
  for (std::size_t r = 0, printed = 0; r < table.rows && printed < shown; ++r) {
    if (!listed_row(r)) continue;
    ++printed;
    out << "  " << std::setw(6) << r << std::setw(6) << table.at(r, body) << std::setw(10)
        << table.at(r, count) << std::setw(13) << table.at(r, mass);
    for (int d = 0; d < dim; ++d)
      out << std::setw(13) << table.at(r, centroid + static_cast<std::size_t>(d));
    double speed2 = 0.0;
    for (int d = 0; d < dim; ++d) {
      const double v = table.at(r, velocity + static_cast<std::size_t>(d));
      speed2 += v * v;
      out << std::setw(12) << v;
    }
    out << std::setw(12) << std::sqrt(speed2) << std::setw(13) << table.at(r, radius) << '\n';
  }
  if (shown < listed) out << "  ... " << listed - shown << " lighter fragments\n";

  // The cumulative distribution at a few masses, and the fit.
  std::vector<double> fitted;
  for (std::size_t r = 0; r < table.rows; ++r)
    if (table.at(r, count) >= static_cast<double>(options.min_particles) && listed_row(r))
      fitted.push_back(table.at(r, mass));
  out << "  cumulative distribution N(>=m), fragments of at least " << options.min_particles
      << " particle(s)";
  if (options.body) out << " of body " << *options.body;
  out << ":\n";
  out << "  " << std::setw(13) << std::string("m[").append(mass_unit).append("]") << std::setw(10)
      << "N(>=m)" << std::setw(16) << "mass fraction" << '\n';
  double cumulative = 0.0;
  const std::size_t n = fitted.size();
  const std::size_t stride = std::max<std::size_t>(1, n / 10);
  for (std::size_t k = 0; k < n; ++k) {
    cumulative += fitted[k];
    if (k % stride == 0 || k + 1 == n)
      out << "  " << std::setw(13) << fitted[k] << std::setw(10) << k + 1 << std::setw(16)
          << cumulative / covered << '\n';
  }
  const MottFit fit = fit_mott_distribution(fitted);
  if (fit.valid) {
    out << "  Mott fit N(>m) = N0 exp(-(2 m / m0)^(1/2)) over " << fit.fragments
        << " fragments: m0 = " << fit.m0 << ' ' << mass_unit << ", N0 = " << fit.N0
        << ", r = " << std::setprecision(4) << fit.correlation << std::setprecision(5)
        << "; mean fragment mass " << fit.mean_mass << ' ' << mass_unit << '\n';
  } else {
    out << "  Mott fit: too few fragments (" << fit.fragments
        << "; at least 3 of different masses)\n";
  }
  out.flags(old_flags);
  out.precision(old_precision);
}

}  // namespace shard
