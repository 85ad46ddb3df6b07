"""Builds the extension nullspace_studio._core with the project's CMake for `pip install .` (pyproject.toml).

The core and solver are built as static, position-independent libraries and linked into the one extension,
so the wheel needs nothing of ours beside it (only Debian's assimp, urdfdom, FCL and NLopt libraries). The
CMake build folder is build-python/ in the source tree (NSS_PIP_BUILD_DIR elsewhere), so a second install
rebuilds only what changed; it is not build/, the developers' own CMake build.
"""
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent


def project_version():
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(NullspaceStudio VERSION ([0-9.]+)", text)
    if not match:
        sys.exit(f"{ROOT / 'CMakeLists.txt'}: no 'project(NullspaceStudio VERSION ...)' to take the version from")
    return match.group(1)


class CMakeExtension(Extension):
    """An extension whose sources CMake knows: setuptools compiles nothing itself."""

    def __init__(self, name, target):
        super().__init__(name, sources=[])
        self.target = target


class CMakeBuild(build_ext):
    """Configures the project (no editor, tests or benchmarks), builds the extension's target, copies it out."""

    def build_extension(self, ext):
        cmake = shutil.which("cmake")
        if cmake is None:
            sys.exit("nullspace-studio: building the module needs CMake (Debian: apt-get install cmake)")
        build = Path(os.environ.get("NSS_PIP_BUILD_DIR", ROOT / "build-python" / "cmake")).resolve()
        configure = [cmake, "-S", str(ROOT), "-B", str(build), "-DCMAKE_BUILD_TYPE=Release",
                     "-DNSS_BUILD_EDITOR=OFF", "-DBUILD_TESTING=OFF", "-DNSS_BUILD_BENCHMARKS=OFF",
                     "-DBUILD_SHARED_LIBS=OFF", "-DCMAKE_POSITION_INDEPENDENT_CODE=ON",
                     "-DNSS_BUILD_PYTHON=ON", f"-DPython3_EXECUTABLE={sys.executable}"]
        if shutil.which("ninja") and not (build / "Makefile").exists():
            configure += ["-G", "Ninja"]
        subprocess.run(configure, check=True)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL") or str(os.cpu_count() or 1)
        subprocess.run([cmake, "--build", str(build), "--target", ext.target, "--parallel", jobs], check=True)
        built = sorted((build / "python" / "nullspace_studio").glob("_core*.so"))
        if len(built) != 1:
            sys.exit(f"nullspace-studio: expected one built _core module in {build / 'python'}, found {built}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built[0], target)


setup(
    version=project_version(),
    ext_modules=[CMakeExtension("nullspace_studio._core", target="nss_python")],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(Path("build-python") / "setuptools")},
             "egg_info": {"egg_base": "build-python"}},
    zip_safe=False,
)
