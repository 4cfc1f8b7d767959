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

/// The signed distance to a ball or disc of `radius` about the origin (d = x - centre), hollow
/// within `inner_radius` (0: solid), and its outward normal: the nearer of the two spheres.
template <int Dim>
double shell_distance(const Vec<Dim>& d, double radius, double inner_radius, Vec<Dim>& normal) {
  const double r = d.norm();
  const Vec<Dim> radial = r > 0.0 ? Vec<Dim>(d / r) : Vec<Dim>(Vec<Dim>::Unit(Dim - 1));
  const double outer = r - radius;
  if (inner_radius > 0.0 && inner_radius - r > outer) {
    normal = -radial;
    return inner_radius - r;
  }
  normal = radial;
  return outer;
}

}  // namespace

double SphereDistance::operator()(const Vec<3>& x, Vec<3>& normal) const {
  return shell_distance<3>(x - sphere_.centre, sphere_.radius, sphere_.inner_radius, normal);
}

double DiscDistance::operator()(const Vec<2>& x, Vec<2>& normal) const {
  return shell_distance<2>(x - disc_.centre, disc_.radius, disc_.inner_radius, normal);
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
