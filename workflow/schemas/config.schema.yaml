$schema: "https://json-schema.org/draft/2020-12/schema"
description: graspstudy configuration (config.yaml)
type: object
additionalProperties: false
required: [objects]
properties:
  seed:
    type: integer
    minimum: 0
    default: 0
    description: the seed every random choice of the study derives from
  results:
    type: string
    pattern: "^[A-Za-z0-9_./-]+$"
    default: results
    description: >
      the folder every output of this configuration goes to (relative to the working
      directory, inside it, or an absolute path), so that the results of another
      configuration do not overwrite these; never the working directory, the project or one
      of its tracked folders (docs, src, workflow, ...), and no object is named like one of
      its subfolders (logs, benchmarks, figures, another configuration's folder in it)
  objects:
    type: object
    minProperties: 1
    description: >
      objects to study, by name: a library object (`type` and parameter overrides) or a user
      mesh (`mesh`: path in metres); parameters are checked against the object's builder
    propertyNames:
      pattern: "^[A-Za-z0-9_-]+$"
    additionalProperties:
      type: [object, "null"]
      properties:
        type: {type: string}
        mesh: {type: string}
        density: {type: number, exclusiveMinimum: 0}
        friction: {type: number, exclusiveMinimum: 0}
        parts: {type: array, items: {type: string}}
        unit: {enum: [m, mm, cm]}
        source:
          type: string
          description: >
            objects no one here made: pybullet_random, pybullet's 1000 random objects (the
            optional extra '.[objects]'); with count (and seed, learnable_in) a seeded sample
            of them, one object per member (pybullet_random_NNN), or with index one of them
        count: {type: integer, minimum: 1, description: "with source: the sample's size"}
        seed: {type: integer, minimum: 0, description: "with source: the sample's seed"}
        index: {type: integer, minimum: 0, description: "with source: one object of the set"}
        learnable_in:
          type: string
          description: >
            with source and count: draw only from the objects this learnability table (a
            survey's learnability.csv) marks learnable
  descriptors:
    type: object
    additionalProperties: false
    default: {}
    properties:
      segment_length: {type: number, exclusiveMinimum: 0, default: 0.007}
      feature_angle_deg: {type: number, exclusiveMinimum: 0, maximum: 180, default: 30.0}
      position_noise: {type: number, minimum: 0, default: 0.0015}
      direction_noise_deg: {type: number, minimum: 0, default: 3.0}
      camera_distance: {type: number, exclusiveMinimum: 0, default: 0.6}
      occlusion_tolerance: {type: number, minimum: 0, default: 0.002}
      viewpoints:
        type: array
        minItems: 1
        items: {type: array, items: {type: number}, minItems: 2, maxItems: 2}
        default: [[0, 35], [-40, 35], [40, 35]]
  hand:
    type: object
    default: {}
    additionalProperties: false
    description: >
      the hand that executes the grasps (graspstudy.sim.hand; docs/robot.md, "Hands"): a
      built-in one by name or a user's description file (default the BarrettHand BH8-282),
      and numbers of its description to override
    properties:
      name: {type: string, description: "a built-in hand: the name of a folder of src/graspstudy/assets/hands"}
      file: {type: string, description: a hand description (YAML) beside its URDF}
      preshape: {type: number, minimum: -6.3, maximum: 6.3, description: "the preshape joints' value (the Barrett's spread, rad)"}
      grasp_depth: {type: number, minimum: 0.001, maximum: 0.5, description: m in front of the root link where the tool frame lies}
      pregrasp_distance: {type: number, minimum: 0.001, maximum: 0.5, description: m behind the grasp pose the hand starts}
      close_speed: {type: number, minimum: 0.001, maximum: 20, description: "the closing command's speed (rad/s or m/s)"}
      effort: {type: number, minimum: 0.0001, maximum: 10000, description: "the closing joints' effort limit (N m or N)"}
      follower_effort: {type: number, minimum: 0.0001, maximum: 10000, description: "the follower joints' effort limit (N m or N)"}
      stall_velocity: {type: number, minimum: 0.00001, maximum: 10, description: "finger joints slower than this are stalled (rad/s or m/s)"}
  simulation:
    type: object
    default: {}
    description: >
      physics and grasp-trial parameters overriding graspstudy.sim.trial.DEFAULTS (each key
      is checked there too); every number has a plausible range, in the unit given
    properties:
      timestep: {type: number, minimum: 0.0001, maximum: 0.02, description: "SAPIEN's step, s"}
      solver_position_iterations: {type: integer, minimum: 1, maximum: 255, description: PhysX TGS position iterations}
      solver_velocity_iterations: {type: integer, minimum: 1, maximum: 255, description: PhysX TGS velocity iterations}
      contact_offset: {type: number, minimum: 0.0001, maximum: 0.05, description: "PhysX contact generation distance, m"}
      gravity: {type: number, minimum: 0.1, maximum: 100, description: "m/s^2"}
      finger_friction: {type: number, minimum: 0.01, maximum: 10, description: the finger pads' friction coefficient}
      approach_speed: {type: number, minimum: 0.01, maximum: 5, description: "the guarded approach's speed, m/s"}
      close_time: {type: number, minimum: 0.05, maximum: 10, description: "s at most to close"}
      stall_time: {type: number, minimum: 0.001, maximum: 1, description: "s the fingers stay below the hand's stall velocity: stalled"}
      lift_height: {type: number, minimum: 0.001, maximum: 1, description: "m, straight up"}
      lift_time: {type: number, minimum: 0.01, maximum: 10, description: s}
      shake_time: {type: number, minimum: 0.01, maximum: 10, description: s}
      shake_amplitude: {type: number, minimum: 0.0001, maximum: 0.2, description: "m of oscillating translation"}
      shake_angle: {type: number, minimum: 0.0001, maximum: 1.5, description: "rad of oscillating rotation"}
      shake_frequency: {type: number, minimum: 0.1, maximum: 20, description: Hz}
      hold_time: {type: number, minimum: 0.01, maximum: 5, description: "s with gravity along each of the six hand axes"}
      max_displacement: {type: number, minimum: 0.0001, maximum: 1, description: "m the object may move relative to the hand and still hold"}
      max_rotation: {type: number, minimum: 0.001, maximum: 3.15, description: "rad the object may turn relative to the hand and still hold"}
      lost_time: {type: number, minimum: 0.001, maximum: 5, description: "s without any contact: dropped"}
      max_speed: {type: number, minimum: 0.1, maximum: 1000, description: "m/s: faster means the simulation exploded"}
      record_every: {type: integer, minimum: 1, maximum: 1000, description: steps per recorded frame}
      max_steps: {type: integer, minimum: 100, maximum: 1000000, description: "steps a trial may plan at most (approach to the end of the hold test, at the engine's timestep)"}
      noise:
        type: object
        description: the noisy executions' standard deviations
        properties:
          position_sigma: {type: number, minimum: 0, maximum: 0.1, description: "wrist position, m"}
          rotation_sigma: {type: number, minimum: 0, maximum: 3.141592653589793, description: "wrist rotation, rad"}
          friction_sigma: {type: number, minimum: 0, maximum: 2, description: "log-sd of the pads' friction"}
      mujoco:
        type: object
        description: MuJoCo's own settings (docs/robot.md, "The second engine")
        properties:
          timestep: {type: number, minimum: 0.00001, maximum: 0.01, description: "MuJoCo's step, s"}
          impratio: {type: number, minimum: 1, maximum: 1000, description: frictional-to-normal impedance ratio}
          torsional_friction: {type: number, minimum: 0, maximum: 0.1, description: "m, torsional coefficient"}
          iterations: {type: integer, minimum: 1, maximum: 10000, description: constraint solver iterations}
          noslip_iterations: {type: integer, minimum: 0, maximum: 1000, description: "MuJoCo's no-slip post-pass iterations"}
          solref: {type: array, description: "[time constant (s, 2e-5 to 1, at least two timesteps), damping ratio (0.1 to 10)]"}
          solimp: {type: array, description: "[dmin, dmax (1e-4 to 0.9999, dmin <= dmax), width (m, 1e-6 to 0.1)]"}
  labels:
    type: object
    additionalProperties: false
    default: {}
    properties:
      chunks: {type: integer, minimum: 1, default: 8, description: parallel labeling jobs per object}
      robust:
        type: [object, "null"]
        default: null
        additionalProperties: false
        required: [trials, test_subset]
        description: >
          robust labels of each offline object: its labeled grasps and test_subset of its test
          hypotheses each executed trials times under simulation.noise (p_success and its
          standard error, results/{object}/robust_labels.parquet); null: none
        properties:
          trials: {type: integer, minimum: 1, description: noisy executions per grasp}
          test_subset: {type: integer, minimum: 0, description: test hypotheses (a fixed-seed sample)}
          noise_scales:
            type: array
            items: {type: number, minimum: 0}
            description: >
              the label-stability sweep (default [0, 0.5, 1, 2]): the labeled grasps again at
              simulation.noise times each scale (1 is the main robust labels; 0 runs each
              grasp once, the nominal execution, which must repeat its label)
  learnability:
    type: object
    additionalProperties: false
    default: {}
    description: >
      which objects the hypotheses and the hand can learn on (results/learnability.csv)
    properties:
      hypotheses:
        type: [integer, "null"]
        minimum: 2
        default: null
        description: >
          the hypotheses per object of the study the held shares are judged for (a survey
          labels fewer); null: hypotheses.count
      survey:
        type: boolean
        default: false
        description: >
          a survey labels its objects only: no datasets, recordings or closure table for the
          objects nothing learns on (they need not hold the protocol's labeled set)
  engines:
    type: object
    additionalProperties: false
    default: {}
    description: >
      the second physics engine's labels of the same grasps and their agreement with the
      study's (results/engine_agreement.csv)
    properties:
      second:
        enum: [sapien, mujoco, null]
        default: null
        description: the engine to compare with; null is the one simulation.engine is not
      objects:
        type: array
        items: {type: string}
        description: >
          objects whose labeled and test grasps are labeled in the second engine. Default:
          the offline and on-policy objects; [] runs no comparison
      test_subset:
        type: integer
        minimum: 0
        description: >
          test hypotheses labeled too (the robust labels' fixed sample). Default:
          labels.robust.test_subset, or 1000 without robust labels
      replays:
        type: integer
        minimum: 0
        default: 2
        description: disagreements per direction recorded in both engines, per object
  recordings:
    enum: [all, labeled, none]
    default: labeled
    description: which executed grasps get a rerun recording
  dataset:
    type: object
    additionalProperties: false
    default: {}
    properties:
      per_class: {type: integer, minimum: 1, default: 100, description: successes (and failures) in the labeled set}
      unlabeled: {type: integer, minimum: 0, default: 4000, description: size of the unlabeled set}
  study:
    type: object
    additionalProperties: false
    default: {}
    properties:
      offline:
        type: array
        items: {type: string}
        description: >
          objects of the offline study (Sec. V-B); each must be under objects. Default: the
          paddle if it is configured, else the first configured object
      models:
        type: array
        items:
          enum: [klr, ssklr, selftraining, ssklr_consistent, ssklr_weighted, klr_sum, ssklr_sum,
                 labelspreading, labelspreading_knn, gaussian_process]
        minItems: 1
        default: [klr, ssklr, selftraining]
      strategies:
        type: array
        items: {enum: [random, uncertainty]}
        minItems: 1
        default: [random, uncertainty]
        description: the paper's strategies, run for every model and every analysis
      query_strategies:
        type: array
        items: {enum: [density]}
        uniqueItems: true
        default: []
        description: >
          beyond the paper, main curves only, for every model that queries by its model (not
          ssklr_sum and LabelSpreading): density, uncertainty times representativeness (the
          mean kernel to the unlabeled set) to the power study.density_beta
      density_beta: {type: number, minimum: 0, default: 0.25, description: "information density's power of representativeness (0: uncertainty sampling; 0.25 from the sweep in docs/findings.md, \"beta\")"}
      batch_size:
        type: integer
        minimum: 1
        default: 1
        description: >
          beyond the paper: from 2, a family of main curves that add this many grasps a
          round (one robot session), one per strategy of study.batch_strategies, for the
          same models as study.query_strategies; study.added must be a multiple of it
      batch_strategies:
        type: array
        items: {enum: [random, uncertainty, diverse]}
        uniqueItems: true
        default: [random, uncertainty, diverse]
        description: >
          the batch family: random batches, the b most uncertain (top-b), and diverse (a
          kernel k-center batch among the 10 b most uncertain)
      stopping:
        type: object
        additionalProperties: false
        default: {}
        description: >
          the stabilizing-predictions stopping rule, applied to every curve evaluated at
          every round: stop once the mean of the last window kappas (Cohen's, between
          successive models' labels of the unlabeled set) is at least the threshold; the
          first threshold is the rule's (the figure's), the others a sweep
        properties:
          thresholds:
            type: array
            items: {type: number, exclusiveMinimum: 0, maximum: 1}
            minItems: 1
            default: [0.99, 0.95, 0.9]
          window: {type: integer, minimum: 1, default: 3}
          form:
            enum: [mean, all]
            default: mean
            description: >
              mean: the mean of the last window kappas (Bloodgood and Vijay-Shanker's rule);
              all: each of them (stricter)
      folds: {type: integer, minimum: 2, default: 4, description: validation folds}
      train_sets: {type: integer, minimum: 1, default: 5, description: initial training sets per fold}
      initial: {type: integer, minimum: 2, default: 10, description: size of each initial training set}
      added: {type: integer, minimum: 0, default: 50, description: samples added per curve}
      realizations_per_job: {type: integer, minimum: 1, default: 20, description: "realizations per curve job (their SSKLR fits are solved in lockstep: more per job is faster per realization)"}
      solver:
        enum: [newton, clarabel]
        default: newton
        description: >
          the solver of every curve step: newton (fast, exact, certified by its duality gap)
          or clarabel (cvxpy/Clarabel, the convex-solver reference: hours at paper scale)
      unlabeled_sizes:
        type: array
        items: {type: integer, minimum: 1}
        default: []
        description: >
          smaller unlabeled sets (nested subsets of dataset.unlabeled) on which SSKLR's curves
          are run again, for the error-against-u figure; needs ssklr under study.models
      selection_score:
        enum: [error, log_loss, brier]
        default: error
        description: >
          the mean validation score the paper's-grid selection (and the nested one)
          minimises at the initial step: error, the paper's 0-1 error; log_loss or brier, a
          proper scoring rule, which an uninformative p = 1/2 everywhere does not win (the
          selection JSON then also says what each score would choose); the wider grid is
          chosen by error
      nested_selection:
        type: [array, "null"]
        items: {enum: [klr, ssklr, selftraining, ssklr_consistent, ssklr_weighted, klr_sum, ssklr_sum]}
        default: null
        description: >
          models (of study.models) that also get the honest nested selection, which chooses
          per fold without seeing it, beside the paper's (about three times its cost); null:
          those of klr, ssklr and selftraining that are under study.models
      soft_label_noise:
        type: array
        items: {type: integer, minimum: 0, maximum: 100}
        uniqueItems: true
        default: []
        description: >
          the soft-label ablation: SSKLR's curves (random sampling, its selected
          hyperparameters) again with soft labels that are the simulated labels, this
          percentage of them flipped (0: the true labels); needs ssklr under study.models
      soft_label_variants:
        type: array
        items: {enum: [success_flips, failure_flips, class_flips, prior_corrected]}
        uniqueItems: true
        default: []
        description: >
          the ablation's variants (random sampling, SSKLR's selected hyperparameters): the
          simulated labels flipped only among the grasps whose real net soft label is a
          success (success_flips), a failure (failure_flips) or either (class_flips), each at
          the real soft labels' error rate there in the same fit; or the real soft labels with
          each class's mass scaled for the unlabeled set's true class prior (prior_corrected);
          needs ssklr under study.models
      wide_replicated:
        type: object
        additionalProperties: false
        default: {}
        description: >
          beyond the paper: the wider grid taken apart over study.replicates replicates
          (replicate 0 the main dataset): each arm chosen by nested selection over its own
          grid and bandwidth multipliers, its honest validation scores at the initial labels
          compared with its baseline arms', paired over replicates
          (results/claims_wide_replicated.csv)
        properties:
          arms:
            type: object
            default: {}
            description: >
              name -> an arm: a model on a kernel (joint, or two_hop, K K / n over the
              object's hypotheses) with its bandwidth multipliers and axes (epsilon; K and
              lambda for the SSKLR models), fixed before the run
            additionalProperties:
              type: object
              additionalProperties: false
              required: [model, bandwidth_scale, epsilon]
              properties:
                model: {enum: [klr, ssklr, ssklr_weighted]}
                kernel: {enum: [joint, two_hop], default: joint}
                bandwidth_scale:
                  type: array
                  items: {type: number, exclusiveMinimum: 0}
                  minItems: 1
                  uniqueItems: true
                epsilon:
                  type: array
                  items: {type: number, exclusiveMinimum: 0}
                  minItems: 1
                n_neighbors:
                  type: array
                  items: {type: integer, minimum: 0}
                  minItems: 1
                unlabeled_weight:
                  type: array
                  items: {type: number, exclusiveMinimum: 0}
                  minItems: 1
          comparisons:
            type: array
            default: []
            description: "[arm, baseline arm] pairs, each judged arm minus baseline"
            items:
              type: array
              items: {type: string}
              minItems: 2
              maxItems: 2
      replicates:
        type: integer
        minimum: 1
        default: 1
        description: >
          independent replicates of the offline study: each (after the first, the main study)
          draws its own labeled, unlabeled and test sets, folds and initial sets, selects its
          own hyperparameters and runs the curves of study.replicate_models; from 2 on, the
          headline comparisons are tested paired over replicates (results/replicates.csv)
      replicate_models:
        type: [array, "null"]
        items:
          enum: [klr, ssklr, selftraining, ssklr_consistent, ssklr_weighted, klr_sum, ssklr_sum]
        uniqueItems: true
        default: null
        description: >
          the models of every replicate (each must be under study.models), with every
          strategy of study.strategies; null: those of klr and ssklr under study.models; []:
          no replicate curves (the replicates' datasets serve study.wide_replicated alone)
      across_objects:
        type: [array, "null"]
        items: {type: string}
        uniqueItems: true
        default: null
        description: >
          the objects whose replicates (study.replicate_models with study.strategies, the
          main curves as replicate 0) enter the comparison across objects: from 2 objects and
          2 replicates on, results/objects.csv (each object's mean difference over its
          replicates, pooled by random effects) and figures/objects_forest; null: those of
          study.offline. An object here but not offline gets only these curves
      random_at_checkpoints:
        type: array
        items: {enum: [klr, ssklr, selftraining, ssklr_consistent, ssklr_weighted, klr_sum]}
        uniqueItems: true
        default: []
        description: >
          models (of study.models) whose random-sampling curves are evaluated at 0, 10, 25
          and 50 added only (the same queries: random sampling does not use the model in
          between), to save time; uncertainty sampling always runs every step
      wide_grid:
        type: object
        additionalProperties: false
        default: {}
        description: >
          beyond the paper: the headline models' hyperparameters chosen again, by the same
          protocol, on a grid past both of the paper's edges (graspstudy.study.selection.
          WIDE_GRID), their curves run with that choice and every claim judged under both
          grids
        properties:
          models:
            type: array
            items: {enum: [klr, ssklr, ssklr_weighted]}
            uniqueItems: true
            default: []
            description: >
              models chosen again on the wider grid (those under study.models); [] skips it
              (workflow/configs/wide_grid.yaml runs it)
          bandwidth_scale:
            type: array
            items: {type: number, exclusiveMinimum: 0}
            minItems: 1
            uniqueItems: true
            default: [0.125, 0.25, 0.5, 1.0, 2.0]
            description: >
              multipliers of both bandwidths (sigma_s, sigma_r; 1 is the paper's): each
              one other than 1 is a Gram of its own
          klr:
            type: object
            additionalProperties: false
            default: {}
            properties:
              epsilon: &wide_epsilon
                type: array
                items: {type: number, exclusiveMinimum: 0}
                minItems: 1
                uniqueItems: true
                default: [1000.0, 100.0, 10.0, 1.0, 0.1, 0.01, 0.001, 0.0001, 0.00001]
          ssklr:
            type: object
            additionalProperties: false
            default: {}
            properties:
              epsilon:
                <<: *wide_epsilon
                default: [1000.0, 100.0, 10.0, 1.0, 0.1, 0.01, 0.001]
                description: >
                  below 1e-3 each SSKLR fit costs 10 to 40 times more; the paper's grid has
                  SSKLR at 1e-4
              n_neighbors:
                type: array
                items: {type: integer, minimum: 0}
                minItems: 1
                uniqueItems: true
                default: [1, 3, 10, 30, 50, 100]
              unlabeled_weight:
                type: array
                items: {type: number, exclusiveMinimum: 0}
                minItems: 1
                uniqueItems: true
                default: [0.03, 0.1, 0.3, 1.0, 3.0]
                description: lambda, the weight of the soft-labeled term (1 is the paper's)
      kernel_comparison:
        type: array
        items: {enum: [klr, ssklr, selftraining, ssklr_consistent, ssklr_weighted, klr_sum, ssklr_sum]}
        default: [klr, ssklr]
        description: >
          models whose curves are run again with the PSD chordal kernel in place of the
          paper's geodesic one, with random sampling at the checkpoints (each must be under
          study.models); [] skips the comparison
  solver_check:
    type: object
    additionalProperties: false
    default: {}
    description: >
      each realization's initial models of eq. (3) (KLR, SSKLR and their readings) solved by
      both solvers; a disagreement beyond
      |dR| <= 1e-6 max(1, |R|) or |dp| <= 1e-4 fails the run
    properties:
      unlabeled: {type: integer, minimum: 0, default: 500, description: unlabeled points in the SSKLR check}
      realizations: {type: integer, minimum: -1, default: -1, description: "how many, spread over the folds (-1 all)"}
      models:
        type: [array, "null"]
        items: {enum: [klr, ssklr, ssklr_consistent, klr_sum, ssklr_sum]}
        default: null
        description: >
          the models checked (each must be under study.models); null: every model of eq. (3)
          under study.models
  onpolicy:
    type: object
    additionalProperties: false
    default: {}
    properties:
      objects:
        type: array
        items: {type: string}
        description: >
          objects of the on-policy evaluation (Sec. V-C). Default: the watering can if it is
          configured, else none
      params:
        type: object
        additionalProperties: false
        default: {}
        properties:
          initial_per_class: {type: integer, minimum: 1, default: 10}
          queries: {type: integer, minimum: 1, default: 15}
          disagreements: {type: integer, minimum: 1, default: 10}
          seeds: {type: integer, minimum: 1, default: 10}
          n_neighbors: {type: integer, minimum: 0, default: 30}
          epsilon: {type: number, exclusiveMinimum: 0, default: 0.001}
          challenger:
            type: ["null", string]
            pattern: "^(density|(random|uncertainty|diverse)_b[0-9]+)$"
            default: null
            description: >
              beyond the paper: a strategy run beside RS and AS from the same initial sets
              (density, or a batch of b a round: diverse_b5, uncertainty_b5, random_b5, each
              batch executed in SAPIEN when asked for), tested against RS by the paper's test;
              queries must be whole rounds
          beta: {type: number, minimum: 0, default: 0.25, description: "the challenger's density power (challenger: density), as study.density_beta"}
  cold_start:
    type: object
    additionalProperties: false
    default: {}
    description: >
      beyond the paper: robots from their first grasp (graspstudy cold-start): from zero
      labels on each object's pool (every hypothesis but the test set, at its natural success
      rate), every execution counted; each arm's model on the study's selection of it
    properties:
      objects:
        type: array
        items: {type: string}
        default: []
        description: objects of study.offline to run it on (none by default)
      seeds: {type: integer, minimum: 2, default: 10, description: robots per arm (the unit)}
      executions: {type: integer, minimum: 2, default: 80, description: executions per robot}
      top: {type: integer, minimum: 1, default: 10, description: the top-k whose held share is read}
      arms:
        type: object
        default: {}
        description: >
          arm name -> model (one of study.models), strategy (random, uncertainty, density,
          diverse, greedy, ucb, thompson: the last two the GP's), start (cold, or balanced: the
          paper's 10 + 10 found by random executions, counted), exploration until both classes
          are seen (random, k_center), beta (density's power), ucb_beta (GP-UCB's width),
          batch (grasps picked a round, executed before the model is fit again; default 1)
        additionalProperties:
          type: object
          additionalProperties: false
          required: [model, strategy]
          properties:
            model: {type: string}
            strategy: {enum: [random, uncertainty, density, diverse, greedy, ucb, thompson]}
            start: {enum: [cold, balanced]}
            exploration: {enum: [random, k_center]}
            beta: {type: number, minimum: 0}
            ucb_beta: {type: number, minimum: 0}
            batch: {type: integer, minimum: 1}
      baseline: {type: [string, "null"], default: null, description: the arm the others are tested against}
      at:
        type: array
        items: {type: integer, minimum: 1}
        default: [20, 40]
        description: the executions at which the arms are tested against the baseline (and the last)
  hypotheses:
    type: object
    additionalProperties: false
    default: {}
    properties:
      count: {type: integer, minimum: 2, default: 6000}
      file:
        type: [string, "null"]
        default: null
        description: >
          hypotheses from another sampler instead of the paper's ECV pairs: a Parquet or CSV
          file of poses per object ({object} its name) with columns x, y, z, qw, qx, qy, qz
          (object frame, metres, scalar-first unit quaternion; a scalar-last file is
          reordered by name), optionally id and the pair columns; a seeded sample of count
          rows is taken. The pair parameters below then do not apply
      coplanarity_tolerance_deg: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 90,
                                  default: 10.0}
      min_distance: {type: number, exclusiveMinimum: 0, default: 0.01}
      max_distance: {type: number, exclusiveMinimum: 0, default: 0.12}
      min_spread_deg: {type: number, minimum: 0, exclusiveMaximum: 90, default: 20.0}
