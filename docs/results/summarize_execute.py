#!/usr/bin/env python3
# Per CSV of docs/results/run_execute.sh: mean runtime, sum of costs and
# makespan of each method, how many plans validated, and per instance how
# often the executed fixed-speed plan costs less than SIPP-MAPFKC's.
import csv, sys, statistics as st
# mean runtime and sum of costs per mode, and how many plans validated
for f in sys.argv[1:]:
    rows = list(csv.DictReader(open(f)))
    out = []
    for mode in ("kinematic", "fixed", "execute"):
        r = [x for x in rows if x["mode"] == mode]
        if not r: continue
        ok = sum(1 for x in r if x["valid"] == "1" and x["solved"] == "1")
        out.append("%s: %d/%d valid, runtime %.3f s, SoC %.1f s, makespan %.1f s" % (
            mode, ok, len(r), st.mean(float(x["runtime_s"]) for x in r),
            st.mean(float(x["sum_of_costs"]) for x in r), st.mean(float(x["makespan"]) for x in r)))
    print(f, "|", " | ".join(out))
print()
for f in sys.argv[1:]:
    rows = list(csv.DictReader(open(f)))
    k = {x["instance"]: float(x["sum_of_costs"]) for x in rows if x["mode"] == "kinematic"}
    e = {x["instance"]: float(x["sum_of_costs"]) for x in rows if x["mode"] == "execute"}
    fx = {x["instance"]: float(x["sum_of_costs"]) for x in rows if x["mode"] == "fixed"}
    common = [i for i in k if i in e]
    better = sum(1 for i in common if e[i] < k[i])
    ratio = st.mean(e[i] / k[i] for i in common)
    stretch = st.mean(e[i] / fx[i] for i in common)
    print(f, "execute below kinematic on %d/%d instances; mean execute/kinematic %.4f; mean execute/fixed %.4f" % (better, len(common), ratio, stretch))
