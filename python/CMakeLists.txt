# The Python package `standoff`: pure-Python figure/report code from python/standoff/ plus the
# compiled module standoff._core. Both are assembled in ${PROJECT_BINARY_DIR}/python, so
#   PYTHONPATH=<build>/python /usr/bin/python3 -c "import standoff"
# works right after the build.
set(STANDOFF_PYTHON_OUT ${PROJECT_BINARY_DIR}/python/standoff)
# paper_facts.json (the paper's printed numbers) ships beside the modules that read it;
# subpackages (standoff/checks/) are copied with their folder.
file(GLOB_RECURSE STANDOFF_PY_FILES CONFIGURE_DEPENDS
     RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/standoff
     ${CMAKE_CURRENT_SOURCE_DIR}/standoff/*.py ${CMAKE_CURRENT_SOURCE_DIR}/standoff/*.json)
list(FILTER STANDOFF_PY_FILES EXCLUDE REGEX "(^|/)(__pycache__|bin)/")
# checks.py became the package checks/: a build tree from before must not keep the old module.
file(REMOVE ${STANDOFF_PYTHON_OUT}/checks.py)
set(copied)
foreach(name IN LISTS STANDOFF_PY_FILES)
  set(py ${CMAKE_CURRENT_SOURCE_DIR}/standoff/${name})
  add_custom_command(OUTPUT ${STANDOFF_PYTHON_OUT}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${py} ${STANDOFF_PYTHON_OUT}/${name}
                     DEPENDS ${py} COMMENT "Copying python/standoff/${name}")
  list(APPEND copied ${STANDOFF_PYTHON_OUT}/${name})
endforeach()
add_custom_target(standoff_python_files ALL DEPENDS ${copied})
add_dependencies(standoff_cli standoff_python_files)

file(GLOB STANDOFF_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
if(STANDOFF_BINDING_SOURCES)
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development NumPy)
  find_package(pybind11 CONFIG REQUIRED)
  # No link-time optimisation (pybind11_add_module's default in Release): the bindings only
  # convert arguments and call the library, and LTO's serial code generation at link time made
  # linking _core one of the slowest steps of the build (docs/testing.md).
  if(NOT DEFINED CMAKE_INTERPROCEDURAL_OPTIMIZATION)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
  endif()
  pybind11_add_module(_core ${STANDOFF_BINDING_SOURCES})
  target_link_libraries(_core PRIVATE standoff fmt::fmt standoff_warnings)
  standoff_unity_build(_core 5)
  set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${STANDOFF_PYTHON_OUT})
  add_dependencies(_core standoff_python_files)
endif()
install(DIRECTORY ${PROJECT_BINARY_DIR}/python/standoff DESTINATION ${STANDOFF_INSTALL_PYTHONDIR}
        PATTERN "__pycache__" EXCLUDE PATTERN "bin" EXCLUDE)
