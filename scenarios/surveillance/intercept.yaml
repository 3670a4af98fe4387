# Intruder interception (Sec. 1). An intruder walks a scripted loop; the
# robots never see it, only estimates of its position every 0.2 s, with
# 2 cm of noise, trusted to within 6 cm. Each interceptor's set is a
# polygon around the estimate, inflated by that uncertainty, placed at one of
# three slots around it, so that together they close its escape routes. The
# intruder is surrounded when its true position lies inside the triangle of
# the interceptors.
description: "Interception: three robots surround a moving intruder"
dt: 0.02
duration: 90
seed: 7
supervisor_period: 0.02
sensing: {period: 0.2, noise: 0.02, uncertainty_radius: 0.06}
intruders:
  - name: intruder
    waypoints: [[2, 0], [4, 1], [3, 3], [1, 2.5]]
    speed: 0.12
    loop: true
behaviors:
  close_in:
    intercept:
      intruder: intruder
      slots: [[0.35, 0], [-0.175, 0.3031], [-0.175, -0.3031]]
      radius: 0.05
      facets: 8
robots:
  - name: i1
    model: {type: unicycle, v_max: 0.5, w_max: 3.0}
    start: [0, 0, 0]
    behavior: close_in
  - name: i2
    model: {type: unicycle, v_max: 0.5, w_max: 3.0}
    start: [0, 1, 0]
    behavior: close_in
  - name: i3
    model: {type: unicycle, v_max: 0.5, w_max: 3.0}
    start: [0, -1, 1.57]
    behavior: close_in
