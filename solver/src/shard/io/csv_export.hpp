#pragma once
// `shard export RESULT --step N|last --csv FILE`: one output step of a result as a CSV table,
// one row per particle, for spreadsheets and scripts (format: docs/results.md, "CSV export").

#include <filesystem>
#include <optional>
#include <string>

namespace shard {

/// Writes output step `step` (std::nullopt: the last one) of result file `h5` to `csv`.
/// Header row "x[m],y[m],vx[m/s],vy[m/s],m[kg],rho[kg/m^3],p[Pa],e[J/kg],h[m],c[m/s],body,
/// material,id,..." (units in brackets, none for dimensionless columns; coordinates and
/// velocity components as the dimension has them), then the further scalar fields under their
/// field names. Values in the shortest form that reads back exactly.
/// Throws std::out_of_range (with the valid range) for a step that is not in the file,
/// ResultFileError naming the dataset when a dataset of the step is damaged (ResultFile::verify),
/// and std::runtime_error naming the path if `csv` exists and `overwrite` is false.
void export_csv(const std::filesystem::path& h5, std::optional<long> step,
                const std::filesystem::path& csv, bool overwrite = false);

/// Writes FE part `part` of output step `step` (std::nullopt: the last) to `csv`: with
/// `elements` false one row per node, "x[m],y[m],z[m],vx[m/s],vy[m/s],vz[m/s],ux[m],uy[m],uz[m]"
/// then every further vector field by component (e.g. "contact_forcex[N]") and every scalar
/// field; with `elements` true one row per hexahedron, "element,n0,...,n7" (its node indices)
/// then every scalar element field (docs/results.md, "CSV export"). Throws as export_csv does,
/// and std::out_of_range naming the parts the result has for a part it has not.
void export_fe_csv(const std::filesystem::path& h5, std::optional<long> step,
                   const std::string& part, bool elements, const std::filesystem::path& csv,
                   bool overwrite = false);

/// The tables `shard export --table` writes (docs/results.md, "CSV export").
enum class ExportTable { diagnostics, interface_forces };

/// Writes a table of result file `h5` to `csv`, one row per table row, headers "name[unit]":
/// the diagnostics (every column, then the time-step limit and its particle id, "limit" and
/// "limit_particle_id"), or the interface forces after the diagnostics' "step" and "time" of each
/// row. Rows come at every output step and, with [output].diagnostics_interval, between them: a
/// force history at the resolution the case asked for. Throws as export_csv does, and
/// std::runtime_error when the result has no such table (a run without interfaces).
void export_table_csv(const std::filesystem::path& h5, ExportTable table,
                      const std::filesystem::path& csv, bool overwrite = false);

}  // namespace shard
