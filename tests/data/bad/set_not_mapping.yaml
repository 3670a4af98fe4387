# expect: sets\.arena must be a set: a mapping with one of polygon
dt: 0.01
duration: 10
sets:
  arena: [1, 2]
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
