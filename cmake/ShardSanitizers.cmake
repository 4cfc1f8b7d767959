# Sanitizers and fuzzing (docs/testing.md). Both apply to every target of the build, so that the
# libraries the tests and harnesses call are instrumented too; the normal build sets neither.
#
#   SHARD_SANITIZE=ON  AddressSanitizer + UndefinedBehaviorSanitizer (GCC or Clang); any UB report
#                      aborts the program, so that a test that triggers one fails.
#   SHARD_FUZZ=ON      Clang only: coverage instrumentation for libFuzzer on every target
#                      (-fsanitize=fuzzer-no-link), the sanitizers above, and the harnesses of
#                      tests/fuzz.
#   SHARD_FUZZ_SANITIZERS  the sanitizers of a SHARD_FUZZ build (default address,undefined).
#                      "undefined" alone is the build for long campaigns of the HDF5 harnesses:
#                      HDF5 callocs and clears its metadata cache on every open, and under
#                      AddressSanitizer's allocator that (its memset, the page faults of fresh
#                      memory, the allocator itself) is most of an input's time. Measured on the
#                      result harness: 70 inputs a second with ASan, 250 to 300 without. The inputs
#                      such a campaign ends with are replayed under ASan.
option(SHARD_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHARD_FUZZ "Build the libFuzzer harnesses of tests/fuzz (Clang only; implies SHARD_SANITIZE)"
  OFF)
set(SHARD_FUZZ_SANITIZERS "address,undefined" CACHE STRING
  "The -fsanitize= list of a SHARD_FUZZ build: address,undefined, or undefined for long campaigns")
add_feature_info(Sanitizers SHARD_SANITIZE "ASan + UBSan on every target")
add_feature_info(Fuzzing SHARD_FUZZ "libFuzzer harnesses in tests/fuzz")

if(SHARD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHARD_FUZZ needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: "
      "configure with -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14 "
      "(or the preset `sanitize`)")
  endif()
  set(SHARD_SANITIZE ON CACHE BOOL "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(SHARD_SANITIZE)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    message(FATAL_ERROR "SHARD_SANITIZE needs GCC or Clang")
  endif()
  # -O1 keeps the instrumented tests fast enough and the stacks exact; the frame pointer gives
  # ASan's reports whole stacks.
  set(sanitizers address,undefined)
  if(SHARD_FUZZ)
    set(sanitizers ${SHARD_FUZZ_SANITIZERS})
  endif()
  add_compile_options(-O1 -g -fno-omit-frame-pointer -fsanitize=${sanitizers}
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=${sanitizers})
endif()
