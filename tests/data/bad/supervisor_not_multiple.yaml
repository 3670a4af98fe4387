# expect: supervisor_period must be a whole multiple of dt = 0\.01 s \(got 0\.015\)
dt: 0.01
duration: 10
supervisor_period: 0.015
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
