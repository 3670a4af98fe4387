# expect: the run needs 10000000001 robot-samples .*more than limits\.max_samples = 50000000; raise limits\.max_samples
dt: 0.000001
duration: 10000
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
