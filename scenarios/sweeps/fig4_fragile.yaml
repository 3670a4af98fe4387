# A deliberately fragile sweep: the set's radius is drawn from a range that
# includes negative values (an invalid polygon) and the two behaviors' sets
# are moved apart until their composition is empty (Def. 6). Those runs fail
# with the loader's message and the summary counts them; the others run.
scenario: fig4_two_sets.yaml
runs: 24
base_seed: 7
fixed:
  duration: 2
parameters:
  sets.arena.polygon.radius: {uniform: [-0.1, 0.4]}
  sets.shifted.polygon.center[0]: {uniform: [0.0, 1.0]}
  robots[0].model.w_max: {choice: [0.5, 1.0, 2.0]}
