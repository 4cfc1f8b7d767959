#include "shard/preprocessor/placement.hpp"

#include <Eigen/Geometry>
#include <numbers>
#include <stdexcept>

namespace shard {

Mat<3> Placement::rotation() const {
  const double to_radians = std::numbers::pi / 180.0;
  using Eigen::AngleAxisd;
  return (AngleAxisd(rotate_deg[2] * to_radians, Vec<3>::UnitZ()) *
          AngleAxisd(rotate_deg[1] * to_radians, Vec<3>::UnitY()) *
          AngleAxisd(rotate_deg[0] * to_radians, Vec<3>::UnitX()))
      .toRotationMatrix();
}

Vec<3> Placement::apply(const Vec<3>& x) const {
  return rotation() * (scale * x) + Vec<3>(translate[0], translate[1], translate[2]);
}

namespace {

void place_points(std::vector<Vec<3>>& points, const Placement& placement) {
  if (!(placement.scale > 0.0)) throw std::invalid_argument("placement: scale must be > 0");
  const Mat<3> R = placement.rotation() * placement.scale;
  const Vec<3> t(placement.translate[0], placement.translate[1], placement.translate[2]);
  for (Vec<3>& x : points)
    x = R * x + t;
}

}  // namespace

void place(TriangleSurface& surface, const Placement& placement) {
  place_points(surface.vertices, placement);
}

void place(VolumeMesh& mesh, const Placement& placement) {
  place_points(mesh.nodes, placement);
}

}  // namespace shard
