# Installs the already-built standoff into a scratch prefix, MOVES the prefix (the installed tree
# must be relocatable), then configures, builds and runs the tiny consumer project against the
# moved tree with find_package(standoff), and checks that the moved CLI and Python package work
# from where they are, never from the build tree.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(moved ${WORK_DIR}/moved-prefix)
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BINARY_DIR} --prefix ${prefix}
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed (${rc})")
endif()
file(RENAME ${prefix} ${moved})

# No installed text file may name the build tree or the original prefix.
file(GLOB_RECURSE installed_text ${moved}/*.cmake ${moved}/*.hpp ${moved}/*.py)
foreach(file IN LISTS installed_text)
  file(READ ${file} contents)
  foreach(forbidden IN ITEMS ${BINARY_DIR} ${prefix})
    string(FIND "${contents}" "${forbidden}" found)
    if(NOT found EQUAL -1)
      message(FATAL_ERROR "${file} names ${forbidden}: the install tree is not relocatable")
    endif()
  endforeach()
endforeach()

execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${WORK_DIR}/build
                        -DCMAKE_PREFIX_PATH=${moved} -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer configure failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK_DIR}/build RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer build failed (${rc})")
endif()
execute_process(COMMAND ${WORK_DIR}/build/consumer RESULT_VARIABLE rc OUTPUT_VARIABLE out)
message(STATUS "consumer printed: ${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer run failed (${rc})")
endif()
if(NOT out MATCHES "eta_d_star_ok")
  message(FATAL_ERROR "consumer did not print the expected check")
endif()

# The moved CLI runs, and renders with the moved Python package.
execute_process(COMMAND ${moved}/bin/standoff --version RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "moved standoff --version failed (${rc}): ${out}")
endif()
if(PYTHON_PACKAGE)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env STANDOFF_VERBOSE_PYTHON=1
                          ${moved}/bin/standoff reproduce --only table1 --out ${WORK_DIR}/render
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "moved standoff reproduce failed (${rc}): ${err}")
  endif()
  string(FIND "${err}" "rendering with the Python package in ${moved}/" found)
  if(found EQUAL -1)
    message(FATAL_ERROR "moved standoff did not render with its own Python package: ${err}")
  endif()
  if(NOT EXISTS ${WORK_DIR}/render/report.html)
    message(FATAL_ERROR "moved standoff reproduce wrote no report")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${moved}/lib/python3/dist-packages
                          /usr/bin/python3 -c "import standoff; print(standoff.__file__)"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "^${moved}/")
    message(FATAL_ERROR "the moved Python package did not import from the moved tree: ${out}")
  endif()
endif()
