# expect: behaviors\.forward\.profile has 2 keys; a profile mapping has exactly one of
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: {constant: [0, 0, 0], goto: {point: [0, 0], speed: 1}}}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
