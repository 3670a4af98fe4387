# expect: behaviors\.avoid\.obstacle_avoidance\.polygons\[0\] is not a valid set: .*collinear
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
  avoid: {obstacle_avoidance: {polygons: [[[0, 0], [1, 0], [2, 0]]], safety_distance: 0.05, width: 0.1}}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
