// vtkShardReader: reads a Shard result file (format shard-result, docs/results.md) into
// ParaView through Shard's own result reader (solver/src/shard/io/result_file.hpp).
//
// Outputs, all at the output step nearest below the requested time (the file's output times are
// the reader's time steps):
//   0 "Particles": a vtkMultiBlockDataSet with one block per body, named after the body, and in
//     it one vtkPolyData per material the body's particles have, named after the material: one
//     vertex per particle, every selected field as a point array named "NAME [UNIT]" (vectors
//     with 3 components, tensors with 9, zero-padded in 1D and 2D), plus the derived
//     "particle_radius [m]", the radius of the sphere (disc in 2D, segment in 1D) whose volume is
//     the particle's m/rho, for drawing particles as spheres of their size;
//   1 "Broken Bonds": a vtkPolyData of every particle of the loaded bodies with one line cell per
//     broken bond (the step's broken_bonds), point arrays id, body, particle_radius and, when
//     the run has pair damage, damage and fragment; cell array bond_length [m];
//   2 "Fragments": the step's fragment table as a vtkTable (one row per fragment, heaviest first;
//     columns with their units; empty without pair damage);
//   3 "FE Parts": a vtkMultiBlockDataSet with one vtkUnstructuredGrid per FE part (a body with
//     discretisation = "fe"), named after the part: its nodes at the step's positions, one
//     VTK_HEXAHEDRON per element, every node field (but the position, which the points are) as
//     a point array and every element field as a cell array, named "NAME [UNIT]" as the
//     particles' are (vectors with 3 components, tensors with 9); no blocks without FE parts.
//     The Fields and Bodies selections apply to the particles only.
// Every output carries the field data "dimension" (1, 2 or 3) and "time [s]".
#pragma once

#include "ShardReadersModule.h"  // export macro
#include "vtkMultiBlockDataSetAlgorithm.h"
#include "vtkNew.h"

class vtkDataArraySelection;

class SHARDREADERS_EXPORT vtkShardReader : public vtkMultiBlockDataSetAlgorithm {
 public:
  static vtkShardReader* New();
  vtkTypeMacro(vtkShardReader, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The result file (STEM.h5).
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// 1 when `name` is an HDF5 file whose root attribute format is "shard-result" and whose
  /// version this build reads; ParaView's File > Open asks this to pick the reader.
  int CanReadFile(const char* name);

  /// Which fields to load (all by default); names without the unit, as the file stores them.
  int GetNumberOfPointArrays();
  const char* GetPointArrayName(int index);
  int GetPointArrayStatus(const char* name);
  void SetPointArrayStatus(const char* name, int status);

  /// Which bodies to load (all by default), by name.
  int GetNumberOfBodyArrays();
  const char* GetBodyArrayName(int index);
  int GetBodyArrayStatus(const char* name);
  void SetBodyArrayStatus(const char* name, int status);

 protected:
  vtkShardReader();
  ~vtkShardReader() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation* request, vtkInformationVector** inputs,
                         vtkInformationVector* outputs) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputs,
                  vtkInformationVector* outputs) override;

 private:
  vtkShardReader(const vtkShardReader&) = delete;
  void operator=(const vtkShardReader&) = delete;

  /// Opens FileName if it is not the open file yet; false (with vtkErrorMacro) on failure.
  bool OpenFile();

  char* FileName = nullptr;
  vtkNew<vtkDataArraySelection> PointArraySelection;
  vtkNew<vtkDataArraySelection> BodySelection;
  class vtkInternals;
  vtkInternals* Internals;
};
