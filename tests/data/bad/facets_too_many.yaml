# expect: facets must be an integer <= 4096 \(got 5000\); raise limits\.max_facets
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 5000, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
