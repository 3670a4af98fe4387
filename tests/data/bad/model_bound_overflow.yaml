# expect: model_bound_overflow\.yaml:10:44: robots\[0\]\.model: v_max / r_min = inf rad/s is not allowed; allowed: \[2\.2250738585072014e-308, 1000000\] rad/s
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: car, v_max: 1000, r_min: 1e-308}
    start: [0, 0, 0]
    behavior: forward
