# A copy of models/kane_beam.yaml for examples/embed/, with one short scenario (the example runs
# the first scenario of its model file by default).
#
# Kane, Ryan and Banerjee (1987) rotating beam, the reference of the paper (formulation note,
# section 4): a uniform cantilever clamped to a hub of radius 0 that spins about an axis normal
# to the beam with the spin-up profile of the paper's eq. 52 (6 rad/s replaced by the rate).
#
# Assumptions (not given by the source, stated here):
#  - The hub is a small rigid body (1 kg, inertia 0.01 kg m^2 about each axis). With the hub
#    angle prescribed its inertia changes the driving torque only, never the beam's motion.
#  - G = 2.7e10 N/m^2 (nu ~ 0.3 with E = 7e10); the note gives no shear modulus. It is not used
#    while torsion: 0 and k2 = k3 = 0, but keeps the section complete.
#  - J = 4e-7 m^4 = I2 + I3 (circular-like section); unused while torsion: 0.
#  - k2 = k3 = 0: no shear deformation (Euler-Bernoulli), like Kane's beam.
#  - 10 elements, lumped mass (the paper's model), 2 axial, 3 + 3 bending modes. The axial modes
#    carry the axial force that geometric stiffening needs (formulation note 3.4).
#  - No gravity: the beam spins in a horizontal plane (or in space).
# Frames: the hub turns about world z (its joint's r3); the beam lies along the hub's n1, so
# bending_12 (u2) is in the plane of rotation and bending_13 (u3) is out of it.
name: kane_beam
gravity: [0, 0, 0]
options:
  geometric_stiffening: true

bodies:
  - name: hub
    type: rigid
    mass: 1.0                      # kg, assumed
    com: [0, 0, 0]
    inertia: [0.01, 0.01, 0.01]    # kg m^2, assumed
  - name: beam
    type: beam
    mass_model: lumped
    modal_damping: 0.0
    modes: {axial: 2, torsion: 0, bending_12: 3, bending_13: 3}
    segments:
      # EA = 2.8e7 N, EI = 1.4e4 N m^2, rho A = 1.2 kg/m (formulation note, section 4)
      - {length: 10.0, E: 7.0e10, G: 2.7e10, rho: 3000.0, A: 4.0e-4, I2: 2.0e-7, I3: 2.0e-7,
         J: 4.0e-7, k2: 0.0, k3: 0.0, elements: 10}

joints:
  - name: hub_joint
    parent: ground
    child: hub
    at: [0, 0, 0]
    r3: {mode: prescribed, profile: hub_angle}   # spin about world z; all other DOFs locked
  - name: clamp
    parent: hub
    child: beam
    at: [0, 0, 0]                  # hub radius 0: the beam's root is on the spin axis
    # r1..t3 all locked (the default): the beam is clamped to the hub

profiles:
  # Paper eq. 52: the spin rate rises smoothly from 0 to `rate` over `duration`, then stays.
  hub_angle: {type: spin_up, rate: 6.0, duration: 15.0}

sensors:
  - {name: tip, type: deflection, body: beam}   # u1, u2, u3 of the tip in the hub-fixed frame

scenarios:
  # The paper's spin-up (eq. 52) to 4 rad/s, just above the first bending frequency (3.80 rad/s),
  # in 10 s instead of 15: the beam bends back in the plane of rotation (tip u2 = -0.62 m at
  # t = 4.9 s, mid spin-up), straightens as the hub's acceleration ends, and geometric stiffening
  # keeps it stable. About 10^5 evaluations of
  # b and f; faster spin-ups bend the beam past the small-deformation limit (10 % of its length).
  short:
    t_end: 10.0
    output_dt: 0.01
    rtol: 1.0e-8
    atol: 1.0e-10
    profiles: {hub_angle: {type: spin_up, rate: 4.0, duration: 10.0}}
