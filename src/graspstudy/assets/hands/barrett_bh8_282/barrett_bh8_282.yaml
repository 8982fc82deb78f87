# The BarrettHand BH8-282 as a hand description (graspstudy.sim.hand; docs/robot.md, "Hands").
# Its geometry, masses and joint ranges are in the URDF, each number with its source there;
# this file says how the trial drives it. Lengths in m, angles in rad, torques in N m.
name: barrett_bh8_282
urdf: barrett_bh8_282.urdf
# the root link: its origin the centre of the palm surface, +z out of the palm (the approach),
# +y from finger 3 (the thumb) towards fingers 1 and 2 (the closing direction)
palm: palm
# the hand parts contacts are counted by (held: two fingers, or a finger and the palm); the
# spread knuckles sit on the palm and count as it
parts:
  f1: [f1_proximal_link, f1_distal_link]
  f2: [f2_proximal_link, f2_distal_link]
  f3: [f3_proximal_link, f3_distal_link]
  palm: [palm, f1_knuckle, f2_knuckle, f3_knuckle]
# the links SAPIEN gives the finger pads' material (simulation.finger_friction); the rest keep
# PhysX's default (0.3). MuJoCo gives each finger part's links the pads' friction and the palm
# part's the palm's, so the knuckles differ between the engines (docs/robot.md, "Hands").
pads: [f1_knuckle, f1_proximal_link, f1_distal_link, f2_knuckle, f2_proximal_link,
       f2_distal_link, f3_knuckle, f3_proximal_link, f3_distal_link]
# the tool frame: the grasp centre this far in front of the palm on its axis, deep enough that
# the fingers envelop an edge rather than pinch it with their tips (the fingertips of the
# closing hand meet 0.135 m in front: tests/sim/barrett_numbers.py, grasp_centre_depth)
grasp_depth: 0.09
pregrasp_distance: 0.10  # the hand starts this far behind the grasp pose, along -z
# the preshape: fingers 1 and 2 turn about the palm normal (coupled), 0 .. pi
preshape:
  joints: [f1_spread, f2_spread]
  value: 0.0
  range: [0.0, 3.1416]
  drive: {stiffness: 20.0, damping: 0.2, effort: 2.0}
# each finger's flexion (proximal) joint closes from 0 towards `closed` (the URDF's upper limit);
# its distal joint follows at closed / closed of the proximal (0.84 / 2.44, about a third)
fingers:
  - {part: f1, joint: f1_proximal, closed: 2.44, contact_link: f1_proximal_link,
     follower: f1_distal, follower_closed: 0.84}
  - {part: f2, joint: f2_proximal, closed: 2.44, contact_link: f2_proximal_link,
     follower: f2_distal, follower_closed: 0.84}
  - {part: f3, joint: f3_proximal, closed: 2.44, contact_link: f3_proximal_link,
     follower: f3_distal, follower_closed: 0.84}
close:
  speed: 3.0  # rad/s of the proximal command
  drive: {stiffness: 10.0, damping: 0.1, effort: 1.5}  # limited effort of the flexion motors
  follower_drive: {stiffness: 2.0, damping: 0.02, effort: 0.5}
  stall_velocity: 0.05  # rad/s: finger joints slower than this for simulation.stall_time stalled
  # TorqueSwitch: a finger whose proximal joint stalls with its proximal link on the object
  # is blocked, and from then on its distal link closes on alone
  on_stall: breakaway
  # the BH8's worm drives are not backdrivable: a stalled finger cannot be pushed open
  backdrivable: false
