"""Builds the lesplan Python package with CMake (pyproject.toml: `pip install .`).

build_ext configures a CMake build tree (build/pip, Release, the Python module for this
interpreter, no tests or benchmarks; LESPLAN_CMAKE_ARGS adds arguments) or reuses the configured
tree named by LESPLAN_CMAKE_BUILD_DIR, builds its target lesplan_python, and copies the extension
module into the package with the project's shared libraries it loads (in lesplan/_libs, found with
ldd among the build tree's files). The copies' run paths are rewritten to $ORIGIN, so that the
installed package needs nothing from the build tree.
"""
import os
import re
import shlex
import shutil
import subprocess
import sys
import sysconfig
import tempfile
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = Path(__file__).resolve().parent
LIBS = "_libs"  # inside the package: the project's shared libraries the module loads


def project_version():
    """The VERSION of project(lesplan ...) in CMakeLists.txt: the one source of the version."""
    text = (ROOT / "CMakeLists.txt").read_text()
    match = re.search(r"project\(\s*lesplan\s+VERSION\s+([0-9]+(?:\.[0-9]+)*)", text)
    if not match:
        sys.exit("setup.py: no project(lesplan VERSION x.y.z) in " + str(ROOT / "CMakeLists.txt"))
    return match.group(1)


def cmake_build_dir():
    """build/pip, or the configured build tree LESPLAN_CMAKE_BUILD_DIR names (checked)."""
    given = os.environ.get("LESPLAN_CMAKE_BUILD_DIR")
    if not given:
        return ROOT / "build" / "pip"
    tree = Path(given).resolve()
    cache = tree / "CMakeCache.txt"
    if not cache.is_file():
        sys.exit("setup.py: LESPLAN_CMAKE_BUILD_DIR=%s is not a configured CMake build tree (no "
                 "CMakeCache.txt)" % given)
    if not re.search(r"^LESPLAN_WITH_PYTHON:BOOL=(ON|TRUE|1)$", cache.read_text(), re.MULTILINE):
        sys.exit("setup.py: the build tree LESPLAN_CMAKE_BUILD_DIR=%s was configured without "
                 "-DLESPLAN_WITH_PYTHON=ON" % given)
    return tree


def run(command, **kwargs):
    print("setup.py: " + " ".join(shlex.quote(str(c)) for c in command), flush=True)
    subprocess.run([str(c) for c in command], check=True, **kwargs)


def build_jobs():
    if os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL"):
        return []  # cmake --build reads it
    return ["--parallel", str(len(os.sched_getaffinity(0)))]


def runpath(path):
    """The DT_RUNPATH (or DT_RPATH) entries of an ELF file, [] without one."""
    out = subprocess.run(["readelf", "-d", str(path)], check=True, capture_output=True,
                         text=True).stdout
    match = re.search(r"\((?:RUNPATH|RPATH)\)\s+Library r(?:un)?path: \[([^\]]*)\]", out)
    return match.group(1).split(":") if match else []


def inside(path, directory):
    try:
        Path(path).resolve().relative_to(directory)
        return True
    except ValueError:
        return False


def tree_libraries(module, build_dir):
    """(needed name, file) of each shared library the module loads from the build tree."""
    out = subprocess.run(["ldd", str(module)], check=True, capture_output=True, text=True).stdout
    missing = [line.split()[0] for line in out.splitlines() if "not found" in line]
    if missing:
        sys.exit("setup.py: %s needs %s, which the loader does not find" %
                 (module, ", ".join(missing)))
    found = []
    for line in out.splitlines():
        match = re.match(r"\s*(\S+) => (/\S+)", line)
        if match and inside(match.group(2), build_dir):
            found.append((match.group(1), Path(match.group(2)).resolve()))
    return found


# CMake's ELF editor (no other tool needed); the values arrive as variables, never as code.
SET_RPATH_SCRIPT = 'file(RPATH_SET FILE "${FILE}" NEW_RPATH "${RPATH}")\n'


def set_runpath(path, new_entries, build_dir, script):
    """Replaces the entries of the file's run path that point into the build tree by
    new_entries, keeping the others."""
    old = runpath(path)
    if not old:
        return
    kept = [e for e in old if e and not e.startswith("$ORIGIN") and not inside(e, build_dir)]
    run(["cmake", "-DFILE=" + str(path), "-DRPATH=" + ":".join(new_entries + kept), "-P",
         script])


class CMakeBuild(build_ext):
    """Builds lesplan._lesplan with CMake and puts it and its libraries into the package."""

    def build_extension(self, ext):
        build_dir = cmake_build_dir()
        self.configure(build_dir)
        run(["cmake", "--build", build_dir, "--target", "lesplan_python"] + build_jobs())
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        module = build_dir / "python" / "lesplan" / ("_lesplan" + suffix)
        if not module.is_file():
            found = sorted(p.name for p in (build_dir / "python" / "lesplan").glob("_lesplan*"))
            sys.exit("setup.py: %s has no %s for this interpreter (%s; found: %s); configure it "
                     "with -DPython_EXECUTABLE=%s" % (build_dir, module.name, sys.executable,
                                                      ", ".join(found) or "none", sys.executable))
        target = Path(self.get_ext_fullpath(ext.name)).resolve()
        libs = target.parent / LIBS
        shutil.rmtree(libs, ignore_errors=True)
        libs.mkdir(parents=True)
        with tempfile.TemporaryDirectory() as tmp:  # created exclusively
            script = Path(tmp) / "set_rpath.cmake"
            script.write_text(SET_RPATH_SCRIPT)
            for name, path in tree_libraries(module, build_dir):
                shutil.copyfile(path, libs / name)
                set_runpath(libs / name, ["$ORIGIN"], build_dir, script)
            shutil.copyfile(module, target)
            set_runpath(target, ["$ORIGIN/" + LIBS], build_dir, script)
        out = subprocess.run(["ldd", str(target)], check=True, capture_output=True, text=True,
                             env={"PATH": os.environ.get("PATH", "")}).stdout
        leftover = [line.strip() for line in out.splitlines() if "not found" in line or (
            "=> /" in line and inside(line.split("=> ")[1].split()[0], build_dir) and
            not inside(line.split("=> ")[1].split()[0], libs))]
        if leftover:
            sys.exit("setup.py: the packaged module still needs the build tree: " +
                     "; ".join(leftover))

    def configure(self, build_dir):
        if os.environ.get("LESPLAN_CMAKE_BUILD_DIR"):
            return  # a tree of the user's (cmake_build_dir() checked it): built as configured
        python = getattr(sys, "_base_executable", None) or sys.executable
        run(["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
             "-DLESPLAN_WITH_PYTHON=ON", "-DLESPLAN_BUILD_TESTS=OFF",
             "-DLESPLAN_BUILD_BENCHMARKS=OFF", "-DPython_EXECUTABLE=" + python] +
            shlex.split(os.environ.get("LESPLAN_CMAKE_ARGS", "")))


# setuptools' own intermediate files (build/, egg-info) go beside the CMake tree, not into the
# sources.
SETUPTOOLS_DIR = cmake_build_dir() / "setuptools"
SETUPTOOLS_DIR.mkdir(parents=True, exist_ok=True)

setup(
    version=project_version(),
    ext_modules=[Extension("lesplan._lesplan", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    options={"build": {"build_base": str(SETUPTOOLS_DIR)},
             "egg_info": {"egg_base": str(SETUPTOOLS_DIR)}},
    zip_safe=False,
)
