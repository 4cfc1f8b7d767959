#include "shard/io/result_summary.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <optional>
#include <sstream>

#include "shard/io/result_format.hpp"

namespace shard {

ConservationDrift conservation_drift(const DiagnosticsTable& table) {
  ConservationDrift drift;
  drift.rows = table.rows;
  if (table.rows == 0) return drift;
  const std::size_t first = 0, last = table.rows - 1;
  const auto change = [&](std::size_t column) {
    return table.at(last, column) - table.at(first, column);
  };
  const auto max_abs = [&](std::size_t column) {
    double m = 0.0;
    for (std::size_t r = 0; r < table.rows; ++r)
      m = std::max(m, std::abs(table.at(r, column)));
    return m;
  };

  const std::size_t mass = table.column("mass");
  const double m0 = std::abs(table.at(first, mass));
  drift.mass_relative = m0 > 0.0;
  drift.mass = drift.mass_relative ? change(mass) / m0 : change(mass);

  const std::size_t energy = table.column("total_energy");
  drift.energy_scale =
      std::max(std::abs(table.at(first, energy)), max_abs(table.column("kinetic_energy")));
  drift.energy_relative = drift.energy_scale > 0.0;
  if (std::find(table.columns.begin(), table.columns.end(), "boundary_work") != table.columns.end())
    drift.boundary_work = change(table.column("boundary_work"));
  const double balance = change(energy) - drift.boundary_work;
  drift.energy = drift.energy_relative ? balance / drift.energy_scale : balance;

  drift.momentum_scale = max_abs(table.column("momentum_scale"));
  drift.momentum_relative = drift.momentum_scale > 0.0;
  const char* components[3] = {"momentum_x", "momentum_y", "momentum_z"};
  const char* impulses[3] = {"external_impulse_x", "external_impulse_y", "external_impulse_z"};
  for (int d = 0; d < 3; ++d) {
    if (std::find(table.columns.begin(), table.columns.end(), impulses[d]) != table.columns.end())
      drift.external_impulse[d] = change(table.column(impulses[d]));
    const double dp = change(table.column(components[d])) - drift.external_impulse[d];
    drift.momentum[d] = drift.momentum_relative ? dp / drift.momentum_scale : dp;
  }
  return drift;
}

namespace {

void print_drift_line(std::ostream& out, const std::string& label, double value, bool relative,
                      const std::string& against, const std::string& unit) {
  out << "    " << std::left << std::setw(14) << label << std::right << std::scientific
      << std::setprecision(2) << std::setw(10) << value << std::defaultfloat;
  if (relative)
    out << "  (relative to " << against << ")\n";
  else
    out << " " << unit << "  (absolute change: the scale is zero)\n";
}

std::string with_precision(double value, int digits = 6) {
  std::ostringstream text;
  text.imbue(std::locale::classic());
  text << std::setprecision(digits) << value;
  return text.str();
}

std::size_t line_count(const std::string& text) {
  if (text.empty()) return 0;
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) +
         (text.back() == '\n' ? 0 : 1);
}

/// Version, commit, command line, threads, start and end of the run, and the embedded case.
void print_provenance(const ResultFile& file, std::ostream& out) {
  const RunProvenance& run = file.provenance();
  const std::string not_recorded = "(not recorded)";
  out << "  shard         "
      << (run.version.empty() ? not_recorded
                              : run.version + ", commit " +
                                    (run.commit.empty() ? std::string("unknown") : run.commit))
      << "\n";
  out << "  command line  " << (run.command_line.empty() ? not_recorded : run.command_line) << "\n";
  out << "  threads       " << (run.threads > 0 ? std::to_string(run.threads) : not_recorded)
      << "\n";
  for (std::size_t k = 0; k < run.restarts.size(); ++k)
    out << "  restart " << std::left << std::setw(6) << k + 1 << std::right << run.restarts[k]
        << "\n";
  out << "  started       " << file.created() << "\n";
  out << "  finished      ";
  if (!file.finished().empty())
    out << file.finished() << "\n";
  else if (file.completed())
    out << not_recorded << "\n";  // a file from before the end time was recorded
  else
    out << "(not recorded: the run did not finish)\n";
  const std::size_t lines = line_count(file.case_text());
  out << "  case file     ";
  if (lines == 0)
    out << "(not recorded)\n";
  else
    out << lines << " lines, embedded (shard info --case prints it)\n";
}

}  // namespace

void print_result_info(const std::filesystem::path& h5, std::ostream& out_stream, bool verify) {
  const ResultFile file(h5);
  std::optional<VerifyReport> verified;
  if (verify) verified = file.verify();
  std::ostringstream out;
  out.imbue(std::locale::classic());
  const std::size_t steps = file.step_count();

  out << "Shard result " << h5.string() << "\n";
  out << "  status        ";
  if (!file.status().empty())
    out << file.status() << "\n";
  else
    out << (file.completed() ? "completed" : "not completed") << " (no status recorded)\n";
  out << "  title         " << (file.title().empty() ? "(none)" : file.title()) << "\n";
  out << "  format        " << result_format::kFormatName << " version " << file.format_version()
      << ", created " << file.created() << "\n";
  out << "  dimension     " << file.dimension() << "D\n";
  out << "  completed     "
      << (file.completed() ? "yes" : "no (the run stopped early or is still running)") << "\n";
  print_provenance(file, out);
  if (verified) {
    out << "  integrity     " << verified->datasets << " datasets read and checked, ";
    if (verified->checksummed == verified->datasets)
      out << "all with Fletcher32 checksums\n";
    else if (verified->checksummed == 0)
      out << "none with checksums (a file from before checksums: damaged values are found only "
             "where they break the format)\n";
    else
      out << verified->checksummed << " with Fletcher32 checksums\n";
  }
  if (steps == 0) {
    out << "  output steps  0\n";
    out_stream << out.str();
    return;
  }
  std::size_t n_min = file.particle_count(0), n_max = n_min;
  for (std::size_t k = 1; k < steps; ++k) {
    n_min = std::min(n_min, file.particle_count(k));
    n_max = std::max(n_max, file.particle_count(k));
  }
  out << "  particles     " << n_max;
  if (n_min != n_max) out << " (varies: " << n_min << " to " << n_max << ")";
  out << "\n";
  for (const ResultFePart& part : file.fe_parts())
    out << "  FE part       " << part.name << ": " << part.nodes << " nodes, " << part.elements
        << " hexahedra\n";
  out << "  output steps  " << steps << ", t = " << with_precision(file.time(0)) << " s to "
      << with_precision(file.time(steps - 1)) << " s (solver steps " << file.solver_step(0)
      << " to " << file.solver_step(steps - 1) << ")\n";
  out << "  output every  "
      << (file.output_interval() > 0.0 ? with_precision(file.output_interval()) + " s"
                                       : std::string("first and last step only"))
      << "\n";

  out << "  fields:\n";
  for (const auto& field : file.fields(steps - 1)) {
    out << "    " << std::left << std::setw(30) << field.name << std::setw(8)
        << result_format::rank_name(field.rank) << std::setw(14) << ("[" + field.unit + "]")
        << field.description << std::right << "\n";
  }

  const DiagnosticsTable table = file.read_diagnostics();
  const ConservationDrift drift = conservation_drift(table);
  if (table.rows == 0) {
    out << "  conservation  no diagnostics rows\n";
  } else {
    const std::size_t last = table.rows - 1;
    out << "  conservation, first to last diagnostics row (t = "
        << with_precision(table.at(0, table.column("time"))) << " s to "
        << with_precision(table.at(last, table.column("time"))) << " s):\n";
    // The units as the file states them (per metre of thickness in 2D: core/extent_units.hpp).
    const std::string& mass_unit = table.units[table.column("mass")];
    const std::string& energy_unit = table.units[table.column("total_energy")];
    const std::string& momentum_unit = table.units[table.column("momentum_scale")];
    print_drift_line(
        out, "mass", drift.mass, drift.mass_relative,
        "M0 = " + with_precision(table.at(0, table.column("mass")), 4) + " " + mass_unit,
        mass_unit);
    // With walls or prescribed velocities that did work, the balance is E - W_b.
    const bool worked = drift.boundary_work != 0.0;
    print_drift_line(
        out, worked ? "energy balance" : "total energy", drift.energy, drift.energy_relative,
        "max(|E0|, max kinetic) = " + with_precision(drift.energy_scale, 4) + " " + energy_unit,
        energy_unit);
    if (worked)
      out << "    " << std::left << std::setw(14) << "boundary work" << std::right
          << std::scientific << std::setprecision(2) << std::setw(10) << drift.boundary_work
          << std::defaultfloat << " " << energy_unit
          << "  (by rigid walls and prescribed velocities; the balance is E less it)\n";
    // With walls, prescribed velocities or gravity that gave an impulse, the balance is P - J.
    const char* axes = "xyz";
    const bool pushed = std::any_of(drift.external_impulse.begin(), drift.external_impulse.end(),
                                    [](double j) { return j != 0.0; });
    for (int d = 0; d < file.dimension(); ++d)
      print_drift_line(
          out, std::string(pushed ? "mom. bal. " : "momentum ") + axes[d], drift.momentum[d],
          drift.momentum_relative,
          "max sum m|v| = " + with_precision(drift.momentum_scale, 4) + " " + momentum_unit,
          momentum_unit);
    if (pushed) {
      out << "    " << std::left << std::setw(14) << "ext. impulse" << std::right << " ("
          << std::scientific << std::setprecision(2);
      for (int d = 0; d < file.dimension(); ++d)
        out << (d ? ", " : "") << drift.external_impulse[d];
      out << std::defaultfloat << ") " << momentum_unit
          << "  (by rigid walls, prescribed velocities and gravity; the balance is P less it; "
             "along a symmetry plane's normal P is not conserved)\n";
    }
    // The limit of the last row (a killed run can leave one row without its limit record).
    if (!table.limit_reasons.empty() && table.limit_reasons.size() == table.rows) {
      out << "  last time step " << with_precision(table.at(last, table.column("dt")), 4)
          << " s, limited by " << table.limit_reasons.back();
      if (table.limit_particle_ids.back() >= 0)
        out << " at particle id " << table.limit_particle_ids.back();
      out << "\n";
    }
  }
  // Per interface (contact pair, rigid plane or surface: three columns each), the force at the
  // last output and the largest magnitude over the outputs.
  const DiagnosticsTable forces = file.read_interface_forces();
  if (forces.rows > 0 && forces.columns.size() % 3 == 0) {
    out << "  interface forces (" << forces.units.front()
        << "), at the last output and largest over the outputs:\n";
    for (std::size_t c = 0; c < forces.columns.size(); c += 3) {
      const std::string& name = forces.columns[c];
      double largest = 0.0;
      for (std::size_t row = 0; row < forces.rows; ++row)
        largest = std::max(
            largest, std::hypot(forces.at(row, c), forces.at(row, c + 1), forces.at(row, c + 2)));
      const std::size_t last = forces.rows - 1;
      out << "    " << name.substr(0, name.rfind('.')) << "  ("
          << with_precision(forces.at(last, c), 4) << ", "
          << with_precision(forces.at(last, c + 1), 4) << ", "
          << with_precision(forces.at(last, c + 2), 4) << "), largest |F| "
          << with_precision(largest, 4) << "\n";
    }
  }
  out_stream << out.str();
}

void print_case_text(const std::filesystem::path& h5, std::ostream& out) {
  const ResultFile file(h5);
  out << file.case_text();
}

}  // namespace shard
