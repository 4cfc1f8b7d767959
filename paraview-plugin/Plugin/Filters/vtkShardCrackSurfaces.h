// vtkShardCrackSurfaces: a surface through the broken bonds of a Shard result (the reader's
// Broken Bonds output): for each broken bond a small facet at the bond's midpoint, normal to the
// bond, as wide as the particle spacing there (the mean of the two particles' spacing
// (m/rho)^(1/Dim), from their particle_radius, times SizeFactor): a square in 3D, a segment in the
// plane in 2D, a vertex in 1D. Facets are merged where their corners coincide (bonds of a lattice
// plane give one connected surface). With FragmentBoundariesOnly, only the bonds between particles
// of different fragments (point array fragment) are kept: the surfaces that separate the fragments,
// without the damage inside them. Cell arrays: "damage [1]" (mean of the two particles' damage,
// when the input has it), "body [1]" (the first particle's) and "bond_length [m]".
#pragma once

#include "ShardFiltersModule.h"  // export macro
#include "vtkPolyDataAlgorithm.h"

class SHARDFILTERS_EXPORT vtkShardCrackSurfaces : public vtkPolyDataAlgorithm {
 public:
  static vtkShardCrackSurfaces* New();
  vtkTypeMacro(vtkShardCrackSurfaces, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Facet width over the particle spacing (default 1: facets of a lattice plane just touch).
  vtkSetClampMacro(SizeFactor, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(SizeFactor, double);

  /// Keep only the broken bonds whose particles are in different fragments (default off).
  vtkSetMacro(FragmentBoundariesOnly, vtkTypeBool);
  vtkGetMacro(FragmentBoundariesOnly, vtkTypeBool);
  vtkBooleanMacro(FragmentBoundariesOnly, vtkTypeBool);

 protected:
  vtkShardCrackSurfaces() = default;
  ~vtkShardCrackSurfaces() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputs,
                  vtkInformationVector* outputs) override;

 private:
  vtkShardCrackSurfaces(const vtkShardCrackSurfaces&) = delete;
  void operator=(const vtkShardCrackSurfaces&) = delete;

  double SizeFactor = 1.0;
  vtkTypeBool FragmentBoundariesOnly = 0;
};
