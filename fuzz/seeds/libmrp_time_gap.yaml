schedule:
  agent0:
    - {x: 0, y: 0, t: 0}
    - {x: 1, y: 0, t: 49000000}
  agent1:
    - {x: 2, y: 0, t: 0}
    - {x: 2, y: 1, t: 2147483000}
