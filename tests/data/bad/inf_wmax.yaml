# expect: robots\[0\]\.model\.w_max must be a finite number \(got \.Inf\)
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: .Inf}
    start: [0, 0, 0]
    behavior: forward
