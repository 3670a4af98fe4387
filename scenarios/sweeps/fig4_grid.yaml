# Fig. 4 over a grid: three set radii crossed with two start headings, each
# cell repeated twice with a random start x.
scenario: ../paper/fig4_elliptic.yaml
repeats: 2
base_seed: 11
fixed:
  duration: 2
parameters:
  sets.arena.polygon.radius: {grid: [0.2, 0.3, 0.4]}
  robots[0].start[2]: {grid: [0.0, 1.5707963267948966]}
  robots[0].start[0]: {uniform: [0.4, 0.8]}
