# Fig. 4 (scenarios/paper/fig4_elliptic.yaml) from random starts: the robot
# starts anywhere in a 2 m x 2 m square with any heading, and the elliptic
# behavior must bring it into the 15-facet set and keep it there.
scenario: ../paper/fig4_elliptic.yaml
runs: 10000
base_seed: 2024
fixed:
  duration: 10
parameters:
  robots[0].start[0]: {uniform: [-1.0, 1.0]}
  robots[0].start[1]: {uniform: [-1.0, 1.0]}
  robots[0].start[2]: {uniform: [-3.14159, 3.14159]}
  robots[0].model.v_max: {normal: {mean: 0.1, std: 0.01}}
