#include "shard/preprocessor/primitive_distance.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace shard {

namespace {

/// A unit vector perpendicular to a (any, for a point on the axis or at the centre).
Vec<3> any_perpendicular(const Vec<3>& a) {
  const Vec<3> e = std::abs(a[0]) < 0.9 ? Vec<3>::UnitX() : Vec<3>::UnitY();
  return a.cross(e).normalized();
}

}  // namespace

double SphereDistance::operator()(const Vec<3>& x, Vec<3>& normal) const {
  const Vec<3> d = x - sphere_.centre;
  const double r = d.norm();
  const Vec<3> radial = r > 0.0 ? Vec<3>(d / r) : Vec<3>(Vec<3>::UnitZ());
  const double outer = r - sphere_.radius;
  if (sphere_.inner_radius > 0.0 && sphere_.inner_radius - r > outer) {
    normal = -radial;
    return sphere_.inner_radius - r;
  }
  normal = radial;
  return outer;
}

double DiscDistance::operator()(const Vec<2>& x, Vec<2>& normal) const {
  const Vec<2> d = x - disc_.centre;
  const double r = d.norm();
  const Vec<2> radial = r > 0.0 ? Vec<2>(d / r) : Vec<2>(Vec<2>::UnitY());
  const double outer = r - disc_.radius;
  if (disc_.inner_radius > 0.0 && disc_.inner_radius - r > outer) {
    normal = -radial;
    return disc_.inner_radius - r;
  }
  normal = radial;
  return outer;
}

double CylinderDistance::operator()(const Vec<3>& x, Vec<3>& normal) const {
  const CylinderShape& c = cylinder_;
  const Vec<3> d = x - c.base;
  const double z = d.dot(c.axis);
  const Vec<3> off_axis = d - z * c.axis;
  const double r = off_axis.norm();
  const Vec<3> radial = r > 0.0 ? Vec<3>(off_axis / r) : any_perpendicular(c.axis);
  // The radial coordinate measured from the band's nearer edge, outwards from the band.
  double q_r = r - c.radius;
  Vec<3> n_r = radial;
  if (c.inner_radius > 0.0) {
    const double middle = 0.5 * (c.radius + c.inner_radius);
    const double half = 0.5 * (c.radius - c.inner_radius);
    q_r = std::abs(r - middle) - half;
    if (r < middle) n_r = -radial;
  }
  const double q_z = std::abs(z - 0.5 * c.length) - 0.5 * c.length;
  const Vec<3> n_z = z < 0.5 * c.length ? Vec<3>(-c.axis) : c.axis;
  if (q_r > 0.0 && q_z > 0.0) {
    const double phi = std::hypot(q_r, q_z);
    normal = (q_r * n_r + q_z * n_z) / phi;
    return phi;
  }
  if (q_r >= q_z) {
    normal = n_r;
    return q_r;
  }
  normal = n_z;
  return q_z;
}

}  // namespace shard
