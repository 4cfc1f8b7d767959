#include "vtkShardCrackSurfaces.h"

#include <array>
#include <cmath>

#include "ShardArrayNames.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCleanPolyData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTypeInt64Array.h"

vtkStandardNewMacro(vtkShardCrackSurfaces);

namespace {

using Vec3 = std::array<double, 3>;

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

/// Two unit vectors spanning the plane normal to the unit vector n: t1 from the coordinate axis
/// least aligned with n (the first such axis, so that an axis-aligned bond gets axis-aligned
/// facets whose corners meet those of its lattice neighbours), t2 = n x t1.
std::array<Vec3, 2> tangents(const Vec3& n) {
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (std::abs(n[d]) < std::abs(n[axis])) axis = d;
  Vec3 t1{};
  t1[axis] = 1.0;
  const double along = t1[axis] * n[axis];
  for (int d = 0; d < 3; ++d)
    t1[d] -= along * n[d];
  const double norm = std::sqrt(t1[0] * t1[0] + t1[1] * t1[1] + t1[2] * t1[2]);
  for (double& c : t1)
    c /= norm;
  return {t1, cross(n, t1)};
}

/// The particle spacing (m/rho)^(1/Dim) from the reader's particle_radius, the radius of the
/// sphere (3D), disc (2D) or segment (1D) of volume m/rho.
double spacing_of(double radius, int dim) {
  constexpr double pi = 3.14159265358979323846;
  if (dim == 3) return std::cbrt(4.0 * pi / 3.0) * radius;
  if (dim == 2) return std::sqrt(pi) * radius;
  return 2.0 * radius;
}

/// The facet of a broken bond: across the bond (unit vector n) through its midpoint, `half` its
/// half-width: a point in 1D, a segment in the plane in 2D, a square in 3D.
void add_facet(const Vec3& mid, const Vec3& n, double half, int dim, vtkPoints* points,
               vtkCellArray* facets) {
  if (dim == 1) {
    const vtkIdType p = points->InsertNextPoint(mid.data());
    facets->InsertNextCell(1, &p);
  } else if (dim == 2) {
    // In the plane: the segment through the midpoint normal to the bond.
    const Vec3 t{-n[1], n[0], 0.0};
    const vtkIdType segment[2] = {
        points->InsertNextPoint(mid[0] - half * t[0], mid[1] - half * t[1], mid[2]),
        points->InsertNextPoint(mid[0] + half * t[0], mid[1] + half * t[1], mid[2])};
    facets->InsertNextCell(2, segment);
  } else {
    const auto [t1, t2] = tangents(n);
    vtkIdType quad[4];
    const double signs[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) {
      double corner[3];
      for (int d = 0; d < 3; ++d)
        corner[d] = mid[d] + half * (signs[k][0] * t1[d] + signs[k][1] * t2[d]);
      quad[k] = points->InsertNextPoint(corner);
    }
    facets->InsertNextCell(4, quad);
  }
}

/// output = raw with the corners that coincide to 1e-9 of the bounding box diagonal (round-off)
/// merged, so that neighbouring facets form one surface.
void merge_coincident_corners(vtkPolyData* raw, vtkPolyData* output) {
  vtkNew<vtkCleanPolyData> merge;
  merge->SetInputData(raw);
  merge->SetTolerance(1e-9);
  merge->PointMergingOn();
  merge->ConvertLinesToPointsOff();
  merge->ConvertPolysToLinesOff();
  merge->ConvertStripsToPolysOff();
  merge->Update();
  output->ShallowCopy(merge->GetOutput());
}

/// The Broken Bonds output of the reader and the arrays the facets take (null: absent; fragment
/// set only to keep the bonds between fragments).
struct BrokenBonds {
  vtkPolyData* input = nullptr;
  vtkDataArray* radius = nullptr;
  vtkDataArray* damage = nullptr;
  vtkDataArray* body = nullptr;
  vtkDataArray* length = nullptr;
  vtkDataArray* fragment = nullptr;
  int dim = 3;
};

/// One facet per broken bond (of those between fragments when bonds.fragment is set), size_factor
/// times the mean spacing of its two particles wide, with the cell arrays damage (the two
/// particles' mean; 1 without the array), body (the first particle's) and bond_length.
vtkSmartPointer<vtkPolyData> facets_of(const BrokenBonds& bonds, double size_factor) {
  vtkPolyData* input = bonds.input;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> facets;
  vtkNew<vtkDoubleArray> facet_damage, facet_length;
  facet_damage->SetName("damage [1]");
  facet_length->SetName("bond_length [m]");
  vtkNew<vtkTypeInt64Array> facet_body;
  facet_body->SetName("body [1]");

  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType cell = 0;
  vtkCellArray* lines = input->GetLines();
  for (lines->InitTraversal(); lines->GetNextCell(npts, ids); ++cell) {
    if (npts != 2) continue;
    if (bonds.fragment && bonds.fragment->GetTuple1(ids[0]) == bonds.fragment->GetTuple1(ids[1]))
      continue;
    double a[3], b[3];
    input->GetPoint(ids[0], a);
    input->GetPoint(ids[1], b);
    Vec3 n{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double distance = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (!(distance > 0.0)) continue;
    for (double& c : n)
      c /= distance;
    const Vec3 mid{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
    // Half the facet width: half the mean spacing of the two particles.
    const double half = 0.25 * size_factor *
                        (spacing_of(bonds.radius->GetTuple1(ids[0]), bonds.dim) +
                         spacing_of(bonds.radius->GetTuple1(ids[1]), bonds.dim));
    add_facet(mid, n, half, bonds.dim, points, facets);
    facet_damage->InsertNextValue(
        bonds.damage ? 0.5 * (bonds.damage->GetTuple1(ids[0]) + bonds.damage->GetTuple1(ids[1]))
                     : 1.0);
    facet_body->InsertNextValue(
        bonds.body ? static_cast<vtkTypeInt64>(bonds.body->GetTuple1(ids[0])) : 0);
    facet_length->InsertNextValue(bonds.length ? bonds.length->GetTuple1(cell) : distance);
  }

  auto raw = vtkSmartPointer<vtkPolyData>::New();
  raw->SetPoints(points);
  if (bonds.dim == 1)
    raw->SetVerts(facets);
  else if (bonds.dim == 2)
    raw->SetLines(facets);
  else
    raw->SetPolys(facets);
  raw->GetCellData()->AddArray(facet_damage);
  raw->GetCellData()->AddArray(facet_body);
  raw->GetCellData()->AddArray(facet_length);
  return raw;
}

}  // namespace

void vtkShardCrackSurfaces::PrintSelf(ostream& os, vtkIndent indent) {
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SizeFactor: " << this->SizeFactor << "\n";
  os << indent << "FragmentBoundariesOnly: " << this->FragmentBoundariesOnly << "\n";
}

int vtkShardCrackSurfaces::FillInputPortInformation(int, vtkInformation* info) {
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkShardCrackSurfaces::RequestData(vtkInformation*, vtkInformationVector** inputs,
                                       vtkInformationVector* outputs) {
  using shard_paraview::find_field;
  vtkPolyData* input = vtkPolyData::GetData(inputs[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputs, 0);
  vtkCellArray* lines = input->GetLines();
  if (!lines || lines->GetNumberOfCells() == 0) return 1;
  BrokenBonds bonds;
  bonds.input = input;
  bonds.radius = find_field(input->GetPointData(), "particle_radius");
  if (!bonds.radius) {
    vtkErrorMacro(<< "the input has no particle_radius point array: use the Broken Bonds output "
                     "(port 1) of the Shard Result Reader");
    return 0;
  }
  bonds.damage = find_field(input->GetPointData(), "damage");
  bonds.body = find_field(input->GetPointData(), "body");
  bonds.length = find_field(input->GetCellData(), "bond_length");
  bonds.dim = shard_paraview::dimension_of(input->GetFieldData());
  if (this->FragmentBoundariesOnly) {
    bonds.fragment = find_field(input->GetPointData(), "fragment");
    if (!bonds.fragment) {
      vtkErrorMacro(<< "FragmentBoundariesOnly needs the point array fragment (a run with pair "
                       "damage, the field fragment loaded)");
      return 0;
    }
  }
  merge_coincident_corners(facets_of(bonds, this->SizeFactor), output);
  output->GetFieldData()->PassData(input->GetFieldData());
  return 1;
}
