# expect: model_bound_underflow\.yaml:10:65: robots\[0\]\.model: w_scale \* w_max = 0 rad/s is not allowed; allowed: \[2\.2250738585072014e-308, 1000\] rad/s
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1e-300, w_scale: 1e-300}
    start: [0, 0, 0]
    behavior: forward
