#include "python_runner.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "standoff/error.hpp"

extern char** environ;

namespace standoff::cli {

namespace {

// The folder of this executable (Linux: /proc/self/exe), or empty.
std::filesystem::path executable_directory() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  return error ? std::filesystem::path() : self.parent_path();
}

std::vector<std::filesystem::path> package_candidates() {
  const std::filesystem::path bin = executable_directory();
  if (bin.empty()) return {};
  return {bin / "python",                  // build tree: <build>/standoff, <build>/python
          bin / STANDOFF_PYTHON_FROM_BIN,  // install tree: <prefix>/bin, <prefix>/lib/python3/...
          bin / ".." / ".."};              // pip: <site-packages>/standoff/bin/standoff
}

}  // namespace

std::filesystem::path python_package_root() {
  for (const std::filesystem::path& root : package_candidates()) {
    std::error_code error;
    if (std::filesystem::exists(root / "standoff" / "__init__.py", error) &&
        std::filesystem::exists(root / "standoff" / "render.py", error)) {
      return std::filesystem::weakly_canonical(root, error);
    }
  }
  return {};
}

int run_python_module(const std::string& module, const std::vector<std::string>& arguments,
                      const std::string& without) {
  const char* interpreter_env = std::getenv("STANDOFF_PYTHON");
  const std::string interpreter = interpreter_env ? interpreter_env : "/usr/bin/python3";
  const std::filesystem::path root = python_package_root();
  if (root.empty()) {
    std::string looked;
    for (const auto& candidate : package_candidates()) {
      looked += (looked.empty() ? "" : ", ") + candidate.lexically_normal().string();
    }
    throw UnavailableError("cannot find the standoff Python package (looked in " + looked +
                           "); rebuild or reinstall, or " + without);
  }
  if (std::getenv("STANDOFF_VERBOSE_PYTHON") != nullptr) {
    std::fprintf(stderr, "standoff: rendering with the Python package in %s\n", root.c_str());
  }
  const char* old_path = std::getenv("PYTHONPATH");
  std::string python_path = root.string();
  if (old_path && *old_path) python_path += std::string(":") + old_path;
  ::setenv("PYTHONPATH", python_path.c_str(), 1);
  ::setenv("MPLBACKEND", "Agg", 0);

  std::vector<std::string> words = {interpreter, "-m", module};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (auto& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawn_error =
      ::posix_spawn(&pid, interpreter.c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawn_error != 0) {
    throw UnavailableError("cannot start " + interpreter + ": " + std::strerror(spawn_error) +
                           " (set STANDOFF_PYTHON, or " + without + ")");
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw IoError("waiting for " + interpreter + " failed");
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace standoff::cli
