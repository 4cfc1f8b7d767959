#include "shard/materials/elastic_strength.hpp"

#include <memory>

namespace shard {
namespace {

// The rows of elastic.* in a case and a preset, in the order `shard materials` lists them.
constexpr ParameterRow<ElasticParameters> kElasticStrengthParameters[] = {
    {"shear_modulus", "Pa", &ElasticParameters::shear_modulus, kPositive, "G, the shear modulus"},
};

}  // namespace

const StrengthDescriptor& elastic_strength_model() {
  static const StrengthDescriptor model{
      "elastic",
      "elastic",
      "Hooke's law in rate form (Gray, Monaghan & Swift 2001)",
      parameter_table(kElasticStrengthParameters),
      /*temperature_dependent=*/false,
      [](std::span<const double> values) -> std::shared_ptr<const StrengthModel> {
        return std::make_shared<ElasticStrength>(
            parameters_from(kElasticStrengthParameters, values));
      }};
  return model;
}

std::string_view ElasticStrength::name() const {
  return elastic_strength_model().name;
}

}  // namespace shard
