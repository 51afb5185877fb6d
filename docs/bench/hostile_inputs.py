#!/usr/bin/env python3
"""Writes the hostile inputs timed in docs/performance.md into a folder:
park1000.json (1000 agents parked on one point), blocked.map + diag.json (one
diagonal move on a 4096x4096 blocked map) and open.map (8192x2048, all free)."""
import json
import math
import pathlib
import sys

out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "hostile")
out.mkdir(parents=True, exist_ok=True)
model = {"radius": 0.5, "v_max": 2.0, "a_max": 1.0, "d_max": 1.0, "turn_time": 1.0}
park = {"format": "mapfkc.plan", "version": 1,
        "map": {"width": 3, "height": 3, "rows": ["...", "...", "..."]},
        "model": model, "planner": {},
        "agents": [{"id": i, "goal": [1, 1], "states": [[0.0, 1, 1, 0, 0.0]]} for i in range(1000)]}
(out / "park1000.json").write_text(json.dumps(park))
side = 4096
(out / "blocked.map").write_text(f"type octile\nheight {side}\nwidth {side}\nmap\n" + ("@" * side + "\n") * side)
length = math.sqrt(2) * 4000
diag = {"format": "mapfkc.plan", "version": 1, "map": "blocked.map", "model": model, "planner": {},
        "agents": [{"id": 0, "goal": [4010, 4010],
                    "states": [[0.0, 10, 10, 45, 0.0], [length, 4010, 4010, 45, 2.0]]}]}
(out / "diag.json").write_text(json.dumps(diag))
(out / "open.map").write_text("type octile\nheight 2048\nwidth 8192\nmap\n" + ("." * 8192 + "\n") * 2048)
