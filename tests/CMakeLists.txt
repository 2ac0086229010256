find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (matrix comparator, temporary directories); the fuzzers' contracts
# (fuzz/contract.hpp) are linked into every test executable, replayed by tests/fuzz.
add_library(standoff_test_support INTERFACE)
target_include_directories(standoff_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(standoff_test_support INTERFACE standoff GTest::gtest GTest::gmock GTest::gtest_main
                      fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus SQLite::SQLite3)

option(STANDOFF_BUILD_UNIT_TESTS "Build the GoogleTest executables (OFF: only the integration tests)"
       ON)

# Every test target is compiled with the same flags, so one precompiled header of the heavy
# third-party headers (GoogleTest, Eigen, nlohmann_json, toml++) serves them all. On by default
# with Clang (the sanitizer pass of scripts/test.sh, where the tests are built). Off by default
# with GCC: GCC 12 at -O3 then reports a false -Warray-bounds in std::string concatenation.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(STANDOFF_TEST_PCH_DEFAULT ON)
else()
  set(STANDOFF_TEST_PCH_DEFAULT OFF)
endif()
option(STANDOFF_TEST_PCH "Precompile GoogleTest, Eigen, nlohmann_json and toml++ for the tests"
       ${STANDOFF_TEST_PCH_DEFAULT})
set(STANDOFF_TEST_DEFINITIONS
    STANDOFF_SOURCE_DIR="${PROJECT_SOURCE_DIR}" STANDOFF_BINARY_DIR="${PROJECT_BINARY_DIR}"
    STANDOFF_CLI="$<TARGET_FILE:standoff_cli>")
if(STANDOFF_BUILD_UNIT_TESTS AND STANDOFF_TEST_PCH)
  add_library(standoff_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/pch.cpp)
  target_link_libraries(standoff_test_pch PRIVATE standoff_test_support standoff_warnings)
  target_compile_definitions(standoff_test_pch PRIVATE ${STANDOFF_TEST_DEFINITIONS})
  target_precompile_headers(standoff_test_pch PRIVATE
    <gtest/gtest.h> <gmock/gmock.h> <Eigen/Core> <Eigen/Dense> <nlohmann/json.hpp>
    <toml++/toml.h> <fmt/format.h> <algorithm> <cmath> <filesystem> <fstream> <functional>
    <limits> <numbers> <random> <sstream> <string> <vector>)
endif()

# One executable per module: tests/<module>/*_test.cpp -> test_<module>. The glob picks up new
# test files and new module folders by itself.
file(GLOB_RECURSE STANDOFF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(NOT STANDOFF_BUILD_UNIT_TESTS)
  set(STANDOFF_TEST_SOURCES)
endif()
set(STANDOFF_TEST_MODULES)
foreach(source IN LISTS STANDOFF_TEST_SOURCES)
  file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "/.*$" "" module ${relative})
  list(APPEND STANDOFF_TEST_MODULES ${module})
  list(APPEND STANDOFF_TEST_SOURCES_${module} ${source})
endforeach()
list(REMOVE_DUPLICATES STANDOFF_TEST_MODULES)
foreach(module IN LISTS STANDOFF_TEST_MODULES)
  set(target test_${module})
  add_executable(${target} ${STANDOFF_TEST_SOURCES_${module}})
  target_link_libraries(${target} PRIVATE standoff_test_support standoff_fuzz_contracts
                        standoff_warnings)
  target_compile_definitions(${target} PRIVATE ${STANDOFF_TEST_DEFINITIONS})
  if(STANDOFF_TEST_PCH)
    target_precompile_headers(${target} REUSE_FROM standoff_test_pch)
  endif()
  add_dependencies(${target} standoff_cli)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endforeach()
# The sweep's MPI equality test runs `mpirun -np 2` when the CLI is built with MPI (also in the
# sanitizer build, where the unit tests run; leak reports of OpenMPI's start-up are off there).
if(STANDOFF_MPI AND TARGET test_cli)
  target_compile_definitions(test_cli PRIVATE STANDOFF_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# find_package(standoff) from an install tree: install into a scratch prefix, build and run
# the consumer project in tests/consumer against it.
if(NOT STANDOFF_SANITIZE)
  add_test(NAME consumer_find_package
           COMMAND ${CMAKE_COMMAND}
             -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
             -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
             -DPYTHON_PACKAGE=${STANDOFF_BUILD_PYTHON}
             -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
  set_tests_properties(consumer_find_package PROPERTIES LABELS integration TIMEOUT 600)
endif()

# pip install . and pip install -e . into venvs with system site packages, reusing this build.
if(STANDOFF_BUILD_PYTHON AND NOT STANDOFF_SANITIZE)
  add_test(NAME pip_install
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/pip_install.sh ${PROJECT_SOURCE_DIR}
                   ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pip_work)
  set_tests_properties(pip_install PROPERTIES LABELS integration TIMEOUT 600)
endif()

# The one build folder of scripts/build-config.sh: reproduce.sh then test.sh in one clone (a
# folder made with another generator is configured again without a clash). Configure only.
if(NOT STANDOFF_SANITIZE)
  add_test(NAME build_folder_convention
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/build_folder.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/build_folder_work)
  set_tests_properties(build_folder_convention PROPERTIES LABELS integration TIMEOUT 300)
endif()

# The one-way module order of docs/design.md, checked on the sources.
add_test(NAME architecture_layers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture_layers PROPERTIES LABELS unit)
