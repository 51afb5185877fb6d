# libMultiRobotPlanning input: x is the column, y the row
agents:
-   goal: [4, 0]
    name: agent0
    start: [0, 0]
-   goal: [0, 2]
    name: agent1
    start: [4, 2]
-   goal: [2, 2]
    name: agent2
    start: [2, 1]
map:
    dimensions: [5, 3]
    obstacles:
    - [1, 1]
    - [3, 1]
