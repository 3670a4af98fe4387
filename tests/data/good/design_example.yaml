dt: 0.01                 # control period [s]
duration: 60             # [s]
seed: 1                  # for anything random
sets:
  # regular polygon inscribed in a circle: vertex k at center + radius*(cos a_k, sin a_k),
  # a_k = 2*pi*k/facets + rotation (rotation defaults to 0)
  arena: {polygon: {facets: 15, radius: 0.3, center: [0, 0], rotation: 0}}
  room:  {vertices: [[0, 0], [2, 0], [2, 1], [0, 1]]}           # convex hull of points
  half:  {halfplanes: [[1, 0, 0.5]]}                             # rows a1 a2 b: a·x <= b; [] is the whole plane
behaviors:
  forward:  {set: arena, profile: forward}      # p = R(q)[1 0 0]'
  left:     {set: arena, profile: turn_left}    # p = R(q)[0 0 1]'
  elliptic: {compose: [forward, left]}          # C = intersection, p = sum
  home:     {set: room, profile: {goto: {point: [1.5, 0.5], speed: 0.2}}}
  drift:    {set: half, profile: {constant: [0.1, 0.0, 0.2]}}   # p = [xdot ydot thetadot]
  avoid:    {obstacle_avoidance: {obstacles: [[0, 0]], safety_distance: 0.05, width: 0.1}}
  careful:  {compose: [elliptic, avoid]}
  roam:     {profile: {goto: {point: [3, 0], speed: 1.0}}}      # no set: the whole plane
  clear:    {avoid_robots: {radius: 0.05, range: 1.0}}         # other robots' safety disks excluded
  crowd:    {compose: [roam, clear]}
robots:
  - name: leader
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}   # w bounded by w_scale*w_max, w_scale 0.5 as Eq. (12)
    start: [0.6, 0.4, 0.0]                     # x y theta
    behavior: careful
  - name: f1
    model: {type: unicycle, v_max: 0.2, w_max: 2.0}
    start: [0.5, 0.0, 0.0]
    behavior: {follow: {leader: leader, offset: [0, 0.1], set: {polygon: {facets: 8, radius: 0.05}}}}
