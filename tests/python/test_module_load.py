"""Loading the package: a package folder without its
compiled module, or an interpreter without numpy or of another version, says
in one line what to do instead of "No module named 'mapfkc._mapfkc'"."""
import pathlib
import shutil
import subprocess
import sys

import mapfkc

PACKAGE = pathlib.Path(mapfkc.__file__).parent


def import_error(pythonpath, code="import mapfkc"):
    run = subprocess.run(
        [sys.executable, "-c", code], env={"PYTHONPATH": str(pythonpath)}, capture_output=True, text=True
    )
    assert run.returncode == 1, run
    return run.stderr.strip().splitlines()[-1]


def copy_without_module(tmp_path):
    target = tmp_path / "mapfkc"
    target.mkdir()
    for name in ("__init__.py", "_built_for.py"):
        shutil.copy(PACKAGE / name, target / name)
    return target


def test_the_package_says_which_interpreter_it_was_built_for():
    from mapfkc import _built_for

    assert pathlib.Path(_built_for.PYTHON).exists()
    assert _built_for.VERSION == f"{sys.version_info.major}.{sys.version_info.minor}"


def test_a_package_without_its_compiled_module_says_how_to_build_it(tmp_path):
    target = copy_without_module(tmp_path)
    line = import_error(tmp_path)
    assert line == (
        f"ImportError: mapfkc's compiled module _mapfkc is not in {target}: build it with "
        "`cmake --build build --target mapfkc_python` (`make build` and `make demo` build it too)"
    )


def test_another_interpreter_version_is_named(tmp_path):
    target = copy_without_module(tmp_path)
    (target / "_built_for.py").write_text('PYTHON = "/opt/other/python3"\nVERSION = "3.99"\n')
    line = import_error(tmp_path)
    assert line.startswith("ImportError: mapfkc was built for /opt/other/python3 (Python 3.99), not for ")
    assert line.endswith(": run it with /opt/other/python3")


def test_an_interpreter_without_numpy_names_the_one_built_for():
    line = import_error(PACKAGE.parent, "import sys; sys.modules['numpy'] = None; import mapfkc")
    from mapfkc import _built_for

    assert line.startswith("ImportError: mapfkc needs numpy, which ")
    assert line.endswith(f"mapfkc was built for {_built_for.PYTHON} (Python {_built_for.VERSION}): run that one")
