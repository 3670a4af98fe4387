# The paper's first simulation (Sec. 5.1, Fig. 4): the behavior automaton at
# work. One unicycle with the "elliptic" behavior, the composition of go
# forward and turn left (Eq. (17)), both in the same viable set: a regular
# polygon of fifteen facets and radius 0.3 m centred at the origin.
#
# The robot starts outside the set: the behavior-inactive controller (z1)
# turns it towards the set's centre and drives it in. Inside (z0) it follows
# the elliptic profile until it reaches the border, slides along it, and goes
# back into the interior.
description: "Fig. 4: elliptic behavior in a 15-facet set of radius 0.3"
dt: 0.01
duration: 40
seed: 1
sets:
  arena: {polygon: {facets: 15, radius: 0.3, center: [0, 0]}}
behaviors:
  forward:  {set: arena, profile: forward}
  left:     {set: arena, profile: turn_left}
  elliptic: {compose: [forward, left]}
robots:
  - name: robot
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0.6, 0.4, 0.0]
    behavior: elliptic
