// `standoff explore`: the browser explorer (web/), built if needed and served on 127.0.0.1.
// It runs the source tree's scripts/explore.sh, found through the build tree this executable
// lives in (CMakeCache.txt names the source folder); an installed standoff has no web build.
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "standoff/error.hpp"

namespace standoff::cli {
namespace {

// The source folder of the build tree holding this executable, or empty.
std::filesystem::path source_folder() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  std::ifstream cache(self.parent_path() / "CMakeCache.txt");
  const std::string key = "standoff_SOURCE_DIR:STATIC=";
  for (std::string line; std::getline(cache, line);) {
    if (line.rfind(key, 0) == 0) return line.substr(key.size());
  }
  return {};
}

}  // namespace

Runner add_explore_command(CLI::App& app) {
  auto port = std::make_shared<int>(0);
  auto no_build = std::make_shared<bool>(false);
  app.footer(
      "Serve the browser explorer on http://127.0.0.1:PORT/ (the URL is printed; Ctrl-C stops).\n"
      "The page runs the C++ library compiled to WebAssembly: move the policy, gamma_des, the\n"
      "standoff, the sensor noise, the target, the wind or the aircraft limits and it\n"
      "re-simulates at once (ground tracks with CRLB ellipses, range, gamma, eta_hat, rho_max,\n"
      "and eta_hat_final against sigma_hat for the current geometry). 'Download scenario' writes\n"
      "a TOML file that `standoff simulate` reproduces; a TOML file dropped on the page is read\n"
      "with the same checks and messages as `standoff simulate`.\n"
      "The first run builds the page with emscripten (a few minutes; bash scripts/setup.sh\n"
      "installs emscripten, node-acorn and npm); later runs rebuild only what changed.\n"
      "Runs the source tree's scripts/explore.sh, so it works from a build tree (not from an\n"
      "installed standoff).\n"
      "Examples:\n"
      "  standoff explore                 a free port, printed\n"
      "  standoff explore --port 8080");
  app.add_option("--port", *port, "port on 127.0.0.1 (0: a free one)")
      ->check(CLI::Range(0, 65535))
      ->type_name("PORT");
  app.add_flag("--no-build", *no_build, "serve the page as built, without rebuilding");
  return [port, no_build]() -> int {
    const std::filesystem::path source = source_folder();
    const std::filesystem::path script = source / "scripts" / "explore.sh";
    std::error_code error;
    if (source.empty() || !std::filesystem::exists(script, error)) {
      throw UnavailableError(
          "standoff explore runs from a build tree of the source (it builds the page with "
          "emscripten there); in a source checkout run: bash scripts/explore.sh");
    }
    std::vector<std::string> arguments = {"bash", script.string(), "--port", std::to_string(*port)};
    if (*no_build) arguments.push_back("--no-build");
    std::vector<char*> argv;
    for (std::string& argument : arguments) argv.push_back(argument.data());
    argv.push_back(nullptr);
    execvp("bash", argv.data());
    throw UnavailableError(
        fmt::format("cannot run bash {}: {}", script.string(), std::strerror(errno)));
  };
}

}  // namespace standoff::cli
