#include "shard/simulation/guard_diagnosis.hpp"

#include <locale>
#include <sstream>

namespace shard {

namespace {
template <int Dim>
void write_vector(std::ostream& out, const Vec<Dim>& value) {
  out << "(";
  for (int d = 0; d < Dim; ++d)
    out << (d > 0 ? ", " : "") << value[d];
  out << ")";
}

std::string name_or_index(const std::vector<std::string>& names, int index) {
  if (index >= 0 && static_cast<std::size_t>(index) < names.size() && !names[index].empty())
    return "'" + names[index] + "'";
  return std::to_string(index);
}
}  // namespace

template <int Dim>
std::string describe_particle(const Model<Dim>& model, std::size_t neighbours, std::size_t i) {
  const auto& p = model.particles;
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out.precision(6);
  std::vector<std::string> materials;
  for (const Material& material : model.materials)
    materials.push_back(material.name);
  out << "particle id " << p.id[i] << " (index " << i << ") of body "
      << name_or_index(model.body_names, p.body[i]) << ", material "
      << name_or_index(materials, p.material[i]) << ", at x = ";
  write_vector<Dim>(out, p.x[i]);
  out << " m: v = ";
  write_vector<Dim>(out, p.v[i]);
  out << " m/s, rho = " << p.rho[i] << " kg/m^3, e = " << p.e[i] << " J/kg, p = " << p.p[i]
      << " Pa, c = " << p.c[i] << " m/s, h = " << p.h[i]
      << " m, von Mises stress = " << p.sigma_eq[i] << " Pa, " << neighbours << " neighbours";
  return out.str();
}

template std::string describe_particle(const Model<1>&, std::size_t, std::size_t);
template std::string describe_particle(const Model<2>&, std::size_t, std::size_t);
template std::string describe_particle(const Model<3>&, std::size_t, std::size_t);

}  // namespace shard
