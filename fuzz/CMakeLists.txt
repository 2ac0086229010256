# Fuzz harnesses. Each harness NAME is one line below, standoff_add_fuzzer(NAME), and four files:
#   fuzz/NAME_contract.cpp  defines std::string standoff::fuzz::check_NAME_input(std::string_view):
#                           "" when the input keeps the contract, else what broke (contract.hpp);
#   fuzz/NAME.dict          the libFuzzer dictionary;
#   fuzz/regression/NAME/   inputs the fuzzer found (replayed by tests/fuzz in every build);
#   a seed function in fuzz/seeds.py (the seed corpus, from examples/ and the test fixtures).
# Every build compiles the contracts (the regression test replays them with any compiler);
# -DSTANDOFF_FUZZ=ON (Clang, libFuzzer) also builds the executables fuzz_NAME, and scripts/fuzz.sh
# runs each of them for a bounded time.
add_library(standoff_fuzz_contracts STATIC EXCLUDE_FROM_ALL contract_support.cpp)
target_include_directories(standoff_fuzz_contracts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(standoff_fuzz_contracts PUBLIC standoff PRIVATE standoff_warnings)
if(STANDOFF_FUZZ)
  # Coverage feedback from the parsers, including toml++ and nlohmann_json, which are compiled
  # into these translation units.
  target_compile_options(standoff_fuzz_contracts PRIVATE -fsanitize=fuzzer-no-link)
endif()
set(STANDOFF_FUZZ_HARNESSES "" CACHE INTERNAL "")

function(standoff_add_fuzzer name)
  target_sources(standoff_fuzz_contracts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${name}_contract.cpp)
  set(STANDOFF_FUZZ_HARNESSES ${STANDOFF_FUZZ_HARNESSES} ${name} CACHE INTERNAL "")
  if(STANDOFF_FUZZ)
    add_executable(fuzz_${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_main.cpp)
    target_compile_definitions(fuzz_${name} PRIVATE STANDOFF_FUZZ_CHECK=check_${name}_input
                               STANDOFF_FUZZ_NAME="fuzz_${name}")
    target_link_libraries(fuzz_${name} PRIVATE standoff_fuzz_contracts standoff_warnings)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    add_dependencies(standoff_fuzzers fuzz_${name})
  endif()
endfunction()
if(STANDOFF_FUZZ)
  add_custom_target(standoff_fuzzers)
endif()

standoff_add_fuzzer(scenario)
standoff_add_fuzzer(sweep)

# What tests/fuzz/regression_test.cpp replays and scripts/fuzz.sh runs: one X(NAME) per harness.
list(TRANSFORM STANDOFF_FUZZ_HARNESSES PREPEND "X(" OUTPUT_VARIABLE harness_lines)
list(TRANSFORM harness_lines APPEND ")")
list(JOIN harness_lines "\n" harness_lines)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/fuzz/harnesses.inc CONTENT "${harness_lines}\n")
list(JOIN STANDOFF_FUZZ_HARNESSES "\n" harness_names)
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/fuzz/harnesses.txt CONTENT "${harness_names}\n")
target_include_directories(standoff_fuzz_contracts PUBLIC ${PROJECT_BINARY_DIR}/fuzz)
