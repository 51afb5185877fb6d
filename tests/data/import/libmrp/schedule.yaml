statistics:
  cost: 10
  makespan: 6
schedule:
  agent0:
    - x: 0
      y: 0
      t: 0
    - {t: 1, y: 0, x: 1}
    - x: 2
      y: 0
      t: 2
    - x: 3
      y: 0
      t: 3
    - x: 4
      y: 0
      t: 4
  agent1:
    - x: 4
      y: 2
      t: 0
    - x: 3
      y: 2
      t: 3
    - x: 2
      y: 2
      t: 4
    - x: 1
      y: 2
      t: 5
    - x: 0
      y: 2
      t: 6
  agent2:
    []
