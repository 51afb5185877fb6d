# libMultiRobotPlanning's SIPP leaves waits implicit: a 49-million-step gap
# between two entries is one wait, read without expanding it step by step.
schedule:
  agent0:
    - {x: 0, y: 0, t: 0}
    - {x: 1, y: 0, t: 49000000}
