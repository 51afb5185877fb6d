schedule:
  agent0:
    - {x: 0, y: 0, t: 0}
    - {x: 2, y: 0, t: 1}
