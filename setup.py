"""Builds the extension module mapfkc._mapfkc with the project's CMake for
`pip install .` (pyproject.toml says why setuptools). Only the module and the
libraries it links are built: no tests, no drawing module."""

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
    text = (ROOT / "CMakeLists.txt").read_text(encoding="utf-8")
    match = re.search(r"project\(mapfkc VERSION ([0-9.]+)", text)
    if not match:
        raise RuntimeError("CMakeLists.txt: no project(mapfkc VERSION …) line")
    return match.group(1)


class CMakeBuild(build_ext):
    """Configures and builds the target mapfkc_python, then copies the module
    where setuptools packs it."""

    def build_extension(self, ext):
        build_dir = ROOT / "build-pip" / "cmake"
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 2))
        configure = [
            "cmake", "-S", str(ROOT), "-B", str(build_dir),
            "-DCMAKE_BUILD_TYPE=Release",
            "-DMAPFKC_TESTS=OFF", "-DMAPFKC_RENDER=OFF", "-DMAPFKC_PYTHON=ON",
            "-DCMAKE_DISABLE_FIND_PACKAGE_OpenCV=ON",
            f"-DPython3_EXECUTABLE={sys.executable}",
        ]
        if shutil.which("ccache"):
            configure.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "-j", jobs,
                        "--target", "mapfkc_python"], check=True)
        built = next((build_dir / "python" / "mapfkc").glob("_mapfkc*.so"), None)
        if built is None:
            raise RuntimeError(f"the build wrote no _mapfkc module in {build_dir}")
        target = Path(self.get_ext_fullpath(ext.name))
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(built, target)
        # The interpreter the module is built for, which CMake writes beside
        # it: the package names it when the module cannot be loaded.
        shutil.copyfile(build_dir / "python" / "mapfkc" / "_built_for.py",
                        target.parent / "_built_for.py")


setup(
    version=project_version(),
    ext_modules=[Extension("mapfkc._mapfkc", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(ROOT / "build-pip")}},
)
