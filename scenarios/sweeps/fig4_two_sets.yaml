# Fig. 4 with the turn-left behavior in a second set, `shifted`, which a
# sweep moves along x: beyond twice the radius the composition of the two
# behaviors is empty.
description: "Fig. 4 variant: forward and turn_left in two sets"
dt: 0.01
duration: 40
seed: 1
sets:
  arena: {polygon: {facets: 15, radius: 0.3, center: [0, 0]}}
  shifted: {polygon: {facets: 15, radius: 0.3, center: [0.1, 0]}}
behaviors:
  forward:  {set: arena, profile: forward}
  left:     {set: shifted, profile: turn_left}
  elliptic: {compose: [forward, left]}
robots:
  - name: robot
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0.6, 0.4, 0.0]
    behavior: elliptic
