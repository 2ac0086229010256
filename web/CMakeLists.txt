# The explorer's WebAssembly module: the part of the standoff library the page needs (scenario
# reading, policies, simulation, information) and web/src/bindings.cpp, compiled by emscripten
# with embind. A configure of its own, separate from the native build:
#   emcmake cmake -S web -B build-web && cmake --build build-web
# (scripts/build-web.sh does this and assembles the page). Header-only dependencies come from
# the system's include folder (Eigen, toml++, nlohmann_json, and fmt in header-only mode); no
# SQLite, MPI or Python.
cmake_minimum_required(VERSION 3.25)
project(standoff_web LANGUAGES CXX)

if(NOT CMAKE_SYSTEM_NAME STREQUAL "Emscripten")
  message(FATAL_ERROR "web/ is built with emscripten: emcmake cmake -S web -B build-web")
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(STANDOFF_SYSTEM_INCLUDE_DIR "/usr/include" CACHE PATH
    "Where the header-only dependencies (Eigen3, toml++, nlohmann, fmt) are installed")

get_filename_component(STANDOFF_ROOT ${PROJECT_SOURCE_DIR}/.. ABSOLUTE)
# The modules below simulation in docs/design.md's order, and the scenario-file reader.
file(GLOB STANDOFF_WEB_LIBRARY_SOURCES CONFIGURE_DEPENDS
     ${STANDOFF_ROOT}/src/error.cpp ${STANDOFF_ROOT}/src/kinematics.cpp
     ${STANDOFF_ROOT}/src/flight_cost.cpp
     ${STANDOFF_ROOT}/src/sensing/*.cpp ${STANDOFF_ROOT}/src/sensing/channels/*.cpp
     ${STANDOFF_ROOT}/src/information/*.cpp
     ${STANDOFF_ROOT}/src/guidance/*.cpp ${STANDOFF_ROOT}/src/policies/*.cpp
     ${STANDOFF_ROOT}/src/scenario.cpp ${STANDOFF_ROOT}/src/simulation.cpp
     ${STANDOFF_ROOT}/src/io/scenario_file.cpp
     ${STANDOFF_ROOT}/src/terrain/elevation_grid.cpp)
file(READ ${STANDOFF_ROOT}/CMakeLists.txt STANDOFF_TOP_LEVEL)
string(REGEX MATCH "project\\(standoff VERSION ([0-9.]+)" _ "${STANDOFF_TOP_LEVEL}")
set(PROJECT_VERSION ${CMAKE_MATCH_1})
configure_file(${STANDOFF_ROOT}/cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/standoff/version.hpp @ONLY)

# geodesy_unavailable.cpp: the site's frame (GeographicLib) and the elevation loader (GDAL) are
# not compiled to WebAssembly; a [site] or [terrain] gets NotYetError there.
add_executable(standoff_wasm ${STANDOFF_WEB_LIBRARY_SOURCES} src/bindings.cpp
               src/geodesy_unavailable.cpp)
set_target_properties(standoff_wasm PROPERTIES OUTPUT_NAME standoff SUFFIX ".js")
target_include_directories(standoff_wasm PRIVATE ${STANDOFF_ROOT}/include ${PROJECT_BINARY_DIR}/include)
# After the project's own headers, so that emscripten's sysroot is not shadowed by /usr/include's
# C library headers: only the four dependency folders are added.
target_include_directories(standoff_wasm SYSTEM PRIVATE ${STANDOFF_SYSTEM_INCLUDE_DIR}/eigen3
                           ${PROJECT_BINARY_DIR}/deps)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/deps)
foreach(dependency toml++ nlohmann fmt)
  file(CREATE_LINK ${STANDOFF_SYSTEM_INCLUDE_DIR}/${dependency} ${PROJECT_BINARY_DIR}/deps/${dependency}
       SYMBOLIC)
endforeach()
target_compile_definitions(standoff_wasm PRIVATE FMT_HEADER_ONLY=1 EIGEN_MPL2_ONLY)
target_compile_options(standoff_wasm PRIVATE -fexceptions -Wall -Wextra -Wno-unused-parameter)
# -fexceptions: the library reports bad input by throwing InputError. SINGLE_FILE: the .wasm is
# embedded in standoff.js (loading it by path fails under node 20; one file also serves the
# page from anywhere). MODULARIZE: the page calls createStandoff() and awaits the module.
target_link_options(standoff_wasm PRIVATE -fexceptions --bind -sSINGLE_FILE=1 -sMODULARIZE=1
                    -sEXPORT_NAME=createStandoff -sALLOW_MEMORY_GROWTH=1 -sENVIRONMENT=web,node
                    -sFILESYSTEM=0)
