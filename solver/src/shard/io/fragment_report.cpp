#include "shard/io/fragment_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>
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

/// The fragment table of the step, after the whole step is checked (ResultFile::verify: its
/// fragment table, the particles' masses and fragment indices, and every other dataset). Throws
/// std::runtime_error when the step has none (a run without pair damage).
DiagnosticsTable read_checked_fragments(const ResultFile& file, std::size_t step) {
  file.verify(step);
  DiagnosticsTable table = file.read_fragments(step);
  if (table.columns.empty())
    throw std::runtime_error(file.path().string() + ": output step " + std::to_string(step) +
                             " has no fragment table (the run had no material with pair damage)");
  return table;
}

/// The index of the body `body` names: a name among the file's body names, or an index below the
/// body count (any index for a file without names). Throws std::invalid_argument listing the
/// bodies otherwise.
long resolve_body(const ResultFile& file, const std::string& body) {
  const std::vector<std::string>& names = file.body_names();
  for (std::size_t b = 0; b < names.size(); ++b)
    if (names[b] == body) return static_cast<long>(b);
  std::size_t parsed = 0;
  long index = -1;
  try {
    index = std::stol(body, &parsed);
  } catch (const std::exception&) {
    parsed = 0;
  }
  // A file written before the names were recorded takes any index.
  if (parsed == body.size() && index >= 0 &&
      (names.empty() || static_cast<std::size_t>(index) < names.size()))
    return index;
  std::string known;
  for (std::size_t b = 0; b < names.size(); ++b)
    known += (b ? ", " : "") + std::to_string(b) + " '" + names[b] + "'";
  throw std::invalid_argument("--body " + body + ": " + file.path().string() +
                              (names.empty() ? " names no bodies: give the body's index"
                                             : " has no such body (its bodies: " + known + ")"));
}

/// One output step's fragment table, with what the report lists of it.
struct FragmentListing {
  const DiagnosticsTable& table;
  const FragmentReportOptions& options;
  std::optional<long> body_index;  ///< the body whose fragments are listed; none: all
  std::string body_label;          ///< "body 1 'target'"
  int dim;
  std::size_t body, count, mass, radius, centroid, velocity;  ///< the table's columns
  std::string mass_unit;
  double particles_total = 0.0;  ///< the mass of every particle of the step
  std::size_t listed = 0;        ///< the fragments listed: every one, or those of the body
  double covered = 0.0;          ///< their mass, which the mass fractions are of

  FragmentListing(const DiagnosticsTable& fragments, const FragmentReportOptions& report,
                  std::optional<long> body_of_listing, std::string label, int dimension,
                  double particle_mass)
      : table(fragments),
        options(report),
        body_index(body_of_listing),
        body_label(std::move(label)),
        dim(dimension),
        body(fragments.column("body")),
        count(fragments.column("particle_count")),
        mass(fragments.column("mass")),
        radius(fragments.column("radius_of_gyration")),
        centroid(fragments.column("centroid.x")),
        velocity(fragments.column("velocity.x")),
        mass_unit(fragments.units[mass]),
        particles_total(particle_mass) {
    covered = body_index ? 0.0 : particles_total;
    for (std::size_t r = 0; r < table.rows; ++r)
      if (listed_row(r)) {
        ++listed;
        if (body_index) covered += table.at(r, mass);
      }
  }
  bool listed_row(std::size_t r) const {
    return !body_index || table.at(r, body) == static_cast<double>(*body_index);
  }
};

/// The count and mass of the fragments against the particles' (and the body's, when asked for).
void print_totals(const FragmentListing& f, std::ostream& out) {
  double fragments_total = 0.0;
  for (std::size_t r = 0; r < f.table.rows; ++r)
    fragments_total += f.table.at(r, f.mass);
  out << "  " << f.table.rows << " fragments, mass " << std::setprecision(10) << fragments_total
      << ' ' << f.mass_unit << " (the particles': " << f.particles_total << ' ' << f.mass_unit
      << ", relative difference " << std::setprecision(3)
      << (f.particles_total > 0 ? (fragments_total - f.particles_total) / f.particles_total : 0.0)
      << ")\n";
  if (f.body_index)
    out << "  " << f.listed << " of them of " << f.body_label << ", mass " << std::setprecision(10)
        << f.covered << ' ' << f.mass_unit << '\n';
}

/// The listed fragments, heaviest first, up to options.rows of them.
void print_fragment_rows(const FragmentListing& f, std::ostream& out) {
  const DiagnosticsTable& table = f.table;
  const char* axes[] = {"x", "y", "z"};
  out << "  " << std::setw(6) << "rank" << std::setw(6) << "body" << std::setw(10) << "particles"
      << std::setw(13) << std::string("mass[").append(f.mass_unit).append("]");
  for (int d = 0; d < f.dim; ++d)
    out << std::setw(13) << std::string(axes[d]).append("[m]");
  for (int d = 0; d < f.dim; ++d)
    out << std::setw(12) << std::string("v").append(axes[d]).append("[m/s]");
  out << std::setw(12) << "|v|[m/s]" << std::setw(13) << "radius[m]" << '\n';
  const std::size_t shown = f.options.rows == 0 ? f.listed : std::min(f.options.rows, f.listed);
  out << std::setprecision(5);
  for (std::size_t r = 0, printed = 0; r < table.rows && printed < shown; ++r) {
    if (!f.listed_row(r)) continue;
    ++printed;
    out << "  " << std::setw(6) << r << std::setw(6) << table.at(r, f.body) << std::setw(10)
        << table.at(r, f.count) << std::setw(13) << table.at(r, f.mass);
    for (int d = 0; d < f.dim; ++d)
      out << std::setw(13) << table.at(r, f.centroid + static_cast<std::size_t>(d));
    double speed2 = 0.0;
    for (int d = 0; d < f.dim; ++d) {
      const double v = table.at(r, f.velocity + static_cast<std::size_t>(d));
      speed2 += v * v;
      out << std::setw(12) << v;
    }
    out << std::setw(12) << std::sqrt(speed2) << std::setw(13) << table.at(r, f.radius) << '\n';
  }
  if (shown < f.listed) out << "  ... " << f.listed - shown << " lighter fragments\n";
}

/// The cumulative distribution N(>=m) at a few masses and Mott's fit to it (damage/mott_fit.hpp),
/// over the listed fragments of at least options.min_particles particles.
void print_distribution_and_fit(const FragmentListing& f, std::ostream& out) {
  std::vector<double> fitted;
  for (std::size_t r = 0; r < f.table.rows; ++r)
    if (f.table.at(r, f.count) >= static_cast<double>(f.options.min_particles) && f.listed_row(r))
      fitted.push_back(f.table.at(r, f.mass));
  out << "  cumulative distribution N(>=m), fragments of at least " << f.options.min_particles
      << " particle(s)";
  if (f.body_index) out << " of " << f.body_label;
  out << ":\n";
  out << "  " << std::setw(13) << std::string("m[").append(f.mass_unit).append("]") << std::setw(10)
      << "N(>=m)" << std::setw(16) << "mass fraction" << '\n';
  double cumulative = 0.0;
  const std::size_t n = fitted.size();
  const std::size_t stride = std::max<std::size_t>(1, n / 10);
  for (std::size_t k = 0; k < n; ++k) {
    cumulative += fitted[k];
    if (k % stride == 0 || k + 1 == n)
      out << "  " << std::setw(13) << fitted[k] << std::setw(10) << k + 1 << std::setw(16)
          << cumulative / f.covered << '\n';
  }
  const MottFit fit = fit_mott_distribution(fitted);
  if (fit.valid) {
    out << "  Mott fit N(>m) = N0 exp(-(2 m / m0)^(1/2)) over " << fit.fragments
        << " fragments: m0 = " << fit.m0 << ' ' << f.mass_unit << " +- " << fit.m0_error << ' '
        << f.mass_unit << " (jackknife standard error), N0 = " << fit.N0
        << ", r = " << std::setprecision(4) << fit.correlation << std::setprecision(5)
        << "; mean fragment mass " << fit.mean_mass << ' ' << f.mass_unit << '\n';
    if (!fit.well_determined) {
      out << "  caution: the fit is under-determined: ";
      if (fit.fragments < kMottFitMinFragments)
        out << "only " << fit.fragments << " fragments (at least " << kMottFitMinFragments
            << " are needed for a two-parameter fit)";
      else
        out << "one fragment left out moves m0 by " << std::setprecision(3)
            << 100.0 * fit.m0_error / fit.m0 << " % (standard error; at most "
            << 100.0 * kMottFitMaxRelativeError << " % is accepted)";
      out << "; read m0 and N0 as indications only, and pool runs of several flaw seeds\n";
    }
  } else {
    out << "  Mott fit: too few fragments (" << fit.fragments
        << "; at least 3 of different masses)\n";
  }
}
}  // namespace

void print_fragment_report(const std::filesystem::path& h5, const FragmentReportOptions& options,
                           std::ostream& out) {
  const ResultFile file(h5);
  const std::size_t step = resolve_step(file, options.step);
  const DiagnosticsTable table = read_checked_fragments(file, step);
  const FieldData particle_mass = file.read_field(step, "mass");
  std::optional<long> body;
  std::string body_label;
  if (options.body) {
    body = resolve_body(file, *options.body);
    body_label = "body " + std::to_string(*body);
    if (!file.body_names().empty()) body_label += " '" + file.body_names()[*body] + "'";
  }
  const FragmentListing listing(
      table, options, body, body_label, file.dimension(),
      std::accumulate(particle_mass.values.begin(), particle_mass.values.end(), 0.0));

  const auto old_flags = out.flags();
  const auto old_precision = out.precision();
  out << "fragments of " << h5.string() << ", output step " << step
      << " (t = " << std::setprecision(6) << file.time(step) << " s)\n";
  print_totals(listing, out);
  print_fragment_rows(listing, out);
  print_distribution_and_fit(listing, out);
  out.flags(old_flags);
  out.precision(old_precision);
}

namespace {
/// The fragments of one run of an ensemble: the masses that count (min_particles, body).
struct RunFragments {
  std::filesystem::path path;
  double time = 0.0;
  int dimension = 0;
  std::string mass_unit;
  std::vector<double> masses;  ///< of the counted fragments, heaviest first
};

RunFragments read_run_fragments(const std::filesystem::path& h5,
                                const FragmentReportOptions& options) {
  const ResultFile file(h5);
  const std::size_t step = resolve_step(file, options.step);
  const DiagnosticsTable table = read_checked_fragments(file, step);
  const std::optional<long> body =
      options.body ? std::optional<long>(resolve_body(file, *options.body)) : std::nullopt;
  const std::size_t body_column = table.column("body"), count = table.column("particle_count"),
                    mass = table.column("mass");
  RunFragments run{h5, file.time(step), file.dimension(), table.units[mass], {}};
  for (std::size_t r = 0; r < table.rows; ++r)
    if (table.at(r, count) >= static_cast<double>(options.min_particles) &&
        (!body || table.at(r, body_column) == static_cast<double>(*body)))
      run.masses.push_back(table.at(r, mass));
  std::sort(run.masses.begin(), run.masses.end(), std::greater<>());
  return run;
}

/// Mean, standard deviation (n - 1), min and max of the values.
struct Spread {
  double mean = 0.0, deviation = 0.0, min = 0.0, max = 0.0;
};
Spread spread_of(const std::vector<double>& values) {
  Spread s{0.0, 0.0, *std::min_element(values.begin(), values.end()),
           *std::max_element(values.begin(), values.end())};
  const double n = static_cast<double>(values.size());
  for (const double v : values)
    s.mean += v / n;
  double squares = 0.0;
  for (const double v : values)
    squares += (v - s.mean) * (v - s.mean);
  s.deviation = values.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0;
  return s;
}
}  // namespace

void print_ensemble_fragment_report(std::span<const std::filesystem::path> results,
                                    const FragmentReportOptions& options, std::ostream& out) {
  std::vector<RunFragments> runs;
  for (const auto& h5 : results) {
    runs.push_back(read_run_fragments(h5, options));
    if (runs.back().dimension != runs.front().dimension)
      throw std::invalid_argument(h5.string() + " is a " + std::to_string(runs.back().dimension) +
                                  "D run and " + runs.front().path.string() + " a " +
                                  std::to_string(runs.front().dimension) +
                                  "D one: an ensemble is of one case");
  }
  const std::string& unit = runs.front().mass_unit;
  const auto old_flags = out.flags();
  const auto old_precision = out.precision();
  out << "fragments of an ensemble of " << runs.size() << " runs (output step "
      << (options.step ? std::to_string(*options.step) : std::string("last"))
      << " of each), fragments of at least " << options.min_particles << " particle(s)";
  if (options.body) out << " of body " << *options.body;
  out << ":\n";
  out << "  " << std::setw(5) << "run" << std::setw(13) << "t[s]" << std::setw(11) << "fragments"
      << std::setw(16) << std::string("heaviest[").append(unit).append("]") << "  result\n";
  std::vector<double> counts;
  std::vector<std::vector<double>> masses;
  out << std::setprecision(5);
  for (std::size_t r = 0; r < runs.size(); ++r) {
    counts.push_back(static_cast<double>(runs[r].masses.size()));
    masses.push_back(runs[r].masses);
    out << "  " << std::setw(5) << r << std::setw(13) << runs[r].time << std::setw(11)
        << runs[r].masses.size() << std::setw(16)
        << (runs[r].masses.empty() ? 0.0 : runs[r].masses.front()) << "  " << runs[r].path.string()
        << '\n';
  }
  const Spread count = spread_of(counts);
  out << "  fragment count: mean " << count.mean << ", standard deviation " << count.deviation
      << " (standard error of the mean " << count.deviation / std::sqrt(counts.size()) << "), min "
      << count.min << ", max " << count.max << '\n';

  // N(>=m) per run at ten masses spaced evenly in log m over the pooled fragments.
  std::vector<double> pooled;
  for (const auto& m : masses)
    pooled.insert(pooled.end(), m.begin(), m.end());
  if (!pooled.empty()) {
    const double lightest = *std::min_element(pooled.begin(), pooled.end());
    const double heaviest = *std::max_element(pooled.begin(), pooled.end());
    const int points = lightest < heaviest ? 10 : 1;
    out << "  cumulative distribution N(>=m) per run over the " << runs.size()
        << " runs (mean, standard deviation, min, max):\n";
    out << "  " << std::setw(13) << std::string("m[").append(unit).append("]") << std::setw(10)
        << "mean" << std::setw(10) << "std dev" << std::setw(7) << "min" << std::setw(7) << "max"
        << '\n';
    for (int k = 0; k < points; ++k) {
      const double m = points == 1 ? heaviest
                                   : lightest * std::pow(heaviest / lightest,
                                                         static_cast<double>(k) / (points - 1));
      std::vector<double> at_m;
      for (const auto& run : masses)
        at_m.push_back(static_cast<double>(
            std::count_if(run.begin(), run.end(), [&](double x) { return x >= m * (1 - 1e-12); })));
      const Spread n = spread_of(at_m);
      out << "  " << std::setw(13) << m << std::setw(10) << n.mean << std::setw(10) << n.deviation
          << std::setw(7) << n.min << std::setw(7) << n.max << '\n';
    }
  }
  const MottFit fit = fit_mott_ensemble(masses);
  if (fit.valid) {
    out << "  Mott fit N(>m) = N0 exp(-(2 m / m0)^(1/2)) over the " << fit.fragments
        << " fragments of " << runs.size() << " runs: m0 = " << fit.m0 << ' ' << unit << " +- "
        << fit.m0_error << ' ' << unit << " (jackknife over the runs), N0 = " << fit.N0
        << " per run, r = " << std::setprecision(4) << fit.correlation << std::setprecision(5)
        << "; mean fragment mass " << fit.mean_mass << ' ' << unit << '\n';
    if (!fit.well_determined) {
      out << "  caution: the fit is under-determined: ";
      if (fit.fragments < kMottFitMinFragments)
        out << "only " << fit.fragments << " fragments in all (at least " << kMottFitMinFragments
            << " are needed for a two-parameter fit)";
      else
        out << "m0 varies by " << std::setprecision(3) << 100.0 * fit.m0_error / fit.m0
            << " % between draws (standard error; at most " << 100.0 * kMottFitMaxRelativeError
            << " % is accepted)";
      out << "; add draws before reading m0 and N0\n";
    }
  } else {
    out << "  Mott fit: too few fragments (" << fit.fragments
        << " in all; at least 3 of different masses)\n";
  }
  out.flags(old_flags);
  out.precision(old_precision);
}

}  // namespace shard
