// libFuzzer entry point of every harness: fuzz/CMakeLists.txt compiles it once per harness NAME
// with STANDOFF_FUZZ_CHECK = check_NAME_input (contract.hpp). A violation prints what broke and
// traps, so that libFuzzer keeps the input as a crash artifact.
// Build: CC=clang CXX=clang++ cmake -DSTANDOFF_FUZZ=ON; run: scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "contract.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string violation = standoff::fuzz::STANDOFF_FUZZ_CHECK(
      std::string_view(reinterpret_cast<const char*>(data), size));
  if (!violation.empty()) {
    std::fprintf(stderr, "%s: contract violated: %s\n", STANDOFF_FUZZ_NAME, violation.c_str());
    __builtin_trap();
  }
  return 0;
}
