"""mapfkc.read_plan, Plan.from_dict and the plan's arrays, against the CLI."""
import json

import numpy as np
import pytest

import mapfkc
from conftest import DATA, cli_error

SPEC = DATA / "validator" / "spec_example.json"
GOLDEN = DATA / "validator" / "golden_plan.json"


def test_read_plan_gives_the_states_of_the_file(cli):
    plan = mapfkc.read_plan(GOLDEN)
    document = json.loads(GOLDEN.read_text())
    assert len(plan) == len(document["agents"])
    assert list(plan.ids()) == [a["id"] for a in document["agents"]]
    for i, agent in enumerate(document["agents"]):
        states = plan.states(i)
        assert states.shape == (len(agent["states"]), 5)
        assert states.dtype == np.float64
        np.testing.assert_array_equal(states, np.array(agent["states"], dtype=float))
    assert plan.state_count == sum(len(a["states"]) for a in document["agents"])
    # The CLI counts the same agents and states.
    verdict = cli("validate", GOLDEN).out.strip().splitlines()[-1]
    assert f"{len(plan)} agents, {plan.state_count} states" in verdict


def test_from_dict_reads_as_the_file_does(tmp_path, cli):
    document = json.loads(SPEC.read_text())
    document["map"] = str((SPEC.parent / document["map"]).resolve())
    from_dict = mapfkc.Plan.from_dict(document)
    from_file = mapfkc.read_plan(SPEC)
    np.testing.assert_array_equal(from_dict.states(0), from_file.states(0))
    assert from_dict.model == from_file.model
    assert from_dict.map_file == from_file.map_file
    # Written back, the bytes `mapfkc convert`-style writing gives for the same plan.
    from_dict.write(tmp_path / "a.json")
    from_file.write(tmp_path / "b.json")
    assert (tmp_path / "a.json").read_bytes() == (tmp_path / "b.json").read_bytes()
    assert mapfkc.validate(from_dict).to_json() == mapfkc.validate(from_file).to_json()


def test_a_malformed_plan_raises_the_cli_message(tmp_path, cli):
    bad = json.loads(SPEC.read_text())
    bad["agents"][0]["states"][2][1] = "two"
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(bad))
    expected = cli_error(cli("validate", path))
    with pytest.raises(mapfkc.InputError) as error:
        mapfkc.read_plan(path)
    assert str(error.value) == expected
    assert error.value.file == str(path)
    assert error.value.where == "/agents/0/states/2/1"
    assert isinstance(error.value, ValueError)
    # The same document as a dict: the same place named.
    with pytest.raises(mapfkc.InputError) as from_dict:
        mapfkc.Plan.from_dict(bad)
    assert from_dict.value.where == "/agents/0/states/2/1"
    assert str(from_dict.value).startswith("<dict>: /agents/0/states/2/1: ")


def test_a_missing_file_raises_the_cli_message(tmp_path, cli):
    missing = tmp_path / "missing.json"
    with pytest.raises(mapfkc.InputError) as error:
        mapfkc.read_plan(missing)
    assert str(error.value) == cli_error(cli("validate", missing))


def test_agent_accessors():
    plan = mapfkc.read_plan(SPEC)
    assert plan.goal(0) == (3.0, 1.0)
    assert plan.goal(-1) == (3.0, 1.0)
    assert plan.agent_model(0) == plan.model
    assert plan.model.a_max == 1.0 and plan.model.turn_time == 1.0
    assert plan.planner["algorithm"] == "sipp-mapfkc"
    assert plan.map_file.name == "map1.map" and plan.map_file.is_absolute()
    assert len(plan.map_rows) == 24 and len(plan.map_rows[0]) == 46
    with pytest.raises(IndexError):
        plan.states(1)
    assert repr(plan) == "<mapfkc.Plan: 1 agents, 4 states>"


def test_from_dict_with_nan_names_the_value_not_a_json_column():
    document = json.loads(SPEC.read_text())
    document["map"] = str((SPEC.parent / document["map"]).resolve())
    document["agents"][0]["states"][1][2] = float("nan")
    with pytest.raises(mapfkc.InputError) as error:
        mapfkc.Plan.from_dict(document, path="mine")
    assert str(error.value) == "mine: /agents/0/states/1/2: NaN is not a number the format allows (numbers are finite)"
    document["agents"][0]["states"][1][2] = float("-inf")
    with pytest.raises(mapfkc.InputError, match="/agents/0/states/1/2: -infinity is not a number"):
        mapfkc.Plan.from_dict(document)
