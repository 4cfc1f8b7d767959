// vtkShardFragments: the fragments of a Shard result step (the point array "fragment [1]" that
// the solver writes with pair damage; damage/fragments.hpp), on any time step of the reader's
// Particles output (or any dataset or composite dataset with that array).
//
// Output 0: the particles of the NumberOfLargest heaviest fragments (all with 0) as one
// vtkPolyData of vertices, with the input's point arrays and "fragment_rank [1]" (0: the
// heaviest of those present), to colour by fragment.
// Output 1: a vtkTable with one row per fragment present, heaviest first: rank, fragment, body,
// particle_count, mass, centroid.x/y/z and velocity.x/y/z of the centre of mass, the kinetic
// energy of that motion 1/2 M |V|^2, and the radius of gyration sqrt(sum m |x - x_c|^2 / M),
// as in the solver's own fragment table (docs/results.md), so that the two can be compared.
#pragma once

#include "ShardFiltersModule.h"  // export macro
#include "vtkPolyDataAlgorithm.h"

class SHARDFILTERS_EXPORT vtkShardFragments : public vtkPolyDataAlgorithm {
 public:
  static vtkShardFragments* New();
  vtkTypeMacro(vtkShardFragments, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// How many of the heaviest fragments output 0 keeps; 0 keeps all.
  vtkSetClampMacro(NumberOfLargest, int, 0, VTK_INT_MAX);
  vtkGetMacro(NumberOfLargest, int);

  /// Fragments of fewer particles are left out of both outputs (default 1: none is).
  vtkSetClampMacro(MinimumParticles, int, 1, VTK_INT_MAX);
  vtkGetMacro(MinimumParticles, int);

 protected:
  vtkShardFragments();
  ~vtkShardFragments() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputs,
                  vtkInformationVector* outputs) override;

 private:
  vtkShardFragments(const vtkShardFragments&) = delete;
  void operator=(const vtkShardFragments&) = delete;

  int NumberOfLargest = 10;
  int MinimumParticles = 1;
};
