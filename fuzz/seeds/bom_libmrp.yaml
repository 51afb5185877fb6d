schedule:
  agent0:
    - {x: 0, y: 0, t: 0}
