#pragma once
// `shard info RESULT`: what a result file holds and how well the run conserved mass, momentum
// and energy, for a quick look without ParaView.

#include <array>
#include <filesystem>
#include <ostream>
#include <string>

#include "shard/io/result_file.hpp"

namespace shard {

/// Conservation drift from the first to the last diagnostics row (docs/results.md):
///   mass:     (M_last - M_0) / M_0
///   energy:   (B_last - B_0) / max(|E_0|, max_k K_k), B = E - W_b the energy balance (E total,
///             W_b the boundaries' work: column boundary_work, zero in files that lack it), K
///             kinetic energy over all rows, so a run that starts with E_0 ~ 0 is measured
///             against its kinetic energy scale
///   momentum: (P_last - P_0 - J_last + J_0)_d / max_k (sum_i m_i |v_i|)_k, per component
///             d < dimension: the momentum balance, J the external impulse of walls, prescribed
///             velocities and gravity (columns external_impulse_*, zero in files that lack them)
/// A scale that is zero leaves the drift as the absolute change (`*_relative` false).
struct ConservationDrift {
  std::size_t rows = 0;
  double mass = 0.0;
  bool mass_relative = true;
  double energy = 0.0;
  double energy_scale = 0.0;  ///< J, the denominator used
  bool energy_relative = true;
  double boundary_work = 0.0;  ///< J, W_b over the rows (0 when the file has no such column)
  std::array<double, 3> momentum{0, 0, 0};
  /// kg m/s, J over the rows (zero when the file has no such columns)
  std::array<double, 3> external_impulse{0, 0, 0};
  double momentum_scale = 0.0;  ///< kg m/s, the denominator used
  bool momentum_relative = true;
};

/// The drift over a diagnostics table (columns named as kDiagnosticsColumns).
ConservationDrift conservation_drift(const DiagnosticsTable& table);

/// Prints title, dimension, completion, where the result came from (version, commit, command
/// line, threads, start and end), particle count, output steps and times, the fields with their
/// units, the conservation drift and the last time-step limit. With `verify` (the default) it
/// first reads and checks every dataset of the file (ResultFile::verify) and says how many carry
/// a checksum. Throws std::runtime_error (ResultFileError naming the dataset for a damaged file)
/// if the file cannot be read as a result; nothing is printed then.
void print_result_info(const std::filesystem::path& h5, std::ostream& out, bool verify = true);

/// Prints the case file text the run started from (`shard info --case`), as it was: it can be
/// saved and run again.
void print_case_text(const std::filesystem::path& h5, std::ostream& out);

}  // namespace shard
