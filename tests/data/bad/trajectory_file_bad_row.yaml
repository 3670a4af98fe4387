# expect: trajectory_bad\.csv:3:3: 'oops' is not a finite number; rows are t,x,y \(trajectory_file of intruders\[0\]\.trajectory_file in .*trajectory_file_bad_row\.yaml\)
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots:
  - name: r1
    model: {type: unicycle, v_max: 0.1, w_max: 1.0}
    start: [0, 0, 0]
    behavior: forward
intruders:
  - {name: x, trajectory_file: data/trajectory_bad.csv}
