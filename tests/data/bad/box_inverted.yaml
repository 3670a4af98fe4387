# expect: sets\.b\.box has min \[1, 0\] not below max \[0, 1\]; a box needs min < max
dt: 0.01
duration: 10
sets:
  b: {box: {min: [1, 0], max: [0, 1]}}
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
