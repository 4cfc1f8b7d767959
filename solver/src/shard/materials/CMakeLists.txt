# Sources of the materials module of Shard::solver.
target_sources(shard_solver PRIVATE
  material.cpp
  strength_update.cpp
  radial_return.cpp
  deviatoric_stress.cpp
  elastic_constants.cpp
  model_registry.cpp
  fracture_model_descriptor.cpp
  material_library.cpp
  programmed_burn.cpp
)

# The material models. shard_add_material_model(FAMILY name), FAMILY EOS, STRENGTH, FAILURE or
# DAMAGE: compiles <name>.cpp, which defines the model's descriptor `const EosDescriptor&
# <name>_model()` (StrengthDescriptor, FailureDescriptor, DamageDescriptor: model_descriptor.hpp,
# fracture_model_descriptor.hpp), and lists it in the registry (model_registry.hpp) in the order of
# these lines, the order of the reader's lists and messages. The generated list declares the
# function itself: a model that no other code uses by its class needs no header.
set(SHARD_MATERIAL_MODEL_DECLARATIONS "")
set(SHARD_EOS_MODELS "")
set(SHARD_STRENGTH_MODELS "")
set(SHARD_FAILURE_MODELS "")
set(SHARD_DAMAGE_MODELS "")
function(shard_add_material_model family name)
  if(family STREQUAL "EOS")
    set(descriptor EosDescriptor)
  elseif(family STREQUAL "STRENGTH")
    set(descriptor StrengthDescriptor)
  elseif(family STREQUAL "FAILURE")
    set(descriptor FailureDescriptor)
  elseif(family STREQUAL "DAMAGE")
    set(descriptor DamageDescriptor)
  else()
    message(FATAL_ERROR
      "shard_add_material_model: the family is EOS, STRENGTH, FAILURE or DAMAGE, not '${family}'")
  endif()
  set(list SHARD_${family}_MODELS)
  target_sources(shard_solver PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp)
  set(SHARD_MATERIAL_MODEL_DECLARATIONS
    "${SHARD_MATERIAL_MODEL_DECLARATIONS}const ${descriptor}& ${name}_model();\n" PARENT_SCOPE)
  set(${list} "${${list}}      &${name}_model(),\n" PARENT_SCOPE)
endfunction()

shard_add_material_model(EOS ideal_gas)
shard_add_material_model(EOS linear_eos)
shard_add_material_model(EOS polynomial_eos)
shard_add_material_model(EOS mie_gruneisen_eos)
shard_add_material_model(EOS tillotson_eos)
shard_add_material_model(EOS jwl_eos)
shard_add_material_model(STRENGTH hydrodynamic_strength)
shard_add_material_model(STRENGTH elastic_strength)
shard_add_material_model(STRENGTH von_mises_strength)
shard_add_material_model(STRENGTH johnson_cook_strength)
shard_add_material_model(STRENGTH steinberg_guinan_strength)
shard_add_material_model(FAILURE johnson_cook_failure)
shard_add_material_model(FAILURE grady_kipp_damage)
shard_add_material_model(DAMAGE pair_damage)

configure_file(model_list.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/model_list.cpp @ONLY)
target_sources(shard_solver PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/model_list.cpp)
