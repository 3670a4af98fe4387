# expect: behaviors\.both\.compose: the time windows of 'early' \[0, 1\] and 'late' \[2, 3\] do not overlap
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
  early: {set: arena, profile: forward, window: [0, 1]}
  late: {set: arena, profile: turn_left, window: [2, 3]}
  both: {compose: [early, late]}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
