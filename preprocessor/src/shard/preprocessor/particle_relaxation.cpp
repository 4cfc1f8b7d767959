#include "shard/preprocessor/particle_relaxation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "shard/kernels/wendland_c2.hpp"
#include "shard/neighbours/cell_list.hpp"
#include "shard/preprocessor/level_set_grid.hpp"

namespace shard {

namespace {

/// The level-set grid's step, in spacings; its cells are the quadrature of the outside integral.
/// (On the ball of radius 10 s, a grid of s/4 changed the relaxed surface error by 0.001 s; the
/// field of S on s/2 nodes instead of s/4 ones raised its RMS from 0.12 s to 0.18 s.)
constexpr double kGridStep = 0.5;
/// The largest move of a particle in one iteration, in smoothing lengths.
constexpr double kMaxStep = 0.2;
/// The descent step beta / h^2 while no particle would move more than kMaxStep h. For comparison,
/// 1 / k = 0.53 h^2 for the stiffness k = 2 s^3 |W''(0)| = 1.9 / h^2 of one particle displaced in
/// a uniform lattice (h = 1.3 s); measured on the ball of radius 10 s, 0.5 h^2 and 1.0 h^2 let
/// the residual grow, 0.2 h^2 lets it fall steadily.
constexpr double kStepCoefficient = 0.2;

/// a^Dim, as the product a a (a).
template <int Dim>
double power(double a) {
  double p = a;
  for (int d = 1; d < Dim; ++d)
    p *= a;
  return p;
}

/// The Wendland C2 kernel of Dim dimensions at smoothing length h.
template <int Dim>
struct Kernel {
  double h = 0.0;
  double sigma = 0.0;  ///< 1 / m^Dim
  explicit Kernel(double h_) : h(h_), sigma(WendlandC2::normalisation(Dim) / power<Dim>(h_)) {}
  double reach() const { return WendlandC2::support * h; }
  double value(double r) const { return sigma * WendlandC2::shape(r / h, Dim); }
  double derivative(double r) const { return sigma / h * WendlandC2::shape_derivative(r / h, Dim); }
};

/// A mirror in Dim dimensions (in 2D, the first two components of a MirrorPlane).
template <int Dim>
struct Plane {
  Vec<Dim> point;
  Vec<Dim> normal;
};

template <int Dim>
std::vector<Plane<Dim>> planes_of(const std::vector<MirrorPlane>& mirrors) {
  std::vector<Plane<Dim>> planes;
  for (const MirrorPlane& m : mirrors) {
    if constexpr (Dim == 2)
      if (m.normal[2] != 0.0)
        throw std::invalid_argument("relax_particles: a 2D mirror's normal must lie in the plane");
    planes.push_back({m.point.head<Dim>(), m.normal.head<Dim>()});
  }
  return planes;
}

void check_mirrors(const std::vector<MirrorPlane>& mirrors) {
  if (mirrors.size() > 3) throw std::invalid_argument("relax_particles: at most three mirrors");
  for (std::size_t a = 0; a < mirrors.size(); ++a) {
    if (std::abs(mirrors[a].normal.norm() - 1.0) > 1e-9)
      throw std::invalid_argument("relax_particles: a mirror's normal must be a unit vector");
    for (std::size_t b = 0; b < a; ++b)
      if (std::abs(mirrors[a].normal.dot(mirrors[b].normal)) > 1e-9)
        throw std::invalid_argument("relax_particles: mirrors must be perpendicular");
  }
}

template <int Dim>
double plane_distance(const Plane<Dim>& plane, const Vec<Dim>& x) {
  return (x - plane.point).dot(plane.normal);
}

/// The relaxation's state: the particles, their images in the mirrors and the cell list over
/// both, the particles' signed distances, normals and forces.
template <int Dim>
class Relaxation {
 public:
  Relaxation(std::vector<Vec<Dim>>& x, double spacing, const BasicSignedDistance<Dim>& surface,
             const RelaxationOptions& options)
      : x_(x),
        n_(x.size()),
        spacing_(spacing),
        kernel_(options.smoothing_ratio * spacing),
        grid_(surface, bounds(x, kernel_.reach() + spacing).first,
              bounds(x, kernel_.reach() + spacing).second, kGridStep * spacing),
        options_(options),
        mirrors_(planes_of<Dim>(options.mirrors)),
        phi_(n_),
        normal_(n_),
        force_(n_) {
    integrate_outside();
    // Each particle has at most 2^Dim - 1 images; reserve what the first lattice needs, twice.
    all_.reserve(n_);
    rebuild();
    all_.reserve(2 * all_.size());
    const auto n = static_cast<std::ptrdiff_t>(n_);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      locate(static_cast<std::size_t>(i));
  }

  /// Computes the forces; returns the RMS of |F_i| h.
  double forces() {
    const double reach2 = kernel_.reach() * kernel_.reach();
    const double V = power<Dim>(spacing_);
    double sum2 = 0.0, largest = 0.0;
    const auto n = static_cast<std::ptrdiff_t>(n_);
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : sum2) reduction(max : largest)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      const Vec<Dim> xi = x_[i];
      Vec<Dim> sum = Vec<Dim>::Zero();
      cells_.for_each_nearby(cells_.cell_of(xi), [&](std::size_t j) {
        if (j == i) return;
        const Vec<Dim> r = xi - all_[j];
        const double r2 = r.squaredNorm();
        if (r2 >= reach2 || r2 == 0.0) return;
        const double rr = std::sqrt(r2);
        sum += (kernel_.derivative(rr) / rr) * r;
      });
      Vec<Dim> F = -2.0 * V * sum;
      if (options_.surface_term && near_surface(i))
        F -= 2.0 * field_.interpolate(outside_gradient_, xi);
      force_[i] = F;
      const double f = F.norm();
      sum2 += f * f;
      largest = std::max(largest, f);
    }
    largest_force_ = largest;
    return std::sqrt(sum2 / static_cast<double>(n_)) * kernel_.h;
  }

  /// Moves the particles along their forces, keeps them inside the surface and on the modelled
  /// side of the mirrors, and rebuilds the cell list.
  void move() {
    const double h = kernel_.h;
    const double beta = largest_force_ > 0.0
                            ? std::min(kStepCoefficient * h * h, kMaxStep * h / largest_force_)
                            : 0.0;
    const auto n = static_cast<std::ptrdiff_t>(n_);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      Vec<Dim>& xi = x_[i];
      xi += beta * force_[i];
      for (const Plane<Dim>& plane : mirrors_) {
        const double d = plane_distance(plane, xi);
        if (d < 0.0) xi -= 2.0 * d * plane.normal;
      }
      locate(i);
      if (phi_[i] > 0.0) {
        xi -= phi_[i] * normal_[i];
        locate(i);
      }
    }
    rebuild();
  }

  /// The kernel volumes 1 / (sum_j W_ij + the kernel's integral beyond the surface / s^3).
  void kernel_volumes(std::vector<double>& volume) const {
    const double reach2 = kernel_.reach() * kernel_.reach();
    const double V = power<Dim>(spacing_);
    volume.resize(n_);
    const auto n = static_cast<std::ptrdiff_t>(n_);
#pragma omp parallel for schedule(dynamic, 256)
    for (std::ptrdiff_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      double sum = 0.0;
      cells_.for_each_nearby(cells_.cell_of(x_[i]), [&](std::size_t j) {
        const double r2 = (x_[i] - all_[j]).squaredNorm();
        if (r2 < reach2) sum += kernel_.value(std::sqrt(r2));
      });
      if (near_surface(i)) sum += field_.interpolate(outside_value_, x_[i]) / V;
      volume[i] = 1.0 / sum;
    }
  }

 private:
  /// The box around the particles, widened by margin on every side.
  using Bounds = std::pair<Vec<Dim>, Vec<Dim>>;
  static Bounds bounds(const std::vector<Vec<Dim>>& x, double margin) {
    Vec<Dim> lo = x.front(), hi = x.front();
    for (const Vec<Dim>& xi : x) {
      lo = lo.cwiseMin(xi);
      hi = hi.cwiseMax(xi);
    }
    return {lo - Vec<Dim>::Constant(margin), hi + Vec<Dim>::Constant(margin)};
  }
  /// The kernel's integrals over the outside of the body, int grad_x W(x - y) dy and int W(x -
  /// y) dy, at the grid's nodes within reach of it (by the midpoint rule over the nodes' cells,
  /// LevelSetGrid::for_each_outside_node; zero elsewhere): fields of x alone, so computed once
  /// and interpolated at the particles.
  void integrate_outside() {
    const Bounds box = bounds(x_, kernel_.reach() + spacing_);
    field_ = BasicUniformGrid<Dim>(box.first, box.second, 0.5 * grid_.step());
    const std::size_t nodes = field_.size();
    outside_gradient_.assign(nodes, Vec<Dim>::Zero());
    outside_value_.assign(nodes, 0.0);
    const double cell = std::pow(grid_.step(), static_cast<double>(Dim)), reach = kernel_.reach();
    const auto n = static_cast<std::ptrdiff_t>(nodes);
#pragma omp parallel for schedule(dynamic, 1024)
    for (std::ptrdiff_t node = 0; node < n; ++node) {
      const auto k = static_cast<std::size_t>(node);
      const Vec<Dim> x = field_.node(k);
      Vec<Dim> normal;
      // Particles stay inside: only the band from the reach under the surface to just outside
      // it is ever interpolated.
      const double phi = grid_.distance(x, normal);
      if (phi < -(reach + 2.0 * grid_.step()) || phi > 2.0 * grid_.step()) continue;
      Vec<Dim> gradient = Vec<Dim>::Zero();
      double value = 0.0;
      grid_.for_each_outside_node(x, reach, [&](const Vec<Dim>& y, double fraction) {
        const Vec<Dim> r = x - y;
        const double rr = r.norm();
        value += fraction * kernel_.value(rr);
        if (rr > 0.0) gradient += (fraction * kernel_.derivative(rr) / rr) * r;
      });
      outside_gradient_[k] = cell * gradient;
      outside_value_[k] = cell * value;
    }
  }

  /// Whether a node outside the body may lie within the kernel's reach.
  bool near_surface(std::size_t i) const {
    return phi_[i] > -(kernel_.reach() + grid_.step());
  }
  void locate(std::size_t i) {
    phi_[i] = grid_.distance(x_[i], normal_[i]);
  }

  /// The particles, then their images in every combination of the mirrors within reach.
  void rebuild() {
    all_.assign(x_.begin(), x_.end());
    const std::size_t m = mirrors_.size();
    const double reach = kernel_.reach();
    for (std::size_t i = 0; i < n_ && m > 0; ++i) {
      for (unsigned mask = 1; mask < (1u << m); ++mask) {
        Vec<Dim> image = x_[i];
        bool near = true;
        for (std::size_t p = 0; p < m && near; ++p) {
          if (!(mask & (1u << p))) continue;
          const double d = plane_distance(mirrors_[p], x_[i]);
          near = d < reach;
          image -= 2.0 * d * mirrors_[p].normal;
        }
        if (near) all_.push_back(image);
      }
    }
    cells_.build(all_, kernel_.reach(), 2);
  }

  std::vector<Vec<Dim>>& x_;
  std::size_t n_;
  double spacing_;
  Kernel<Dim> kernel_;
  BasicLevelSetGrid<Dim> grid_;
  const RelaxationOptions& options_;
  std::vector<Plane<Dim>> mirrors_;
  std::vector<double> phi_;
  std::vector<Vec<Dim>> normal_, force_, all_;
  BasicUniformGrid<Dim> field_;  ///< the nodes of the outside integrals: half the level set's step
  std::vector<Vec<Dim>> outside_gradient_;  ///< at field_'s nodes (integrate_outside)
  std::vector<double> outside_value_;
  CellList<Dim> cells_;
  double largest_force_ = 0.0;
};

template <int Dim>
SurfaceError surface_error_in(std::span<const Vec<Dim>> x, double spacing,
                              const BasicSignedDistance<Dim>& surface) {
  if (!(spacing > 0.0)) throw std::invalid_argument("surface_error: spacing must be > 0");
  double sum2 = 0.0, largest = 0.0;
  std::size_t layer = 0;
  const auto n = static_cast<std::ptrdiff_t>(x.size());
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : sum2, layer) reduction(max : largest)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    Vec<Dim> normal;
    const double phi = surface(x[static_cast<std::size_t>(i)], normal);
    if (phi <= -spacing) continue;
    const double e = std::abs(std::abs(phi) - 0.5 * spacing) / spacing;
    sum2 += e * e;
    largest = std::max(largest, e);
    ++layer;
  }
  SurfaceError error;
  error.layer = layer;
  error.max = largest;
  error.rms = layer > 0 ? std::sqrt(sum2 / static_cast<double>(layer)) : 0.0;
  return error;
}

template <int Dim>
RelaxationReport relax(std::vector<Vec<Dim>>& x, std::vector<double>& volume, double spacing,
                       double shape_volume, const BasicSignedDistance<Dim>& surface,
                       const RelaxationOptions& options) {
  if (x.empty()) throw std::invalid_argument("relax_particles: no particles");
  if (!(spacing > 0.0)) throw std::invalid_argument("relax_particles: spacing must be > 0");
  if (!(shape_volume > 0.0))
    throw std::invalid_argument("relax_particles: the shape's volume must be > 0");
  check_mirrors(options.mirrors);
  const auto start = std::chrono::steady_clock::now();
  RelaxationReport report;
  report.surface_before = surface_error_in<Dim>(x, spacing, surface);
  Relaxation<Dim> relaxation(x, spacing, surface, options);
  report.residual_before = relaxation.forces();
  report.residual_after = report.residual_before;
  const double target = options.residual_drop * report.residual_before;
  while (report.iterations < options.max_iterations && report.residual_after > target) {
    relaxation.move();
    report.residual_after = relaxation.forces();
    ++report.iterations;
  }
  relaxation.kernel_volumes(volume);
  double sum = 0.0;
  for (const double v : volume)
    sum += v;
  for (double& v : volume)
    v *= shape_volume / sum;
  report.kernel_volume = sum;
  report.volume_error = sum / shape_volume - 1.0;
  report.surface_after = surface_error_in<Dim>(x, spacing, surface);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace

SurfaceError surface_error(std::span<const Vec<3>> x, double spacing,
                           const SignedDistance& surface) {
  return surface_error_in<3>(x, spacing, surface);
}

SurfaceError surface_error(std::span<const Vec<2>> x, double spacing,
                           const PlanarSignedDistance& outline) {
  return surface_error_in<2>(x, spacing, outline);
}

RelaxationReport relax_particles(std::vector<Vec<3>>& x, std::vector<double>& volume,
                                 double spacing, double shape_volume, const SignedDistance& surface,
                                 const RelaxationOptions& options) {
  return relax<3>(x, volume, spacing, shape_volume, surface, options);
}

RelaxationReport relax_particles(std::vector<Vec<2>>& x, std::vector<double>& area, double spacing,
                                 double shape_area, const PlanarSignedDistance& outline,
                                 const RelaxationOptions& options) {
  return relax<2>(x, area, spacing, shape_area, outline, options);
}

}  // namespace shard
