# The paper's third simulation (Sec. 5.1, Fig. 6): leader-follower formation.
# The leader runs the elliptic behavior in a larger set. Each follower's set
# is a polygon of radius 0.05 m placed 0.1 m to the leader's side, in the
# leader's frame; its profile is the motion of that slot, received from the
# leader over a link. The followers start apart, reach their sets through
# the behavior-inactive controller (with the slot's velocity as
# feed-forward), then move with the leader.
description: "Fig. 6: leader-follower formation"
dt: 0.01
duration: 60
seed: 1
sets:
  field: {polygon: {facets: 15, radius: 0.6, center: [0, 0]}}
behaviors:
  forward:  {set: field, profile: forward}
  left:     {set: field, profile: turn_left}
  elliptic: {compose: [forward, left]}
  left_slot:  {follow: {leader: leader, offset: [0, 0.1], set: {polygon: {facets: 8, radius: 0.05}}}}
  right_slot: {follow: {leader: leader, offset: [0, -0.1], set: {polygon: {facets: 8, radius: 0.05}}}}
robots:
  - name: leader
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0.0, -0.1, 0.0]
    behavior: elliptic
  - name: f1
    model: {type: unicycle, v_max: 0.2, w_max: 2.0}
    start: [-0.3, 0.25, 0.0]
    behavior: left_slot
  - name: f2
    model: {type: unicycle, v_max: 0.2, w_max: 2.0}
    start: [-0.35, -0.4, 1.0]
    behavior: right_slot
