# The flexible_tree of tests/engine_test_models.hpp (lumped mass) as a model file, for the
# generated-code tests: a rigid hub (free r3, prescribed t2) carrying a clamped beam, a second
# beam on a revolute joint at an interior point of the first, and a rigid tip mass on the second.
# Eigenmodes only (attachment_modes: none): attachment_tree.yaml is the same tree with them.
name: flexible_tree
gravity: [0, 0, -9.81]

bodies:
  - name: hub
    type: rigid
    mass: 20.0
    com: [0, 0, 0.05]
    inertia: [1.0, 1.0, 1.5]
  - name: beam1
    type: beam
    mass_model: lumped
    attachment_modes: none
    modes: {axial: 1, torsion: 1, bending_12: 2, bending_13: 2}
    segments:
      - {length: 1.2, E: 7.0e10, G: 2.7e10, rho: 2700, A: 1.0e-3, I2: 1.0e-7, I3: 2.0e-7, J: 3.0e-7,
         k2: 2.0, k3: 2.0, elements: 3}
      - {length: 0.8, E: 7.0e10, G: 2.7e10, rho: 2700, A: 6.0e-4, I2: 0.8e-7, I3: 1.5e-7, J: 2.3e-7,
         k2: 2.0, k3: 2.0, elements: 2}
  - name: beam2
    type: beam
    mass_model: lumped
    attachment_modes: none
    modes: {axial: 1, torsion: 1, bending_12: 2, bending_13: 2}
    segments:
      - {length: 1.5, E: 7.0e10, G: 2.7e10, rho: 2700, A: 1.0e-3, I2: 1.0e-7, I3: 2.0e-7, J: 3.0e-7,
         k2: 2.0, k3: 2.0, elements: 4}
  - name: tip
    type: rigid
    mass: 0.5
    com: [0.05, 0, 0]
    inertia: [1.0e-3, 2.0e-3, 2.0e-3]

joints:
  - name: hub_joint
    parent: ground
    child: hub
    at: [0, 0, 0]
    r3: {mode: free, initial: 0.2, rate: 0.5}
    t2: {mode: prescribed, profile: shake}
  - name: clamp
    parent: hub
    child: beam1
    at: [0.3, 0, 0]
    orientation: {axis: [0, 1, 0], angle: 0.3}
  - name: elbow
    parent: beam1
    child: beam2
    at: 1.4
    r2: {mode: free, initial: 0.4, rate: -0.3}
  - name: tip_joint
    parent: beam2
    child: tip
    at: 1.5

profiles:
  shake: {type: sine, amplitude: 0.05, omega: 3.0}
