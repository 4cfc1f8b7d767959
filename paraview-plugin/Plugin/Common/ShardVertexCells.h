// One vertex cell per point, 0 .. n-1, built straight into a vtkCellArray's offsets and
// connectivity: how the reader and the Shard Fragments filter make particles renderable (Point
// Gaussian and Points representations draw vertex cells).
#pragma once

#include "vtkCellArray.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

namespace shard_paraview {

inline vtkSmartPointer<vtkCellArray> vertex_cells(vtkIdType n) {
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(n + 1);
  connectivity->SetNumberOfValues(n);
  for (vtkIdType k = 0; k < n; ++k) {
    offsets->SetValue(k, k);
    connectivity->SetValue(k, k);
  }
  offsets->SetValue(n, n);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

}  // namespace shard_paraview
