find_package(GTest REQUIRED)
include(GoogleTest)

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
      target_compile_definitions(clod_${room}_tests PRIVATE
                                 CLOD_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
      gtest_discover_tests(clod_${room}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
    endif()
  endif()
endforeach()

# Validation tests: each tests/validation/test_*.py runs the real `clod` on scenario files and checks
# the results against closed-form physics. Files named *_slow.py get the label "slow" and run with
# `make test-slow` only. The system Python is used because python3-vtk9 installs there.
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
    set_tests_properties(validation.${name} PROPERTIES LABELS "validation;slow" TIMEOUT 3600)
  else()
    set_tests_properties(validation.${name} PROPERTIES LABELS validation TIMEOUT 900)
  endif()
endforeach()

