# Issue 18 item 3's figure: users of the default population (docs/users.md) each try the
# thumb-index roll of schedules/users/roll_sim.yaml in the physical mode (the simulated hand
# holding a 10 g spool, a 15 mm marker between two 40 mm balls, off the table by friction alone,
# no coupling).
# Developed on seeds 10001+, measured on 1-200 (docs/experiments.md, "Dextrous roll (issue 18
# item 3)"):
#   tactus sweep schedules/sweeps/users_roll.yaml -o DIR
#   tactus sweep report DIR
tactus_sweep: 1
schedule: ../users/roll_sim.yaml
seeds: {from: 1, to: 200}
metrics:
  expectations: true
  events:
    - {name: grasps, event: grasp, source: grasp}
    - {name: rolls, event: roll, source: user}
  ports:
    - {name: marker_z_max_m, port: world.marker, field: "p_m[2]", stat: max}
    - {name: hand_depth_max_m, port: world.hand_depth_m, stat: max}
  summary: [wall_time_s]
