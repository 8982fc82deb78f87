# The default study with MuJoCo's labels: every grasp of config.yaml executed in MuJoCo
# instead of SAPIEN (simulation.engine; MuJoCo's contact settings are simulation.mujoco,
# docs/robot.md "The second engine: MuJoCo"), end to end: labels, selection, curves,
# on-policy test and the paper's claims, in results/mujoco. Given after config.yaml, whose
# settings it changes only here:
#   snakemake --cores 2 --configfile config.yaml workflow/configs/mujoco.yaml
# Its engine comparison labels the same grasps in SAPIEN (engines.second), and its claims
# set beside the default study's are docs/claims_engines.md.
results: results/mujoco

simulation:
  engine: mujoco

study:
  wide_grid: {models: []}     # the paper's grid: its verdicts are compared with SAPIEN's
