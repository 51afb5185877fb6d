#!/usr/bin/env python3
"""Prints the tables of docs/results.md from one bench CSV.

Usage: docs/results/summarize.py docs/results/map1_v2.csv

Runtime: mean / median over all runs of a cell (an unsolved run counts its
time up to the limit); cost and expansions: means over the solved runs.
"""
import csv
import statistics
import sys
from collections import defaultdict


def number(text):
    return float(text) if text else 0.0


def main(path):
    rows = list(csv.DictReader(open(path, newline="")))
    kinematic = defaultdict(list)
    fixed = defaultdict(list)
    for r in rows:
        if r["mode"] == "kinematic":
            kinematic[(r["heuristic"], number(r["speed_step"]))].append(r)
        else:
            fixed[number(r["fixed_speed"])].append(r)
    steps = sorted({s for _, s in kinematic})
    heuristics = sorted({h for h, _ in kinematic})
    instances = len({r["instance"] for r in rows})
    invalid = sum(1 for r in rows if r["valid"] != "1")
    print(f"{rows[0]['map']}, {rows[0]['agents']} agents, {instances} instances, "
          f"{len(rows)} runs, {invalid} infeasible plans")
    print()
    print("| | " + " | ".join(f"step {s:g}" for s in steps) + " |")
    print("|---" * (len(steps) + 1) + "|")

    def line(heuristic, label, cell):
        cells = (cell(kinematic[(heuristic, s)]) for s in steps)
        print(f"| {heuristic.upper()} {label} | " + " | ".join(cells) + " |")

    def runtime(runs):
        times = [number(r["runtime_s"]) for r in runs]
        unsolved = sum(1 for r in runs if r["solved"] != "1")
        text = f"{statistics.mean(times):.3g} / {statistics.median(times):.3g}"
        return text + (f" ({unsolved} unsolved)" if unsolved else "")

    def mean_of(field, digits):
        def cell(runs):
            solved = [number(r[field]) for r in runs if r["solved"] == "1"]
            return f"{statistics.mean(solved):.{digits}f}" if solved else "-"
        return cell

    for h in heuristics:
        line(h, "runtime s, mean / median", runtime)
    for h in heuristics:
        line(h, "sum of costs s", mean_of("sum_of_costs", 1))
    for h in heuristics:
        line(h, "expansions", mean_of("expansions", 0))
    print()
    for v in sorted(fixed):
        runs = fixed[v]
        unsolved = sum(1 for r in runs if r["solved"] != "1")
        print(f"- Fixed speed {v:g} m/s: {runtime(runs)} s, sum of costs "
              f"{mean_of('sum_of_costs', 1)(runs)} s" + (f", {unsolved} unsolved" if unsolved else ""))


if __name__ == "__main__":
    main(sys.argv[1])
