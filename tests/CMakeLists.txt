find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test helpers (matrix comparator, temporary directories).
add_library(standoff_test_support INTERFACE)
target_include_directories(standoff_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(standoff_test_support INTERFACE standoff GTest::gtest GTest::gmock GTest::gtest_main
                      fmt::fmt nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus SQLite::SQLite3)

# One executable per test file: tests/<module>/<name>_test.cpp -> test_<module>_<name>.
file(GLOB_RECURSE STANDOFF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source IN LISTS STANDOFF_TEST_SOURCES)
  file(RELATIVE_PATH relative ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "_test\\.cpp$" "" stem ${relative})
  string(REPLACE "/" "_" stem ${stem})
  set(target test_${stem})
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE standoff_test_support standoff_warnings)
  target_compile_definitions(${target} PRIVATE
    STANDOFF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STANDOFF_BINARY_DIR="${PROJECT_BINARY_DIR}"
    STANDOFF_CLI="$<TARGET_FILE:standoff_cli>")
  add_dependencies(${target} standoff_cli)
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endforeach()
# The sweep's MPI equality test runs `mpirun -np 2` when the CLI is built with MPI (not in the
# sanitizer build: OpenMPI's uninstrumented run-time start-up is not what that build checks).
if(STANDOFF_MPI AND NOT STANDOFF_SANITIZE AND TARGET test_cli_sweep)
  target_compile_definitions(test_cli_sweep PRIVATE STANDOFF_MPIEXEC="${MPIEXEC_EXECUTABLE}")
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

# The one-way module order of docs/design.md, checked on the sources.
add_test(NAME architecture_layers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/check_layers.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture_layers PROPERTIES LABELS unit)
