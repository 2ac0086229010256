"""Build glue for `pip install .`: CMake builds the C++ parts, setuptools installs the package.

The extension ``standoff._core`` and the command-line tool are built by the project's CMake
(targets ``_core`` and ``standoff_cli``, no tests or benchmarks) and copied into the package:
``standoff/_core*.so`` and ``standoff/bin/standoff`` (run by the ``standoff`` console script).
Set ``STANDOFF_CMAKE_BUILD_DIR`` to reuse an existing CMake build folder (the test suite does, so
that the pip test does not compile everything a second time); otherwise a private folder under
``build-pip/`` is configured with Ninja when available.
"""
import os
import pathlib
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = pathlib.Path(__file__).resolve().parent


def project_version() -> str:
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(standoff VERSION ([0-9.]+)", text)
    if not match:
        raise RuntimeError("cannot find the project version in CMakeLists.txt")
    return match.group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext: Extension) -> None:
        build_dir = os.environ.get("STANDOFF_CMAKE_BUILD_DIR")
        if build_dir:
            build_dir = pathlib.Path(build_dir).resolve()
            if not (build_dir / "CMakeCache.txt").exists():
                raise RuntimeError(f"STANDOFF_CMAKE_BUILD_DIR={build_dir} is not a CMake build folder")
        else:
            build_dir = ROOT / "build-pip" / "cmake"
            if not (build_dir / "CMakeCache.txt").exists():
                generator = ["-G", "Ninja"] if shutil.which("ninja") else []
                subprocess.run(["cmake", "-S", str(ROOT), "-B", str(build_dir), *generator,
                                "-DCMAKE_BUILD_TYPE=Release",
                                f"-DPython3_EXECUTABLE={sys.executable}",
                                "-DSTANDOFF_BUILD_TESTS=OFF", "-DSTANDOFF_BUILD_BENCHMARKS=OFF"],
                               check=True)
        jobs = str(os.cpu_count() or 1)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_core", "standoff_cli",
                        "--parallel", jobs], check=True)
        built = sorted((build_dir / "python" / "standoff").glob("_core*.so"))
        if not built:
            raise RuntimeError(f"the CMake build in {build_dir} produced no standoff/_core*.so")
        destination = pathlib.Path(self.get_ext_fullpath(ext.name))
        destination.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(built[0], destination)
        # The command-line tool, inside the package: <site-packages>/standoff/bin/standoff. An
        # editable install (pip install -e .) imports the package from python/standoff, so the
        # module and the tool go there too.
        targets = [destination.parent]
        if getattr(self, "editable_mode", False) or self.inplace:
            source_package = ROOT / "python" / "standoff"
            shutil.copy2(built[0], source_package / destination.name)
            targets.append(source_package)
        for package in targets:
            tool = package / "bin" / "standoff"
            tool.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(build_dir / "standoff", tool)


setup(
    version=project_version(),
    packages=["standoff", "standoff.checks"],
    package_dir={"standoff": "python/standoff", "standoff.checks": "python/standoff/checks"},
    package_data={"standoff": ["*.json", "bin/standoff"]},
    ext_modules=[Extension("standoff._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build-pip"}},
    zip_safe=False,
)
