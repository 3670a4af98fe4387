# Every key of docs/scenarios.md with a non-default value.
description: "every key, once"
dt: 0.02
duration: 4
seed: 18446744073709551615
supervisor_period: 0.1
limits: {max_samples: 1e6, max_robots: 8, max_facets: 64, max_output_bytes: 5e8}
sets:
  arena: {polygon: {facets: 6, radius: 2, center: [1, -1], rotation: 0.5}}
  room:  {vertices: [[0, 0], [2, 0], [2, 1], [0, 1], [1, 0.5]]}
  plane: {halfplanes: []}
  wall:  {halfplanes: [[0, 2, 4]], hard: true}
  lot:   {box: {min: [-1, -2], max: [3, 4]}, hard: false}
behaviors:
  fwd:      {set: arena, profile: forward, window: [0.5, 3.5], hard_set: wall}
  spin:     {set: {box: {min: [-5, -5], max: [5, 5]}}, profile: turn_left}
  still:    {set: room}
  ell:      {set: lot, profile: elliptic}
  go:       {set: plane, profile: {goto: {point: [1.5, 0.5], speed: 0.3, gain: 2, slow_radius: 0.2}}}
  mix:      {profile: {sum: [forward, {scale: {by: -0.5, profile: {constant: [0.1, 0.2, 0.3]}}}, zero]}}
  both:     {compose: [fwd, spin]}
  nested:   {compose: [both, ell]}
  avoid:    {obstacle_avoidance: {obstacles: [[0, 0], [1, 1]], polygons: [[[3, 3], [4, 3], [4, 4]]], safety_distance: 0.05, width: 0.1}}
  clear:    {avoid_robots: {radius: 0.1, range: 0.5, pass_gain: 3, yield_gain: 0.2, slide_speed: 2}}
  tour:     {patrol: {waypoints: [[0, 0], [2, 0], [2, 2]], closed: false, width: 0.4, speed: 0.5, tolerance: 0.05}}
  loop:     {patrol: {waypoints: [[0, 0], [2, 0], [2, 2]], width: 0.4, speed: 0.5}}
  catch:    {intercept: {intruder: thief, slots: [[0.2, 0], [-0.2, 0]], radius: 0.1, facets: 12}}
robots:
  - name: lead
    model: {type: unicycle, v_max: 0.5, w_max: 2, w_scale: 1}
    start: [0, 0, 1.5707963267948966]
    behavior: nested
  - name: car
    model: {type: car, v_max: 1.5, r_min: 0.5}
    start: [1, 2, -3]
    behavior: {follow: {leader: lead, offset: [-0.3, 0.2], set: arena, delay: 0.25, profile: turn_left}}
  - name: slow
    model: {type: unicycle, v_max: 0.1, w_max: 1}
    start: [2, 2, 0]
    behavior: {follow: {leader: car, offset: [0, 0.5], set: {polygon: {facets: 4, radius: 0.05}}}}
  - name: hunter
    model: {type: unicycle, v_max: 1, w_max: 1}
    start: [5, 5, 0]
    behavior: {compose: [catch, avoid, clear]}
intruders:
  - {name: thief, waypoints: [[4, 4], [6, 4]], speed: 0.2, loop: true}
  - {name: ghost, trajectory_file: data/ghost.csv}
  - {name: statue, waypoints: [[9, 9]]}
sensing: {period: 0.2, noise: 0.01}
remedy: {enabled: true, stuck_time: 2.5}
