# scripts/validate (the validation report, README "Validation report") checked end to end: a quick
# run of a few fast cases into the build tree, the report's figures and verdicts checked, and a
# second run that must resume without rerunning anything (check_report.py). It needs a Python 3
# with numpy, matplotlib and h5py (Debian's python3-numpy, python3-matplotlib, python3-h5py).
set(shard_validation_python "")
find_program(shard_path_python3 python3)
foreach(candidate /usr/bin/python3 ${shard_path_python3})
  if(NOT shard_validation_python AND EXISTS ${candidate})
    execute_process(COMMAND ${candidate} -c "import numpy, matplotlib, h5py"
      RESULT_VARIABLE missing OUTPUT_QUIET ERROR_QUIET)
    if(missing EQUAL 0)
      set(shard_validation_python ${candidate})
    endif()
  endif()
endforeach()
add_feature_info(ValidationReportTest shard_validation_python
  "scripts/validate --quick test (needs Python 3 with numpy, matplotlib and h5py)")
if(shard_validation_python)
  add_test(NAME validation_quick_report
    COMMAND ${shard_validation_python} ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py
      --python ${shard_validation_python} --validate ${PROJECT_SOURCE_DIR}/scripts/validate
      --build-dir ${PROJECT_BINARY_DIR} --out ${CMAKE_CURRENT_BINARY_DIR}/quick-report
      --cases B1,B3,C1,D3)
  set_tests_properties(validation_quick_report PROPERTIES LABELS "validation" TIMEOUT 600
    PROCESSORS 2)
endif()
