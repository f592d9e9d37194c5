"""Builds the Python module with the project's own CMake build (pyproject.toml says how to run
it): setuptools packages python/aoplan/, and the extension aoplan._aoplan is the CMake target
aoplan_python. Extra CMake arguments can be given in the environment as CMAKE_ARGS."""

import os
import re
import shlex
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt"), encoding="utf-8") as f:
        return re.search(r"project\(aoplan VERSION ([0-9.]+)", f.read()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build = os.path.abspath(os.path.join(self.build_temp, "cmake"))
        configure = ["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DAOPLAN_BUILD_TESTS=OFF",
                     "-DAOPLAN_BUILD_BENCHMARKS=OFF", "-DAOPLAN_BUILD_PYTHON=ON", f"-DAOPLAN_PYTHON={sys.executable}"]
        if shutil.which("ninja"):
            configure += ["-G", "Ninja"]
        configure += shlex.split(os.environ.get("CMAKE_ARGS", ""))
        subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", build, "--target", "aoplan_python"])
        built = os.path.join(build, "python", "aoplan", os.path.basename(self.get_ext_filename(ext.name)))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built, target)


setup(
    version=project_version(),
    packages=["aoplan"],
    package_dir={"": "python"},
    ext_modules=[Extension("aoplan._aoplan", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": "build-python"}},
    zip_safe=False,
)
