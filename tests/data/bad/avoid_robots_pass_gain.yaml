# expect: behaviors\.clear\.avoid_robots\.pass_gain must be >= 0 rad/s \(got -1\)
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
  clear: {avoid_robots: {radius: 0.5, range: 1.5, pass_gain: -1}}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
