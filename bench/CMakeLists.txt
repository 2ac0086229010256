find_package(benchmark REQUIRED)
# One benchmark program per file: bench/<name>_bench.cpp -> bench_<name>.
file(GLOB STANDOFF_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source IN LISTS STANDOFF_BENCH_SOURCES)
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_bench$" "" stem ${stem})
  add_executable(bench_${stem} ${source})
  target_link_libraries(bench_${stem} PRIVATE standoff benchmark::benchmark benchmark::benchmark_main
                        standoff_warnings)
  target_compile_definitions(bench_${stem} PRIVATE STANDOFF_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
