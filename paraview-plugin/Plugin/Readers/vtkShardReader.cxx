#include "vtkShardReader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "../Common/ShardVertexCells.h"
#include "shard/io/result_file.hpp"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkCompositeDataPipeline.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArraySelection.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkTable.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnstructuredGrid.h"

vtkStandardNewMacro(vtkShardReader);

namespace {

constexpr int kParticlesPort = 0;
constexpr int kBrokenBondsPort = 1;
constexpr int kFragmentsPort = 2;
constexpr int kFePartsPort = 3;
constexpr int kPortCount = 4;

/// The array name ParaView shows: "NAME [UNIT]", as the XDMF sidecar names its attributes.
std::string display_name(const std::string& name, const std::string& unit) {
  return name + " [" + unit + "]";
}

/// The output step shown at time t: the last one whose time is at or before t (with a relative
/// tolerance of 1e-12), the first one before the first time.
std::size_t step_at(const std::vector<double>& times, double t) {
  const double tolerance = 1e-12 * std::max(1.0, std::abs(t));
  const auto after = std::upper_bound(times.begin(), times.end(), t + tolerance);
  return after == times.begin() ? 0 : static_cast<std::size_t>(after - times.begin() - 1);
}

/// One field of the step gathered over `indices` into a VTK array: integers as int64, scalars
/// with one component, vectors with 3 (zero-padded), tensors with 9 (row-major, zero-padded).
vtkSmartPointer<vtkDataArray> gather(const shard::ResultField& field, const shard::FieldData& data,
                                     const std::vector<vtkIdType>& indices, int dim) {
  vtkSmartPointer<vtkDataArray> array;
  int components = 1;
  if (field.rank == shard::FieldRank::vector)
    components = 3;
  else if (field.rank == shard::FieldRank::tensor)
    components = 9;
  if (field.integer && components == 1)
    array = vtkSmartPointer<vtkTypeInt64Array>::New();
  else
    array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(display_name(field.name, field.unit).c_str());
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(indices.size()));
  std::vector<double> tuple(components, 0.0);
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const auto i = static_cast<std::size_t>(indices[k]);
    std::fill(tuple.begin(), tuple.end(), 0.0);
    if (components == 1) {
      tuple[0] = data.values[i];
    } else if (components == 3) {
      for (int d = 0; d < dim; ++d)
        tuple[d] = data.values[i * dim + d];
    } else {
      for (int r = 0; r < dim; ++r)
        for (int c = 0; c < dim; ++c)
          tuple[3 * r + c] = data.values[(i * dim + r) * dim + c];
    }
    array->SetTuple(static_cast<vtkIdType>(k), tuple.data());
  }
  return array;
}

/// Points (position3) and one vertex cell per point for the particles `indices`.
vtkSmartPointer<vtkPolyData> particle_cloud(const shard::FieldData& position3,
                                            const std::vector<vtkIdType>& indices) {
  const auto n = static_cast<vtkIdType>(indices.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(indices[k]);
    points->SetPoint(k, position3.values[3 * i], position3.values[3 * i + 1],
                     position3.values[3 * i + 2]);
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(points);
  cloud->SetVerts(shard_paraview::vertex_cells(n));
  return cloud;
}

/// Field data "dimension" and "time [s]" on an output.
void add_step_information(vtkDataObject* output, int dim, double time) {
  vtkNew<vtkIntArray> dimension;
  dimension->SetName("dimension");
  dimension->InsertNextValue(dim);
  vtkNew<vtkDoubleArray> time_array;
  time_array->SetName("time [s]");
  time_array->InsertNextValue(time);
  output->GetFieldData()->AddArray(dimension);
  output->GetFieldData()->AddArray(time_array);
}

/// The datasets of one output step, each read once however many outputs use it.
struct StepDatasets {
  const shard::ResultFile& file;
  std::size_t step;
  std::map<std::string, shard::FieldData> read{};

  const shard::FieldData& get(const std::string& name) {
    auto found = read.find(name);
    if (found == read.end()) found = read.emplace(name, file.read_field(step, name)).first;
    return found->second;
  }
};

/// The particles of the loaded bodies: by body, then material (the blocks), and all of them.
struct LoadedParticles {
  std::map<int, std::map<int, std::vector<vtkIdType>>> groups;
  std::vector<vtkIdType> all;
};

/// The time the pipeline asks for (the first output port's that has one), else the first time.
double requested_time(const shard::ResultFile& file, vtkInformationVector* outputs) {
  for (int port = 0; port < kPortCount; ++port) {
    vtkInformation* info = outputs->GetInformationObject(port);
    if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
      return info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  return file.times().front();
}

/// The field particle_radius that the reader adds (from mass and density).
const shard::ResultField kRadiusField{"particle_radius", "r", "m",
                                      "radius of the sphere of the particle's volume m/rho"};

/// The radius of the sphere (3D), disc (2D) or segment (1D) of each particle's volume m/rho;
/// nullopt when the step lacks the mass or the density.
std::optional<shard::FieldData> particle_radius(StepDatasets& datasets, int dim) {
  if (!datasets.file.has_dataset(datasets.step, "mass") ||
      !datasets.file.has_dataset(datasets.step, "density"))
    return std::nullopt;
  const shard::FieldData& mass = datasets.get("mass");
  const shard::FieldData& density = datasets.get("density");
  const std::size_t n = datasets.file.particle_count(datasets.step);
  shard::FieldData radius;
  radius.shape = {n};
  radius.values.resize(n);
  constexpr double pi = 3.14159265358979323846;
  for (std::size_t i = 0; i < n; ++i) {
    const double volume = mass.values[i] / density.values[i];
    radius.values[i] = dim == 3   ? std::cbrt(3.0 * volume / (4.0 * pi))
                       : dim == 2 ? std::sqrt(volume / pi)
                                  : 0.5 * volume;
  }
  return radius;
}

/// Output 1: the loaded particles as points, the broken bonds between them as line cells with
/// their length, and the point arrays id, body, damage, fragment and particle_radius.
void fill_broken_bonds(StepDatasets& datasets, const std::vector<vtkIdType>& loaded,
                       const std::optional<shard::FieldData>& radius, vtkPolyData* bonds) {
  const int dim = datasets.file.dimension();
  vtkSmartPointer<vtkPolyData> bond_cloud = particle_cloud(datasets.get("position3"), loaded);
  bonds->SetPoints(bond_cloud->GetPoints());
  const shard::FieldData& id = datasets.get("id");
  std::unordered_map<std::int64_t, vtkIdType> local_of;
  local_of.reserve(loaded.size());
  for (std::size_t k = 0; k < loaded.size(); ++k)
    local_of[static_cast<std::int64_t>(id.values[static_cast<std::size_t>(loaded[k])])] =
        static_cast<vtkIdType>(k);
  const std::vector<std::int64_t> pairs = datasets.file.read_broken_bonds(datasets.step);
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> length;
  length->SetName("bond_length [m]");
  for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) {
    const auto a = local_of.find(pairs[k]), c = local_of.find(pairs[k + 1]);
    if (a == local_of.end() || c == local_of.end()) continue;
    const vtkIdType line[2] = {a->second, c->second};
    lines->InsertNextCell(2, line);
    double pa[3], pc[3];
    bonds->GetPoints()->GetPoint(a->second, pa);
    bonds->GetPoints()->GetPoint(c->second, pc);
    length->InsertNextValue(std::sqrt((pa[0] - pc[0]) * (pa[0] - pc[0]) +
                                      (pa[1] - pc[1]) * (pa[1] - pc[1]) +
                                      (pa[2] - pc[2]) * (pa[2] - pc[2])));
  }
  bonds->SetLines(lines);
  bonds->GetCellData()->AddArray(length);
  for (const shard::ResultField& field : datasets.file.fields(datasets.step))
    if (field.name == "id" || field.name == "body" || field.name == "damage" ||
        field.name == "fragment")
      bonds->GetPointData()->AddArray(gather(field, datasets.get(field.name), loaded, dim));
  if (radius) bonds->GetPointData()->AddArray(gather(kRadiusField, *radius, loaded, dim));
}

/// Output 2: the step's fragment table, one row per fragment, with a leading fragment index
/// column; empty without one.
void fill_fragment_table(const shard::DiagnosticsTable& table, vtkTable* fragments) {
  if (table.columns.empty()) return;
  vtkNew<vtkTypeInt64Array> index;
  index->SetName("fragment [1]");
  index->SetNumberOfValues(static_cast<vtkIdType>(table.rows));
  for (std::size_t r = 0; r < table.rows; ++r)
    index->SetValue(static_cast<vtkIdType>(r), static_cast<vtkTypeInt64>(r));
  fragments->AddColumn(index);
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    const bool integral = table.columns[c] == "body" || table.columns[c] == "particle_count";
    vtkSmartPointer<vtkDataArray> column;
    if (integral)
      column = vtkSmartPointer<vtkTypeInt64Array>::New();
    else
      column = vtkSmartPointer<vtkDoubleArray>::New();
    column->SetName(display_name(table.columns[c], table.units[c]).c_str());
    column->SetNumberOfTuples(static_cast<vtkIdType>(table.rows));
    for (std::size_t r = 0; r < table.rows; ++r)
      column->SetTuple1(static_cast<vtkIdType>(r), table.at(r, c));
    fragments->AddColumn(column);
  }
}

/// Output 3: one vtkUnstructuredGrid per FE part of the result (docs/results.md, "FE parts"),
/// named after it: the points at the step's node positions, a VTK_HEXAHEDRON per element (the
/// file stores VTK's node order), every node field but the position as point data and every
/// element field as cell data, named "NAME [UNIT]"; no blocks for a result without FE parts.
void fill_fe_parts(const shard::ResultFile& file, std::size_t step, vtkMultiBlockDataSet* parts) {
  const int dim = file.dimension();
  parts->SetNumberOfBlocks(0);
  unsigned int block = 0;
  for (const shard::ResultFePart& part : file.fe_parts()) {
    const shard::ResultFeMesh mesh = file.read_fe_mesh(part.name);
    const shard::FieldData position =
        file.read_fe_field(step, part.name, shard::FeCentre::nodes, "position");
    const auto n = static_cast<vtkIdType>(mesh.nodes);
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i) {
      double x[3] = {0.0, 0.0, 0.0};
      for (int d = 0; d < dim; ++d)
        x[d] = position.values[static_cast<std::size_t>(i) * dim + d];
      points->SetPoint(i, x);
    }
    vtkNew<vtkCellArray> cells;
    cells->AllocateExact(static_cast<vtkIdType>(mesh.elements), 8 * mesh.elements);
    for (std::size_t k = 0; k < mesh.elements; ++k) {
      vtkIdType nodes[8];
      for (int c = 0; c < 8; ++c)
        nodes[c] = static_cast<vtkIdType>(mesh.hexahedra[8 * k + c]);
      cells->InsertNextCell(8, nodes);
    }
    vtkNew<vtkUnstructuredGrid> grid;
    grid->SetPoints(points);
    grid->SetCells(VTK_HEXAHEDRON, cells);
    for (const shard::FeCentre centre : {shard::FeCentre::nodes, shard::FeCentre::elements}) {
      const std::size_t count = centre == shard::FeCentre::nodes ? mesh.nodes : mesh.elements;
      std::vector<vtkIdType> all(count);
      for (std::size_t i = 0; i < count; ++i)
        all[i] = static_cast<vtkIdType>(i);
      vtkDataSetAttributes* attributes =
          centre == shard::FeCentre::nodes
              ? static_cast<vtkDataSetAttributes*>(grid->GetPointData())
              : grid->GetCellData();
      for (const shard::ResultField& field : file.fe_fields(step, part.name, centre)) {
        if (centre == shard::FeCentre::nodes && field.name == "position") continue;
        attributes->AddArray(
            gather(field, file.read_fe_field(step, part.name, centre, field.name), all, dim));
      }
    }
    add_step_information(grid, dim, file.time(step));
    parts->SetBlock(block, grid);
    parts->GetMetaData(block)->Set(vtkCompositeDataSet::NAME(), part.name);
    ++block;
  }
}

/// The particles of the bodies `bodies` enables, by body and material, and all of them in file
/// order.
LoadedParticles loaded_particles(StepDatasets& datasets, const std::vector<std::string>& body_names,
                                 vtkDataArraySelection* bodies) {
  const shard::FieldData& body = datasets.get("body");
  const shard::FieldData& material = datasets.get("material");
  std::vector<char> body_loaded(body_names.size(), 0);
  for (std::size_t b = 0; b < body_names.size(); ++b)
    body_loaded[b] = bodies->ArrayIsEnabled(body_names[b].c_str()) ? 1 : 0;
  LoadedParticles loaded;
  const std::size_t n = datasets.file.particle_count(datasets.step);
  for (std::size_t i = 0; i < n; ++i) {
    const auto b = static_cast<std::size_t>(body.values[i]);
    if (b < body_loaded.size() && !body_loaded[b]) continue;
    loaded.groups[static_cast<int>(b)][static_cast<int>(material.values[i])].push_back(
        static_cast<vtkIdType>(i));
    loaded.all.push_back(static_cast<vtkIdType>(i));
  }
  return loaded;
}

/// Output 0: a block per loaded body, a leaf per material in it, with the fields `selection`
/// enables and the particle radius.
void fill_particle_blocks(StepDatasets& datasets, const LoadedParticles& loaded,
                          const std::optional<shard::FieldData>& radius,
                          vtkDataArraySelection* selection,
                          const std::vector<std::string>& body_names,
                          const std::vector<std::string>& material_names,
                          vtkMultiBlockDataSet* particles) {
  const int dim = datasets.file.dimension();
  // Every selected field, read once.
  std::vector<std::pair<const shard::ResultField*, const shard::FieldData*>> selected;
  const std::vector<shard::ResultField> fields = datasets.file.fields(datasets.step);
  for (const shard::ResultField& field : fields)
    if (field.name != "position" && selection->ArrayIsEnabled(field.name.c_str()))
      selected.emplace_back(&field, &datasets.get(field.name));
  const auto name_of = [](const std::vector<std::string>& names, int index, const char* kind) {
    return index >= 0 && static_cast<std::size_t>(index) < names.size()
               ? names[static_cast<std::size_t>(index)]
               : std::string(kind) + " " + std::to_string(index);
  };
  const shard::FieldData& position3 = datasets.get("position3");
  particles->SetNumberOfBlocks(0);
  unsigned int block = 0;
  for (const auto& [b, by_material] : loaded.groups) {
    vtkNew<vtkMultiBlockDataSet> body_block;
    unsigned int leaf = 0;
    for (const auto& [m, indices] : by_material) {
      vtkSmartPointer<vtkPolyData> cloud = particle_cloud(position3, indices);
      for (const auto& [field, data] : selected)
        cloud->GetPointData()->AddArray(gather(*field, *data, indices, dim));
      if (radius) cloud->GetPointData()->AddArray(gather(kRadiusField, *radius, indices, dim));
      add_step_information(cloud, dim, datasets.file.time(datasets.step));
      body_block->SetBlock(leaf, cloud);
      body_block->GetMetaData(leaf)->Set(vtkCompositeDataSet::NAME(),
                                         name_of(material_names, m, "material"));
      ++leaf;
    }
    particles->SetBlock(block, body_block);
    particles->GetMetaData(block)->Set(vtkCompositeDataSet::NAME(), name_of(body_names, b, "body"));
    ++block;
  }
}

}  // namespace

class vtkShardReader::vtkInternals {
 public:
  std::unique_ptr<shard::ResultFile> file;
  std::string opened;  ///< the FileName the open file was opened from
  std::vector<std::string> body_names;
  std::vector<std::string> material_names;
};

vtkShardReader::vtkShardReader() : Internals(new vtkInternals) {
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(kPortCount);
}

vtkShardReader::~vtkShardReader() {
  this->SetFileName(nullptr);
  delete this->Internals;
}

void vtkShardReader::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}

int vtkShardReader::CanReadFile(const char* name) {
  // A result file is claimed by its root attribute alone, however damaged the rest: opening it
  // then reports what is wrong (RequestInformation) instead of ParaView finding no reader.
  return name && shard::ResultFile::is_result_file(name) ? 1 : 0;
}

int vtkShardReader::GetNumberOfPointArrays() {
  return this->PointArraySelection->GetNumberOfArrays();
}
const char* vtkShardReader::GetPointArrayName(int index) {
  return this->PointArraySelection->GetArrayName(index);
}
int vtkShardReader::GetPointArrayStatus(const char* name) {
  return this->PointArraySelection->ArrayIsEnabled(name);
}
void vtkShardReader::SetPointArrayStatus(const char* name, int status) {
  if (status == this->GetPointArrayStatus(name)) return;
  status ? this->PointArraySelection->EnableArray(name)
         : this->PointArraySelection->DisableArray(name);
  this->Modified();
}

int vtkShardReader::GetNumberOfBodyArrays() {
  return this->BodySelection->GetNumberOfArrays();
}
const char* vtkShardReader::GetBodyArrayName(int index) {
  return this->BodySelection->GetArrayName(index);
}
int vtkShardReader::GetBodyArrayStatus(const char* name) {
  return this->BodySelection->ArrayIsEnabled(name);
}
void vtkShardReader::SetBodyArrayStatus(const char* name, int status) {
  if (status == this->GetBodyArrayStatus(name)) return;
  status ? this->BodySelection->EnableArray(name) : this->BodySelection->DisableArray(name);
  this->Modified();
}

int vtkShardReader::FillOutputPortInformation(int port, vtkInformation* info) {
  if (port == kParticlesPort)
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMultiBlockDataSet");
  else if (port == kBrokenBondsPort)
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
  else if (port == kFragmentsPort)
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
  else if (port == kFePartsPort)
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkMultiBlockDataSet");
  else
    return 0;
  return 1;
}

bool vtkShardReader::OpenFile() {
  if (!this->FileName || !*this->FileName) {
    vtkErrorMacro(<< "no file name: set FileName to a Shard result (.h5)");
    return false;
  }
  vtkInternals& internals = *this->Internals;
  if (internals.file && internals.opened == this->FileName) return true;
  internals.file.reset();
  try {
    internals.file = std::make_unique<shard::ResultFile>(this->FileName);
  } catch (const shard::ResultFileError& error) {
    vtkErrorMacro(<< error.what());  // "FILE: DATASET: what is wrong"
    return false;
  } catch (const std::exception& error) {
    vtkErrorMacro(<< "cannot read " << this->FileName << ": " << error.what());
    return false;
  } catch (...) {
    vtkErrorMacro(<< "cannot read " << this->FileName << ": unknown error");
    return false;
  }
  internals.opened = this->FileName;
  const shard::ResultFile& file = *internals.file;
  this->PointArraySelection->RemoveAllArrays();
  this->BodySelection->RemoveAllArrays();
  internals.body_names = file.body_names();
  internals.material_names = file.material_names();
  if (file.step_count() == 0) return true;
  try {
    // Fields: those of the first and of the last output step (a field may start later).
    for (std::size_t step : {std::size_t{0}, file.step_count() - 1})
      for (const shard::ResultField& field : file.fields(step))
        if (field.name != "position" && !this->PointArraySelection->ArrayExists(field.name.c_str()))
          this->PointArraySelection->AddArray(field.name.c_str());
    // Bodies: by name, or "body K" in a file written without names, for K from 0 to the
    // largest index of the first step (the reader has checked that the indices are integers
    // >= 0; a body index is at most the particle count in a file without names).
    if (internals.body_names.empty()) {
      const shard::FieldData body = file.read_field(0, "body");
      const double last =
          body.values.empty() ? -1.0 : *std::max_element(body.values.begin(), body.values.end());
      if (last >= static_cast<double>(std::max<std::size_t>(file.particle_count(0), 1)))
        throw std::runtime_error("/steps/000000/body: body index " + std::to_string(last) +
                                 " in a file of " + std::to_string(file.particle_count(0)) +
                                 " particles that names no bodies");
      for (int b = 0; b <= static_cast<int>(last); ++b)
        internals.body_names.push_back("body " + std::to_string(b));
    }
    for (const std::string& name : internals.body_names)
      this->BodySelection->AddArray(name.c_str());
  } catch (const shard::ResultFileError& error) {
    vtkErrorMacro(<< error.what());
    internals.file.reset();
    return false;
  } catch (const std::exception& error) {
    vtkErrorMacro(<< "cannot read " << this->FileName << ": " << error.what());
    internals.file.reset();
    return false;
  } catch (...) {
    vtkErrorMacro(<< "cannot read " << this->FileName << ": unknown error");
    internals.file.reset();
    return false;
  }
  return true;
}

int vtkShardReader::RequestInformation(vtkInformation*, vtkInformationVector**,
                                       vtkInformationVector* outputs) {
  if (!this->OpenFile()) return 0;
  const std::vector<double>& times = this->Internals->file->times();
  for (int port = 0; port < kPortCount; ++port) {
    vtkInformation* info = outputs->GetInformationObject(port);
    if (times.empty()) {
      info->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
      info->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
      continue;
    }
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), times.data(),
              static_cast<int>(times.size()));
    const double range[2] = {times.front(), times.back()};
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

int vtkShardReader::RequestData(vtkInformation*, vtkInformationVector**,
                                vtkInformationVector* outputs) {
  if (!this->OpenFile()) return 0;
  vtkInternals& internals = *this->Internals;
  const shard::ResultFile& file = *internals.file;
  if (file.step_count() == 0) {
    vtkWarningMacro(<< this->FileName << " has no output step yet");
    return 1;
  }
  const std::size_t step = step_at(file.times(), requested_time(file, outputs));
  const double time = file.time(step);
  const int dim = file.dimension();
  try {
    StepDatasets datasets{file, step};
    const LoadedParticles loaded =
        loaded_particles(datasets, internals.body_names, this->BodySelection);
    const std::optional<shard::FieldData> radius = particle_radius(datasets, dim);

    auto* particles = vtkMultiBlockDataSet::GetData(outputs, kParticlesPort);
    fill_particle_blocks(datasets, loaded, radius, this->PointArraySelection, internals.body_names,
                         internals.material_names, particles);
    add_step_information(particles, dim, time);

    auto* bonds = vtkPolyData::GetData(outputs, kBrokenBondsPort);
    fill_broken_bonds(datasets, loaded.all, radius, bonds);
    add_step_information(bonds, dim, time);

    auto* fragments = vtkTable::GetData(outputs, kFragmentsPort);
    fill_fragment_table(file.read_fragments(step), fragments);
    add_step_information(fragments, dim, time);

    auto* fe_parts = vtkMultiBlockDataSet::GetData(outputs, kFePartsPort);
    fill_fe_parts(file, step, fe_parts);
    add_step_information(fe_parts, dim, time);
  } catch (const shard::ResultFileError& error) {
    // The reader (shard::ResultFile) checks every dataset it reads against the format: a
    // damaged file ends here with the file and the dataset named, never in a crash of ParaView.
    vtkErrorMacro(<< error.what());
    return 0;
  } catch (const std::exception& error) {
    vtkErrorMacro(<< "cannot read output step " << step << " of " << this->FileName << ": "
                  << error.what());
    return 0;
  } catch (...) {
    vtkErrorMacro(<< "cannot read output step " << step << " of " << this->FileName
                  << ": unknown error");
    return 0;
  }
  for (int port = 0; port < kPortCount; ++port)
    vtkDataObject::GetData(outputs, port)
        ->GetInformation()
        ->Set(vtkDataObject::DATA_TIME_STEP(), time);
  return 1;
}
