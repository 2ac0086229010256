#include "python_runner.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "standoff/error.hpp"

extern char** environ;

namespace standoff::cli {

std::filesystem::path python_package_root() {
  for (const char* candidate : {STANDOFF_PYTHON_BUILD_DIR, STANDOFF_PYTHON_INSTALL_DIR}) {
    const std::filesystem::path root(candidate);
    std::error_code error;
    if (std::filesystem::exists(root / "standoff" / "__init__.py", error)) return root;
  }
  return {};
}

int run_python_module(const std::string& module, const std::vector<std::string>& arguments) {
  const char* interpreter_env = std::getenv("STANDOFF_PYTHON");
  const std::string interpreter = interpreter_env ? interpreter_env : "/usr/bin/python3";
  const std::filesystem::path root = python_package_root();
  if (root.empty()) {
    throw Error("cannot find the standoff Python package (looked in " +
                std::string(STANDOFF_PYTHON_BUILD_DIR) + " and " + STANDOFF_PYTHON_INSTALL_DIR +
                "); rebuild, or pass --no-render");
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
    throw Error("cannot start " + interpreter + ": " + std::strerror(spawn_error) +
                " (set STANDOFF_PYTHON, or pass --no-render)");
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error("waiting for " + interpreter + " failed");
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace standoff::cli
