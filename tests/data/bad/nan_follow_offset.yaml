# expect: robots\[1\]\.behavior\.follow\.offset\[1\] must be a finite number
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
  - name: f1
    model: {type: unicycle, v_max: 0.2, w_max: 2.0}
    start: [0.5, 0.0, 0.0]
    behavior: {follow: {leader: r1, offset: [0, .nan], set: {polygon: {facets: 8, radius: 0.05}}}}
