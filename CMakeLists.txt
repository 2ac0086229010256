cmake_minimum_required(VERSION 3.25)
project(standoff VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Cooperative target geolocalization under orbit coordination")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STANDOFF_BUILD_TESTS "Build the GoogleTest suite" ON)
option(STANDOFF_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(STANDOFF_BUILD_PYTHON "Build the pybind11 module" ON)
option(STANDOFF_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(STANDOFF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STANDOFF_FUZZ "Build the libFuzzer harnesses of fuzz/ (Clang only; implies STANDOFF_SANITIZE)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)  # results.sqlite of `standoff sweep` (Debian: libsqlite3-dev)
# Geodetic coordinates ([site], docs/scenario-files.md): GeographicLib's local tangent plane
# (Debian: libgeographiclib-dev, which ships a library and pkg-config file but no CMake package).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GeographicLib REQUIRED IMPORTED_TARGET geographiclib)
# Terrain ([terrain], docs/terrain.md): elevation rasters in any format and CRS GDAL reads
# (Debian: libgdal-dev, which ships GDAL's CMake package).
find_package(GDAL CONFIG REQUIRED)
# MPI is optional: with it the CLI's sweep distributes cases over the processes of mpirun/srun.
find_package(MPI COMPONENTS CXX QUIET)
# NLopt is optional: with it `standoff optimize` computes the optimum (src/optimal/optimizer.cpp);
# without it the command says "built without NLopt" (exit 3). Debian: libnlopt-dev, libnlopt-cxx-dev.
find_package(NLopt CONFIG QUIET)
option(STANDOFF_NLOPT "Build standoff optimize with NLopt (needs libnlopt-dev)" ${NLopt_FOUND})
option(STANDOFF_MPI "Build standoff sweep with MPI (needs an MPI implementation, e.g. OpenMPI)" ${MPI_CXX_FOUND})

add_library(standoff_warnings INTERFACE)
target_compile_options(standoff_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                       $<$<BOOL:${STANDOFF_WARNINGS_AS_ERRORS}>:-Werror>)
if(STANDOFF_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STANDOFF_FUZZ=ON needs Clang's libFuzzer: configure with CC=clang CXX=clang++ "
                      "(Debian: apt-get install clang libfuzzer-14-dev)")
endif()
if(STANDOFF_FUZZ)
  set(STANDOFF_SANITIZE ON)
endif()
if(STANDOFF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

# Unity build of the product (the library, the CLI, the Python module): each target's sources
# compiled in batches of a few files, so that the heavy headers (Eigen, fmt, nlohmann_json, CLI11,
# pybind11) are parsed once per batch instead of once per file. Measured: 652 -> ~440 CPU s for a
# first build (docs/testing.md, "Where the build time goes"); the results are the same bits (no
# floating-point flag changes). OFF rebuilds only the edited file, quicker while editing one.
# (The test programs are not batched yet: their files share helper names.)
option(STANDOFF_UNITY_BUILD "Compile the product's sources in batches (unity build)" ON)
function(standoff_unity_build target batch_size)
  if(STANDOFF_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${batch_size})
  endif()
endfunction()

# ---- library ---------------------------------------------------------------
file(GLOB_RECURSE STANDOFF_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
add_library(standoff ${STANDOFF_SOURCES})
add_library(standoff::standoff ALIAS standoff)
set_target_properties(standoff PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME standoff)
standoff_unity_build(standoff 6)
target_include_directories(standoff PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# nlohmann_json is public (artifact parameters are JSON); fmt is compiled, so an installed
# static standoff needs it at link time; toml++ is header-only and private.
if(STANDOFF_FUZZ)
  target_compile_options(standoff PRIVATE -fsanitize=fuzzer-no-link)  # coverage for libFuzzer
endif()
target_link_libraries(standoff PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json PRIVATE fmt::fmt
                      SQLite::SQLite3 Threads::Threads PkgConfig::GeographicLib GDAL::GDAL
                      $<BUILD_INTERFACE:tomlplusplus::tomlplusplus> $<BUILD_INTERFACE:standoff_warnings>)
if(STANDOFF_NLOPT)
  if(NOT NLopt_FOUND)
    message(FATAL_ERROR "STANDOFF_NLOPT=ON but NLopt was not found (install libnlopt-dev)")
  endif()
  # Only the optimiser's driver includes nlopt.h; the rest of the library does not know it.
  set_source_files_properties(${PROJECT_SOURCE_DIR}/src/optimal/optimizer.cpp PROPERTIES
                              COMPILE_DEFINITIONS STANDOFF_WITH_NLOPT=1)
  target_link_libraries(standoff PRIVATE NLopt::nlopt)
endif()
configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/standoff/version.hpp @ONLY)
# The paper's printed facts (Table 1, the Sec. IV numbers, the captions) have one copy in the
# project, python/standoff/paper_facts.json; the paper module compiles it in (paper::paper_facts()).
file(READ ${PROJECT_SOURCE_DIR}/python/standoff/paper_facts.json STANDOFF_PAPER_FACTS_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS python/standoff/paper_facts.json)
configure_file(cmake/paper_facts_json.inc.in ${PROJECT_BINARY_DIR}/generated/paper_facts_json.inc @ONLY)
target_include_directories(standoff PRIVATE ${PROJECT_BINARY_DIR}/generated)

# ---- command-line tool -----------------------------------------------------
file(GLOB STANDOFF_APP_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/apps/standoff/*.cpp)
# The MPI driver of `standoff sweep` is the only file that includes mpi.h (none of the library's).
list(FILTER STANDOFF_APP_SOURCES EXCLUDE REGEX "sweep_mpi\\.cpp$")
if(STANDOFF_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "STANDOFF_MPI=ON but no MPI was found (install libopenmpi-dev)")
  endif()
  list(APPEND STANDOFF_APP_SOURCES ${PROJECT_SOURCE_DIR}/apps/standoff/sweep_mpi.cpp)
endif()
add_executable(standoff_cli ${STANDOFF_APP_SOURCES})
set_target_properties(standoff_cli PROPERTIES OUTPUT_NAME standoff)
standoff_unity_build(standoff_cli 8)
target_link_libraries(standoff_cli PRIVATE standoff fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11
                      standoff_warnings)
# Where the installed Python package goes, relative to the install prefix. Debian's python3 looks
# in <prefix>/lib/python3/dist-packages for the prefix /usr; for another prefix, put that folder
# on PYTHONPATH (the installed CLI finds it by itself, relative to its own location).
include(GNUInstallDirs)
set(STANDOFF_INSTALL_PYTHONDIR "lib/python3/dist-packages" CACHE STRING
    "Install folder of the standoff Python package, relative to CMAKE_INSTALL_PREFIX")
# The CLI finds the Python figure package relative to its own executable (no absolute path is
# compiled in, so build and install trees can move): <exe dir>/python in the build tree,
# <exe dir>/../${STANDOFF_INSTALL_PYTHONDIR} in an install tree, <exe dir>/../.. inside a
# pip-installed package (<site-packages>/standoff/bin/standoff).
file(RELATIVE_PATH STANDOFF_PYTHON_FROM_BIN /${CMAKE_INSTALL_BINDIR} /${STANDOFF_INSTALL_PYTHONDIR})
target_compile_definitions(standoff_cli PRIVATE
  STANDOFF_PYTHON_FROM_BIN="${STANDOFF_PYTHON_FROM_BIN}")
if(STANDOFF_MPI)
  target_link_libraries(standoff_cli PRIVATE MPI::MPI_CXX)
  target_compile_definitions(standoff_cli PRIVATE STANDOFF_WITH_MPI=1)
endif()

# ---- Python ------------------------------------------------------------------
if(STANDOFF_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# ---- install -----------------------------------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS standoff EXPORT standoffTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS standoff_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/standoff DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/standoff/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/standoff)
install(EXPORT standoffTargets NAMESPACE standoff:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/standoff)
configure_package_config_file(cmake/standoffConfig.cmake.in
  ${PROJECT_BINARY_DIR}/standoffConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/standoff)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/standoffConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/standoffConfig.cmake ${PROJECT_BINARY_DIR}/standoffConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/standoff)

# ---- tests and benchmarks ----------------------------------------------------
if(STANDOFF_BUILD_TESTS OR STANDOFF_FUZZ)
  add_subdirectory(fuzz)
endif()
if(STANDOFF_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STANDOFF_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
