# Anchors and aliases are allowed; a UTF-8 description and quoted names are fine.
description: "Żółw — the tortoise"
dt: 0.01
duration: 2
sets:
  arena: &arena {polygon: {facets: 15, radius: 0.3}}
  same: *arena
behaviors:
  fwd: {set: arena, profile: forward}
robots:
  - &robot {name: "a", model: {type: unicycle, v_max: 0.1, w_max: 1}, start: [0, 0, 0], behavior: fwd}
  - {name: b, model: {type: unicycle, v_max: 0.1, w_max: 1}, start: [0.1, 0, 0], behavior: fwd}
