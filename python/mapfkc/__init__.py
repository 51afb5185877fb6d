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
