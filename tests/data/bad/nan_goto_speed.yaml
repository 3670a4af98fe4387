# expect: behaviors\.home\.profile\.goto\.speed must be a finite number
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
  home: {profile: {goto: {point: [1, 1], speed: .nan}}}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
