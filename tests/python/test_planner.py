"""mapfkc.plan and mapfkc.generate_instance against `mapfkc plan` and
`mapfkc generate instance`: the same bytes for the same settings, every
plan validated."""
import json

import pytest

import mapfkc
from conftest import SAMPLES, checked, cli_error

DEMO = SAMPLES / "instances" / "demo.json"
MAP1 = SAMPLES / "maps" / "map1.map"


@pytest.mark.parametrize(
    "keywords, flags",
    [
        ({}, []),
        ({"heuristic": "h1", "speed_step": 1.0}, ["--heuristic", "h1", "--speed-step", "1"]),
        ({"fixed_speed": 1.0}, ["--fixed-speed", "1"]),
        ({"order": "random", "seed": 7, "a_max": 0.5}, ["--order", "random", "--seed", "7", "--a-max", "0.5"]),
        ({"suboptimality": 2.0, "heuristic_sees_endpoints": True}, ["--suboptimality", "2", "--heuristic-sees-endpoints"]),
    ],
)
def test_plan_writes_the_bytes_of_the_cli(tmp_path, cli, keywords, flags):
    run = cli("plan", "--instance", DEMO, "-o", tmp_path / "cli.json", *flags)
    result = mapfkc.plan(DEMO, **keywords)
    assert run.exit_code == (0 if not result.unsolved_ids else 1)
    result.plan.write(tmp_path / "py.json")
    assert (tmp_path / "py.json").read_bytes() == (tmp_path / "cli.json").read_bytes()
    stats = result.stats
    assert f"solved {stats['solved']}/{stats['agents']} agents" in run.out
    assert f"sum of costs {stats['sum_of_costs']:.3f} s, makespan {stats['makespan']:.3f} s" in run.out
    assert f"expansions {stats['expansions']}" in run.out
    checked(result.plan)


def test_an_instance_as_a_dict_or_an_instance_plans_the_same(tmp_path):
    document = json.loads(DEMO.read_text())
    document["map"] = str(MAP1)
    from_dict = mapfkc.plan(document)
    from_instance = mapfkc.plan(mapfkc.Instance.read(DEMO))
    from_path = mapfkc.plan(DEMO)
    assert from_dict.plan.to_json() == from_path.plan.to_json() == from_instance.plan.to_json()
    checked(from_dict.plan)


def test_a_time_limit_leaves_agents_unsolved_as_the_cli_lists_them(tmp_path, cli):
    instance = mapfkc.generate_instance(MAP1, 60, seed=3)
    instance.write(tmp_path / "i.json")
    run = cli("plan", "--instance", tmp_path / "i.json", "--time-limit", "1e-9", "-o", tmp_path / "p.json")
    result = mapfkc.plan(tmp_path / "i.json", time_limit=1e-9)
    assert run.exit_code == 1
    assert result.unsolved_ids
    assert "unsolved agents: " + " ".join(map(str, result.unsolved_ids)) in run.out
    assert "  the time limit ran out: " in run.out
    # Every agent stays in the plan; the unsolved ones at their starts, goals unreached.
    assert len(result.plan) == 60
    assert {result.statuses[i] for i in result.unsolved_ids} == {"timed_out"}
    assert set(result.reasons) == set(result.unsolved_ids)
    report = mapfkc.validate(result.plan)
    assert not report.valid
    assert {v.type for v in report.violations} == {"goal"}
    assert {v.agents[0] for v in report.violations} == set(result.unsolved_ids)


@pytest.mark.parametrize(
    "keywords, flags, where",
    [
        ({"speed_step": 0.0}, ["--speed-step", "0"], None),
        ({"heuristic": "h9"}, None, "heuristic"),
        ({"suboptimality": 0.5}, None, None),
        ({"v_max": -1.0}, ["--v-max=-1"], "v_max"),
    ],
)
def test_bad_settings_raise_input_error(cli, keywords, flags, where):
    with pytest.raises(mapfkc.InputError) as error:
        mapfkc.plan(DEMO, **keywords)
    if flags:
        assert cli("plan", "--instance", DEMO, *flags).exit_code == 2
    if where:
        assert str(error.value).startswith(where + ": ")
    if flags == ["--speed-step", "0"]:
        assert str(error.value) == cli_error(cli("plan", "--instance", DEMO, *flags))


def test_a_malformed_instance_raises_the_cli_message(tmp_path, cli):
    document = json.loads(DEMO.read_text())
    document["agents"][3]["goal"] = [1000, 1000]
    document["map"] = str(MAP1)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(document))
    expected = cli_error(cli("plan", "--instance", path))
    with pytest.raises(mapfkc.InputError) as error:
        mapfkc.plan(path)
    assert str(error.value) == expected
    with pytest.raises(mapfkc.InputError) as from_dict:
        mapfkc.plan(document)
    assert str(from_dict.value) == expected.replace(str(path), "<dict>")


@pytest.mark.parametrize("agents, seed, model", [(20, 1, {}), (35, 9, {"v_max": 1.5, "radius": 0.4})])
def test_generate_instance_writes_the_bytes_of_the_cli(tmp_path, cli, agents, seed, model):
    flags = []
    for key, value in model.items():
        flags += ["--" + key.replace("_", "-"), value]
    run = cli("generate", "instance", "--map", MAP1, "--agents", agents, "--seed", seed,
              "-o", tmp_path / "cli.json", *flags)
    assert run.exit_code == 0
    instance = mapfkc.generate_instance(MAP1, agents, seed=seed, **model)
    instance.write(tmp_path / "py.json")
    assert (tmp_path / "py.json").read_bytes() == (tmp_path / "cli.json").read_bytes()
    assert len(instance) == agents
    assert instance.starts().shape == (agents, 2) and instance.goals().shape == (agents, 2)
    assert list(instance.ids()) == [a["id"] for a in json.loads((tmp_path / "cli.json").read_text())["agents"]]
    checked(mapfkc.plan(instance).plan)


def test_generate_refuses_what_the_cli_refuses(cli, tmp_path):
    run = cli("generate", "instance", "--map", MAP1, "--agents", "100000", "-o", tmp_path / "i.json")
    with pytest.raises(mapfkc.InputError) as error:
        mapfkc.generate_instance(MAP1, 100000)
    assert str(error.value) == cli_error(run)
    with pytest.raises(mapfkc.InputError, match="^agents: must be a positive number"):
        mapfkc.generate_instance(MAP1, 0)
