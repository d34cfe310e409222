find_package(GTest REQUIRED)
include(GoogleTest)

# Under the sanitizers (CLOD_SANITIZE, make sanitize) every executable makes a report fatal and
# checks leaks (tests/sanitize/sanitizer_options.cpp), and the time limits, ctest's and the Python
# tests' own (CLOD_TIMEOUT_SCALE), are scaled: the instrumented code runs several times slower.
set(CLOD_TEST_TIMEOUT_SCALE 1)
if(CLOD_SANITIZE)
  set(CLOD_TEST_TIMEOUT_SCALE 6)
endif()
math(EXPR CLOD_UNIT_TIMEOUT "1500 * ${CLOD_TEST_TIMEOUT_SCALE}")
math(EXPR CLOD_VALIDATION_TIMEOUT "900 * ${CLOD_TEST_TIMEOUT_SCALE}")
math(EXPR CLOD_SLOW_TIMEOUT "3600 * ${CLOD_TEST_TIMEOUT_SCALE}")

# Unit tests: tests/unit/<room>/ mirrors src/<room>/ and builds one executable per room,
# clod_<room>_tests, linked against that room's library (so a room's tests build on their own).
file(GLOB CLOD_TEST_ROOMS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/unit/*)
foreach(dir ${CLOD_TEST_ROOMS})
  if(IS_DIRECTORY ${dir})
    get_filename_component(room ${dir} NAME)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${dir}/*.cpp)
    if(sources)
      add_executable(clod_${room}_tests ${sources})
      target_link_libraries(clod_${room}_tests PRIVATE clod_${room} GTest::gtest GTest::gtest_main
                                                       GTest::gmock)
      if(TARGET clod_sanitizer_options)
        target_link_libraries(clod_${room}_tests PRIVATE clod_sanitizer_options)
      endif()
      target_compile_definitions(clod_${room}_tests PRIVATE
                                 CLOD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
      gtest_discover_tests(clod_${room}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit
                           TIMEOUT ${CLOD_UNIT_TIMEOUT})
    endif()
  endif()
endforeach()

# Fuzz regressions: the inputs the fuzzers (fuzz/, make fuzz) found problems with, fed to the same
# entry points (fuzz/targets.cpp) with the normal compiler; no libFuzzer needed.
add_executable(clod_fuzz_regressions fuzz_regressions/test_fuzz_regressions.cpp
                                     ${CMAKE_SOURCE_DIR}/fuzz/targets.cpp)
target_include_directories(clod_fuzz_regressions PRIVATE ${CMAKE_SOURCE_DIR}/fuzz)
target_link_libraries(clod_fuzz_regressions PRIVATE clod_io clod_geometry clod_opener clod_stats
                                                    GTest::gtest GTest::gtest_main)
if(TARGET clod_sanitizer_options)
  target_link_libraries(clod_fuzz_regressions PRIVATE clod_sanitizer_options)
endif()
target_compile_definitions(clod_fuzz_regressions PRIVATE
                           CLOD_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz_regressions")
gtest_discover_tests(clod_fuzz_regressions DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit;fuzz"
                     TIMEOUT ${CLOD_UNIT_TIMEOUT})

# Validation tests: each tests/validation/test_*.py runs the real `clod` on scenario files and checks
# the results against closed-form physics. Files named *_slow.py get the label "slow" and run with
# `make test-slow` only. The system Python is used because python3-paraview installs its vtk there.
find_program(CLOD_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT CLOD_PYTHON)
  find_program(CLOD_PYTHON NAMES python3 REQUIRED)
endif()
file(GLOB CLOD_VALIDATION_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/test_*.py)
foreach(script ${CLOD_VALIDATION_TESTS})
  get_filename_component(name ${script} NAME_WE)
  set(workdir ${CMAKE_CURRENT_BINARY_DIR}/validation/${name})
  add_test(NAME validation.${name}
           COMMAND ${CLOD_PYTHON} ${script} --clod $<TARGET_FILE:clod> --work ${workdir}
                   --source ${CMAKE_SOURCE_DIR})
  if(name MATCHES "_slow$")
    set_tests_properties(validation.${name} PROPERTIES LABELS "validation;slow"
                         TIMEOUT ${CLOD_SLOW_TIMEOUT})
  else()
    set_tests_properties(validation.${name} PROPERTIES LABELS validation
                         TIMEOUT ${CLOD_VALIDATION_TIMEOUT})
  endif()
  if(CLOD_SANITIZE)
    set_tests_properties(validation.${name} PROPERTIES
                         ENVIRONMENT "CLOD_TIMEOUT_SCALE=${CLOD_TEST_TIMEOUT_SCALE}")
  endif()
endforeach()


# The cross-checks with LIGGGHTS 3.8 (docs/crosscheck.md). The short ones, validation/test_xcheck_*.py,
# stay in the default suite with the extra label crosscheck-short; the long ones, crosscheck/*.py,
# have the label crosscheck and run with `make crosscheck` only (excluded from `make test`).
foreach(script ${CLOD_VALIDATION_TESTS})
  get_filename_component(name ${script} NAME_WE)
  if(name MATCHES "^test_xcheck_")
    set_tests_properties(validation.${name} PROPERTIES LABELS "validation;crosscheck-short")
  endif()
endforeach()
file(GLOB CLOD_CROSSCHECK_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/crosscheck/xcheck_*.py)
foreach(script ${CLOD_CROSSCHECK_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME crosscheck.${name}
           COMMAND ${CLOD_PYTHON} ${script} --clod $<TARGET_FILE:clod>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/crosscheck/${name} --source ${CMAKE_SOURCE_DIR})
  set_tests_properties(crosscheck.${name} PROPERTIES LABELS crosscheck TIMEOUT 1800)
endforeach()
# The clump bed and the disk through it pour 3 beds in both codes (about 15 minutes of one core).
set_tests_properties(crosscheck.xcheck_clump_bed PROPERTIES TIMEOUT 3600)
