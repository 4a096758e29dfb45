# Stiff case: the Kane beam (models/kane_beam.yaml) of a material 1000 times stiffer (E, G x 1000):
# every natural frequency x 31.6, the deflections 1000 times smaller.
# Same scenarios as the original; not code-generated (a subfolder of models/).
name: kane_beam_stiff1000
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
      - {length: 10.0, E: 7.0e13, G: 2.7e13, rho: 3000.0, A: 4.0e-4, I2: 2.0e-7, I3: 2.0e-7,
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
  spin_up_6:
    t_end: 30.0
    output_dt: 0.01
    rtol: 1.0e-8
    atol: 1.0e-10
    profiles: {hub_angle: {type: spin_up, rate: 6.0, duration: 15.0}}
  spin_up_4:
    t_end: 30.0
    output_dt: 0.01
    rtol: 1.0e-8
    atol: 1.0e-10
    profiles: {hub_angle: {type: spin_up, rate: 4.0, duration: 15.0}}
  spin_up_10:
    t_end: 30.0
    output_dt: 0.01
    rtol: 1.0e-8
    atol: 1.0e-10
    profiles: {hub_angle: {type: spin_up, rate: 10.0, duration: 15.0}}
  # Without geometric stiffening the beam spun above its first bending frequency (3.80 rad/s)
  # has negative effective stiffness and its deflection diverges (formulation note, section 1).
  spin_up_6_no_stiffening:
    t_end: 30.0
    output_dt: 0.01
    rtol: 1.0e-8
    atol: 1.0e-10
    geometric_stiffening: false
    profiles: {hub_angle: {type: spin_up, rate: 6.0, duration: 15.0}}
  spin_up_4_no_stiffening:
    t_end: 30.0
    output_dt: 0.01
    rtol: 1.0e-8
    atol: 1.0e-10
    geometric_stiffening: false
    profiles: {hub_angle: {type: spin_up, rate: 4.0, duration: 15.0}}
  spin_up_10_no_stiffening:
    t_end: 30.0
    output_dt: 0.01
    rtol: 1.0e-8
    atol: 1.0e-10
    geometric_stiffening: false
    profiles: {hub_angle: {type: spin_up, rate: 10.0, duration: 15.0}}
