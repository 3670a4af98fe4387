# expect: the sets of 'h1' \(set 'a'\) and 'h2' \(set 'b'\) and 'h3' \(set 'c'\) have an empty intersection
dt: 0.01
duration: 10
sets:
  a: {halfplanes: [[-1, 0, 0]]}
  b: {halfplanes: [[0, -1, 0]]}
  c: {halfplanes: [[1, 1, -1]]}
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
  h1: {set: a}
  h2: {set: b}
  h3: {set: c}
  all: {compose: [h1, h2, h3]}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
