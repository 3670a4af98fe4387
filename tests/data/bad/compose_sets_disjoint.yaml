# expect: behaviors\.both\.compose: the sets of 'left_side' \(set 'west'\) and 'right_side' \(set 'east'\) have an empty intersection
dt: 0.01
duration: 10
sets:
  west: {box: {min: [-2, -1], max: [-1, 1]}}
  east: {box: {min: [1, -1], max: [2, 1]}}
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
  left_side: {set: west}
  right_side: {set: east}
  both: {compose: [left_side, right_side]}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
