# Every sample is also a test: each runs through the command line at a resolution that fits CI
# (the shock tubes at their own resolution: they take about a second). The verification tests in
# tests/verification check the numbers; these check that the sample runs end to end.
function(shard_add_sample_test name case_file)
  add_test(NAME sample_${name}
    COMMAND shard run ${CMAKE_CURRENT_SOURCE_DIR}/${case_file}
      -o ${CMAKE_CURRENT_BINARY_DIR}/${name} --overwrite --quiet)
  set_tests_properties(sample_${name} PROPERTIES LABELS "sample" TIMEOUT 600)
endfunction()

# `shard fragments RESULT ARGN` on the result of sample `sample` (a test sample_<label>_fragments
# run after it), passing when its output matches `pattern`.
function(shard_add_sample_fragments_test label sample result pattern)
  set_tests_properties(sample_${sample} PROPERTIES FIXTURES_SETUP ${sample}_result)
  add_test(NAME sample_${label}_fragments
    COMMAND shard fragments ${CMAKE_CURRENT_BINARY_DIR}/${sample}/${result} ${ARGN})
  set_tests_properties(sample_${label}_fragments PROPERTIES FIXTURES_REQUIRED ${sample}_result
    LABELS "sample" TIMEOUT 60 PASS_REGULAR_EXPRESSION "${pattern}")
endfunction()

shard_add_sample_test(shock_tube_sod shock-tube/sod.toml)
shard_add_sample_test(shock_tube_mild shock-tube/mild.toml)
shard_add_sample_test(shock_tube_mild_moving_referential shock-tube/mild-moving-referential.toml)
shard_add_sample_test(shock_tube_sod_moving_referential shock-tube/sod-moving-referential.toml)
shard_add_sample_test(shock_tube_monaghan_gingold shock-tube/monaghan-gingold.toml)
# Periodic lateral faces: a 3D plate impact in uniaxial strain; tests/verification/
# test_plate_impact_periodic checks it against the two-wave solution.
shard_add_sample_test(plate_impact_periodic plate-impact-periodic/plate-impact-periodic.toml)
# Stress-point SPH on a rigid wall; tests/verification/test_bar_on_wall checks it.
shard_add_sample_test(bar_on_wall_stress_point bar-on-wall/bar-on-wall-stress-point.toml)
# Stress-point SPH: a clamped-free bar; tests/verification/test_stress_point_bar checks its period.
shard_add_sample_test(stress_point_clamped_bar stress-point/clamped-bar.toml)
# Stress-point SPH: colliding elastic hoops at 2 mm (about 25 s); tests/verification/
# test_rubber_rings checks them with the rings' acceptance.
shard_add_sample_test(stress_point_hoops_ci stress-point/hoops-ci.toml)

# cad-impact (issue 6): the gmsh binary writes the geometry (STEP and STL) into the build tree, the
# CI case is copied beside it, `shard fill` fills both files, and the CI case runs.
find_program(SHARD_GMSH_EXECUTABLE gmsh)
add_feature_info(CadImpactSample SHARD_GMSH_EXECUTABLE "cad-impact sample test (needs the gmsh binary)")
if(SHARD_GMSH_EXECUTABLE)
  set(cad_impact_dir ${CMAKE_CURRENT_BINARY_DIR}/cad-impact)
  configure_file(cad-impact/cad-impact-ci.toml ${cad_impact_dir}/cad-impact-ci.toml COPYONLY)
  add_test(NAME sample_cad_impact_geometry
    COMMAND ${CMAKE_COMMAND} -E env GMSH=${SHARD_GMSH_EXECUTABLE}
      sh ${CMAKE_CURRENT_SOURCE_DIR}/cad-impact/generate-geometry.sh ${cad_impact_dir})
  set_tests_properties(sample_cad_impact_geometry PROPERTIES
    FIXTURES_SETUP cad_impact_geometry LABELS "sample" TIMEOUT 120)
  add_test(NAME sample_cad_impact_fill_step
    COMMAND shard fill ${cad_impact_dir}/projectile.step --scale 0.001 --spacing 0.001
      --method hcp -o ${cad_impact_dir}/projectile.h5 --overwrite)
  add_test(NAME sample_cad_impact_fill_stl
    COMMAND shard fill ${cad_impact_dir}/plate.stl --scale 0.001 --spacing 0.001
      -o ${cad_impact_dir}/plate.h5 --overwrite)
  add_test(NAME sample_cad_impact
    COMMAND shard run ${cad_impact_dir}/cad-impact-ci.toml -o ${cad_impact_dir}/run
      --overwrite --quiet)
  set_tests_properties(sample_cad_impact_fill_step sample_cad_impact_fill_stl sample_cad_impact
    PROPERTIES FIXTURES_REQUIRED cad_impact_geometry LABELS "sample" TIMEOUT 300)
endif()

# taylor-bar (D1): the CI case through the command line, then the summary script on its result.
shard_add_sample_test(taylor_bar_ci taylor-bar/taylor-bar-ci.toml)
add_test(NAME sample_taylor_bar_summary
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/taylor-bar/measure.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/taylor_bar_ci/taylor-bar-coarse.h5 0.0008)
set_tests_properties(sample_taylor_bar_summary PROPERTIES DEPENDS sample_taylor_bar_ci
  LABELS "sample" PASS_REGULAR_EXPRESSION "final length +[0-9.]+ mm.*mushroom radius +[0-9.]+ mm")
# D1 on an unstructured fill: Gmsh's tetrahedral mesh of taylor-bar.geo, one particle per cell.
shard_add_sample_test(taylor_bar_mesh_ci taylor-bar/taylor-bar-mesh-ci.toml)
# The quarter model with symmetry planes; tests/verification/test_taylor_bar checks that it
# equals the whole bar.
shard_add_sample_test(taylor_bar_quarter_ci taylor-bar/taylor-bar-quarter-ci.toml)
add_test(NAME sample_taylor_bar_quarter_summary
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/taylor-bar/measure.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/taylor_bar_quarter_ci/taylor-bar-quarter.h5 0.0008)
set_tests_properties(sample_taylor_bar_quarter_summary PROPERTIES
  DEPENDS sample_taylor_bar_quarter_ci LABELS "sample"
  PASS_REGULAR_EXPRESSION "final length +2[01][.][0-9]+ mm.*mushroom radius +[67][.][0-9]+ mm")
# D1 with total-Lagrangian SPH, the bulk viscosity and the viscous hourglass control in plastic
# flow, quarter model (taylor-bar-quarter-tl.toml at 0.8 mm; the 0.4 mm case, the main job's,
# meets 3 %, README.md).
shard_add_sample_test(taylor_bar_quarter_tl_ci taylor-bar/taylor-bar-quarter-tl-ci.toml)
add_test(NAME sample_taylor_bar_quarter_tl_summary
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/taylor-bar/measure.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/taylor_bar_quarter_tl_ci/taylor-bar-quarter-tl.h5 0.0008)
set_tests_properties(sample_taylor_bar_quarter_tl_summary PROPERTIES
  DEPENDS sample_taylor_bar_quarter_tl_ci LABELS "sample"
  PASS_REGULAR_EXPRESSION "final length +2[12][.][0-9]+ mm.*mushroom radius +6[.][0-9]+ mm")
# D2 with the same total-Lagrangian settings, quarter model at 0.762 mm
# (taylor-bar-johnson-cook-quarter-tl.toml at twice the spacing, README.md).
shard_add_sample_test(taylor_bar_johnson_cook_quarter_tl_ci
  taylor-bar/taylor-bar-johnson-cook-quarter-tl-ci.toml)
add_test(NAME sample_taylor_bar_johnson_cook_quarter_tl_summary
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/taylor-bar/measure.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/taylor_bar_johnson_cook_quarter_tl_ci/taylor-bar-johnson-cook-quarter-tl.h5
    0.000762 d2)
set_tests_properties(sample_taylor_bar_johnson_cook_quarter_tl_summary PROPERTIES
  DEPENDS sample_taylor_bar_johnson_cook_quarter_tl_ci LABELS "sample"
  PASS_REGULAR_EXPRESSION "final length +1[67][.][0-9]+ mm = 0[.]6[4-9][0-9] L0.*PASS")
# D4 and D5, published Taylor tests of other metals (4340 steel at 208 m/s, 6061-T6 aluminium at
# 200 m/s) with D1's total-Lagrangian settings, quarter model at 4 spacings across the radius
# (taylor-bar-4340-steel-quarter-tl.toml and taylor-bar-al6061-quarter-tl.toml at twice the
# spacing; README.md): the final length within 3 % of the measured one (PASS), the face diameter
# in the band these settings give (steel 9.8 mm, 11.7 % short of the experiment: the model's
# figure, README.md; aluminium 8.4 mm).
shard_add_sample_test(taylor_bar_4340_steel_quarter_tl_ci
  taylor-bar/taylor-bar-4340-steel-quarter-tl-ci.toml)
add_test(NAME sample_taylor_bar_4340_steel_quarter_tl_summary
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/taylor-bar/measure.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/taylor_bar_4340_steel_quarter_tl_ci/taylor-bar-4340-steel-quarter-tl.h5
    0.0009525 d4)
set_tests_properties(sample_taylor_bar_4340_steel_quarter_tl_summary PROPERTIES
  DEPENDS sample_taylor_bar_4340_steel_quarter_tl_ci LABELS "sample"
  PASS_REGULAR_EXPRESSION "final length +22[.][0-9]+ mm = 0[.]8[89][0-9] L0[^\n]*PASS\n  impact-face diameter +(9[.][5-9]|10[.][0-2])[0-9]* mm")
shard_add_sample_test(taylor_bar_al6061_quarter_tl_ci taylor-bar/taylor-bar-al6061-quarter-tl-ci.toml)
add_test(NAME sample_taylor_bar_al6061_quarter_tl_summary
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/taylor-bar/measure.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/taylor_bar_al6061_quarter_tl_ci/taylor-bar-al6061-quarter-tl.h5
    0.0007875 d5)
set_tests_properties(sample_taylor_bar_al6061_quarter_tl_summary PROPERTIES
  DEPENDS sample_taylor_bar_al6061_quarter_tl_ci LABELS "sample"
  PASS_REGULAR_EXPRESSION "final length +28[.][0-9]+ mm = 0[.]8[89][0-9] L0[^\n]*PASS\n  impact-face diameter +8[.][2-6][0-9]* mm")
# D1 in hexahedral finite elements, quarter model (taylor-bar-quarter-fe.toml at 0.4 mm; about 20 s
# on one thread); tests/verification/test_taylor_bar_fe checks its figures.
shard_add_sample_test(taylor_bar_quarter_fe_ci taylor-bar/taylor-bar-quarter-fe-ci.toml)
add_test(NAME sample_taylor_bar_quarter_fe_summary
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/taylor-bar/measure.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/taylor_bar_quarter_fe_ci/taylor-bar-quarter-fe.h5 --fe-part bar)
set_tests_properties(sample_taylor_bar_quarter_fe_summary PROPERTIES
  DEPENDS sample_taylor_bar_quarter_fe_ci LABELS "sample"
  PASS_REGULAR_EXPRESSION "final length +2[01][.][0-9]+ mm.*mushroom radius +6[.][0-9]+ mm")

# oscillating-plate (docs/validation.md, case C2): the CI case (1.6 periods); tests/verification/
# test_oscillating_plate checks the period.
shard_add_sample_test(oscillating_plate oscillating-plate/oscillating-plate-ci.toml)

# Colliding rubber rings (docs/validation.md, case C3). The 1 mm cases take from about 20 s (standard) to several
# minutes (CNSPH) on 2 cores; the sample test runs the artificial-stress case at 2 mm
# (rings-ci.toml). tests/verification/test_rubber_rings checks the numbers of all three.
shard_add_sample_test(rings_ci rings/rings-ci.toml)
shard_add_sample_test(rings_contact_ci rings/rings-contact-ci.toml)
shard_add_sample_test(rings_total_lagrangian_ci rings/rings-total-lagrangian-ci.toml)
shard_add_sample_test(rings_stress_point_ci rings/rings-stress-point-ci.toml)
# The rings of a brittle material (pair damage): they crack and come apart (about 15 s to the end
# by [run].stop_when at 2.97 ms).
shard_add_sample_test(rings_fracture rings/rings-fracture.toml)

# Plate impact 2D (docs/validation.md, case E1): two steel blocks meeting through the contact; 2000 particles, the
# sample's own resolution (about 3 s). tests/verification/test_contact_plate_impact checks it.
shard_add_sample_test(plate_impact_2d plate-impact-2d/plate-impact-2d.toml)

# Elastic bar onto a rigid polyline wall (docs/validation.md, case E2): the CI case (1 mm) through the command line,
# then the measure script on its result. tests/verification/test_bar_on_wall checks the numbers at
# 1 mm and 0.5 mm.
shard_add_sample_test(bar_on_wall_ci bar-on-wall/bar-on-wall-ci.toml)
set_tests_properties(sample_bar_on_wall_ci PROPERTIES FIXTURES_SETUP bar_on_wall_result)
add_test(NAME sample_bar_on_wall_summary
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/bar-on-wall/measure.sh $<TARGET_FILE:shard>
    ${CMAKE_CURRENT_BINARY_DIR}/bar_on_wall_ci/bar-on-wall-ci.h5 0.001)
set_tests_properties(sample_bar_on_wall_summary PROPERTIES FIXTURES_REQUIRED bar_on_wall_result
  LABELS "sample" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "rebound velocity +[0-9.]+ m/s.*contact ended +between [0-9.]+ and [0-9.]+ us")

# Hertz impact: an elastic sphere on concentric shells dropped on a rigid wall (about 30 s);
# tests/verification/test_hertz_impact checks its contact time and peak force against Hertz.
shard_add_sample_test(hertz_sphere hertz-sphere/hertz-sphere.toml)

# Spall 1D (docs/validation.md, case F1): the sample through the command line, then `shard fragments` on its result.
# tests/verification/test_spall checks the spall plane and the strength threshold.
shard_add_sample_test(spall_1d spall-1d/spall-1d.toml)
# Grady-Kipp spall of a basalt target (3D, uniaxial strain), then `shard fragments` on its result
# (the flyer, the target's front part and the scab, beside the failed particles);
# tests/verification/test_brittle_spall checks the spall plane and that nothing breaks below the
# weakest flaw.
shard_add_sample_test(brittle_spall brittle-spall/brittle-spall.toml)
shard_add_sample_fragments_test(brittle_spall brittle_spall brittle-spall.h5
  "relative difference -?[0-9.]+e-1[3-7].*Mott fit .* over 3 fragments" --min-particles 10)
shard_add_sample_fragments_test(spall_1d spall_1d spall-1d.h5
  "[3-9] fragments, mass .*relative difference -?[0-9.]+e-1[3-7].*Mott fit")

# Expanding-ring fragmentation (docs/validation.md, case F3): the sample (1558 particles, about 25 s on one thread
# to its end by [run].stop_when at 47 us),
# then `shard fragments`; tests/verification/test_expanding_ring checks it at two spacings.
shard_add_sample_test(expanding_ring expanding-ring/expanding-ring.toml)
shard_add_sample_fragments_test(expanding_ring expanding_ring expanding-ring.h5
  "[1-9][0-9] fragments, mass .*Mott fit N.*over [1-9][0-9]* fragments" --min-particles 3)

# Copper onto PMMA (docs/validation.md, case F2): the sample end to end; tests/verification/test_copper_pmma checks
# the interface pressure against impedance matching and the separation.
shard_add_sample_test(copper_pmma copper-pmma/copper-pmma.toml)

# Exploding cylinder (docs/validation.md, case F5): the sample (7238 particles, about 8 s on one thread), then
# `shard fragments --body wall` on the wall; test_gurney_cylinder and test_exploding_cylinder check it.
shard_add_sample_test(exploding_cylinder exploding-cylinder/exploding-cylinder.toml)
shard_add_sample_fragments_test(exploding_cylinder exploding_cylinder exploding-cylinder.h5
  "[1-9][0-9] of them of body 1 'wall', mass .*of body 1 'wall':.*Mott fit N.*over [1-9][0-9]* fragments"
  --body wall --min-particles 3)

# Hypervelocity impact (docs/validation.md, case F4): the CI case (7824 particles, about 10 s on one thread), then
# `shard fragments` on its result (the sphere breaks into hundreds of fragments); tests/verification/
# test_hypervelocity measures the hole and the debris cloud against time.
shard_add_sample_test(hypervelocity_ci hypervelocity/hypervelocity-ci.toml)
shard_add_sample_fragments_test(hypervelocity hypervelocity_ci hypervelocity-ci.h5
  "[1-9][0-9][0-9]+ fragments, mass .*relative difference (0|-?[0-9.]+e-1[1-9]).*Mott fit")

shard_limit_test_threads()

# Water jet on an FE plate (docs/validation.md, cases G1 and G2): the rigid plate (about 20 s) and
# the clamped aluminium plate (about 60 s) through the SPH-FE contact; tests/verification/
# test_water_jet_plate checks their figures (Wilbeck's pressures, the momentum balance).
shard_add_sample_test(water_jet_rigid_plate water-jet-plate/rigid-plate.toml)
shard_add_sample_test(water_jet_aluminium_plate water-jet-plate/aluminium-plate.toml)
# An FE projectile perforating an SPH plate with pair damage (about 10 s), then `shard fragments`
# on its result: perforated, the plate and the plug at least (4 fragments measured, README.md).
shard_add_sample_test(fe_projectile fe-projectile/fe-projectile.toml)
shard_add_sample_fragments_test(fe_projectile fe_projectile fe-projectile.h5 "[2-9] fragments, mass")
