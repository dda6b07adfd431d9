"""`pip install .` into a fresh venv (offline, Debian's setuptools, the current build tree reused
through LESPLAN_CMAKE_BUILD_DIR), then lesplan imported from outside the source and build trees
with a clean environment: its version, a plan, and its type stubs."""
import ast
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("LESPLAN_SOURCE_DIR", Path(__file__).resolve().parents[2]))

# Run by the venv's interpreter, from a directory outside both trees, without PYTHONPATH.
IMPORT_SCRIPT = r"""
import ast, importlib.metadata, inspect, json, pathlib, subprocess, sys
import lesplan, lesplan._lesplan as ext
package = pathlib.Path(lesplan.__file__).parent
result = lesplan.plan(env="potential-2d", sampler="les", iterations=1500, seed=1)
ldd = subprocess.run(["ldd", ext.__file__], capture_output=True, text=True, check=True).stdout
plugin_cost, mapped = None, []
if len(sys.argv) > 1:  # a plugin built against the build tree shares the package's libraries
    lesplan.load_plugin(sys.argv[1])
    plugin_cost = lesplan.plan(env="potential-2d", sampler="path-bias", iterations=1500).best_cost
    mapped = sorted({line.split()[-1] for line in open("/proc/self/maps")
                     if "liblesplan" in line and line.split()[-1] != sys.argv[1]})
def stub_names(path, cls=None):
    tree = ast.parse(path.read_text(), str(path))
    body = tree.body
    if cls:
        body = next(n.body for n in body if isinstance(n, ast.ClassDef) and n.name == cls)
    names = set()
    for n in body:
        if isinstance(n, (ast.FunctionDef, ast.ClassDef)):
            names.add(n.name)
        elif isinstance(n, ast.AnnAssign):
            names.add(n.target.id)
        elif isinstance(n, ast.ImportFrom):
            names.update(a.asname or a.name for a in n.names)
    return names
missing = []
ext_stubs = stub_names(package / "_lesplan.pyi")
for name, value in vars(ext).items():
    if name.startswith("__") and name != "__version__":
        continue
    if name not in ext_stubs:
        missing.append("_lesplan." + name)
    elif inspect.isclass(value) and not issubclass(value, BaseException):
        members = stub_names(package / "_lesplan.pyi", name)
        missing += ["_lesplan.%s.%s" % (name, m) for m in vars(value)
                    if not m.startswith("_") and m not in members]
init_stubs = stub_names(package / "__init__.pyi")
missing += ["lesplan." + n for n in lesplan.__all__ if n not in init_stubs]
for cls in ("Planner", "Stats", "Result", "Sampler"):
    members = stub_names(package / "__init__.pyi", cls)
    missing += ["lesplan.%s.%s" % (cls, m) for m in vars(getattr(lesplan, cls))
                if not m.startswith("_") and m not in members]
print(json.dumps({
    "file": lesplan.__file__, "version": lesplan.__version__,
    "metadata_version": importlib.metadata.version("lesplan"),
    "best_cost": result.best_cost, "path_shape": list(result.path.shape),
    "files": sorted(p.name for p in package.iterdir()), "ldd": ldd,
    "plugin_cost": plugin_cost, "mapped": mapped,
    "missing_stubs": missing, "sys_path": sys.path}))
"""


def clean_env(home):
    return {"PATH": "/usr/bin:/bin", "HOME": str(home), "LANG": "C.UTF-8"}


@pytest.fixture(scope="module")
def venv():
    build = os.environ.get("LESPLAN_BUILD_DIR")
    if not build:
        pytest.skip("LESPLAN_BUILD_DIR (a configured build tree with the Python module) is not set")
    tmp = Path(tempfile.mkdtemp(prefix="lesplan-pip-"))  # created exclusively, mode 0700
    try:
        subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", tmp / "v"],
                       check=True, env=clean_env(tmp), cwd=tmp)
        env = clean_env(tmp)
        env["LESPLAN_CMAKE_BUILD_DIR"] = build
        for name in ("CCACHE_BASEDIR", "CCACHE_DIR", "CMAKE_CXX_COMPILER_LAUNCHER",
                     "CMAKE_C_COMPILER_LAUNCHER", "CMAKE_BUILD_PARALLEL_LEVEL"):
            if name in os.environ:
                env[name] = os.environ[name]
        install = subprocess.run(
            [tmp / "v/bin/pip", "install", "--no-build-isolation", "--no-index",
             "--disable-pip-version-check", "--no-cache-dir", str(SOURCE)],
            env=env, cwd=tmp, capture_output=True, text=True)
        assert install.returncode == 0, install.stdout[-3000:] + install.stderr[-3000:]
        yield tmp
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


@pytest.fixture(scope="module")
def imported(venv):
    import json
    plugin = os.environ.get("LESPLAN_PATH_BIAS_PLUGIN")
    out = subprocess.run([venv / "v/bin/python", "-I", "-c", IMPORT_SCRIPT] +
                         ([plugin] if plugin else []), env=clean_env(venv), cwd=venv,
                         capture_output=True, text=True)
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout)


def test_the_installed_package_is_the_venv_s_and_needs_neither_tree(venv, imported):
    file = Path(imported["file"]).resolve()
    assert file.is_relative_to(venv.resolve())
    build = Path(os.environ["LESPLAN_BUILD_DIR"]).resolve()
    for tree in (SOURCE.resolve(), build):
        assert not any(p.startswith(str(tree)) for p in imported["sys_path"]), tree
        assert str(tree) not in imported["ldd"], imported["ldd"]
    assert "not found" not in imported["ldd"]
    assert "_libs/liblesplan" in imported["ldd"]  # the package's own copies


def test_a_plugin_of_the_build_tree_plans_with_the_package_s_libraries(venv, imported):
    if imported["plugin_cost"] is None:
        pytest.skip("LESPLAN_PATH_BIAS_PLUGIN (the example plugin, examples/sampler_plugin) is not set")
    assert 0 < imported["plugin_cost"] < float("inf")
    package_libs = Path(imported["file"]).parent / "_libs"
    assert imported["mapped"] and all(Path(m).parent == package_libs for m in imported["mapped"])


def test_version_is_the_project_version(imported, cli):
    version = subprocess.run([cli, "--version"], capture_output=True, text=True,
                             check=True).stdout.split()[-1]
    assert imported["version"] == version == imported["metadata_version"]


def test_the_installed_package_plans(imported):
    assert 0 < imported["best_cost"] < float("inf") and imported["path_shape"][1] == 2


def test_stubs_and_py_typed_are_installed_and_cover_the_public_names(venv, imported):
    files = set(imported["files"])
    assert {"__init__.pyi", "_lesplan.pyi", "bench.pyi", "py.typed"} <= files
    package = Path(imported["file"]).parent
    for stub in ("__init__.pyi", "_lesplan.pyi", "bench.pyi"):
        ast.parse((package / stub).read_text(), stub)
    assert imported["missing_stubs"] == []


def test_a_build_dir_that_is_no_configured_tree_is_a_clear_error(venv):
    empty = venv / "empty"
    empty.mkdir()
    env = clean_env(venv)
    env["LESPLAN_CMAKE_BUILD_DIR"] = str(empty)
    out = subprocess.run([venv / "v/bin/pip", "install", "--no-build-isolation", "--no-index",
                          "--disable-pip-version-check", "--no-cache-dir", str(SOURCE)],
                         env=env, cwd=venv, capture_output=True, text=True)
    assert out.returncode != 0
    assert "LESPLAN_CMAKE_BUILD_DIR=%s is not a configured CMake build tree" % empty in \
        out.stdout + out.stderr
    assert list(empty.iterdir()) == []  # nothing written there


def test_stubtest_finds_the_stubs_match_the_module(venv, imported):
    python = venv / "v/bin/python"
    probe = subprocess.run([python, "-I", "-c", "import mypy.stubtest"], env=clean_env(venv),
                           cwd=venv, capture_output=True)
    if probe.returncode != 0:
        pytest.skip("mypy (Debian: python3-mypy) is not installed")
    out = subprocess.run([python, "-I", "-m", "mypy.stubtest",
                          "--allowlist", str(SOURCE / "python/tests/stubtest_allowlist.txt"),
                          "lesplan"], env=clean_env(venv), cwd=venv, capture_output=True,
                         text=True)
    assert out.returncode == 0, out.stdout[-4000:] + out.stderr[-2000:]
