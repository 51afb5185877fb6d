"""mapfkc: multi-agent path finding with kinematic constraints, from Python.

The validator, the importers of other planners' plans, the planner, the
instance generator and the executor of the `mapfkc` command, in-process
(docs/python.md):

    import mapfkc
    plan = mapfkc.read_plan("out/plan.json")
    report = mapfkc.validate(plan, a_max=0.8)
    print(report.valid, report.counts["by_type"])

Every function forwards to the C++ library; bad input raises
mapfkc.InputError with the message `mapfkc` prints.
"""

from ._built_for import PYTHON as _BUILT_FOR, VERSION as _BUILT_VERSION


def _cannot_load(error):
    """The one line that says how to get a working module, for an ImportError."""
    import os
    import sys

    here = f"{sys.executable} (Python {sys.version_info.major}.{sys.version_info.minor})"
    built = f"{_BUILT_FOR} (Python {_BUILT_VERSION})"
    if error.name == "numpy":
        return ImportError(f"mapfkc needs numpy, which {here} does not have; mapfkc was built for {built}: run that one")
    if f"{sys.version_info.major}.{sys.version_info.minor}" != _BUILT_VERSION:
        return ImportError(f"mapfkc was built for {built}, not for {here}: run it with {_BUILT_FOR}")
    folder = os.path.dirname(__file__)
    return ImportError(
        f"mapfkc's compiled module _mapfkc is not in {folder}: build it with "
        "`cmake --build build --target mapfkc_python` (`make build` and `make demo` build it too)"
    )


try:
    import numpy as _numpy  # noqa: F401  the module hands out numpy arrays
    from ._mapfkc import (
        ExecuteResult,
        InputError,
        Instance,
        Model,
        Plan,
        PlanResult,
        Report,
        Violation,
        __version__,
        detect_format,
        execute,
        generate_instance,
        import_formats,
        import_plan,
        plan,
        read_plan,
        validate,
    )
except ImportError as _error:
    if _error.name not in ("numpy", f"{__name__}._mapfkc"):
        raise
    raise _cannot_load(_error) from None

__all__ = [
    "ExecuteResult",
    "InputError",
    "Instance",
    "Model",
    "Plan",
    "PlanResult",
    "Report",
    "Violation",
    "__version__",
    "detect_format",
    "execute",
    "generate_instance",
    "import_formats",
    "import_plan",
    "plan",
    "read_plan",
    "validate",
]
