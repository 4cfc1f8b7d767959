#pragma once
// The exact signed distance (signed_distance.hpp) of the round primitives a relaxed fill takes:
// a ball or spherical shell, a solid or hollow cylinder, and in 2D a disc or annulus
// (primitive_shape.hpp).

#include "shard/preprocessor/primitive_shape.hpp"
#include "shard/preprocessor/signed_distance.hpp"

namespace shard {

/// A ball: phi = |x - c| - R; a shell: max(|x - c| - R, R_i - |x - c|).
class SphereDistance final : public SignedDistance {
 public:
  explicit SphereDistance(const SphereShape& sphere) : sphere_(sphere) {}
  double operator()(const Vec<3>& x, Vec<3>& normal) const override;

 private:
  SphereShape sphere_;
};

/// A cylinder or tube: the distance to the rectangle (radial band [R_i, R] times [0, L]) in the
/// (radius, axial) half plane, exact for the solid of revolution: outside, the length of the
/// positive parts of (q_r, q_z); inside, the larger of them (q_r = r - R or the band's, q_z =
/// |z - L/2| - L/2).
class CylinderDistance final : public SignedDistance {
 public:
  explicit CylinderDistance(const CylinderShape& cylinder) : cylinder_(cylinder) {}
  double operator()(const Vec<3>& x, Vec<3>& normal) const override;

 private:
  CylinderShape cylinder_;
};

/// A disc: phi = |x - c| - R; an annulus: max(|x - c| - R, R_i - |x - c|).
class DiscDistance final : public PlanarSignedDistance {
 public:
  explicit DiscDistance(const DiscShape& disc) : disc_(disc) {}
  double operator()(const Vec<2>& x, Vec<2>& normal) const override;

 private:
  DiscShape disc_;
};

}  // namespace shard
