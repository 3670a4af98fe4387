# expect: yaml:3:11: duration must be a whole multiple of dt = 1 s \(got 2\.5\); allowed: 2 or 3 s, for example
dt: 1
duration: 2.5
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
