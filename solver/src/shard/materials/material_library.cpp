#include "shard/materials/material_library.hpp"

#include <optional>
#include <stdexcept>

#include "shard/core/nearest_key.hpp"
#include "shard/materials/hydrodynamic_strength.hpp"

namespace shard {

std::string_view to_string(EosKind kind) {
  switch (kind) {
    case EosKind::linear:
      return "linear";
    case EosKind::polynomial:
      return "polynomial";
    case EosKind::mie_gruneisen:
      return "mie-gruneisen";
    case EosKind::tillotson:
      return "tillotson";
    case EosKind::jwl:
      return "jwl";
  }
  return "unknown";
}

std::string_view to_string(StrengthKind kind) {
  switch (kind) {
    case StrengthKind::hydrodynamic:
      return "hydrodynamic";
    case StrengthKind::elastic:
      return "elastic";
    case StrengthKind::von_mises:
      return "von-mises";
    case StrengthKind::johnson_cook:
      return "johnson-cook";
    case StrengthKind::steinberg_guinan:
      return "steinberg-guinan";
  }
  return "unknown";
}

namespace {

// Citations used by several presets.
constexpr const char* kCasesD2 =
    "CASES.md D2 / Uintah MaterialData (Uintah/Uintah src/StandAlone/inputs/MPM/MaterialData)";
constexpr const char* kCasesMieGruneisen =
    "CASES.md 'Material parameter sources', Mie-Grueneisen (c0, s, Gamma0)";
constexpr const char* kCasesJohnsonCook =
    "CASES.md 'Material parameter sources', Johnson-Cook (Uintah MaterialData; Johnson & Cook "
    "1983)";
constexpr const char* kSteinberg1996Uintah =
    "Steinberg, UCRL-MA-106439 (1996), as shipped in Uintah MaterialData SCGMaterials/";

MaterialPreset ofhc_copper() {
  MaterialPreset m;
  m.name = "ofhc-copper";
  m.description = "OFHC copper, Johnson-Cook strength, Mie-Grueneisen EOS (Taylor bar D2)";
  m.density = 8960.0;             // kg/m^3, CASES.md D2 (Uintah MaterialData)
  m.initial_temperature = 298.0;  // K, room temperature of Uintah's JC inputs
  m.eos = EosKind::mie_gruneisen;
  m.mie_gruneisen.c0 = 3940.0;    // m/s, CASES.md D2 / MG sources
  m.mie_gruneisen.s = 1.489;      // CASES.md D2 / MG sources
  m.mie_gruneisen.gamma0 = 2.02;  // CASES.md D2 / MG sources
  m.strength = StrengthKind::johnson_cook;
  m.johnson_cook.shear_modulus = 46e9;         // Pa, CASES.md D2
  m.johnson_cook.A = 90e6;                     // Pa, Johnson & Cook 1983 (CASES.md JC sources)
  m.johnson_cook.B = 292e6;                    // Pa, idem
  m.johnson_cook.n = 0.31;                     // idem
  m.johnson_cook.C = 0.025;                    // idem
  m.johnson_cook.m = 1.09;                     // idem
  m.johnson_cook.reference_strain_rate = 1.0;  // 1/s, Johnson & Cook 1983
  m.johnson_cook.room_temperature = 298.0;     // K, Uintah JC inputs
  m.johnson_cook.melt_temperature = 1356.0;    // K, CASES.md JC sources
  m.plastic_heating.specific_heat = 383.0;     // J/(kg K), CASES.md D2
  m.plastic_heating.taylor_quinney = 0.9;      // Taylor & Quinney 1934, the usual value for metals
  m.sources = {kCasesD2, kCasesD2, std::string(kCasesJohnsonCook) + "; G from CASES.md D2"};
  return m;
}

MaterialPreset copper_steinberg_guinan() {
  MaterialPreset m;
  m.name = "ofhc-copper-steinberg-guinan";
  m.description = "OFHC copper (1/2 hard), Steinberg-Guinan strength, Mie-Grueneisen EOS";
  m.density = 8930.0;             // kg/m^3, Steinberg 1996 (Uintah SCG_CopperOFHC.xml)
  m.initial_temperature = 298.0;  // K, idem
  m.eos = EosKind::mie_gruneisen;
  m.mie_gruneisen.c0 = 3940.0;    // m/s, idem
  m.mie_gruneisen.s = 1.489;      // idem
  m.mie_gruneisen.gamma0 = 2.02;  // idem
  m.strength = StrengthKind::steinberg_guinan;
  m.steinberg_guinan.G0 = 47.7e9;                   // Pa, CASES.md SG sources / Steinberg 1996
  m.steinberg_guinan.Y0 = 0.12e9;                   // Pa, idem
  m.steinberg_guinan.Y_max = 0.64e9;                // Pa, idem
  m.steinberg_guinan.beta = 36.0;                   // idem
  m.steinberg_guinan.n = 0.45;                      // idem
  m.steinberg_guinan.initial_plastic_strain = 0.0;  // Uintah SCG_CopperOFHC.xml epsilon_p0
  m.steinberg_guinan.A = 2.83e-11;                  // 1/Pa (2.83 /Mbar), Uintah SCG_CopperOFHC.xml
  m.steinberg_guinan.B = 3.77e-4;                   // 1/K, idem
  m.steinberg_guinan.melt_temperature = 1790.0;     // K, idem
  m.steinberg_guinan.gamma0 = 2.02;                 // idem
  m.steinberg_guinan.a = 1.5;                       // idem
  m.plastic_heating.specific_heat = 383.0;          // J/(kg K), idem
  m.sources = {std::string(kSteinberg1996Uintah) + "SCG_CopperOFHC.xml",
               std::string(kSteinberg1996Uintah) + "SCG_CopperOFHC.xml",
               std::string(kSteinberg1996Uintah) + "SCG_CopperOFHC.xml; CASES.md SG sources"};
  return m;
}

MaterialPreset taylor_bar_copper() {
  // E = 117 GPa, nu = 0.35: G = E / (2 (1 + nu)) = 43.33 GPa, K = E / (3 (1 - 2 nu)) = 130 GPa.
  constexpr double E = 117e9;  // Pa, CASES.md D1
  constexpr double nu = 0.35;  // CASES.md D1
  MaterialPreset m;
  m.name = "taylor-bar-copper";
  m.description = "copper with bilinear plasticity of the Taylor bar D1, linear EOS";
  m.density = 8930.0;  // kg/m^3, CASES.md D1 (SPHinXsys test_3d_taylor_bar)
  m.eos = EosKind::linear;
  m.linear.bulk_modulus = E / (3.0 * (1.0 - 2.0 * nu));  // Pa, from E and nu of CASES.md D1
  m.strength = StrengthKind::von_mises;
  m.von_mises.shear_modulus = E / (2.0 * (1.0 + nu));  // Pa, from E and nu of CASES.md D1
  m.von_mises.yield_stress = 0.4e9;                    // Pa, CASES.md D1
  m.von_mises.hardening_modulus =
      0.1e9;  // Pa, CASES.md D1 "linear hardening modulus", as dY/deps_p
  m.sources = {"CASES.md D1 (SPHinXsys test_3d_taylor_bar)",
               "CASES.md D1: K = E / (3 (1 - 2 nu)) with E = 117 GPa, nu = 0.35",
               "CASES.md D1: G = E / (2 (1 + nu)), yield 0.4 GPa, hardening modulus 0.1 GPa"};
  return m;
}

MaterialPreset armco_iron() {
  MaterialPreset m;
  m.name = "armco-iron";
  m.description = "Armco iron, Johnson-Cook strength, Mie-Grueneisen EOS";
  m.density = 7890.0;             // kg/m^3, Johnson & Cook 1983, table 1
  m.initial_temperature = 298.0;  // K
  m.eos = EosKind::mie_gruneisen;
  m.mie_gruneisen.c0 = 3574.0;    // m/s, CASES.md MG sources (Fe)
  m.mie_gruneisen.s = 1.92;       // idem
  m.mie_gruneisen.gamma0 = 1.69;  // idem
  m.strength = StrengthKind::johnson_cook;
  m.johnson_cook.shear_modulus = 81.8e9;  // Pa, Uintah SCGPlastic4340Steel.xml mu_0 (a steel value)
  m.johnson_cook.A = 175e6;               // Pa, Uintah JohnsonCookPlasticArmcoIron.xml
  m.johnson_cook.B = 380e6;               // Pa, idem
  m.johnson_cook.n = 0.32;                // idem
  m.johnson_cook.C = 0.060;               // idem
  m.johnson_cook.m = 1.44;                // idem
  m.johnson_cook.reference_strain_rate = 1.0;  // 1/s, Johnson & Cook 1983
  m.johnson_cook.room_temperature = 298.0;     // K
  m.johnson_cook.melt_temperature = 1811.0;    // K, Johnson & Cook 1983, table 1
  m.plastic_heating.specific_heat = 452.0;     // J/(kg K), Johnson & Cook 1983, table 1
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
  m.eos = EosKind::mie_gruneisen;
  m.mie_gruneisen.c0 = 4578.0;    // m/s, CASES.md MG sources (4340 steel)
  m.mie_gruneisen.s = 1.33;       // idem
  m.mie_gruneisen.gamma0 = 1.67;  // idem
  m.strength = StrengthKind::johnson_cook;
  m.johnson_cook.shear_modulus = 81.8e9;       // Pa, Uintah SCGPlastic4340Steel.xml mu_0
  m.johnson_cook.A = 792e6;                    // Pa, CASES.md JC sources (4340 steel)
  m.johnson_cook.B = 510e6;                    // Pa, idem
  m.johnson_cook.n = 0.26;                     // idem
  m.johnson_cook.C = 0.014;                    // idem
  m.johnson_cook.m = 1.03;                     // idem
  m.johnson_cook.reference_strain_rate = 1.0;  // 1/s, Johnson & Cook 1983
  m.johnson_cook.room_temperature = 298.0;     // K
  m.johnson_cook.melt_temperature = 1793.0;    // K, CASES.md JC sources
  m.plastic_heating.specific_heat = 477.0;     // J/(kg K), Johnson & Cook 1983, table 1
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
  m.eos = EosKind::mie_gruneisen;
  m.mie_gruneisen.c0 = 5386.0;    // m/s, CASES.md MG sources (Al 6061)
  m.mie_gruneisen.s = 1.339;      // idem
  m.mie_gruneisen.gamma0 = 1.99;  // idem
  m.strength = StrengthKind::johnson_cook;
  m.johnson_cook.shear_modulus = 27.6e9;       // Pa, CASES.md SG sources (G0 of Al 6061-T6)
  m.johnson_cook.A = 324e6;                    // Pa, CASES.md JC sources (Al 6061-T6)
  m.johnson_cook.B = 114e6;                    // Pa, idem
  m.johnson_cook.n = 0.42;                     // idem
  m.johnson_cook.C = 0.002;                    // idem
  m.johnson_cook.m = 1.34;                     // idem
  m.johnson_cook.reference_strain_rate = 1.0;  // 1/s
  m.johnson_cook.room_temperature = 298.0;     // K
  m.johnson_cook.melt_temperature = 925.0;     // K, CASES.md JC sources
  m.plastic_heating.specific_heat = 885.0;     // J/(kg K), Uintah SCG_Aluminum6061-T6.xml
  m.sources = {std::string(kSteinberg1996Uintah) + "SCG_Aluminum6061-T6.xml", kCasesMieGruneisen,
               std::string(kCasesJohnsonCook) + "; G = G0 of CASES.md SG sources"};
  return m;
}

MaterialPreset al_6061_t6_steinberg_guinan() {
  MaterialPreset m;
  m.name = "al-6061-t6-steinberg-guinan";
  m.description = "aluminium 6061-T6, Steinberg-Guinan strength, Mie-Grueneisen EOS";
  m.density = 2703.0;             // kg/m^3, Steinberg 1996 (Uintah SCG_Aluminum6061-T6.xml)
  m.initial_temperature = 298.0;  // K, idem
  m.eos = EosKind::mie_gruneisen;
  m.mie_gruneisen.c0 = 5240.0;    // m/s, Steinberg 1996 (Uintah SCG_Aluminum6061-T6.xml)
  m.mie_gruneisen.s = 1.40;       // idem
  m.mie_gruneisen.gamma0 = 1.97;  // idem
  m.strength = StrengthKind::steinberg_guinan;
  m.steinberg_guinan.G0 = 27.6e9;                   // Pa, CASES.md SG sources / Steinberg 1996
  m.steinberg_guinan.Y0 = 0.29e9;                   // Pa, idem
  m.steinberg_guinan.Y_max = 0.68e9;                // Pa, idem
  m.steinberg_guinan.beta = 125.0;                  // idem
  m.steinberg_guinan.n = 0.1;                       // idem
  m.steinberg_guinan.initial_plastic_strain = 0.0;  // Uintah SCG_Aluminum6061-T6.xml
  m.steinberg_guinan.A = 6.52e-11;                  // 1/Pa (6.52 /Mbar), idem
  m.steinberg_guinan.B = 6.16e-4;                   // 1/K, idem
  m.steinberg_guinan.melt_temperature = 1220.0;     // K, idem
  m.steinberg_guinan.gamma0 = 1.97;                 // idem
  m.steinberg_guinan.a = 1.5;                       // idem
  m.plastic_heating.specific_heat = 885.0;          // J/(kg K), idem
  const std::string file = std::string(kSteinberg1996Uintah) + "SCG_Aluminum6061-T6.xml";
  m.sources = {file, file, file + "; CASES.md SG sources"};
  return m;
}

MaterialPreset al_2024() {
  MaterialPreset m;
  m.name = "al-2024";
  m.description = "aluminium 2024-T4, Steinberg-Guinan strength, Mie-Grueneisen EOS";
  m.density = 2785.0;             // kg/m^3, Steinberg 1996 (Uintah SCG_Aluminum2024-T4.xml)
  m.initial_temperature = 298.0;  // K, idem
  m.eos = EosKind::mie_gruneisen;
  m.mie_gruneisen.c0 = 5328.0;    // m/s, idem
  m.mie_gruneisen.s = 1.338;      // idem
  m.mie_gruneisen.gamma0 = 2.00;  // idem
  m.strength = StrengthKind::steinberg_guinan;
  m.steinberg_guinan.G0 = 28.6e9;                   // Pa, idem
  m.steinberg_guinan.Y0 = 0.26e9;                   // Pa, idem
  m.steinberg_guinan.Y_max = 0.76e9;                // Pa, idem
  m.steinberg_guinan.beta = 310.0;                  // idem
  m.steinberg_guinan.n = 0.185;                     // idem
  m.steinberg_guinan.initial_plastic_strain = 0.0;  // idem
  m.steinberg_guinan.A = 6.52e-11;                  // 1/Pa (6.52 /Mbar), idem
  m.steinberg_guinan.B = 6.16e-4;                   // 1/K, idem
  m.steinberg_guinan.melt_temperature = 1220.0;     // K, idem
  m.steinberg_guinan.gamma0 = 2.00;                 // idem
  m.steinberg_guinan.a = 1.5;                       // idem
  m.plastic_heating.specific_heat = 863.0;          // J/(kg K), idem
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
  m.eos = EosKind::mie_gruneisen;
  m.mie_gruneisen.c0 = 2598.0;    // m/s, idem (Us = 2.598 + 1.516 up km/s)
  m.mie_gruneisen.s = 1.516;      // idem
  m.mie_gruneisen.gamma0 = 0.97;  // Carter & Marsh, LA-13006-MS (1995)
  m.strength = StrengthKind::hydrodynamic;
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
  m.eos = EosKind::linear;
  m.linear.bulk_modulus = 26.7e9;  // Pa, idem (A of their Tillotson basalt)
  m.strength = StrengthKind::von_mises;
  m.von_mises.shear_modulus = 22.7e9;  // Pa, idem
  m.von_mises.yield_stress = 3.5e9;    // Pa, idem (the von Mises limit Y0)
  m.von_mises.hardening_modulus = 0.0;
  m.sources = {
      "Benz & Asphaug 1999 (Icarus 142, 5), Table II, as quoted by OpenSPH and "
      "miluphcuda; not yet checked against the paper in this project",
      "idem: K = A = 26.7 GPa of their Tillotson basalt, taken linear",
      "idem: G = 22.7 GPa, Y0 = 3.5 GPa"};
  return m;
}

MaterialPreset rubber() {
  // CASES.md C3: rho0 = 1010, c0 = 852, K = rho0 c0^2, G = 0.22 rho0 c0^2.
  constexpr double rho0 = 1010.0;  // kg/m^3, CASES.md C3 (Spheral RubberCylinders-2d)
  constexpr double c0 = 852.0;     // m/s, CASES.md C3
  MaterialPreset m;
  m.name = "rubber";
  m.description = "rubber of the colliding rings C3 (Gray, Monaghan & Swift 2001), elastic";
  m.density = rho0;
  m.eos = EosKind::linear;
  m.linear.bulk_modulus = rho0 * c0 * c0;  // Pa, K = rho0 c0^2, CASES.md C3
  m.strength = StrengthKind::elastic;
  m.elastic.shear_modulus = 0.22 * rho0 * c0 * c0;  // Pa, G = 0.22 rho0 c0^2, CASES.md C3
  m.sources = {"CASES.md C3 (Gray, Monaghan & Swift 2001; Spheral RubberCylinders-2d)",
               "CASES.md C3: linear EOS, K = rho0 c0^2", "CASES.md C3: G = 0.22 rho0 c0^2"};
  return m;
}

MaterialPreset water() {
  MaterialPreset m;
  m.name = "water";
  m.description = "water, no strength, Mie-Grueneisen EOS";
  m.density = 1000.0;  // kg/m^3, nominal density of water
  m.eos = EosKind::mie_gruneisen;
  m.mie_gruneisen.c0 = 1650.0;   // m/s, CASES.md MG sources (water)
  m.mie_gruneisen.s = 1.92;      // idem
  m.mie_gruneisen.gamma0 = 0.1;  // idem
  m.strength = StrengthKind::hydrodynamic;
  m.sources = {"nominal density of water, 1000 kg/m^3", kCasesMieGruneisen,
               "none: hydrodynamic (no strength)"};
  return m;
}

MaterialPreset aluminium_tillotson() {
  MaterialPreset m;
  m.name = "aluminium-tillotson";
  m.description = "aluminium for hypervelocity impact (F4), no strength, Tillotson EOS";
  m.density = 2700.0;  // kg/m^3, CASES.md F4 (miluphcuda aluminum.till.cfg)
  m.eos = EosKind::tillotson;
  m.tillotson.A = 75.2e9;     // Pa, CASES.md F4; Tillotson 1962 as tabled by Melosh 1989, app. II
  m.tillotson.B = 65.0e9;     // Pa, idem
  m.tillotson.E0 = 5.0e6;     // J/kg, idem
  m.tillotson.E_iv = 3.0e6;   // J/kg, idem
  m.tillotson.E_cv = 13.9e6;  // J/kg, idem
  m.tillotson.a = 0.5;        // idem
  m.tillotson.b = 1.63;       // idem
  m.tillotson.alpha = 5.0;    // idem
  m.tillotson.beta = 5.0;     // idem
  m.strength = StrengthKind::hydrodynamic;
  m.sources = {"CASES.md F4 (miluphcuda material_data aluminum.till.cfg)",
               "CASES.md F4: Tillotson aluminium (miluphcuda aluminum.till.cfg; Tillotson 1962, "
               "GA-3216, as in Melosh 1989, appendix II)",
               "none: hydrodynamic (CASES.md F4 gives the EOS only; define the material with eos = "
               "'tillotson' and a strength model to add one)"};
  return m;
}

MaterialPreset comp_b() {
  MaterialPreset m;
  m.name = "comp-b";
  m.description =
      "Composition B detonation products (F5), JWL EOS, programmed burn by [[detonations]]";
  m.density = 1717.0;  // kg/m^3, CASES.md F5 (Uintah JWLEOSCompBProd)
  m.eos = EosKind::jwl;
  m.jwl.A = 502.95e9;  // Pa, CASES.md F5 (Uintah JWLEOSCompBProd)
  m.jwl.B = 3.996e9;   // Pa, idem
  m.jwl.R1 = 4.062;    // idem
  m.jwl.R2 = 0.948;    // idem
  m.jwl.omega = 0.35;  // idem
  // J/m^3: Dobratz & Crawford 1985, Comp B grade A, 0.085 Mbar (as ENQ of the LS-DYNA Comp B card
  // of Bueyuek, Balaban & Penekli 2019); the Uintah input's own energy was not found.
  m.jwl.E0 = 8.5e9;
  m.strength = StrengthKind::hydrodynamic;
  m.sources = {"CASES.md F5 (Uintah JWLEOSCompBProd)",
               "CASES.md F5 (Uintah JWLEOSCompBProd: A, B, R1, R2, omega); E0 = 8.5 GJ/m^3 from "
               "Dobratz & Crawford 1985 (Comp B, 0.085 Mbar; MaterialMap 'Bueyuek 2019' LS-DYNA "
               "card)",
               "none: detonation products (hydrodynamic)"};
  return m;
}

MaterialPreset tnt() {
  MaterialPreset m;
  m.name = "tnt";
  m.description = "TNT detonation products, JWL EOS, programmed burn by [[detonations]]";
  m.density = 1630.0;  // kg/m^3, CASES.md 'Material parameter sources' (blastFoam)
  m.eos = EosKind::jwl;
  m.jwl.A = 371.21e9;  // Pa, CASES.md (blastFoam)
  m.jwl.B = 3.23e9;    // Pa, idem
  m.jwl.R1 = 4.15;     // idem
  m.jwl.R2 = 0.95;     // idem
  m.jwl.omega = 0.30;  // idem
  // J/m^3: blastFoam validation KingeryBulmash_wedge phaseProperties (initiation E0 beside this
  // A, B, R1, R2, omega set); Dobratz & Crawford 1985 give 0.07 Mbar.
  m.jwl.E0 = 7.0e9;
  m.strength = StrengthKind::hydrodynamic;
  m.sources = {"CASES.md 'Material parameter sources', JWL TNT (blastFoam)",
               "CASES.md JWL TNT (blastFoam: A, B, R1, R2, omega); E0 = 7.0 GJ/m^3 from blastFoam "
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

// The overridable parameters: a name, the model it belongs to (none: always applies) and where it
// lives in the preset.
enum class Scope { always, eos, strength };
struct Parameter {
  std::string_view name;
  std::string_view unit;  // SI
  Scope scope;
  int kind;  // EosKind or StrengthKind as int, for scope eos or strength
  double& (*value)(MaterialPreset&);
};

constexpr int eos_kind(EosKind k) {
  return static_cast<int>(k);
}
constexpr int strength_kind(StrengthKind k) {
  return static_cast<int>(k);
}

constexpr int kLinear = eos_kind(EosKind::linear);
constexpr int kPolynomial = eos_kind(EosKind::polynomial);
constexpr int kMieGruneisen = eos_kind(EosKind::mie_gruneisen);
constexpr int kTillotson = eos_kind(EosKind::tillotson);
constexpr int kJwl = eos_kind(EosKind::jwl);
constexpr int kElastic = strength_kind(StrengthKind::elastic);
constexpr int kVonMises = strength_kind(StrengthKind::von_mises);
constexpr int kJohnsonCook = strength_kind(StrengthKind::johnson_cook);
constexpr int kSteinbergGuinan = strength_kind(StrengthKind::steinberg_guinan);

// clang-format off
const Parameter kParameters[] = {
    {"density", "kg/m^3", Scope::always, 0, [](MaterialPreset& m) -> double& { return m.density; }},
    {"initial_temperature", "K", Scope::always, 0, [](MaterialPreset& m) -> double& { return m.initial_temperature; }},
    {"specific_heat", "J/(kg K)", Scope::always, 0, [](MaterialPreset& m) -> double& { return m.plastic_heating.specific_heat; }},
    {"taylor_quinney", "1", Scope::always, 0, [](MaterialPreset& m) -> double& { return m.plastic_heating.taylor_quinney; }},
    {"linear.bulk_modulus", "Pa", Scope::eos, kLinear, [](MaterialPreset& m) -> double& { return m.linear.bulk_modulus; }},
    {"polynomial.C0", "Pa", Scope::eos, kPolynomial, [](MaterialPreset& m) -> double& { return m.polynomial.C0; }},
    {"polynomial.C1", "Pa", Scope::eos, kPolynomial, [](MaterialPreset& m) -> double& { return m.polynomial.C1; }},
    {"polynomial.C2", "Pa", Scope::eos, kPolynomial, [](MaterialPreset& m) -> double& { return m.polynomial.C2; }},
    {"polynomial.C3", "Pa", Scope::eos, kPolynomial, [](MaterialPreset& m) -> double& { return m.polynomial.C3; }},
    {"polynomial.C4", "1", Scope::eos, kPolynomial, [](MaterialPreset& m) -> double& { return m.polynomial.C4; }},
    {"polynomial.C5", "1", Scope::eos, kPolynomial, [](MaterialPreset& m) -> double& { return m.polynomial.C5; }},
    {"polynomial.C6", "1", Scope::eos, kPolynomial, [](MaterialPreset& m) -> double& { return m.polynomial.C6; }},
    {"mie_gruneisen.c0", "m/s", Scope::eos, kMieGruneisen, [](MaterialPreset& m) -> double& { return m.mie_gruneisen.c0; }},
    {"mie_gruneisen.s", "1", Scope::eos, kMieGruneisen, [](MaterialPreset& m) -> double& { return m.mie_gruneisen.s; }},
    {"mie_gruneisen.gamma0", "1", Scope::eos, kMieGruneisen, [](MaterialPreset& m) -> double& { return m.mie_gruneisen.gamma0; }},
    {"tillotson.A", "Pa", Scope::eos, kTillotson, [](MaterialPreset& m) -> double& { return m.tillotson.A; }},
    {"tillotson.B", "Pa", Scope::eos, kTillotson, [](MaterialPreset& m) -> double& { return m.tillotson.B; }},
    {"tillotson.E0", "J/kg", Scope::eos, kTillotson, [](MaterialPreset& m) -> double& { return m.tillotson.E0; }},
    {"tillotson.E_iv", "J/kg", Scope::eos, kTillotson, [](MaterialPreset& m) -> double& { return m.tillotson.E_iv; }},
    {"tillotson.E_cv", "J/kg", Scope::eos, kTillotson, [](MaterialPreset& m) -> double& { return m.tillotson.E_cv; }},
    {"tillotson.a", "1", Scope::eos, kTillotson, [](MaterialPreset& m) -> double& { return m.tillotson.a; }},
    {"tillotson.b", "1", Scope::eos, kTillotson, [](MaterialPreset& m) -> double& { return m.tillotson.b; }},
    {"tillotson.alpha", "1", Scope::eos, kTillotson, [](MaterialPreset& m) -> double& { return m.tillotson.alpha; }},
    {"tillotson.beta", "1", Scope::eos, kTillotson, [](MaterialPreset& m) -> double& { return m.tillotson.beta; }},
    {"jwl.A", "Pa", Scope::eos, kJwl, [](MaterialPreset& m) -> double& { return m.jwl.A; }},
    {"jwl.B", "Pa", Scope::eos, kJwl, [](MaterialPreset& m) -> double& { return m.jwl.B; }},
    {"jwl.R1", "1", Scope::eos, kJwl, [](MaterialPreset& m) -> double& { return m.jwl.R1; }},
    {"jwl.R2", "1", Scope::eos, kJwl, [](MaterialPreset& m) -> double& { return m.jwl.R2; }},
    {"jwl.omega", "1", Scope::eos, kJwl, [](MaterialPreset& m) -> double& { return m.jwl.omega; }},
    {"jwl.E0", "J/m^3", Scope::eos, kJwl, [](MaterialPreset& m) -> double& { return m.jwl.E0; }},
    {"elastic.shear_modulus", "Pa", Scope::strength, kElastic, [](MaterialPreset& m) -> double& { return m.elastic.shear_modulus; }},
    {"von_mises.shear_modulus", "Pa", Scope::strength, kVonMises, [](MaterialPreset& m) -> double& { return m.von_mises.shear_modulus; }},
    {"von_mises.yield_stress", "Pa", Scope::strength, kVonMises, [](MaterialPreset& m) -> double& { return m.von_mises.yield_stress; }},
    {"von_mises.hardening_modulus", "Pa", Scope::strength, kVonMises, [](MaterialPreset& m) -> double& { return m.von_mises.hardening_modulus; }},
    {"johnson_cook.shear_modulus", "Pa", Scope::strength, kJohnsonCook, [](MaterialPreset& m) -> double& { return m.johnson_cook.shear_modulus; }},
    {"johnson_cook.A", "Pa", Scope::strength, kJohnsonCook, [](MaterialPreset& m) -> double& { return m.johnson_cook.A; }},
    {"johnson_cook.B", "Pa", Scope::strength, kJohnsonCook, [](MaterialPreset& m) -> double& { return m.johnson_cook.B; }},
    {"johnson_cook.n", "1", Scope::strength, kJohnsonCook, [](MaterialPreset& m) -> double& { return m.johnson_cook.n; }},
    {"johnson_cook.C", "1", Scope::strength, kJohnsonCook, [](MaterialPreset& m) -> double& { return m.johnson_cook.C; }},
    {"johnson_cook.m", "1", Scope::strength, kJohnsonCook, [](MaterialPreset& m) -> double& { return m.johnson_cook.m; }},
    {"johnson_cook.reference_strain_rate", "1/s", Scope::strength, kJohnsonCook, [](MaterialPreset& m) -> double& { return m.johnson_cook.reference_strain_rate; }},
    {"johnson_cook.room_temperature", "K", Scope::strength, kJohnsonCook, [](MaterialPreset& m) -> double& { return m.johnson_cook.room_temperature; }},
    {"johnson_cook.melt_temperature", "K", Scope::strength, kJohnsonCook, [](MaterialPreset& m) -> double& { return m.johnson_cook.melt_temperature; }},
    {"steinberg_guinan.G0", "Pa", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.G0; }},
    {"steinberg_guinan.Y0", "Pa", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.Y0; }},
    {"steinberg_guinan.Y_max", "Pa", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.Y_max; }},
    {"steinberg_guinan.beta", "1", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.beta; }},
    {"steinberg_guinan.n", "1", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.n; }},
    {"steinberg_guinan.initial_plastic_strain", "1", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.initial_plastic_strain; }},
    {"steinberg_guinan.A", "1/Pa", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.A; }},
    {"steinberg_guinan.B", "1/K", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.B; }},
    {"steinberg_guinan.melt_temperature", "K", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.melt_temperature; }},
    {"steinberg_guinan.gamma0", "1", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.gamma0; }},
    {"steinberg_guinan.a", "1", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.a; }},
    {"steinberg_guinan.reference_temperature", "K", Scope::strength, kSteinbergGuinan, [](MaterialPreset& m) -> double& { return m.steinberg_guinan.reference_temperature; }},
};
// clang-format on

bool applies(const Parameter& parameter, const MaterialPreset& preset) {
  switch (parameter.scope) {
    case Scope::always:
      return true;
    case Scope::eos:
      return parameter.kind == eos_kind(preset.eos);
    case Scope::strength:
      return parameter.kind == strength_kind(preset.strength);
  }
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
const Parameter& find_parameter(const MaterialPreset& preset, std::string_view name) {
  for (const auto& parameter : kParameters) {
    if (parameter.name != name) continue;
    if (applies(parameter, preset)) return parameter;
    throw std::invalid_argument("material '" + preset.name + "' uses EOS '" +
                                std::string(to_string(preset.eos)) + "' and strength '" +
                                std::string(to_string(preset.strength)) + "': parameter '" +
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
  for (const auto& parameter : kParameters)
    if (applies(parameter, preset)) names.push_back(parameter.name);
  return names;
}

std::string_view material_parameter_unit(const MaterialPreset& preset, std::string_view parameter) {
  return find_parameter(preset, parameter).unit;
}

double material_parameter(const MaterialPreset& preset, std::string_view parameter) {
  // The accessor only reads here.
  return find_parameter(preset, parameter).value(const_cast<MaterialPreset&>(preset));
}

void set_material_parameter(MaterialPreset& preset, std::string_view parameter, double value) {
  find_parameter(preset, parameter).value(preset) = value;
}

std::shared_ptr<const EquationOfState> make_equation_of_state(const MaterialPreset& preset) {
  switch (preset.eos) {
    case EosKind::linear: {
      auto q = preset.linear;
      q.reference_density = preset.density;
      return std::make_shared<LinearEos>(q);
    }
    case EosKind::polynomial: {
      auto q = preset.polynomial;
      q.reference_density = preset.density;
      return std::make_shared<PolynomialEos>(q);
    }
    case EosKind::mie_gruneisen: {
      auto q = preset.mie_gruneisen;
      q.reference_density = preset.density;
      return std::make_shared<MieGruneisenEos>(q);
    }
    case EosKind::tillotson: {
      auto q = preset.tillotson;
      q.reference_density = preset.density;
      return std::make_shared<TillotsonEos>(q);
    }
    case EosKind::jwl: {
      auto q = preset.jwl;
      q.reference_density = preset.density;
      return std::make_shared<JwlEos>(q);
    }
  }
  throw std::invalid_argument("material '" + preset.name + "': unknown EOS kind");
}

std::shared_ptr<const StrengthModel> make_strength_model(const MaterialPreset& preset) {
  switch (preset.strength) {
    case StrengthKind::hydrodynamic:
      return std::make_shared<HydrodynamicStrength>();
    case StrengthKind::elastic:
      return std::make_shared<ElasticStrength>(preset.elastic);
    case StrengthKind::von_mises:
      return std::make_shared<VonMisesStrength>(preset.von_mises);
    case StrengthKind::johnson_cook:
      return std::make_shared<JohnsonCookStrength>(preset.johnson_cook);
    case StrengthKind::steinberg_guinan:
      return std::make_shared<SteinbergGuinanStrength>(preset.steinberg_guinan);
  }
  throw std::invalid_argument("material '" + preset.name + "': unknown strength kind");
}

Material make_material(const MaterialPreset& preset, const std::string& name) {
  Material material;
  material.name = name;
  material.eos = make_equation_of_state(preset);
  material.reference_density = preset.density;
  if (preset.strength != StrengthKind::hydrodynamic)
    material.strength = make_strength_model(preset);
  // Johnson-Cook and Steinberg-Guinan soften with temperature, which rises by plastic work only
  // with a specific heat; von Mises does not depend on T, and without c_p it is not heated.
  const bool temperature_dependent = preset.strength == StrengthKind::johnson_cook ||
                                     preset.strength == StrengthKind::steinberg_guinan;
  if (temperature_dependent && !(preset.plastic_heating.specific_heat > 0.0))
    throw std::invalid_argument("material '" + name + "': strength '" +
                                std::string(to_string(preset.strength)) +
                                "' softens with the temperature from plastic work and needs "
                                "specific_heat > 0");
  if (!(preset.plastic_heating.taylor_quinney >= 0.0 &&
        preset.plastic_heating.taylor_quinney <= 1.0))
    throw std::invalid_argument("material '" + name + "': taylor_quinney must be in [0, 1]");
  if (material.strength && preset.plastic_heating.specific_heat > 0.0)
    material.heating = preset.plastic_heating;
  return material;
}

std::optional<EosKind> eos_kind_from_name(std::string_view name) {
  for (const EosKind kind : {EosKind::linear, EosKind::polynomial, EosKind::mie_gruneisen,
                             EosKind::tillotson, EosKind::jwl})
    if (to_string(kind) == name) return kind;
  return std::nullopt;
}

std::optional<StrengthKind> strength_kind_from_name(std::string_view name) {
  for (const StrengthKind kind :
       {StrengthKind::hydrodynamic, StrengthKind::elastic, StrengthKind::von_mises,
        StrengthKind::johnson_cook, StrengthKind::steinberg_guinan})
    if (to_string(kind) == name) return kind;
  return std::nullopt;
}

}  // namespace shard
