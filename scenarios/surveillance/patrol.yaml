# Patrol (Sec. 1): "constraining the robot position to a closed and narrow
# region containing the locations to visit". The route is split into legs;
# each leg is a narrow convex corridor of width 0.3 m with a steering profile
# towards the leg's end. The supervisor hands over to the next leg by the
# paper's rule (C ∩ C' ≠ ∅, q ∈ int C'), so the robot never leaves a set to
# change legs. The route is closed: lap after lap.
description: "Patrol: a closed route of four waypoints, corridor 0.3 m"
dt: 0.02
duration: 120
seed: 1
behaviors:
  rounds:
    patrol:
      waypoints: [[0, 0], [3, 0], [3, 2], [0.5, 2.5]]
      closed: true
      width: 0.3
      speed: 0.4
      tolerance: 0.1
robots:
  - name: guard
    model: {type: unicycle, v_max: 0.5, w_max: 2.0}
    start: [-0.5, -0.4, 0.0]
    behavior: rounds
