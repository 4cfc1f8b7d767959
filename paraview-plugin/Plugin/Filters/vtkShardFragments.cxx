#include "vtkShardFragments.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "../Common/ShardVertexCells.h"
#include "ShardArrayNames.h"
#include "shard/core/extent_units.hpp"
#include "vtkCellArray.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataObjectTreeIterator.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"
#include "vtkTypeInt64Array.h"

vtkStandardNewMacro(vtkShardFragments);

namespace {

/// The leaves of the input with points: the dataset itself, or each leaf of a composite.
std::vector<vtkDataSet*> leaves_of(vtkDataObject* input) {
  std::vector<vtkDataSet*> leaves;
  if (auto* dataset = vtkDataSet::SafeDownCast(input)) {
    leaves.push_back(dataset);
  } else if (auto* composite = vtkCompositeDataSet::SafeDownCast(input)) {
    vtkSmartPointer<vtkCompositeDataIterator> it;
    it.TakeReference(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      if (auto* leaf = vtkDataSet::SafeDownCast(it->GetCurrentDataObject())) leaves.push_back(leaf);
  }
  return leaves;
}

/// Sums over one fragment's particles.
struct FragmentSums {
  std::int64_t fragment = 0;
  std::int64_t body = -1;
  std::int64_t particle_count = 0;
  double mass = 0.0;
  std::array<double, 3> moment{};    ///< sum m x
  std::array<double, 3> momentum{};  ///< sum m v
  double inertia = 0.0;              ///< sum m |x - x_c|^2 (second pass)
  std::array<double, 3> centroid() const {
    return {moment[0] / mass, moment[1] / mass, moment[2] / mass};
  }
};

/// The fragments of the input: their sums, and the model's dimension (for the units).
struct FragmentTally {
  std::vector<FragmentSums> sums;
  int dim = 3;
  /// The point array a leaf with points lacks ("fragment" or "mass"); empty when none is missing.
  std::string missing;
};

/// Pass 1: mass, moment and momentum per fragment; pass 2: the inertia about each centroid.
/// Stops at the first leaf with points that lacks the fragment or the mass array (`missing`).
FragmentTally tally_fragments(const std::vector<vtkDataSet*>& leaves, vtkDataObject* input) {
  using shard_paraview::find_field;
  FragmentTally tally;
  tally.dim = shard_paraview::dimension_of(input->GetFieldData());
  std::unordered_map<std::int64_t, std::size_t> slot_of;
  std::vector<FragmentSums>& sums = tally.sums;
  for (vtkDataSet* leaf : leaves) {
    if (leaf->GetNumberOfPoints() == 0) continue;
    vtkPointData* pd = leaf->GetPointData();
    vtkDataArray* fragment = find_field(pd, "fragment");
    vtkDataArray* mass = find_field(pd, "mass");
    if (!fragment || !mass) {
      tally.missing = fragment ? "mass" : "fragment";
      return tally;
    }
    tally.dim = shard_paraview::dimension_of(leaf->GetFieldData());
    vtkDataArray* velocity = find_field(pd, "velocity");
    vtkDataArray* body = find_field(pd, "body");
    for (vtkIdType i = 0; i < leaf->GetNumberOfPoints(); ++i) {
      const auto f = static_cast<std::int64_t>(fragment->GetTuple1(i));
      auto [at, added] = slot_of.try_emplace(f, sums.size());
      if (added) sums.push_back({f});
      FragmentSums& s = sums[at->second];
      const double m = mass->GetTuple1(i);
      double x[3];
      leaf->GetPoint(i, x);
      s.mass += m;
      ++s.particle_count;
      if (s.body < 0 && body) s.body = static_cast<std::int64_t>(body->GetTuple1(i));
      for (int d = 0; d < 3; ++d) {
        s.moment[d] += m * x[d];
        if (velocity) s.momentum[d] += m * velocity->GetComponent(i, d);
      }
    }
  }
  for (vtkDataSet* leaf : leaves) {
    if (leaf->GetNumberOfPoints() == 0) continue;
    vtkDataArray* fragment = find_field(leaf->GetPointData(), "fragment");
    vtkDataArray* mass = find_field(leaf->GetPointData(), "mass");
    for (vtkIdType i = 0; i < leaf->GetNumberOfPoints(); ++i) {
      FragmentSums& s = sums[slot_of[static_cast<std::int64_t>(fragment->GetTuple1(i))]];
      const auto c = s.centroid();
      double x[3];
      leaf->GetPoint(i, x);
      double r2 = 0.0;
      for (int d = 0; d < 3; ++d)
        r2 += (x[d] - c[d]) * (x[d] - c[d]);
      s.inertia += mass->GetTuple1(i) * r2;
    }
  }
  return tally;
}

/// The fragments of at least min_particles, by decreasing mass (ties: the smaller fragment index
/// first), as the solver numbers them.
std::vector<std::size_t> heaviest_first(const std::vector<FragmentSums>& sums, int min_particles) {
  std::vector<std::size_t> order;
  for (std::size_t k = 0; k < sums.size(); ++k)
    if (sums[k].particle_count >= min_particles) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (sums[a].mass != sums[b].mass) return sums[a].mass > sums[b].mass;
    return sums[a].fragment < sums[b].fragment;
  });
  return order;
}

/// Output 1: one row per fragment in `order`, with units in the column names (per metre of
/// thickness in 2D: core/extent_units.hpp).
void fill_fragment_table(const FragmentTally& tally, const std::vector<std::size_t>& order,
                         vtkTable* table) {
  const std::string mass_unit(shard::unit_in_dimension("kg", tally.dim));
  const std::string energy_unit(shard::unit_in_dimension("J", tally.dim));
  const auto integer_column = [&](const char* name) {
    vtkNew<vtkTypeInt64Array> column;
    column->SetName(name);
    column->SetNumberOfValues(static_cast<vtkIdType>(order.size()));
    table->AddColumn(column);
    return column.GetPointer();
  };
  const auto real_column = [&](const std::string& name) {
    vtkNew<vtkDoubleArray> column;
    column->SetName(name.c_str());
    column->SetNumberOfValues(static_cast<vtkIdType>(order.size()));
    table->AddColumn(column);
    return column.GetPointer();
  };
  vtkTypeInt64Array* rank = integer_column("rank [1]");
  vtkTypeInt64Array* fragment_index = integer_column("fragment [1]");
  vtkTypeInt64Array* body = integer_column("body [1]");
  vtkTypeInt64Array* count = integer_column("particle_count [1]");
  vtkDoubleArray* mass = real_column(std::string("mass [") + mass_unit + "]");
  std::array<vtkDoubleArray*, 3> centroid{}, velocity{};
  for (int d = 0; d < 3; ++d) {
    const std::string axis(1, static_cast<char>('x' + d));
    centroid[d] = real_column("centroid." + axis + " [m]");
  }
  for (int d = 0; d < 3; ++d) {
    const std::string axis(1, static_cast<char>('x' + d));
    velocity[d] = real_column("velocity." + axis + " [m/s]");
  }
  vtkDoubleArray* kinetic = real_column(std::string("kinetic_energy [") + energy_unit + "]");
  vtkDoubleArray* gyration = real_column("radius_of_gyration [m]");
  for (std::size_t r = 0; r < order.size(); ++r) {
    const FragmentSums& s = tally.sums[order[r]];
    const auto row = static_cast<vtkIdType>(r);
    rank->SetValue(row, static_cast<vtkTypeInt64>(r));
    fragment_index->SetValue(row, s.fragment);
    body->SetValue(row, s.body);
    count->SetValue(row, s.particle_count);
    mass->SetValue(row, s.mass);
    double v2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      centroid[d]->SetValue(row, s.moment[d] / s.mass);
      const double v = s.momentum[d] / s.mass;
      velocity[d]->SetValue(row, v);
      v2 += v * v;
    }
    kinetic->SetValue(row, 0.5 * s.mass * v2);
    gyration->SetValue(row, std::sqrt(s.inertia / s.mass));
  }
}

/// Output 0: the particles of the fragments ranked below `kept`, with the point arrays every leaf
/// has and their rank as "fragment_rank [1]".
void copy_kept_particles(const std::vector<vtkDataSet*>& leaves,
                         const std::unordered_map<std::int64_t, std::int64_t>& rank_of,
                         std::int64_t kept, vtkPolyData* particles) {
  vtkDataSetAttributes::FieldList fields(static_cast<int>(leaves.size()));
  bool first = true;
  for (vtkDataSet* leaf : leaves) {
    if (first)
      fields.InitializeFieldList(leaf->GetPointData());
    else
      fields.IntersectFieldList(leaf->GetPointData());
    first = false;
  }
  vtkIdType total = 0;
  for (vtkDataSet* leaf : leaves)
    total += leaf->GetNumberOfPoints();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->Allocate(total);
  vtkPointData* out = particles->GetPointData();
  out->CopyAllocate(fields, total);
  vtkNew<vtkTypeInt64Array> rank_array;
  rank_array->SetName("fragment_rank [1]");
  for (int index = 0; index < static_cast<int>(leaves.size()); ++index) {
    vtkDataSet* leaf = leaves[static_cast<std::size_t>(index)];
    vtkDataArray* fragment = shard_paraview::find_field(leaf->GetPointData(), "fragment");
    if (!fragment) continue;
    for (vtkIdType i = 0; i < leaf->GetNumberOfPoints(); ++i) {
      const auto found = rank_of.find(static_cast<std::int64_t>(fragment->GetTuple1(i)));
      if (found == rank_of.end() || found->second >= kept) continue;
      double x[3];
      leaf->GetPoint(i, x);
      const vtkIdType to = points->InsertNextPoint(x);
      out->CopyData(fields, leaf->GetPointData(), index, i, to);
      rank_array->InsertNextValue(found->second);
    }
  }
  particles->SetPoints(points);
  particles->SetVerts(shard_paraview::vertex_cells(points->GetNumberOfPoints()));
  out->AddArray(rank_array);
}

}  // namespace

vtkShardFragments::vtkShardFragments() {
  this->SetNumberOfOutputPorts(2);
}

void vtkShardFragments::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfLargest: " << this->NumberOfLargest << "\n";
  os << indent << "MinimumParticles: " << this->MinimumParticles << "\n";
}

int vtkShardFragments::FillInputPortInformation(int, vtkInformation* info) {
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkCompositeDataSet");
  return 1;
}

int vtkShardFragments::FillOutputPortInformation(int port, vtkInformation* info) {
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkPolyData" : "vtkTable");
  return 1;
}

int vtkShardFragments::RequestData(vtkInformation*, vtkInformationVector** inputs,
                                   vtkInformationVector* outputs) {
  vtkDataObject* input = vtkDataObject::GetData(inputs[0], 0);
  const std::vector<vtkDataSet*> leaves = leaves_of(input);
  if (leaves.empty()) return 1;
  const FragmentTally tally = tally_fragments(leaves, input);
  if (!tally.missing.empty()) {
    vtkErrorMacro(<< "the input has no " << tally.missing
                  << " point array: load a Shard result of a run with pair damage "
                     "([materials.damage]) and keep the fields fragment and mass selected");
    return 0;
  }
  const std::vector<std::size_t> order = heaviest_first(tally.sums, this->MinimumParticles);
  auto* table = vtkTable::GetData(outputs, 1);
  fill_fragment_table(tally, order, table);
  std::unordered_map<std::int64_t, std::int64_t> rank_of;
  for (std::size_t r = 0; r < order.size(); ++r)
    rank_of[tally.sums[order[r]].fragment] = static_cast<std::int64_t>(r);
  const std::int64_t kept =
      this->NumberOfLargest == 0 ? static_cast<std::int64_t>(order.size()) : this->NumberOfLargest;
  auto* particles = vtkPolyData::GetData(outputs, 0);
  copy_kept_particles(leaves, rank_of, kept, particles);
  particles->GetFieldData()->PassData(leaves.front()->GetFieldData());
  table->GetFieldData()->PassData(leaves.front()->GetFieldData());
  return 1;
}
