#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace standoff::cli {

// Runs `python3 -m <module> <arguments>` with the standoff Python package on PYTHONPATH
// (the build tree's, else the install tree's). The interpreter is $STANDOFF_PYTHON, else
// /usr/bin/python3. Returns the exit status; throws standoff::Error if it cannot start, whose
// message ends with how to run the command without Python (`without`, e.g. "pass --no-render").
int run_python_module(const std::string& module, const std::vector<std::string>& arguments,
                      const std::string& without);

// The folder holding the `standoff` Python package, or empty if none is found.
std::filesystem::path python_package_root();

}  // namespace standoff::cli
