#pragma once
// The library of named material presets: an equation of state and a strength model with their
// parameters, each value from a cited source (docs/validation.md, "Material parameter sources"; the
// values and their sources are tabled in docs/materials.md). A case names a preset and may override
// single parameters by name ("johnson_cook.A", "mie_gruneisen.c0", "density", ...).

#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "shard/materials/equation_of_state.hpp"
#include "shard/materials/hydrodynamic_strength.hpp"
#include "shard/materials/ideal_gas.hpp"
#include "shard/materials/material.hpp"
#include "shard/materials/model_choice.hpp"
#include "shard/materials/plastic_heating.hpp"
#include "shard/materials/strength_model.hpp"

namespace shard {

/// Where a preset's numbers come from, one citation per group of parameters.
struct MaterialSources {
  std::string density;   ///< density, specific heat, initial temperature
  std::string eos;       ///< equation of state parameters
  std::string strength;  ///< strength model parameters
};

/// A named material: its EOS, its strength model and, where it has them, its failure and damage
/// models, each with the values of its own parameters only (model_choice.hpp); the EOS takes its
/// reference density from `density`. A material defined in a case is one too, without a
/// description and sources.
struct MaterialPreset {
  std::string name;                    ///< lookup key, lower case with dashes, e.g. "ofhc-copper"
  std::string description;             ///< one line for listings
  double density = 0.0;                ///< rho0, kg/m^3
  double initial_temperature = 298.0;  ///< T0, K
  /// p_min, Pa (<= 0): the pressure never falls below it (cavitation, Material::minimum_pressure);
  /// -infinity: the EOS's tension is kept.
  double minimum_pressure = -std::numeric_limits<double>::infinity();
  EosChoice eos{ideal_gas_model()};                        ///< an ideal gas until one is set
  StrengthChoice strength{hydrodynamic_strength_model()};  ///< none until one is set
  /// c_p and chi for the temperature from plastic work; specific_heat = 0 where a preset gives none
  /// (a material without plasticity).
  PlasticHeatingParameters plastic_heating;
  /// Its failure model ([materials.failure]: Johnson-Cook fracture, Grady-Kipp damage); none: its
  /// particles never fail. No preset has one yet: a case gives it.
  std::optional<FailureChoice> failure;
  /// Its damage model ([materials.damage]: pair damage); none: its bonds never break.
  std::optional<DamageChoice> damage;
  MaterialSources sources;
};

/// All presets, in a fixed order.
std::span<const MaterialPreset> material_presets();

/// The preset called name. Throws std::invalid_argument naming the nearest known name (if one is
/// close) and listing all of them.
const MaterialPreset& find_material_preset(std::string_view name);

/// The names of the parameters that apply to this preset: the common ones, then its EOS's and its
/// strength model's under their prefixes, e.g. "density", "mie_gruneisen.c0", "johnson_cook.A".
std::vector<std::string_view> material_parameter_names(const MaterialPreset& preset);

/// The SI unit of one parameter ("Pa", "kg/m^3", "1"); throws as set_material_parameter does.
std::string_view material_parameter_unit(const MaterialPreset& preset, std::string_view parameter);

/// The value of one parameter; throws std::invalid_argument as set_material_parameter does.
double material_parameter(const MaterialPreset& preset, std::string_view parameter);

/// Overrides one parameter of the preset by name. Throws std::invalid_argument for an unknown name
/// (with the nearest known one) or a parameter of a model the preset does not use. Ranges are
/// checked when the models are made.
void set_material_parameter(MaterialPreset& preset, std::string_view parameter, double value);

/// The preset's EOS, with reference_density = density. Throws std::invalid_argument for invalid
/// parameters.
std::shared_ptr<const EquationOfState> make_equation_of_state(const MaterialPreset& preset);

/// The preset's strength model. Throws std::invalid_argument for invalid parameters.
std::shared_ptr<const StrengthModel> make_strength_model(const MaterialPreset& preset);

/// Whether the preset's strength model gives it strength (a solid), as a failure model may need
/// (FractureModelDescriptor::needs_strength): every strength model but the hydrodynamic one.
bool has_strength(const MaterialPreset& preset);

/// The failure or damage model with its defaults for the preset: a parameter with a default_from
/// (Johnson-Cook failure's reference strain rate and temperatures) takes the preset's value of
/// that parameter where the preset has it, the row's default otherwise.
template <class Descriptor>
ModelChoice<Descriptor> fracture_choice_for(const MaterialPreset& preset, const Descriptor& model);

/// The preset as the solver's Material called name: its EOS, its strength model (none for a
/// hydrodynamic one), rho0, its plastic heating, and its failure and damage models. Throws
/// std::invalid_argument for invalid parameters, including a strength model that softens with
/// temperature but no specific heat (c_p <= 0; StrengthDescriptor::temperature_dependent) and a
/// failure model that needs strength on a material without it.
Material make_material(const MaterialPreset& preset, const std::string& name);

}  // namespace shard
