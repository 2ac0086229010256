# The one build-folder convention of standoff's scripts (sourced, not run).
#
# Every script that builds the product (reproduce.sh, build.sh, test.sh) configures the same
# folder, `build`, with the same options, so that one script reuses what another compiled:
#   Release, Ninja when the folder is new, warnings as errors, /usr/bin/python3, the GoogleTest
#   executables declared (built only when a script asks for them), ccache when installed.
# A folder configured earlier keeps its generator: CMake refuses to change the generator of an
# existing folder, so standoff_configure passes -G only to a new one (an old `build` made with
# Unix Makefiles keeps working, only slower).
#
#   standoff_configure DIR [-DOPTION=VALUE ...]   configure DIR with the convention above

standoff_launcher=()
if [[ ${STANDOFF_CCACHE:-1} != 0 ]] && command -v ccache >/dev/null; then
  standoff_launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

standoff_configure() {
  local dir=$1
  shift
  local generator=()
  if [[ ! -f "$dir/CMakeCache.txt" ]]; then
    if command -v ninja >/dev/null; then generator=(-G Ninja); fi
  fi
  cmake -S . -B "$dir" "${generator[@]}" "${standoff_launcher[@]}" -DCMAKE_BUILD_TYPE=Release \
    -DPython3_EXECUTABLE=/usr/bin/python3 -DSTANDOFF_WARNINGS_AS_ERRORS=ON "$@"
}
