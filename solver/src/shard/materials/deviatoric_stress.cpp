#include "shard/materials/deviatoric_stress.hpp"

#include <cmath>

namespace shard {

template <int Dim>
double von_mises_stress(const Mat<Dim>& S) {
  double S_S = S.squaredNorm();
  if constexpr (Dim < 3) {
    // The 3 - Dim out-of-plane diagonal components, equal, making the 3 x 3 deviator traceless.
    const double S_out = -S.trace() / (3 - Dim);
    S_S += (3 - Dim) * S_out * S_out;
  }
  return std::sqrt(1.5 * S_S);
}

template <int Dim>
Mat<Dim> jaumann_deviatoric_stress_rate(const Mat<Dim>& S, const Mat<Dim>& L, double G) {
  const Mat<Dim> D = 0.5 * (L + L.transpose());
  const Mat<Dim> W = 0.5 * (L - L.transpose());
  const Mat<Dim> D_dev = D - (D.trace() / 3.0) * Mat<Dim>::Identity();
  return 2.0 * G * D_dev + W * S - S * W;
}

template <int Dim>
DeviatoricStressUpdate update_deviatoric_stress(Mat<Dim>& S, const Mat<Dim>& L, double dt,
                                                const StrengthModel& model,
                                                const StrengthState& state) {
  const double G = model.shear_modulus(state);
  S += dt * jaumann_deviatoric_stress_rate<Dim>(S, L, G);
  const RadialReturn r = radial_return(von_mises_stress<Dim>(S), G, model, state);
  if (r.scale != 1.0) S *= r.scale;
  return {r.plastic_strain_increment, r.equivalent_stress, G};
}

template double von_mises_stress<1>(const Mat<1>&);
template Mat<1> jaumann_deviatoric_stress_rate<1>(const Mat<1>&, const Mat<1>&, double);
template DeviatoricStressUpdate update_deviatoric_stress<1>(Mat<1>&, const Mat<1>&, double,
                                                            const StrengthModel&,
                                                            const StrengthState&);
template double von_mises_stress<2>(const Mat<2>&);
template Mat<2> jaumann_deviatoric_stress_rate<2>(const Mat<2>&, const Mat<2>&, double);
template DeviatoricStressUpdate update_deviatoric_stress<2>(Mat<2>&, const Mat<2>&, double,
                                                            const StrengthModel&,
                                                            const StrengthState&);
template double von_mises_stress<3>(const Mat<3>&);
template Mat<3> jaumann_deviatoric_stress_rate<3>(const Mat<3>&, const Mat<3>&, double);
template DeviatoricStressUpdate update_deviatoric_stress<3>(Mat<3>&, const Mat<3>&, double,
                                                            const StrengthModel&,
                                                            const StrengthState&);

}  // namespace shard
