#include "shard/materials/material_library.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "shard/core/nearest_key.hpp"
#include "shard/materials/elastic_strength.hpp"
#include "shard/materials/johnson_cook_strength.hpp"
#include "shard/materials/jwl_eos.hpp"
#include "shard/materials/linear_eos.hpp"
#include "shard/materials/mie_gruneisen_eos.hpp"
#include "shard/materials/model_registry.hpp"
#include "shard/materials/polynomial_eos.hpp"
#include "shard/materials/steinberg_guinan_strength.hpp"
#include "shard/materials/tillotson_eos.hpp"
#include "shard/materials/von_mises_strength.hpp"

namespace shard {

namespace {

// Citations used by several presets.
constexpr const char* kCasesD2 =
    "docs/validation.md, case D2 / Uintah MaterialData (Uintah/Uintah "
    "src/StandAlone/inputs/MPM/MaterialData)";
constexpr const char* kCasesMieGruneisen =
    "docs/validation.md, 'Material parameter sources', Mie-Grueneisen (c0, s, Gamma0)";
constexpr const char* kCasesJohnsonCook =
    "docs/validation.md, 'Material parameter sources', Johnson-Cook (Uintah MaterialData; "
    "Johnson & Cook 1983)";
constexpr const char* kSteinberg1996Uintah =
    "Steinberg, UCRL-MA-106439 (1996), as shipped in Uintah MaterialData SCGMaterials/";

MaterialPreset ofhc_copper() {
  MaterialPreset m;
  m.name = "ofhc-copper";
  m.description = "OFHC copper, Johnson-Cook strength, Mie-Grueneisen EOS (Taylor bar D2)";
  m.density = 8960.0;             // kg/m^3, docs/validation.md, case D2 (Uintah MaterialData)
  m.initial_temperature = 298.0;  // K, room temperature of Uintah's JC inputs
  m.eos = EosChoice(mie_gruneisen_eos_model());
  m.eos.set("c0", 3940.0);    // m/s, docs/validation.md, case D2 / material sources
  m.eos.set("s", 1.489);      // docs/validation.md, case D2 / material sources
  m.eos.set("gamma0", 2.02);  // docs/validation.md, case D2 / material sources
  m.strength = StrengthChoice(johnson_cook_strength_model());
  m.strength.set("shear_modulus", 46e9);  // Pa, docs/validation.md, case D2
  m.strength.set("A", 90e6);   // Pa, Johnson & Cook 1983 (docs/validation.md, material sources)
  m.strength.set("B", 292e6);  // Pa, idem
  m.strength.set("n", 0.31);   // idem
  m.strength.set("C", 0.025);  // idem
  m.strength.set("m", 1.09);   // idem
  m.strength.set("reference_strain_rate", 1.0);  // 1/s, Johnson & Cook 1983
  m.strength.set("room_temperature", 298.0);     // K, Uintah JC inputs
  m.strength.set("melt_temperature", 1356.0);    // K, docs/validation.md, material sources
  m.plastic_heating.specific_heat = 383.0;       // J/(kg K), docs/validation.md, case D2
  m.plastic_heating.taylor_quinney = 0.9;  // Taylor & Quinney 1934, the usual value for metals
  m.sources = {kCasesD2, kCasesD2,
               std::string(kCasesJohnsonCook) + "; G from case D2 of docs/validation.md"};
  return m;
}

MaterialPreset copper_steinberg_guinan() {
  MaterialPreset m;
  m.name = "ofhc-copper-steinberg-guinan";
  m.description = "OFHC copper (1/2 hard), Steinberg-Guinan strength, Mie-Grueneisen EOS";
  m.density = 8930.0;             // kg/m^3, Steinberg 1996 (Uintah SCG_CopperOFHC.xml)
  m.initial_temperature = 298.0;  // K, idem
  m.eos = EosChoice(mie_gruneisen_eos_model());
  m.eos.set("c0", 3940.0);    // m/s, idem
  m.eos.set("s", 1.489);      // idem
  m.eos.set("gamma0", 2.02);  // idem
  m.strength = StrengthChoice(steinberg_guinan_strength_model());
  m.strength.set("G0", 47.7e9);     // Pa, docs/validation.md, material sources / Steinberg 1996
  m.strength.set("Y0", 0.12e9);     // Pa, idem
  m.strength.set("Y_max", 0.64e9);  // Pa, idem
  m.strength.set("beta", 36.0);     // idem
  m.strength.set("n", 0.45);        // idem
  m.strength.set("initial_plastic_strain", 0.0);  // Uintah SCG_CopperOFHC.xml epsilon_p0
  m.strength.set("A", 2.83e-11);                  // 1/Pa (2.83 /Mbar), Uintah SCG_CopperOFHC.xml
  m.strength.set("B", 3.77e-4);                   // 1/K, idem
  m.strength.set("melt_temperature", 1790.0);     // K, idem
  m.strength.set("gamma0", 2.02);                 // idem
  m.strength.set("a", 1.5);                       // idem
  m.plastic_heating.specific_heat = 383.0;        // J/(kg K), idem
  m.sources = {std::string(kSteinberg1996Uintah) + "SCG_CopperOFHC.xml",
               std::string(kSteinberg1996Uintah) + "SCG_CopperOFHC.xml",
               std::string(kSteinberg1996Uintah) +
                   "SCG_CopperOFHC.xml; docs/validation.md, material sources"};
  return m;
}

MaterialPreset taylor_bar_copper() {
  // E = 117 GPa, nu = 0.35: G = E / (2 (1 + nu)) = 43.33 GPa, K = E / (3 (1 - 2 nu)) = 130 GPa.
  constexpr double E = 117e9;  // Pa, docs/validation.md, case D1
  constexpr double nu = 0.35;  // docs/validation.md, case D1
  MaterialPreset m;
  m.name = "taylor-bar-copper";
  m.description = "copper with bilinear plasticity of the Taylor bar D1, linear EOS";
  m.density = 8930.0;  // kg/m^3, docs/validation.md, case D1 (SPHinXsys test_3d_taylor_bar)
  m.eos = EosChoice(linear_eos_model());
  m.eos.set("bulk_modulus",
            E / (3.0 * (1.0 - 2.0 * nu)));  // Pa, from E and nu of case D1 (docs/validation.md)
  m.strength = StrengthChoice(von_mises_strength_model());
  m.strength.set("shear_modulus",
                 E / (2.0 * (1.0 + nu)));  // Pa, from E and nu of case D1 (docs/validation.md)
  m.strength.set("yield_stress", 0.4e9);   // Pa, docs/validation.md, case D1
  m.strength.set(
      "hardening_modulus",
      0.1e9);  // Pa, docs/validation.md, case D1 "linear hardening modulus", as dY/deps_p
  m.sources = {"docs/validation.md, case D1 (SPHinXsys test_3d_taylor_bar)",
               "docs/validation.md, case D1: K = E / (3 (1 - 2 nu)) with E = 117 GPa, nu = 0.35",
               "docs/validation.md, case D1: G = E / (2 (1 + nu)), yield 0.4 GPa, hardening "
               "modulus 0.1 GPa"};
  return m;
}

MaterialPreset armco_iron() {
  MaterialPreset m;
  m.name = "armco-iron";
  m.description = "Armco iron, Johnson-Cook strength, Mie-Grueneisen EOS";
  m.density = 7890.0;             // kg/m^3, Johnson & Cook 1983, table 1
  m.initial_temperature = 298.0;  // K
  m.eos = EosChoice(mie_gruneisen_eos_model());
  m.eos.set("c0", 3574.0);    // m/s, docs/validation.md, material sources (Fe)
  m.eos.set("s", 1.92);       // idem
  m.eos.set("gamma0", 1.69);  // idem
  m.strength = StrengthChoice(johnson_cook_strength_model());
  m.strength.set("shear_modulus",
                 81.8e9);      // Pa, Uintah SCGPlastic4340Steel.xml mu_0 (a steel value)
  m.strength.set("A", 175e6);  // Pa, Uintah JohnsonCookPlasticArmcoIron.xml
  m.strength.set("B", 380e6);  // Pa, idem
  m.strength.set("n", 0.32);   // idem
  m.strength.set("C", 0.060);  // idem
  m.strength.set("m", 1.44);   // idem
  m.strength.set("reference_strain_rate", 1.0);  // 1/s, Johnson & Cook 1983
  m.strength.set("room_temperature", 298.0);     // K
  m.strength.set("melt_temperature", 1811.0);    // K, Johnson & Cook 1983, table 1
  m.plastic_heating.specific_heat = 452.0;       // J/(kg K), Johnson & Cook 1983, table 1
  m.sources = {"Johnson & Cook 1983, table 1 (density, specific heat, melt temperature)",
               kCasesMieGruneisen,
               "Uintah MaterialData JohnsonCookPlasticArmcoIron.xml (A, B, n, C, m); G from "
               "Uintah SCGPlastic4340Steel.xml"};
  return m;
}

MaterialPreset steel_4340() {
  MaterialPreset m;
  m.name = "4340-steel";
  m.description = "4340 steel, Johnson-Cook strength, Mie-Grueneisen EOS";
  m.density = 7830.0;             // kg/m^3, Johnson & Cook 1983, table 1
  m.initial_temperature = 298.0;  // K
  m.eos = EosChoice(mie_gruneisen_eos_model());
  m.eos.set("c0", 4578.0);    // m/s, docs/validation.md, material sources (4340 steel)
  m.eos.set("s", 1.33);       // idem
  m.eos.set("gamma0", 1.67);  // idem
  m.strength = StrengthChoice(johnson_cook_strength_model());
  m.strength.set("shear_modulus", 81.8e9);  // Pa, Uintah SCGPlastic4340Steel.xml mu_0
  m.strength.set("A", 792e6);               // Pa, docs/validation.md, material sources (4340 steel)
  m.strength.set("B", 510e6);               // Pa, idem
  m.strength.set("n", 0.26);                // idem
  m.strength.set("C", 0.014);               // idem
  m.strength.set("m", 1.03);                // idem
  m.strength.set("reference_strain_rate", 1.0);  // 1/s, Johnson & Cook 1983
  m.strength.set("room_temperature", 298.0);     // K
  m.strength.set("melt_temperature", 1793.0);    // K, docs/validation.md, material sources
  m.plastic_heating.specific_heat = 477.0;       // J/(kg K), Johnson & Cook 1983, table 1
  m.sources = {"Johnson & Cook 1983, table 1 (density, specific heat)", kCasesMieGruneisen,
               std::string(kCasesJohnsonCook) + "; G from Uintah SCGPlastic4340Steel.xml"};
  return m;
}

MaterialPreset al_6061_t6() {
  MaterialPreset m;
  m.name = "al-6061-t6";
  m.description = "aluminium 6061-T6, Johnson-Cook strength, Mie-Grueneisen EOS";
  m.density = 2703.0;             // kg/m^3, Steinberg 1996 (Uintah SCG_Aluminum6061-T6.xml)
  m.initial_temperature = 298.0;  // K
  m.eos = EosChoice(mie_gruneisen_eos_model());
  m.eos.set("c0", 5386.0);    // m/s, docs/validation.md, material sources (Al 6061)
  m.eos.set("s", 1.339);      // idem
  m.eos.set("gamma0", 1.99);  // idem
  m.strength = StrengthChoice(johnson_cook_strength_model());
  m.strength.set("shear_modulus",
                 27.6e9);      // Pa, docs/validation.md, material sources (G0 of Al 6061-T6)
  m.strength.set("A", 324e6);  // Pa, docs/validation.md, material sources (Al 6061-T6)
  m.strength.set("B", 114e6);  // Pa, idem
  m.strength.set("n", 0.42);   // idem
  m.strength.set("C", 0.002);  // idem
  m.strength.set("m", 1.34);   // idem
  m.strength.set("reference_strain_rate", 1.0);  // 1/s
  m.strength.set("room_temperature", 298.0);     // K
  m.strength.set("melt_temperature", 925.0);     // K, docs/validation.md, material sources
  m.plastic_heating.specific_heat = 885.0;       // J/(kg K), Uintah SCG_Aluminum6061-T6.xml
  m.sources = {std::string(kSteinberg1996Uintah) + "SCG_Aluminum6061-T6.xml", kCasesMieGruneisen,
               std::string(kCasesJohnsonCook) + "; G = G0 of docs/validation.md, material sources"};
  return m;
}

MaterialPreset al_6061_t6_steinberg_guinan() {
  MaterialPreset m;
  m.name = "al-6061-t6-steinberg-guinan";
  m.description = "aluminium 6061-T6, Steinberg-Guinan strength, Mie-Grueneisen EOS";
  m.density = 2703.0;             // kg/m^3, Steinberg 1996 (Uintah SCG_Aluminum6061-T6.xml)
  m.initial_temperature = 298.0;  // K, idem
  m.eos = EosChoice(mie_gruneisen_eos_model());
  m.eos.set("c0", 5240.0);    // m/s, Steinberg 1996 (Uintah SCG_Aluminum6061-T6.xml)
  m.eos.set("s", 1.40);       // idem
  m.eos.set("gamma0", 1.97);  // idem
  m.strength = StrengthChoice(steinberg_guinan_strength_model());
  m.strength.set("G0", 27.6e9);     // Pa, docs/validation.md, material sources / Steinberg 1996
  m.strength.set("Y0", 0.29e9);     // Pa, idem
  m.strength.set("Y_max", 0.68e9);  // Pa, idem
  m.strength.set("beta", 125.0);    // idem
  m.strength.set("n", 0.1);         // idem
  m.strength.set("initial_plastic_strain", 0.0);  // Uintah SCG_Aluminum6061-T6.xml
  m.strength.set("A", 6.52e-11);                  // 1/Pa (6.52 /Mbar), idem
  m.strength.set("B", 6.16e-4);                   // 1/K, idem
  m.strength.set("melt_temperature", 1220.0);     // K, idem
  m.strength.set("gamma0", 1.97);                 // idem
  m.strength.set("a", 1.5);                       // idem
  m.plastic_heating.specific_heat = 885.0;        // J/(kg K), idem
  const std::string file = std::string(kSteinberg1996Uintah) + "SCG_Aluminum6061-T6.xml";
  m.sources = {file, file, file + "; docs/validation.md, material sources"};
  return m;
}

MaterialPreset al_2024() {
  MaterialPreset m;
  m.name = "al-2024";
  m.description = "aluminium 2024-T4, Steinberg-Guinan strength, Mie-Grueneisen EOS";
  m.density = 2785.0;             // kg/m^3, Steinberg 1996 (Uintah SCG_Aluminum2024-T4.xml)
  m.initial_temperature = 298.0;  // K, idem
  m.eos = EosChoice(mie_gruneisen_eos_model());
  m.eos.set("c0", 5328.0);    // m/s, idem
  m.eos.set("s", 1.338);      // idem
  m.eos.set("gamma0", 2.00);  // idem
  m.strength = StrengthChoice(steinberg_guinan_strength_model());
  m.strength.set("G0", 28.6e9);                   // Pa, idem
  m.strength.set("Y0", 0.26e9);                   // Pa, idem
  m.strength.set("Y_max", 0.76e9);                // Pa, idem
  m.strength.set("beta", 310.0);                  // idem
  m.strength.set("n", 0.185);                     // idem
  m.strength.set("initial_plastic_strain", 0.0);  // idem
  m.strength.set("A", 6.52e-11);                  // 1/Pa (6.52 /Mbar), idem
  m.strength.set("B", 6.16e-4);                   // 1/K, idem
  m.strength.set("melt_temperature", 1220.0);     // K, idem
  m.strength.set("gamma0", 2.00);                 // idem
  m.strength.set("a", 1.5);                       // idem
  m.plastic_heating.specific_heat = 863.0;        // J/(kg K), idem
  const std::string file = std::string(kSteinberg1996Uintah) + "SCG_Aluminum2024-T4.xml";
  m.sources = {file, file, file};
  return m;
}

MaterialPreset pmma() {
  MaterialPreset m;
  m.name = "pmma";
  m.description = "PMMA (Plexiglas), no strength, Mie-Grueneisen EOS";
  m.density =
      1186.0;  // kg/m^3, Marsh (ed.), LASL Shock Hugoniot Data, 1980 (polymethyl methacrylate)
  m.eos = EosChoice(mie_gruneisen_eos_model());
  m.eos.set("c0", 2598.0);    // m/s, idem (Us = 2.598 + 1.516 up km/s)
  m.eos.set("s", 1.516);      // idem
  m.eos.set("gamma0", 0.97);  // Carter & Marsh, LA-13006-MS (1995)
  m.strength = StrengthChoice(hydrodynamic_strength_model());
  m.sources = {"Marsh (ed.), LASL Shock Hugoniot Data, 1980",
               "Marsh 1980 (c0, s); Carter & Marsh 1995 (Gamma0); quoted values, not yet checked "
               "against the compendia in this project",
               "none: hydrodynamic (no strength)"};
  return m;
}

MaterialPreset basalt() {
  // The brittle rock of Benz & Asphaug's fragmentation studies; its Grady-Kipp flaws are given in
  // the case ([materials.failure] model = "grady-kipp", k = 4e35 m^-3, m = 9 in B&A 1999).
  MaterialPreset m;
  m.name = "basalt";
  m.description = "basalt (Benz & Asphaug 1999), linear EOS, von Mises; brittle with Grady-Kipp";
  m.density = 2700.0;  // kg/m^3, Benz & Asphaug, Icarus 142, 5 (1999), Table II
  m.eos = EosChoice(linear_eos_model());
  m.eos.set("bulk_modulus", 26.7e9);  // Pa, idem (A of their Tillotson basalt)
  m.strength = StrengthChoice(von_mises_strength_model());
  m.strength.set("shear_modulus", 22.7e9);  // Pa, idem
  m.strength.set("yield_stress", 3.5e9);    // Pa, idem (the von Mises limit Y0)
  m.strength.set("hardening_modulus", 0.0);
  m.sources = {
      "Benz & Asphaug 1999 (Icarus 142, 5), Table II, as quoted by OpenSPH and "
      "miluphcuda; not yet checked against the paper in this project",
      "idem: K = A = 26.7 GPa of their Tillotson basalt, taken linear",
      "idem: G = 22.7 GPa, Y0 = 3.5 GPa"};
  return m;
}

MaterialPreset rubber() {
  // docs/validation.md, case C3: rho0 = 1010, c0 = 852, K = rho0 c0^2, G = 0.22 rho0 c0^2.
  constexpr double rho0 =
      1010.0;                   // kg/m^3, docs/validation.md, case C3 (Spheral RubberCylinders-2d)
  constexpr double c0 = 852.0;  // m/s, docs/validation.md, case C3
  MaterialPreset m;
  m.name = "rubber";
  m.description = "rubber of the colliding rings C3 (Gray, Monaghan & Swift 2001), elastic";
  m.density = rho0;
  m.eos = EosChoice(linear_eos_model());
  m.eos.set("bulk_modulus", rho0 * c0 * c0);  // Pa, K = rho0 c0^2, docs/validation.md, case C3
  m.strength = StrengthChoice(elastic_strength_model());
  m.strength.set("shear_modulus",
                 0.22 * rho0 * c0 * c0);  // Pa, G = 0.22 rho0 c0^2, docs/validation.md, case C3
  m.sources = {
      "docs/validation.md, case C3 (Gray, Monaghan & Swift 2001; Spheral RubberCylinders-2d)",
      "docs/validation.md, case C3: linear EOS, K = rho0 c0^2",
      "docs/validation.md, case C3: G = 0.22 rho0 c0^2"};
  return m;
}

MaterialPreset water() {
  MaterialPreset m;
  m.name = "water";
  m.description = "water, no strength, Mie-Grueneisen EOS";
  m.density = 1000.0;  // kg/m^3, nominal density of water
  m.eos = EosChoice(mie_gruneisen_eos_model());
  m.eos.set("c0", 1650.0);   // m/s, docs/validation.md, material sources (water)
  m.eos.set("s", 1.92);      // idem
  m.eos.set("gamma0", 0.1);  // idem
  m.strength = StrengthChoice(hydrodynamic_strength_model());
  m.sources = {"nominal density of water, 1000 kg/m^3", kCasesMieGruneisen,
               "none: hydrodynamic (no strength)"};
  return m;
}

MaterialPreset aluminium_tillotson() {
  MaterialPreset m;
  m.name = "aluminium-tillotson";
  m.description = "aluminium for hypervelocity impact (F4), no strength, Tillotson EOS";
  m.density = 2700.0;  // kg/m^3, docs/validation.md, case F4 (miluphcuda aluminum.till.cfg)
  m.eos = EosChoice(tillotson_eos_model());
  m.eos.set(
      "A",
      75.2e9);  // Pa, docs/validation.md, case F4; Tillotson 1962 as tabled by Melosh 1989, app. II
  m.eos.set("B", 65.0e9);     // Pa, idem
  m.eos.set("E0", 5.0e6);     // J/kg, idem
  m.eos.set("E_iv", 3.0e6);   // J/kg, idem
  m.eos.set("E_cv", 13.9e6);  // J/kg, idem
  m.eos.set("a", 0.5);        // idem
  m.eos.set("b", 1.63);       // idem
  m.eos.set("alpha", 5.0);    // idem
  m.eos.set("beta", 5.0);     // idem
  m.strength = StrengthChoice(hydrodynamic_strength_model());
  m.sources = {"docs/validation.md, case F4 (miluphcuda material_data aluminum.till.cfg)",
               "docs/validation.md, case F4: Tillotson aluminium (miluphcuda aluminum.till.cfg; "
               "Tillotson 1962, "
               "GA-3216, as in Melosh 1989, appendix II)",
               "none: hydrodynamic (case F4 of docs/validation.md gives the EOS only; define the "
               "material with eos = "
               "'tillotson' and a strength model to add one)"};
  return m;
}

MaterialPreset comp_b() {
  MaterialPreset m;
  m.name = "comp-b";
  m.description =
      "Composition B detonation products (F5), JWL EOS, programmed burn by [[detonations]]";
  m.density = 1717.0;  // kg/m^3, docs/validation.md, case F5 (Uintah JWLEOSCompBProd)
  m.eos = EosChoice(jwl_eos_model());
  m.eos.set("A", 502.95e9);  // Pa, docs/validation.md, case F5 (Uintah JWLEOSCompBProd)
  m.eos.set("B", 3.996e9);   // Pa, idem
  m.eos.set("R1", 4.062);    // idem
  m.eos.set("R2", 0.948);    // idem
  m.eos.set("omega", 0.35);  // idem
  // J/m^3: Dobratz & Crawford 1985, Comp B grade A, 0.085 Mbar (as ENQ of the LS-DYNA Comp B card
  // of Bueyuek, Balaban & Penekli 2019); the Uintah input's own energy was not found.
  m.eos.set("E0", 8.5e9);
  m.strength = StrengthChoice(hydrodynamic_strength_model());
  m.sources = {"docs/validation.md, case F5 (Uintah JWLEOSCompBProd)",
               "docs/validation.md, case F5 (Uintah JWLEOSCompBProd: A, B, R1, R2, omega); E0 = "
               "8.5 GJ/m^3 from "
               "Dobratz & Crawford 1985 (Comp B, 0.085 Mbar; MaterialMap 'Bueyuek 2019' LS-DYNA "
               "card)",
               "none: detonation products (hydrodynamic)"};
  return m;
}

MaterialPreset tnt() {
  MaterialPreset m;
  m.name = "tnt";
  m.description = "TNT detonation products, JWL EOS, programmed burn by [[detonations]]";
  m.density = 1630.0;  // kg/m^3, docs/validation.md, 'Material parameter sources' (blastFoam)
  m.eos = EosChoice(jwl_eos_model());
  m.eos.set("A", 371.21e9);  // Pa, docs/validation.md (blastFoam)
  m.eos.set("B", 3.23e9);    // Pa, idem
  m.eos.set("R1", 4.15);     // idem
  m.eos.set("R2", 0.95);     // idem
  m.eos.set("omega", 0.30);  // idem
  // J/m^3: blastFoam validation KingeryBulmash_wedge phaseProperties (initiation E0 beside this
  // A, B, R1, R2, omega set); Dobratz & Crawford 1985 give 0.07 Mbar.
  m.eos.set("E0", 7.0e9);
  m.strength = StrengthChoice(hydrodynamic_strength_model());
  m.sources = {"docs/validation.md, 'Material parameter sources', JWL TNT (blastFoam)",
               "docs/validation.md, material sources, JWL TNT (blastFoam: A, B, R1, R2, omega); E0 "
               "= 7.0 GJ/m^3 from blastFoam "
               "validation/blastFoam/KingeryBulmash/KingeryBulmash_wedge/constant/phaseProperties",
               "none: detonation products (hydrodynamic)"};
  return m;
}

const std::vector<MaterialPreset>& presets() {
  static const std::vector<MaterialPreset> all = {ofhc_copper(),
                                                  copper_steinberg_guinan(),
                                                  taylor_bar_copper(),
                                                  armco_iron(),
                                                  steel_4340(),
                                                  al_6061_t6(),
                                                  al_6061_t6_steinberg_guinan(),
                                                  al_2024(),
                                                  pmma(),
                                                  rubber(),
                                                  basalt(),
                                                  water(),
                                                  aluminium_tillotson(),
                                                  comp_b(),
                                                  tnt()};
  return all;
}

// The parameters every material has, whatever its models.
struct CommonParameter {
  std::string_view name;
  std::string_view unit;  // SI
  double& (*value)(MaterialPreset&);
};

const CommonParameter kCommonParameters[] = {
    {"density", "kg/m^3", [](MaterialPreset& m) -> double& { return m.density; }},
    {"initial_temperature", "K",
     [](MaterialPreset& m) -> double& { return m.initial_temperature; }},
    {"specific_heat", "J/(kg K)",
     [](MaterialPreset& m) -> double& { return m.plastic_heating.specific_heat; }},
    {"taylor_quinney", "1",
     [](MaterialPreset& m) -> double& { return m.plastic_heating.taylor_quinney; }},
    {"minimum_pressure", "Pa", [](MaterialPreset& m) -> double& { return m.minimum_pressure; }},
};

// One parameter of a preset: its unit and where its value is.
template <class Value>
struct FoundParameter {
  std::string_view unit;
  Value* value;
};

// The parameter "prefix.key" of the model choice, if it is the choice's model's.
template <class Choice,
          class Value = std::remove_reference_t<decltype(std::declval<Choice&>().values[0])>>
std::optional<FoundParameter<Value>> find_in(Choice& choice, std::string_view name) {
  const auto dot = name.find('.');
  if (dot == std::string_view::npos || name.substr(0, dot) != choice.model->prefix)
    return std::nullopt;
  const auto k = choice.model->find(name.substr(dot + 1));
  if (!k) return std::nullopt;
  return FoundParameter<Value>{choice.model->parameters[*k].unit, &choice.values[*k]};
}

// Whether name is "prefix.key" of a parameter of some registered model.
template <class Descriptor>
bool names_a_parameter_of(std::span<const Descriptor* const> models, std::string_view name) {
  for (const Descriptor* model : models)
    for (const std::string& qualified : model->qualified_names)
      if (qualified == name) return true;
  return false;
}

std::string joined(std::span<const std::string_view> names) {
  std::string out;
  for (const auto name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

// The parameter called name that applies to the preset, or a std::invalid_argument that says why
// there is none.
template <class Preset>
auto find_parameter(Preset& preset, std::string_view name) {
  using Value = std::conditional_t<std::is_const_v<Preset>, const double, double>;
  for (const auto& parameter : kCommonParameters) {
    if (parameter.name == name)
      return FoundParameter<Value>{parameter.unit,
                                   &parameter.value(const_cast<MaterialPreset&>(preset))};
  }
  if (const auto found = find_in(preset.eos, name)) return *found;
  if (const auto found = find_in(preset.strength, name)) return *found;
  if (names_a_parameter_of(eos_models(), name) || names_a_parameter_of(strength_models(), name)) {
    throw std::invalid_argument("material '" + preset.name + "' uses EOS '" +
                                std::string(preset.eos.model->name) + "' and strength '" +
                                std::string(preset.strength.model->name) + "': parameter '" +
                                std::string(name) + "' does not apply to it");
  }
  const auto names = material_parameter_names(preset);
  std::string message = "unknown material parameter '" + std::string(name) + "'";
  if (const auto nearest = nearest_key(name, names))
    message += " (did you mean '" + *nearest + "'?)";
  message += "; parameters of '" + preset.name + "': " + joined(names);
  throw std::invalid_argument(message);
}

}  // namespace

std::span<const MaterialPreset> material_presets() {
  return presets();
}

const MaterialPreset& find_material_preset(std::string_view name) {
  for (const auto& preset : presets())
    if (preset.name == name) return preset;
  std::vector<std::string_view> names;
  for (const auto& preset : presets())
    names.push_back(preset.name);
  std::string message = "unknown material preset '" + std::string(name) + "'";
  if (const auto nearest = nearest_key(name, names))
    message += " (did you mean '" + *nearest + "'?)";
  message += "; known presets: " + joined(names);
  throw std::invalid_argument(message);
}

std::vector<std::string_view> material_parameter_names(const MaterialPreset& preset) {
  std::vector<std::string_view> names;
  for (const auto& parameter : kCommonParameters)
    names.push_back(parameter.name);
  for (const std::string& name : preset.eos.model->qualified_names)
    names.push_back(name);
  for (const std::string& name : preset.strength.model->qualified_names)
    names.push_back(name);
  return names;
}

std::string_view material_parameter_unit(const MaterialPreset& preset, std::string_view parameter) {
  return find_parameter(preset, parameter).unit;
}

double material_parameter(const MaterialPreset& preset, std::string_view parameter) {
  return *find_parameter(preset, parameter).value;
}

void set_material_parameter(MaterialPreset& preset, std::string_view parameter, double value) {
  *find_parameter(preset, parameter).value = value;
}

std::shared_ptr<const EquationOfState> make_equation_of_state(const MaterialPreset& preset) {
  return preset.eos.make(preset.density);
}

std::shared_ptr<const StrengthModel> make_strength_model(const MaterialPreset& preset) {
  return preset.strength.make();
}

bool has_strength(const MaterialPreset& preset) {
  return preset.strength.model != &hydrodynamic_strength_model();
}

template <class Descriptor>
ModelChoice<Descriptor> fracture_choice_for(const MaterialPreset& preset, const Descriptor& model) {
  ModelChoice<Descriptor> choice(model);
  const std::vector<std::string_view> names = material_parameter_names(preset);
  for (std::size_t k = 0; k < model.parameters.size(); ++k) {
    const std::string_view from = model.parameters[k].default_from;
    if (!from.empty() && std::find(names.begin(), names.end(), from) != names.end())
      choice.values[k] = material_parameter(preset, from);
  }
  return choice;
}

template FailureChoice fracture_choice_for(const MaterialPreset&, const FailureDescriptor&);
template DamageChoice fracture_choice_for(const MaterialPreset&, const DamageDescriptor&);

Material make_material(const MaterialPreset& preset, const std::string& name) {
  Material material;
  material.name = name;
  material.eos = make_equation_of_state(preset);
  material.reference_density = preset.density;
  if (preset.strength.model != &hydrodynamic_strength_model())
    material.strength = make_strength_model(preset);
  // A model that softens with temperature (Johnson-Cook, Steinberg-Guinan) needs the temperature
  // from plastic work, which rises only with a specific heat; von Mises does not depend on T, and
  // without c_p it is not heated.
  if (preset.strength.model->temperature_dependent && !(preset.plastic_heating.specific_heat > 0.0))
    throw std::invalid_argument("material '" + name + "': strength '" +
                                std::string(preset.strength.model->name) +
                                "' softens with the temperature from plastic work and needs "
                                "specific_heat > 0");
  if (!(preset.plastic_heating.taylor_quinney >= 0.0 &&
        preset.plastic_heating.taylor_quinney <= 1.0))
    throw std::invalid_argument("material '" + name + "': taylor_quinney must be in [0, 1]");
  if (!(preset.minimum_pressure <= 0.0))
    throw std::invalid_argument("material '" + name +
                                "': minimum_pressure must be <= 0 (a cavitation pressure)");
  material.minimum_pressure = preset.minimum_pressure;
  if (material.strength && preset.plastic_heating.specific_heat > 0.0)
    material.heating = preset.plastic_heating;
  const auto set_fracture_model = [&](const auto& choice) {
    if (!choice) return;
    if (!material.strength && !choice->model->needs_strength.empty())
      throw std::invalid_argument("material '" + name +
                                  "': " + std::string(choice->model->needs_strength));
    choice->make(material);
  };
  set_fracture_model(preset.failure);
  set_fracture_model(preset.damage);
  return material;
}

}  // namespace shard
