# The paper's real-world task (Sec. VI-B, Fig. 1 and 4): a DARKO-like mobile manipulator, a base
# driving along the shelf (x) with a 7-DoF Panda-class arm (scenes/darko/darko.urdf), places a
# small container into a slot 10 mm wider than it (5 mm per side) between two larger containers.
#
# Units: metres and radians; z up, the floor at z = 0, the shelf front facing the robot at
# y = 0.60. Joint order (the URDF's depth-first order): base_x, panda_joint1 .. panda_joint7.
name: darko-shelf
description: >-
  DARKO-like 8-DoF mobile manipulator carrying a 0.30 x 0.20 x 0.147 m container from a pallet
  into a 0.31 m slot between two larger containers on a shelf.
dimension: 8
# No bounds: a robot scene's bounds are the URDF joint limits (base_x +-0.6 m, the Panda's
# published limits).
#
# Start: the container just lifted off the pallet (bottom 20 mm above it), the base at
# x = -0.45 next to the pallet. Goal: the container entering the slot, its back face 10 mm
# past the large containers' front faces, 5 mm from each, 30 mm above the board. Both were
# found by damped least-squares IK for the tool centre point (TCP pointing down); the tests
# check the container poses and clearances they produce. Why entering and not deeper: with the
# goal 20 mm into the slot, AIT* and BIT* found no path in 1 s in 10 of 10 seeds here (5 mm
# lets them); every straight joint-space edge out of the slot must keep the container within
# 5 mm while it leaves, and that cone of directions narrows with the depth.
start: [-0.45, 1.757202469, 1.271028998, -0.022815714, -1.712388277, 0.137471559, 2.981862025,
        0.829322684]
goal:
  state: [0.15, 0.065344981, -0.161964283, -0.065550245, -2.510433101, -0.014828818,
          2.348755658, -0.774340280]
  tolerance: 0.001
# Motions are checked state by state (motion_check: discrete, what robot scenes use) at joint
# steps of at most 0.0018. No point of the robot or the container moves farther than
# L * step per step, with L = 2.70445 m/rad (robot/motion_bound.h derives the bound from the
# URDF), so a step moves every point at most 4.87 mm: less than the 5 mm clearance.
resolution: 0.0018
time_limit: 1.0
robot:
  urdf: darko/darko.urdf
  # Held by the gripper's TCP, fingers 20 mm into the handle at its top centre.
  carried: {label: small container, link: panda_tcp, size: [0.30, 0.20, 0.147],
            xyz: [0.0, 0.0, 0.0535], color: [0.55, 0.56, 0.58]}
  world:
    - {label: floor, size: [6.0, 6.0, 0.05], xyz: [0.0, 0.0, -0.025], color: [0.86, 0.86, 0.84]}
    # Shelf: 1.6 m wide, 0.5 m deep, boards with tops at 0.10, 0.60, 1.25 and 1.80 m.
    - {label: shelf post front left, size: [0.04, 0.04, 1.80], xyz: [-0.78, 0.62, 0.90], color: [0.20, 0.33, 0.62]}
    - {label: shelf post front right, size: [0.04, 0.04, 1.80], xyz: [0.78, 0.62, 0.90], color: [0.20, 0.33, 0.62]}
    - {label: shelf post back left, size: [0.04, 0.04, 1.80], xyz: [-0.78, 1.08, 0.90], color: [0.20, 0.33, 0.62]}
    - {label: shelf post back right, size: [0.04, 0.04, 1.80], xyz: [0.78, 1.08, 0.90], color: [0.20, 0.33, 0.62]}
    - {label: shelf board 1, size: [1.60, 0.50, 0.03], xyz: [0.0, 0.85, 0.085], color: [0.80, 0.62, 0.38]}
    - {label: shelf board 2, size: [1.60, 0.50, 0.03], xyz: [0.0, 0.85, 0.585], color: [0.80, 0.62, 0.38]}
    - {label: shelf board 3, size: [1.60, 0.50, 0.03], xyz: [0.0, 0.85, 1.235], color: [0.80, 0.62, 0.38]}
    - {label: shelf board 4, size: [1.60, 0.50, 0.03], xyz: [0.0, 0.85, 1.785], color: [0.80, 0.62, 0.38]}
    # The two large containers (0.40 x 0.30 x 0.28 m) on board 2, fronts at y = 0.62, leave the
    # slot x in [-0.005, 0.305]: 0.31 m for the 0.30 m container.
    - {label: large container left, size: [0.40, 0.30, 0.28], xyz: [-0.205, 0.77, 0.74], color: [0.16, 0.42, 0.72]}
    - {label: large container right, size: [0.40, 0.30, 0.28], xyz: [0.505, 0.77, 0.74], color: [0.16, 0.42, 0.72]}
    - {label: container board 1 left, size: [0.40, 0.30, 0.28], xyz: [-0.45, 0.80, 0.24], color: [0.16, 0.42, 0.72]}
    - {label: container board 1 right, size: [0.40, 0.30, 0.28], xyz: [0.30, 0.80, 0.24], color: [0.16, 0.42, 0.72]}
    - {label: container board 3, size: [0.40, 0.30, 0.28], xyz: [-0.30, 0.80, 1.39], color: [0.16, 0.42, 0.72]}
    # A Euro pallet beside the shelf, and a container stack on it next to the pick place.
    - {label: pallet, size: [0.80, 1.20, 0.144], xyz: [-1.25, 0.0, 0.072], color: [0.72, 0.55, 0.32]}
    - {label: pallet container stack, size: [0.40, 0.30, 0.42], xyz: [-1.40, 0.35, 0.354], color: [0.16, 0.42, 0.72]}
