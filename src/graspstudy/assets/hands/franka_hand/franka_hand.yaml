# The Franka Emika Hand, a parallel-jaw gripper, as a hand description (graspstudy.sim.hand;
# docs/robot.md, "Hands"). Its geometry, masses and stroke are in the URDF, each number with
# its source there; this file says how the trial drives it. Lengths in m, forces in N.
name: franka_hand
urdf: franka_hand.urdf
# the root link: its origin the flange centre, +z towards the fingers (the approach), +y from
# the right finger towards the left one (the right finger's closing direction)
palm: hand
parts:
  left: [left_finger]
  right: [right_finger]
  palm: [hand]
pads: [left_finger, right_finger]  # rubber tips: simulation.finger_friction; the hand PhysX's 0.3
# the tool frame: the TCP of franka_description, 103.4 mm in front of the flange, between the
# centres of the rubber tips (the 18.5 mm tips span 94.4 to 112.9 mm)
grasp_depth: 0.1034
pregrasp_distance: 0.10
preshape: {joints: []}
# both fingers close from 0 (80 mm open) towards 0.04 m (closed), coupled (close.coupled)
# as the real Hand's are through its one motor: against the object, which stays still until
# the hand has closed, a finger that touches first can only centre the hand by pushing the
# compliant wrist aside
fingers:
  - {part: left, joint: left_finger_joint, closed: 0.04, contact_link: left_finger}
  - {part: right, joint: right_finger_joint, closed: 0.04, contact_link: right_finger}
close:
  # m/s per finger: the width closes at 0.1 m/s, the Hand's top speed (libfranka's
  # Gripper::move); 40 mm take 0.8 s, simulation.close_time
  speed: 0.05
  # the drive follows the closing command within 0.2 mm (damping x speed / stiffness),
  # its force limited to the Hand's continuous grasping force (datasheet: 70 N)
  drive: {stiffness: 5000.0, damping: 20.0, effort: 70.0}
  stall_velocity: 0.001  # m/s: finger joints slower than this for simulation.stall_time stalled
  # a finger that stalls on the object presses with its full force from then on (the Hand's
  # grasp: close at speed, then hold the grasping force)
  on_stall: press
  # the grasping force is held by the motor, not by a lock: the fingers can be pushed open
  # against it
  backdrivable: true
  # the two jaws move as one (one motor, a rack-and-pinion transmission): each engine holds
  # their joints equal, and a jaw stalled on the object makes both press
  coupled: true
