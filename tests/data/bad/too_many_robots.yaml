# expect: robots has 2 robots, more than limits\.max_robots = 1; raise limits\.max_robots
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
  - name: r2
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [1, 0, 0]
    behavior: forward
limits: {max_robots: 1}
