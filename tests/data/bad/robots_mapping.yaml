# expect: robots must be a list of robots \(got a mapping\)
dt: 0.01
duration: 10
sets:
  arena: {polygon: {facets: 15, radius: 0.3}}
behaviors:
  forward: {set: arena, profile: forward}
robots: {r1: 1}
