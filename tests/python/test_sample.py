"""Plan.positions and Plan.sample: the validator's motion model at any time,
checked against the states of plans the CLI writes (the agent is at each
state at its time) and against the constant-acceleration law between them."""
import json
import math

import numpy as np
import pytest

import mapfkc
from conftest import DATA, SAMPLES

SPEC = DATA / "validator" / "spec_example.json"
DEMO = SAMPLES / "instances" / "demo.json"


@pytest.fixture(scope="module")
def planned(tmp_path_factory, cli):
    """A plan of the demo instance written by `mapfkc plan`, and its JSON."""
    path = tmp_path_factory.mktemp("sample") / "plan.json"
    assert cli("plan", "--instance", DEMO, "-o", path).exit_code == 0
    plan = mapfkc.read_plan(path)
    assert mapfkc.validate(plan).valid
    return plan, json.loads(path.read_text())


def last_state_at(states, t):
    """The last state at time t (several at one time: a jump; the last holds)."""
    return [s for s in states if s[0] == t][-1]


def test_the_agents_are_at_their_states_at_the_states_times(planned):
    plan, document = planned
    for i, agent in enumerate(document["agents"]):
        times = sorted({s[0] for s in agent["states"]})
        poses = plan.sample(np.array(times))[:, i, :]
        expected = np.array([last_state_at(agent["states"], t)[1:] for t in times])
        np.testing.assert_allclose(poses, expected, atol=1e-9)


def test_between_states_constant_acceleration(planned):
    plan, document = planned
    checked = 0
    for i, agent in enumerate(document["agents"]):
        for a, b in zip(agent["states"], agent["states"][1:]):
            if b[0] <= a[0] or (a[1], a[2]) == (b[1], b[2]):
                continue
            t = 0.5 * (a[0] + b[0])
            tau, duration = t - a[0], b[0] - a[0]
            accel = (b[4] - a[4]) / duration
            along = a[4] * tau + 0.5 * accel * tau * tau
            length = math.hypot(b[1] - a[1], b[2] - a[2])
            x = a[1] + (b[1] - a[1]) * along / length
            y = a[2] + (b[2] - a[2]) * along / length
            np.testing.assert_allclose(plan.positions(t)[i], [x, y, a[3], a[4] + accel * tau], atol=1e-9)
            checked += 1
    assert checked > 100


def test_sample_is_positions_at_each_time_in_any_order(planned):
    plan, _ = planned
    times = np.array([30.0, 0.0, 12.25, 5.5, 1e9, 12.25])
    sampled = plan.sample(times)
    assert sampled.shape == (6, len(plan), 4)
    for k, t in enumerate(times):
        np.testing.assert_array_equal(sampled[k], plan.positions(t))
    # Long after the end every agent is parked at its goal, at rest.
    for i in range(len(plan)):
        assert tuple(sampled[4, i, :2]) == plan.goal(i)
        assert sampled[4, i, 3] == 0.0


def test_absent_before_the_first_state_and_a_turn_in_place():
    document = json.loads(SPEC.read_text())
    document["map"] = str((SPEC.parent / document["map"]).resolve())
    # Starts at 1 s; turns from 0 to 90 degrees over [1, 2] before moving south.
    document["agents"][0]["states"] = [[1.0, 1, 1, 0, 0.0], [2.0, 1, 1, 90, 0.0], [3.0, 1, 1, 90, 0.0]]
    document["agents"][0]["goal"] = [1, 1]
    plan = mapfkc.Plan.from_dict(document)
    assert np.isnan(plan.positions(0.5)).all()
    np.testing.assert_allclose(plan.positions(1.5)[0], [1.0, 1.0, 45.0, 0.0])
    assert mapfkc.validate(plan).valid


def test_the_speeds_sampled_are_those_the_validator_limits(planned):
    plan, _ = planned
    times = np.linspace(0.0, 40.0, 801)
    speeds = plan.sample(times)[:, :, 3]
    assert np.nanmax(speeds) <= plan.model.v_max + 1e-9
    assert np.nanmin(speeds) >= -1e-9
    accel = np.diff(speeds, axis=0) / np.diff(times)[:, None]
    assert np.nanmax(accel) <= plan.model.a_max + 1e-6
    assert np.nanmin(accel) >= -plan.model.d_max - 1e-6


def test_the_result_takes_the_shape_of_the_times(planned):
    plan, _ = planned
    grid = np.array([[0.0, 5.0, 10.0], [15.0, 20.0, 25.0]])
    sampled = plan.sample(grid)
    assert sampled.shape == (2, 3, len(plan), 4)
    np.testing.assert_array_equal(sampled.reshape(6, len(plan), 4), plan.sample(grid.ravel()))
    assert plan.sample(7.5).shape == (len(plan), 4)
    np.testing.assert_array_equal(plan.sample(7.5), plan.positions(7.5))
    assert plan.sample([]).shape == (0, len(plan), 4)
