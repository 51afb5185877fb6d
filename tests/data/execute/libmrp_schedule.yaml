# A libMultiRobotPlanning schedule on tests/data/import/libmrp/input.yaml:
# agent 2 enters (2, 2) after agent 1 has passed it.
statistics:
  cost: 11
  makespan: 4
schedule:
  agent0:
    - {x: 0, y: 0, t: 0}
    - {x: 1, y: 0, t: 1}
    - {x: 2, y: 0, t: 2}
    - {x: 3, y: 0, t: 3}
    - {x: 4, y: 0, t: 4}
  agent1:
    - {x: 4, y: 2, t: 0}
    - {x: 3, y: 2, t: 1}
    - {x: 2, y: 2, t: 2}
    - {x: 1, y: 2, t: 3}
    - {x: 0, y: 2, t: 4}
  agent2:
    - {x: 2, y: 1, t: 0}
    - {x: 2, y: 1, t: 3}
    - {x: 2, y: 2, t: 4}
