# Three robots patrolling in formation past obstacles: the leader patrols a
# closed route (corridor sets, one per leg) while avoiding the obstacles; two
# followers keep slots 0.3 m to either side of it, in its frame, avoiding
# the obstacles too. Two posts and a wall stand just beside the followers'
# paths: passing them, a follower is pushed to the side of its slot by the
# obstacle-avoidance half-plane and rejoins its path once clear. Obstacle avoidance is hard: no mode of any robot ever
# drives into a safety region.
description: "Formation patrol: a leader and two followers past obstacles"
dt: 0.02
duration: 120
seed: 3
behaviors:
  route:
    patrol:
      waypoints: [[0, 0], [4, 0], [4, 3], [0, 3]]
      closed: true
      width: 0.8
      speed: 0.2
      tolerance: 0.2
  walls:
    obstacle_avoidance:
      obstacles: [[2.0, 0.44], [4.46, 1.5]]
      polygons: [[[1.5, 2.35], [2.5, 2.35], [2.5, 2.44], [1.5, 2.44]]]
      safety_distance: 0.15
      width: 0.4
  lead: {compose: [route, walls]}
  left_slot:  {follow: {leader: leader, offset: [0, 0.3], set: {polygon: {facets: 8, radius: 0.12}}}}
  right_slot: {follow: {leader: leader, offset: [0, -0.3], set: {polygon: {facets: 8, radius: 0.12}}}}
  left_wing:  {compose: [left_slot, walls]}
  right_wing: {compose: [right_slot, walls]}
robots:
  - name: leader
    model: {type: unicycle, v_max: 0.25, w_max: 2.0}
    start: [0, 0, 0]
    behavior: lead
  - name: left
    model: {type: unicycle, v_max: 0.6, w_max: 4.0}
    start: [-0.5, 0.5, 0]
    behavior: left_wing
  - name: right
    model: {type: unicycle, v_max: 0.6, w_max: 4.0}
    start: [-0.5, -0.6, 0]
    behavior: right_wing
