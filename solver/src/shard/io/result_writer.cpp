#include "shard/io/result_writer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <optional>
#include <stdexcept>
#include <type_traits>

#include "shard/core/extent_units.hpp"
#include "shard/damage/fragments.hpp"
#include "shard/io/result_format.hpp"
#include "shard/io/step_group_outputs.hpp"
#include "shard/io/xdmf_sidecar.hpp"

namespace shard {

using namespace result_writing;  // step_group_outputs.hpp: its helpers, and fmt

template <int Dim>
ResultWriter<Dim>::ResultWriter(std::filesystem::path directory, std::string stem,
                                double output_interval, std::string title, std::string case_text,
                                bool overwrite)
    : title_(std::move(title)), interval_(output_interval) {
  if (stem.empty()) throw std::invalid_argument("result writer: the file stem is empty");
  if (!(output_interval >= 0.0) || !std::isfinite(output_interval))
    throw std::invalid_argument("result writer: the output interval must be >= 0 s, not " +
                                std::to_string(output_interval));
  h5_path_ = directory / (stem + ".h5");
  xdmf_path_ = directory / (stem + ".xdmf");
  if (!overwrite && std::filesystem::exists(h5_path_))
    throw std::runtime_error("result file " + h5_path_.string() +
                             " exists; refusing to overwrite it (choose another output name, "
                             "remove the file, or ask for overwrite)");
  if (!directory.empty()) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    if (error)
      throw std::runtime_error("cannot create the run directory " + directory.string() + ": " +
                               error.message());
  }

  hdf5::ErrorSilencer silence;
  const std::string where = " in " + h5_path_.string();
  // The HDF5 1.8 file format (readable by HDF5 1.8 and later): its superblock, object headers
  // (with their attributes and links) and heaps carry checksums, so a damaged header is reported
  // instead of being trusted; the datasets carry their own (kChecksum).
  const hdf5::Handle access = hdf5::checksummed_format_access();
  // Each checksummed dataset has a chunk index (a version 1 B-tree) whose nodes HDF5 sizes for
  // 2 K entries: with the default K = 32 they take about 2 KiB a dataset, a third of a small
  // result, for datasets of one or a few chunks. K = 4 keeps them small.
  hdf5::Handle creation = hdf5::checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose,
                                        "HDF5: cannot create file creation properties");
  hdf5::check(H5Pset_istore_k(creation.get(), kChunkIndexK), "HDF5: cannot size chunk indexes");
  file_ = hdf5::checked(H5Fcreate(h5_path_.c_str(), overwrite ? H5F_ACC_TRUNC : H5F_ACC_EXCL,
                                  creation.get(), access.get()),
                        H5Fclose, "cannot create result file " + h5_path_.string());
  const hid_t root = file_.get();
  write_text(root, fmt::kFormatAttribute, fmt::kFormatName);
  hdf5::write_attribute(root, fmt::kVersionAttribute, std::int64_t{fmt::kFormatVersion});
  hdf5::write_attribute(root, fmt::kDimensionAttribute, std::int64_t{Dim});
  write_text(root, fmt::kTitleAttribute, title_);
  write_text(root, fmt::kCreatedAttribute, utc_now());
  hdf5::write_attribute(root, fmt::kIntervalAttribute, interval_);
  hdf5::write_attribute(root, fmt::kCompletedAttribute, std::int64_t{0});
  write_text(root, fmt::kStatusAttribute, RunOutcome{}.status_text());
  hdf5::write_string_dataset(root, fmt::kCaseDataset, case_text);
  hdf5::checked(H5Gcreate2(root, fmt::kStepsGroup, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
                std::string("HDF5: cannot create ") + fmt::kStepsGroup + where);

  const std::array<hsize_t, 1> columns{kDiagnosticsColumns.size()};
  diagnostics_ = create_table(root, fmt::kDiagnosticsDataset, H5T_IEEE_F64LE, columns);
  std::vector<std::string> names, units;
  for (const auto& column : kDiagnosticsColumns) {
    names.emplace_back(column.name);
    units.emplace_back(unit_in_dimension(column.unit, Dim));
  }
  write_text(diagnostics_.get(), fmt::kColumnsAttribute, names);
  write_text(diagnostics_.get(), fmt::kUnitsAttribute, units);
  hdf5::Handle record = fmt::time_step_limit_type();
  limits_ = create_table(root, fmt::kTimeStepLimitDataset, record.get(), {});
  write_text(limits_.get(), fmt::kDescriptionAttribute,
             "per /diagnostics row: the criterion that set the time step and the id of "
             "the limiting particle (-1 when no particle sets it)");
  hdf5::check(H5Fflush(root, H5F_SCOPE_GLOBAL), "HDF5: cannot flush " + h5_path_.string());
}

template <int Dim>
ResultWriter<Dim>::ResultWriter(const std::filesystem::path& h5_path, double output_interval,
                                std::string title, const ResultResumePoint& point)
    : h5_path_(h5_path), title_(std::move(title)), interval_(output_interval) {
  xdmf_path_ = std::filesystem::path(h5_path).replace_extension(".xdmf");
  if (point.grids_xml.size() != point.steps)
    throw std::invalid_argument("result writer: the resume point's sidecar has " +
                                std::to_string(point.grids_xml.size()) + " grids for " +
                                std::to_string(point.steps) + " output steps");
  if (point.rows < point.steps)
    throw std::invalid_argument(
        "result writer: the resume point counts " + std::to_string(point.rows) +
        " table rows for " + std::to_string(point.steps) + " output steps, each of which has one");
  hdf5::ErrorSilencer silence;
  const std::string where = h5_path_.string() + ": ";
  const hdf5::Handle access = hdf5::checksummed_format_access();
  file_ = hdf5::checked(H5Fopen(h5_path_.c_str(), H5F_ACC_RDWR, access.get()), H5Fclose,
                        "cannot open the result file " + h5_path_.string() + " for writing");
  const hid_t root = file_.get();
  if (!hdf5::has_attribute(root, fmt::kFormatAttribute) ||
      hdf5::read_string_attribute(root, fmt::kFormatAttribute) != fmt::kFormatName)
    throw std::runtime_error(h5_path_.string() + " is not a Shard result file");
  if (hdf5::read_int_attribute(root, fmt::kDimensionAttribute) != Dim)
    throw std::runtime_error(where + "a result of another dimension than the checkpoint's");

  // The output steps up to the checkpoint must all be there; those after it go.
  const auto step_exists = [&](std::size_t k) {
    return hdf5::link_exists(root, fmt::step_group_path(k));
  };
  for (std::size_t k = 0; k < point.steps; ++k)
    if (!step_exists(k))
      throw std::runtime_error(where + "output step " + std::to_string(k) +
                               " is missing; the checkpoint counts " + std::to_string(point.steps));
  if (point.steps > 0) {
    hdf5::Handle last = hdf5::open_group(root, fmt::step_group_path(point.steps - 1));
    if (hdf5::read_int_attribute(last.get(), fmt::kStepAttribute) != point.last_written_step)
      throw std::runtime_error(where + "output step " + std::to_string(point.steps - 1) +
                               " is not the one the checkpoint recorded (solver step " +
                               std::to_string(point.last_written_step) + ")");
  }
  for (std::size_t k = point.steps; step_exists(k); ++k)
    hdf5::check(H5Ldelete(root, fmt::step_group_path(k).c_str(), H5P_DEFAULT),
                "HDF5: cannot remove " + fmt::step_group_path(k) + " from " + h5_path_.string());
  const auto truncate = [&](const char* name) {
    hdf5::Handle table = hdf5::open_dataset(root, name);
    std::vector<hsize_t> dims = hdf5::dataset_shape(table.get());
    if (dims.empty() || dims[0] < point.rows)
      throw std::runtime_error(where + name + " has fewer rows than the checkpoint's " +
                               std::to_string(point.rows));
    dims[0] = point.rows;
    hdf5::check(H5Dset_extent(table.get(), dims.data()),
                "HDF5: cannot truncate " + std::string(name) + " in " + h5_path_.string());
    return table;
  };
  diagnostics_ = truncate(fmt::kDiagnosticsDataset);
  limits_ = truncate(fmt::kTimeStepLimitDataset);
  if (hdf5::link_exists(root, fmt::kInterfaceForcesDataset))
    interface_forces_ = truncate(fmt::kInterfaceForcesDataset);
  hdf5::write_attribute(root, fmt::kCompletedAttribute, std::int64_t{0});
  hdf5::check(H5Fflush(root, H5F_SCOPE_GLOBAL), "HDF5: cannot flush " + h5_path_.string());

  grids_xml_ = point.grids_xml;
  next_output_time_ = point.next_output_time;
  rows_ = point.rows;
  next_row_time_ = point.next_row_time;
  last_row_step_ = point.last_row_step;
  last_written_step_ = point.last_written_step;
  shared_connectivity_size_ = point.shared_connectivity_size;
  resumed_ = true;
  write_sidecar();
}

template <int Dim>
void ResultWriter<Dim>::record_restart(const std::string& line) {
  if (!file_.valid()) throw std::logic_error("result writer: the file is closed");
  hdf5::ErrorSilencer silence;
  const hid_t root = file_.get();
  std::vector<std::string> lines;
  if (hdf5::has_attribute(root, fmt::kRestartsAttribute))
    lines = hdf5::read_strings_attribute(root, fmt::kRestartsAttribute);
  lines.push_back(utc_now() + " " + line);
  write_text(root, fmt::kRestartsAttribute, lines);
  hdf5::check(H5Fflush(root, H5F_SCOPE_GLOBAL), "HDF5: cannot flush " + h5_path_.string());
}

template <int Dim>
ResultResumePoint ResultWriter<Dim>::resume_point(bool with_grids) const {
  ResultResumePoint point{
      steps_written(), next_output_time_, last_written_step_, shared_connectivity_size_, {},
      rows_,           next_row_time_,    last_row_step_};
  if (with_grids) point.grids_xml = grids_xml_;
  return point;
}

template <int Dim>
void ResultWriter<Dim>::write_names(const Model<Dim>& model) {
  if (!file_.valid()) throw std::logic_error("result writer: the file is closed");
  hdf5::ErrorSilencer silence;
  const hid_t root = file_.get();
  if (hdf5::has_attribute(root, fmt::kBodyNamesAttribute)) return;
  std::vector<std::string> materials;
  for (const Material& material : model.materials)
    materials.push_back(material.name);
  if (!model.body_names.empty()) write_text(root, fmt::kBodyNamesAttribute, model.body_names);
  std::vector<std::string> fe_parts;
  for (const FeBody& body : model.fe_bodies)
    fe_parts.push_back(body.name);
  if (!fe_parts.empty()) write_text(root, fmt::kFePartNamesAttribute, fe_parts);
  if (!materials.empty()) write_text(root, fmt::kMaterialNamesAttribute, materials);
}

template <int Dim>
void ResultWriter<Dim>::write_provenance(const RunProvenance& provenance) {
  if (!file_.valid()) throw std::logic_error("result writer: the file is closed");
  hdf5::ErrorSilencer silence;
  const hid_t root = file_.get();
  write_text(root, fmt::kShardVersionAttribute, provenance.version);
  write_text(root, fmt::kShardCommitAttribute, provenance.commit);
  write_text(root, fmt::kCommandLineAttribute, provenance.command_line);
  hdf5::write_attribute(root, fmt::kThreadsAttribute, std::int64_t{provenance.threads});
  hdf5::check(H5Fflush(root, H5F_SCOPE_GLOBAL), "HDF5: cannot flush " + h5_path_.string());
}

template <int Dim>
ResultWriter<Dim>::~ResultWriter() {
  hdf5::ErrorSilencer silence;
  interface_forces_.reset();
  limits_.reset();
  diagnostics_.reset();
  file_.reset();
}

template <int Dim>
void ResultWriter<Dim>::on_start(const Simulation<Dim>& simulation) {
  if (resumed_) return;  // the step of the checkpoint is in the file when it was due
  write_names(simulation.model());
  write_output(simulation);
  next_output_time_ = simulation.time() + interval_;
  next_row_time_ = simulation.time() + diagnostics_interval_;
}

template <int Dim>
void ResultWriter<Dim>::on_step(const Simulation<Dim>& simulation) {
  // A small tolerance so that a time a few ulps short of a multiple still counts as reaching it.
  const auto reached = [&](double next, double interval) {
    return interval > 0.0 && simulation.time() >= next - 1e-9 * interval;
  };
  const auto next_multiple = [&](double interval) {
    return interval * (std::floor(simulation.time() / interval + 1e-9) + 1.0);
  };
  if (reached(next_output_time_, interval_)) {
    write_output(simulation);
    next_output_time_ = next_multiple(interval_);
  }
  if (reached(next_row_time_, diagnostics_interval_)) {
    if (simulation.step_index() != last_row_step_) append_rows(simulation);
    next_row_time_ = next_multiple(diagnostics_interval_);
  }
}

template <int Dim>
void ResultWriter<Dim>::append_rows(const Simulation<Dim>& simulation) {
  if (!file_.valid())
    throw std::logic_error("result writer: " + h5_path_.string() + " is already finished");
  hdf5::ErrorSilencer silence;
  append_diagnostics(simulation.diagnostics(), simulation.last_vote());
  append_interface_forces(simulation);  // flushes when there are interfaces
  hdf5::check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "HDF5: cannot flush " + h5_path_.string());
}

template <int Dim>
void ResultWriter<Dim>::set_diagnostics_interval(double seconds) {
  if (!(seconds > 0.0) || !std::isfinite(seconds))
    throw std::invalid_argument("result writer: the diagnostics interval must be > 0 s, not " +
                                std::to_string(seconds));
  diagnostics_interval_ = seconds;
}

template <int Dim>
void ResultWriter<Dim>::select_fields(std::vector<std::string> names) {
  fields_ = std::move(names);
}

template <int Dim>
bool ResultWriter<Dim>::selected(std::string_view name) const {
  return field_selected(fields_, name);
}

template <int Dim>
std::vector<std::string> ResultWriter<Dim>::available_fields(const Simulation<Dim>& simulation) {
  std::vector<std::string> names;
  simulation.particles().for_each_field(
      [&](const FieldInfo& info, const auto&) { names.emplace_back(info.name); });
  FieldNameOutputs<Dim> outputs(simulation.particles().size());
  for (const auto& package : simulation.packages())
    package->write_outputs(outputs);
  names.insert(names.end(), outputs.names.begin(), outputs.names.end());
  return names;
}

template <int Dim>
void ResultWriter<Dim>::on_finish(const Simulation<Dim>& simulation, const RunOutcome& outcome) {
  if (!file_.valid()) return;
  if (outcome.status != RunStatus::failed) {
    // Completed, stopped by a guard or interrupted: the last state is an output step (a guard's
    // is the faulty state, to be looked at in ParaView).
    if (simulation.step_index() != last_written_step_) write_output(simulation);
    finish(outcome);
    return;
  }
  // The run failed and its own error is on its way up: keep what we can (the last state, the
  // completed = 0 mark) without replacing that error by a secondary I/O one.
  try {
    if (simulation.step_index() != last_written_step_) write_output(simulation);
  } catch (...) {
  }
  try {
    finish(outcome);
  } catch (...) {
  }
}

template <int Dim>
void ResultWriter<Dim>::write_output(const Simulation<Dim>& simulation) {
  write_step(simulation.particles(), simulation.diagnostics(), simulation.last_vote(),
             simulation.packages());
  append_interface_forces(simulation);
}

template <int Dim>
void ResultWriter<Dim>::append_interface_forces(const Simulation<Dim>& simulation) {
  InterfaceForceOutputs<Dim> packages;
  for (const auto& package : simulation.packages())
    package->write_outputs(packages);
  std::vector<Vec<Dim>> plane_forces(simulation.plane_forces().begin(),
                                     simulation.plane_forces().end());
  const auto surface_forces = simulation.surface_forces();
  // A package's force named as a rigid plane's column (an FE body's nodes on that plane,
  // fe/fe_parts.hpp) is part of the plane's force on the bodies.
  for (std::size_t j = 0; j < packages.names.size();) {
    const std::string& name = packages.names[j];
    std::size_t k = 0;
    while (k < plane_forces.size() && name != "plane(" + std::to_string(k) + ")")
      ++k;
    if (k == plane_forces.size()) {
      ++j;
      continue;
    }
    plane_forces[k] += packages.forces[j];
    packages.names.erase(packages.names.begin() + static_cast<std::ptrdiff_t>(j));
    packages.forces.erase(packages.forces.begin() + static_cast<std::ptrdiff_t>(j));
  }
  const std::size_t interfaces =
      packages.forces.size() + plane_forces.size() + surface_forces.size();
  if (interfaces == 0) return;
  hdf5::ErrorSilencer silence;
  if (!interface_forces_.valid()) {
    // Columns: x, y, z of the force on each contact's first body from its second (the packages'
    // interfaces), then of each rigid plane's and each rigid surface's force on the bodies
    // (docs/results.md).
    std::vector<std::string> names, units;
    const auto add = [&](const std::string& stem) {
      for (const char* axis : {"x", "y", "z"}) {
        names.push_back(stem + "." + axis);
        units.emplace_back(unit_in_dimension("N", Dim));
      }
    };
    for (const std::string& name : packages.names)
      add(name);
    for (std::size_t k = 0; k < plane_forces.size(); ++k)
      add("plane(" + std::to_string(k) + ")");
    for (std::size_t k = 0; k < surface_forces.size(); ++k)
      add("surface(" + std::to_string(k) + ")");
    const std::array<hsize_t, 1> columns{names.size()};
    interface_forces_ =
        create_table(file_.get(), fmt::kInterfaceForcesDataset, H5T_IEEE_F64LE, columns);
    write_text(interface_forces_.get(), fmt::kColumnsAttribute, names);
    write_text(interface_forces_.get(), fmt::kUnitsAttribute, units);
    write_text(interface_forces_.get(), fmt::kDescriptionAttribute,
               "per /diagnostics row: the force on each contact's first body from its "
               "second, and each rigid plane's and rigid surface's force on the bodies");
  }
  force_row_.assign(3 * interfaces, 0.0);
  std::size_t column = 0;
  const auto put = [&](const Vec<Dim>& force) {
    for (int d = 0; d < Dim; ++d)
      force_row_[column + d] = force[d];
    column += 3;
  };
  for (const Vec<Dim>& force : packages.forces)
    put(force);
  for (const Vec<Dim>& force : plane_forces)
    put(force);
  for (const Vec<Dim>& force : surface_forces)
    put(force);
  append_row(interface_forces_.get(), H5T_NATIVE_DOUBLE, force_row_.data(),
             fmt::kInterfaceForcesDataset);
  hdf5::check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "HDF5: cannot flush " + h5_path_.string());
}

template <int Dim>
void ResultWriter<Dim>::write_step(const Particles<Dim>& particles, const Diagnostics& diagnostics,
                                   const TimeStepVote& vote,
                                   std::span<const std::unique_ptr<PhysicsPackage<Dim>>> packages) {
  if (!file_.valid())
    throw std::logic_error("result writer: " + h5_path_.string() + " is already finished");
  hdf5::ErrorSilencer silence;
  const std::size_t k = steps_written();
  const std::string group_path = fmt::step_group_path(k);
  const std::size_t n = particles.size();
  hdf5::Handle group = hdf5::checked(
      H5Gcreate2(file_.get(), group_path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
      "HDF5: cannot create " + group_path + " in " + h5_path_.string());
  hdf5::write_attribute(group.get(), fmt::kTimeAttribute, diagnostics.time);
  hdf5::write_attribute(group.get(), fmt::kStepAttribute, std::int64_t{diagnostics.step});
  hdf5::write_attribute(group.get(), fmt::kParticleCountAttribute, static_cast<std::int64_t>(n));

  XdmfGrid grid;
  grid.name = "step " + std::to_string(k);
  grid.time = diagnostics.time;
  grid.points = n;
  std::vector<std::string> names;
  particles.for_each_field([&](const FieldInfo& info, const auto& array) {
    if (!selected(info.name)) return;
    write_field<Dim>(group.get(), group_path, info, array, grid);
    names.emplace_back(info.name);
  });
  std::vector<std::string> fe_grids_xml;
  StepGroupOutputs<Dim> outputs(file_.get(), group.get(), group_path, particles, grid, names,
                                fe_grids_xml, h5_path_.filename().string(), fields_);
  for (const auto& package : packages)
    package->write_outputs(outputs);
  write_text(group.get(), fmt::kFieldsAttribute, names);

  // Connectivity 0..n-1 for the Polyvertex topology: shared while n stays what it was first.
  std::vector<std::int64_t> connectivity;
  const auto write_connectivity = [&](hid_t location, const std::string& name) {
    connectivity.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      connectivity[i] = static_cast<std::int64_t>(i);
    const std::array<hsize_t, 1> dims{n};
    hdf5::write_dataset(location, name, H5T_NATIVE_INT64, H5T_STD_I64LE, dims, connectivity.data(),
                        kChecksum);
  };
  if (k == 0) {
    write_connectivity(file_.get(), fmt::kConnectivityDataset);
    shared_connectivity_size_ = n;
  }
  if (n == shared_connectivity_size_) {
    grid.connectivity = {fmt::kConnectivityDataset, {n}, true, 8};
  } else {
    write_connectivity(group.get(), fmt::kConnectivityName);
    grid.connectivity = {group_path + "/" + fmt::kConnectivityName, {n}, true, 8};
  }
  group.close();

  append_diagnostics(diagnostics, vote);
  hdf5::check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "HDF5: cannot flush " + h5_path_.string());

  if (fe_grids_xml.empty()) {
    grids_xml_.push_back(xdmf_grid_xml(grid, h5_path_.filename().string()));
  } else {
    // FE parts: the step is a Spatial Collection of the particles (when there are any) and the
    // parts' Hexahedron grids.
    std::vector<std::string> blocks;
    if (n > 0) {
      grid.name = "particles";
      blocks.push_back(xdmf_grid_xml(grid, h5_path_.filename().string()));
    }
    blocks.insert(blocks.end(), fe_grids_xml.begin(), fe_grids_xml.end());
    grids_xml_.push_back(
        xdmf_spatial_collection_xml("step " + std::to_string(k), diagnostics.time, blocks));
  }
  last_written_step_ = diagnostics.step;
  write_sidecar();
}

template <int Dim>
void ResultWriter<Dim>::append_diagnostics(const Diagnostics& diagnostics,
                                           const TimeStepVote& vote) {
  ++rows_;
  last_row_step_ = diagnostics.step;
  const auto row = diagnostics_row(diagnostics);
  append_row(diagnostics_.get(), H5T_NATIVE_DOUBLE, row.data(), fmt::kDiagnosticsDataset);

  fmt::TimeStepLimitRecord record{};
  const std::string_view reason = time_step_limit_name(vote.limit);
  std::memcpy(record.reason, reason.data(), std::min(reason.size(), fmt::kReasonLength - 1));
  // Every criterion but the cap and the end time is a particle's (time_step_vote.hpp).
  const bool by_particle =
      vote.limit != TimeStepLimit::cap && vote.limit != TimeStepLimit::end_time;
  record.particle_id = by_particle ? vote.particle_id : -1;
  hdf5::Handle type = fmt::time_step_limit_type();
  append_row(limits_.get(), type.get(), &record, fmt::kTimeStepLimitDataset);
}

template <int Dim>
void ResultWriter<Dim>::write_sidecar() const {
  write_file_atomically(xdmf_path_, xdmf_document(title_, grids_xml_));
}

template <int Dim>
void ResultWriter<Dim>::finish(bool completed) {
  finish(RunOutcome{completed ? RunStatus::completed : RunStatus::failed, {}, 0});
}

template <int Dim>
void ResultWriter<Dim>::finish(const RunOutcome& outcome) {
  if (!file_.valid()) return;
  hdf5::ErrorSilencer silence;
  hdf5::write_attribute(file_.get(), fmt::kCompletedAttribute,
                        std::int64_t{outcome.completed() ? 1 : 0});
  write_text(file_.get(), fmt::kStatusAttribute, outcome.status_text());
  write_text(file_.get(), fmt::kFinishedAttribute, utc_now());
  hdf5::check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "HDF5: cannot flush " + h5_path_.string());
  limits_.close();
  diagnostics_.close();
  file_.close();
}

template class ResultWriter<1>;
template class ResultWriter<2>;
template class ResultWriter<3>;

}  // namespace shard
