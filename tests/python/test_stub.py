"""The package's type stub (__init__.pyi, shipped beside the module) and its
docstrings: every public name and method of the module is declared there
and nothing else is; help() shows the text of the CLI's --help."""
import ast
import inspect
import pathlib

import mapfkc
import mapfkc._mapfkc as native


def stub_tree():
    path = pathlib.Path(mapfkc.__file__).with_name("__init__.pyi")
    assert path.exists(), "the stub is not installed beside the module"
    return ast.parse(path.read_text())


def test_the_stub_declares_exactly_the_public_names():
    tree = stub_tree()
    declared = {n.name for n in tree.body if isinstance(n, (ast.ClassDef, ast.FunctionDef))}
    declared |= {n.target.id for n in tree.body if isinstance(n, ast.AnnAssign)}
    public = {name for name in dir(native) if not name.startswith("_")} | {"__version__"}
    assert declared - {"PathLike"} == public
    assert set(mapfkc.__all__) == public


def test_the_stub_declares_every_method_of_each_class():
    tree = stub_tree()
    for node in tree.body:
        if not isinstance(node, ast.ClassDef) or node.name == "InputError":
            continue
        cls = getattr(native, node.name)
        declared = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
        declared |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
        public = {name for name, _ in inspect.getmembers(cls) if not name.startswith("_")}
        assert declared - {"__init__", "__len__", "__bool__"} == public, node.name


def test_every_public_function_and_class_has_a_docstring():
    for name in mapfkc.__all__:
        if name == "__version__":
            continue
        assert getattr(mapfkc, name).__doc__, name


def test_help_of_plan_and_import_reads_like_the_cli(cli):
    plan_help = cli("plan", "--help").out
    for text in ["Plan collision-free trajectories that respect the agents' speed, acceleration and",
                 "Speed discretization stp in m/s: the speed levels are 0, stp, 2 stp,"]:
        assert text in plan_help and text in mapfkc.plan.__doc__
    convert_help = cli("convert", "--help").out
    for kind in mapfkc.import_formats():
        assert f"  {kind}: " in convert_help and f"  {kind}: " in mapfkc.import_plan.__doc__


def test_help_of_execute_reads_like_the_cli(cli):
    execute_help = cli("execute", "--help").out
    for text in ["Drive a grid plan with a robot's limits: each agent follows its cells (waits",
                 "after the agent that came before it in the source plan has left it (an action"]:
        assert text in execute_help and text in mapfkc.execute.__doc__
