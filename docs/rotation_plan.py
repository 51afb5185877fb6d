#!/usr/bin/env python3
"""A rotation-rich lacam-style plan for timing `mapfkc execute --repair`.

On an open SIDE x SIDE map, 2 x 2 blocks four cells apart; in each, four
agents go round the block in one step (a 4-agent rotation, as lacam3 writes
them), or in every third block two agents swap. Every agent is in a
deadlock. Writes open<SIDE>.map and rot<SIDE>.txt in the current directory.

  docs/rotation_plan.py 80     # 1204 agents, 361 deadlocks
"""
import sys

side = int(sys.argv[1]) if len(sys.argv) > 1 else 80
with open(f"open{side}.map", "w") as f:
    f.write(f"type octile\nheight {side}\nwidth {side}\nmap\n" + "\n".join(["." * side] * side) + "\n")
starts, goals = [], []
block = 0
for by in range(2, side - 2, 4):
    for bx in range(2, side - 2, 4):
        ring = [(bx, by), (bx + 1, by), (bx + 1, by + 1), (bx, by + 1)]
        if block % 3 == 2:
            starts += ring[:2]
            goals += [ring[1], ring[0]]
        else:
            starts += ring
            goals += ring[1:] + ring[:1]
        block += 1


def cells(points):
    return "".join(f"({x},{y})," for x, y in points)


with open(f"rot{side}.txt", "w") as f:
    f.write(f"agents={len(starts)}\nmap_file=open{side}.map\nsolver=docs/rotation_plan.py\n")
    f.write(f"solved=1\nsoc={len(starts)}\nmakespan=1\n")
    f.write(f"starts={cells(starts)}\ngoals={cells(goals)}\nsolution=\n")
    f.write(f"0:{cells(starts)}\n1:{cells(goals)}\n")
print(f"wrote open{side}.map and rot{side}.txt ({len(starts)} agents)")
