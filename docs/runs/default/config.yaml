# The default study: the paper's setup (Erkan et al., IROS 2010, Sec. V).
# Every random choice derives from this seed and the names of the object and stage.
seed: 0

# Objects to study: a library object by name (optionally `type:` and parameter overrides,
# e.g. `small_box: {type: box, extents: [0.05, 0.05, 0.05]}`), or a user mesh in metres,
# e.g. `my_mug: {mesh: data/mug.stl, density: 800}`. More objects are one line each.
objects:
  table_tennis_paddle: {}
  watering_can: {}

# ECV-like edge descriptors (Sec. II).
descriptors:
  segment_length: 0.007        # m, about an ECV segment
  feature_angle_deg: 30.0      # dihedral angle above which a mesh edge is a feature edge
  position_noise: 0.0015       # m, standard deviation per axis
  direction_noise_deg: 3.0
  camera_distance: 0.6         # m
  viewpoints: [[0, 35], [-40, 35], [40, 35]]   # (azimuth, elevation) in degrees, one side

# Grasp hypotheses from co-planar descriptor pairs.
hypotheses:
  count: 6000
  coplanarity_tolerance_deg: 10.0
  min_distance: 0.01           # m between the pair's descriptors
  max_distance: 0.12
  min_spread_deg: 20.0

# The labeling oracle: a SAPIEN simulation of the Barrett hand (graspstudy.sim.trial.DEFAULTS
# lists every parameter with its unit; any of them can be set here).
# the hand (docs/robot.md, "Hands"): none named, the paper's BarrettHand BH8-282
# (barrett_bh8_282, fingers 1 and 2 at spread 0); name: franka_hand, a parallel-jaw gripper;
# file: a description of your own; and numbers of its description to override (preshape,
# grasp_depth, pregrasp_distance, close_speed, effort, follower_effort, stall_velocity)
hand: {}
simulation:
  finger_friction: 1.0
  # the robust labels' execution noise (the nominal labels are exact): the arm repeats to
  # about 0.005 mm (Barrett's WAM accuracy and repeatability study), so the error is where
  # the pose comes from, the stereo ECV descriptors (1.5 mm, 3 degrees above) and the hand-eye
  # calibration: 3 mm per axis, 0.05 rad (3 degrees) about each tool axis, a 10 % log-normal
  # spread of the pads' friction (docs/robot.md, "Execution noise")
  noise: {position_sigma: 0.003, rotation_sigma: 0.05, friction_sigma: 0.1}
labels:
  chunks: 8                    # parallel labeling jobs per object
  # beyond the paper: the labeled 200 and 1000 test grasps of each offline object executed 5
  # times under simulation.noise (p_success, for the calibration), and the labeled ones
  # again at zero, half and double the noise (the label-stability table)
  robust: {trials: 5, test_subset: 1000, noise_scales: [0, 0.5, 1, 2]}
recordings: labeled            # which grasps get a rerun recording: all, labeled or none

# The data of the study (Sec. V-A): 100 successes + 100 failures labeled, 4000 unlabeled.
dataset:
  per_class: 100
  unlabeled: 4000

# The offline study (Sec. V-B): 4 folds x 5 initial training sets of 10, 50 samples added one
# at a time, the paper's grid for n_neighbors and epsilon chosen at the initial step.
study:
  offline: [table_tennis_paddle]
  # selftraining: the baseline of the paper's ref. [20]; ssklr_consistent, klr_sum, ssklr_sum:
  # the other readings of eq. (3) and (1) (see the readings figure; ssklr_sum with random
  # sampling at 0/10/25/50 added only: its selected epsilon / l makes every solve slow);
  # labelspreading(_knn): scikit-learn's LabelSpreading on the joint kernel (random sampling);
  # gaussian_process: GP classification on the joint kernel, the probabilistic baseline
  # (random and uncertainty sampling)
  models: [klr, ssklr, selftraining, ssklr_consistent, klr_sum, ssklr_sum, labelspreading,
           labelspreading_knn, gaussian_process]
  # these models' random-sampling curves at 0/10/25/50 added only (the same queries, fewer
  # fits), their uncertainty-sampling curves at every step
  random_at_checkpoints: [ssklr_consistent, selftraining]
  strategies: [random, uncertainty]
  # beyond the paper, for every model that queries by its model (the main curves only):
  # information density, uncertainty x (mean kernel to the unlabeled set)^beta (beta 0.25:
  # the lowest mean validation error of KLR's density curves in a sweep over 0, 0.25, 0.5,
  # 1, 2, 4 on the smoke scale and over 0 to 2 on this one; docs/findings.md, "beta"), and
  # a family of 5 grasps a round (one robot session): random batches, the 5 most uncertain,
  # a diverse (kernel k-center) batch
  query_strategies: [density]
  density_beta: 0.25
  batch_size: 5
  batch_strategies: [random, uncertainty, diverse]
  # the stabilizing-predictions stopping rule on every curve (Bloodgood and Vijay-Shanker:
  # stop once the mean kappa of successive models on the unlabeled set over the last 3
  # rounds is at least the first threshold; the others a sweep; form: all needs each of
  # the 3 at least the threshold, a stricter rule)
  stopping: {thresholds: [0.99, 0.95, 0.9], window: 3, form: mean}
  folds: 4
  train_sets: 5
  initial: 10
  added: 50
  realizations_per_job: 20     # realizations per curve job: fits of one job share the
                               # unlabeled block (solved in lockstep), so one job for all 20
  solver: newton               # or clarabel: every step by cvxpy/Clarabel (far slower here)
  # beyond the paper: SSKLR's curves again with smaller unlabeled sets (nested subsets of the
  # 4000), for the error-against-u figure
  unlabeled_sizes: [250, 1000]
  # beyond the paper: the soft-label ablation, SSKLR's random-sampling curves again with
  # soft labels that are the simulated labels, this percentage of them flipped (evaluated
  # at 0, 10, 25 and 50 added)
  soft_label_noise: [0, 10, 20, 30, 40]
  # and where the real soft labels' errors do their harm: flips only among the grasps whose
  # real soft label is a success, a failure, or either, at the real soft labels' error rate
  # there; and the real soft labels corrected for the unlabeled set's class prior
  soft_label_variants: [success_flips, failure_flips, class_flips, prior_corrected]
  # the wider grid (KLR and SSKLR chosen again past both of the paper's edges, at 0.125 to
  # 2 times both bandwidths) is its own study: workflow/configs/wide_grid.yaml
  # beyond the paper: these models' curves again with the chordal kernel (positive
  # semidefinite) in place of the geodesic one, with the same hyperparameters (random
  # sampling, at 0/10/25/50 added: the same queries, so the kernel is the only difference)
  kernel_comparison: [klr, ssklr]

# The on-policy evaluation (Sec. V-C): from 20 labeled grasps, 15 more by random (RS) and by
# uncertainty sampling (AS), each executed in SAPIEN when queried; then the 10 hypotheses the
# two models disagree on most are executed; repeated over 10 seeds. The challenger runs
# beside them from the same initial sets and meets RS in the same test.
onpolicy:
  objects: [watering_can, table_tennis_paddle]
  params:
    initial_per_class: 10
    queries: 15
    disagreements: 10
    seeds: 10
    n_neighbors: 30            # K of the paper's Fig. 3
    epsilon: 0.001
    # beyond the paper: the new strategy that reaches random sampling's error in the fewest
    # rounds offline (docs/findings.md, the query strategies), 3 rounds of 5, tested against RS likewise
    challenger: diverse_b5

# The initial models of 4 realizations (one per fold) solved by both solvers (newton and
# cvxpy/Clarabel; -1 checks all 20). SSKLR is checked on a 500-point subsample of the
# unlabeled set: Clarabel's cost grows steeply with it (docs/speed.md; set unlabeled: 4000,
# realizations: 2 to check the full size).
solver_check:
  unlabeled: 500
  realizations: 4
  # ssklr_sum is left out at this scale: Clarabel stops short of the tolerance on it
  # (InsufficientProgress, or |dp| of 1e-4), while Newton's duality gap certifies it
  models: [klr, ssklr, ssklr_consistent, klr_sum]
