"""Builds the extension htloops._htloops with the project's CMake (HTLOOPS_PYTHON=ON) and
packages it with python/htloops/. The CMake build directory persists between installs
(build/python-<interpreter>, or HTLOOPS_BUILD_DIR), so a re-install rebuilds only what
changed; HTLOOPS_BUILD_JOBS sets the parallel jobs (default: the CPU count)."""

import os
import re
import shutil
import subprocess
import sys
import sysconfig

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))
INSTEAD = ("/usr/bin/python3 -m venv --system-site-packages VENV && "
           "VENV/bin/pip install --no-build-isolation .")


def check_interpreter():
    """One line on what to run instead when this Python cannot build or run the module
    (a Python of its own, pyenv's say, without Debian's numpy and wheel)."""
    missing = []
    try:
        import numpy  # noqa: F401
    except ImportError:
        missing.append("numpy")
    if "bdist_wheel" in sys.argv:
        try:
            import setuptools.command.bdist_wheel  # noqa: F401  (setuptools >= 70.1)
        except ImportError:
            try:
                import wheel  # noqa: F401
            except ImportError:
                missing.append("wheel")
    if missing:
        sys.exit(f"htloops: {sys.executable} has no {' and no '.join(missing)}; "
                 f"install with Debian's Python instead: {INSTEAD}")


check_interpreter()
os.makedirs(os.path.join(ROOT, "build", "setuptools"), exist_ok=True)  # setup.cfg's egg_base


def project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        return re.search(r"project\(htloops VERSION ([0-9.]+)", f.read()).group(1)


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("HTLOOPS_BUILD_DIR")
        configure = ["cmake", "-S", ROOT, "-DHTLOOPS_PYTHON=ON"]
        if build_dir:  # someone's own build: turn the module on, leave the rest as it is
            configure += ["-B", build_dir]
        else:
            build_dir = os.path.join(ROOT, "build", "python-" + sys.implementation.cache_tag)
            # The module needs the core and the pictures only: no command, tests or ITK.
            configure += ["-B", build_dir, "-DCMAKE_BUILD_TYPE=Release", "-DHTLOOPS_BUILD_TESTS=OFF",
                          "-DHTLOOPS_BUILD_CLI=OFF", "-DHTLOOPS_WITH_VOLUMES=OFF",
                          f"-DPython_EXECUTABLE={sys.executable}"]
        jobs = os.environ.get("HTLOOPS_BUILD_JOBS", str(os.cpu_count() or 1))
        subprocess.check_call(configure)
        subprocess.check_call(["cmake", "--build", build_dir, "--target", "_htloops", "-j", jobs])
        # The module of this interpreter (an own build dir may have been made for another).
        name = "_htloops" + sysconfig.get_config_var("EXT_SUFFIX")
        built = os.path.join(build_dir, "python", "htloops", name)
        if not os.path.exists(built):
            raise RuntimeError(f"{built} was not built: {build_dir} is configured for another "
                               "Python (its Python_EXECUTABLE); use another HTLOOPS_BUILD_DIR")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built, target)


setup(
    version=project_version(),
    packages=["htloops"],
    package_dir={"": "python"},
    package_data={"htloops": ["__init__.pyi", "py.typed"]},  # the type stubs (PEP 561)
    ext_modules=[Extension("htloops._htloops", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    zip_safe=False,
)
