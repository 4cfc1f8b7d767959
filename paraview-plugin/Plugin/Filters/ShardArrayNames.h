// Finding the arrays of a Shard result by field name: the reader names them "NAME [UNIT]"
// (vtkShardReader.h), so that a filter asks for "mass" and learns the unit from the name.
#pragma once

#include <string>
#include <string_view>

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIntArray.h"

namespace shard_paraview {

/// The array called `name` or "`name` [UNIT]" in `data`, or nullptr.
inline vtkDataArray* find_field(vtkFieldData* data, std::string_view name) {
  if (!data) return nullptr;
  for (int k = 0; k < data->GetNumberOfArrays(); ++k) {
    vtkDataArray* array = data->GetArray(k);
    if (!array || !array->GetName()) continue;
    const std::string_view candidate = array->GetName();
    if (candidate == name ||
        (candidate.size() > name.size() + 2 && candidate.substr(0, name.size()) == name &&
         candidate.substr(name.size(), 2) == " ["))
      return array;
  }
  return nullptr;
}

/// "kg" from "mass [kg]"; "1" when the name carries no unit.
inline std::string unit_of(vtkDataArray* array) {
  const std::string_view name = array && array->GetName() ? array->GetName() : "";
  const auto open = name.rfind(" [");
  if (open == std::string_view::npos || name.back() != ']') return "1";
  return std::string(name.substr(open + 2, name.size() - open - 3));
}

/// The field data "dimension" the reader puts on its outputs (1, 2 or 3), or 3 without it.
inline int dimension_of(vtkFieldData* data) {
  vtkDataArray* dimension = data ? data->GetArray("dimension") : nullptr;
  if (!dimension || dimension->GetNumberOfTuples() < 1) return 3;
  return static_cast<int>(dimension->GetTuple1(0));
}

}  // namespace shard_paraview
