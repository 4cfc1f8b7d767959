#pragma once
// The case builder: turns a validated case (CaseSpec) into a Model<Dim> the solver runs, filling
// each body's shape with particles and setting their initial state. The one way in for the
// command line, the GUI and the tests (docs/architecture.md, "Components and front ends").

#include <stdexcept>
#include <string>
#include <vector>

#include "shard/case/case_spec.hpp"
#include "shard/preprocessor/relaxation_report.hpp"
#include "shard/simulation/model.hpp"

namespace shard {

/// Builds the model of a case whose run.dimension equals Dim. Primitive shapes (box, plate,
/// cylinder, sphere, disc, annulus) are filled as primitive_body.hpp says; geometry files are read,
/// placed and filled as their shape says (geometry.hpp, shape_fill.hpp), particle set files are
/// read and placed (particle_set_file.hpp), each particle's mass being the density times its
/// volume. Throws std::invalid_argument when the case cannot be built (its dimension differs from
/// Dim, or two bodies overlap: body_overlap.hpp) and GeometryError for an unusable geometry file.
/// With `report`, fills it as well.
/// What building a model measured that the user should see before the run (`shard run` prints
/// it): the relaxation of each body a relaxed fill filled (relaxation_report.hpp), and what the
/// builder changed of the case's request (a lattice shifted off a symmetry plane).
struct BuildReport {
  struct Relaxation {
    std::string body;
    RelaxationReport report;
  };
  std::vector<Relaxation> relaxations;
  std::vector<std::string> notes;  ///< one sentence each, naming the body
};

template <int Dim>
Model<Dim> build_model(const CaseSpec& spec, BuildReport* report = nullptr);

}  // namespace shard
