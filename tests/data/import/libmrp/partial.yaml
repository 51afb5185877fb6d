# libMultiRobotPlanning schedule (its examples' output) that leaves out two
# of the three agents of libmrp/input.yaml: they must come back without a
# path, not vanish.
schedule:
  agent0:
    - {x: 0, y: 0, t: 0}
    - {x: 1, y: 0, t: 1}
    - {x: 2, y: 0, t: 2}
    - {x: 3, y: 0, t: 3}
    - {x: 4, y: 0, t: 4}
