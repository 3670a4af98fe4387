# The smallest valid scenario: every optional key takes its default.
dt: 0.05
duration: 1
robots:
  - name: solo
    model: {type: unicycle, v_max: 1, w_max: 1}
    start: [0, 0, 0]
    behavior: {profile: zero}
