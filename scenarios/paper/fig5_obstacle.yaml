# The paper's second simulation (Sec. 5.1, Fig. 5): obstacle avoidance.
# The elliptic behavior of Fig. 4 composed with obstacle avoidance for an
# obstacle at (0, 0) with safety distance 0.05 m; the avoidance set starts to
# count an obstacle within 0.1 m of its safety circle (its width). Far from
# the obstacle the robot follows the elliptic motion; near it, it moves
# along the border of the avoidance set, then goes on once clear.
description: "Fig. 5: elliptic behavior with obstacle avoidance"
dt: 0.01
duration: 60
seed: 1
sets:
  arena: {polygon: {facets: 15, radius: 0.3, center: [0, 0]}}
behaviors:
  forward:  {set: arena, profile: forward}
  left:     {set: arena, profile: turn_left}
  elliptic: {compose: [forward, left]}
  avoid:    {obstacle_avoidance: {obstacles: [[0, 0]], safety_distance: 0.05, width: 0.1}}
  careful:  {compose: [elliptic, avoid]}
robots:
  - name: robot
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0.1, -0.15, 1.5707963267948966]
    behavior: careful
