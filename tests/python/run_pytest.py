"""Runs pytest on tests/python for ctest, or exits 77 (ctest: skipped) with
the reason when pytest or numpy is not installed for this interpreter."""
import sys

for name, package in (("pytest", "python3-pytest"), ("numpy", "python3-numpy")):
    try:
        __import__(name)
    except ImportError:
        print(f"skipped: {name} is not installed for {sys.executable} (Debian: {package})")
        sys.exit(77)

import pytest  # noqa: E402

sys.exit(pytest.main(sys.argv[1:]))
