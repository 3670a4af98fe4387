# expect: YAML syntax error
dt: 0.01
duration: [10, 20
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
