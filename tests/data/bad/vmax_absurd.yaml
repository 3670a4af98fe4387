# expect: robots\[0\]\.model\.v_max must be <= 1000 m/s \(got 1e9\)
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 1e9, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
