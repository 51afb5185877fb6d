"""The long calls release the GIL: while one thread plans (or validates, or
executes), the others keep running Python. Measured, not assumed: the main
thread notes the time at each of its steps during the call. With the GIL
held, it would run only in the interpreter's switch slices at the call's
two ends, and the longest stretch without a step would be nearly the
whole call."""
import threading
import time

import mapfkc
from conftest import SAMPLES, checked

MAP1 = SAMPLES / "maps" / "map1.map"
MAP3 = SAMPLES / "maps" / "map3.map"


def longest_stall(call):
    """Runs `call` in a thread: the longest time during it in which the main
    thread took no step, how long it ran, and its result."""
    span = {}

    def worker():
        span["begin"] = time.perf_counter()
        span["result"] = call()
        span["end"] = time.perf_counter()

    thread = threading.Thread(target=worker)
    ticks = []
    thread.start()
    while thread.is_alive():
        ticks.append(time.perf_counter())
        sum(range(200))  # a little pure-Python work per step
    thread.join()
    inside = [span["begin"]] + [t for t in ticks if span["begin"] < t < span["end"]] + [span["end"]]
    stall = max(b - a for a, b in zip(inside, inside[1:]))
    return stall, span["end"] - span["begin"], span["result"]


def stall_share(call, tries=3):
    """The least, over a few tries, of the longest stall's share of the call:
    near 1 with the GIL held; near 0 with it released, unless the machine
    happened to deschedule the main thread (hence the tries)."""
    best = 1.0
    for _ in range(tries):
        stall, seconds, _ = longest_stall(call)
        assert seconds > 0.005, seconds  # long enough to tell
        best = min(best, stall / seconds)
    return best


def test_plan_lets_other_threads_run():
    instance = mapfkc.generate_instance(MAP1, 100, seed=1)  # some 0.2 s of search
    stall, seconds, result = longest_stall(lambda: mapfkc.plan(instance))
    assert seconds > 0.05
    assert stall < seconds / 2, (stall, seconds)
    checked(result.plan)


def test_validate_and_execute_let_other_threads_run():
    instance = mapfkc.generate_instance(MAP3, 300, seed=1)
    fixed = mapfkc.plan(instance, fixed_speed=2.0).plan  # some 0.4 s
    executed = mapfkc.execute(fixed, a_max=1.0, d_max=1.0)
    checked(executed.plan)
    assert stall_share(lambda: mapfkc.validate(executed.plan)) < 0.5
    assert stall_share(lambda: mapfkc.execute(fixed, a_max=1.0, d_max=1.0)) < 0.5
