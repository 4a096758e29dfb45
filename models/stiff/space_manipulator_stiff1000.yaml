# Stiff case: the space manipulator (models/space_manipulator.yaml) of a material 1000 times stiffer
# (E, G x 1000): every natural frequency x 31.6.
# Same scenarios as the original; not code-generated (a subfolder of models/).
name: space_manipulator_stiff1000
gravity: [0, 0, 0]
options:
  geometric_stiffening: true

bodies:
  - name: link1
    type: rigid
    mass: 8.499                      # kg, assumed (see above)
    com: [4.0, 0, 0]
    inertia: [4.87e-3, 45.33, 45.33]  # kg m^2 about the centre of mass, assumed
    points: {tip: [8.0, 0, 0]}
  - name: link2
    type: rigid
    mass: 8.499
    com: [4.0, 0, 0]
    inertia: [4.87e-3, 45.33, 45.33]
    points: {tip: [8.0, 0, 0]}
  - name: flex
    type: beam
    mass_model: lumped
    modal_damping: 0.0
    modes: {axial: 2, torsion: 1, bending_12: 3, bending_13: 3}
    segments:
      # B1 (paper Sec. V)
      - {length: 2.6666666666666667, E: 6.895e13, G: 2.6519e13, rho: 2766.67, A: 3.84e-4,
         I2: 1.50e-7, I3: 1.50e-7, J: 2.2e-7, k2: 2.09, k3: 2.09, elements: 4}
      # B2: assumed equal to B1 in section, 5 1/3 m long (see above)
      - {length: 5.3333333333333333, E: 6.895e13, G: 2.6519e13, rho: 2766.67, A: 3.84e-4,
         I2: 1.50e-7, I3: 1.50e-7, J: 2.2e-7, k2: 2.09, k3: 2.09, elements: 8}

joints:
  - name: joint1
    parent: ground
    child: link1
    at: [0, 0, 0]
    r2: {mode: prescribed, profile: psi1}
  - name: joint2
    parent: link1
    child: link2
    at: tip
    r3: {mode: prescribed, profile: psi2}
  - name: joint3
    parent: link2
    child: flex
    at: tip
    r3: {mode: prescribed, profile: psi3}

profiles:
  # Deployment, paper eqs. 49-51 (T = 15 s); the scenarios below rebind these.
  psi1: {type: smooth_ramp, from: 3.141592653589793, to: 1.5707963267948966, duration: 15.0}
  psi2: {type: smooth_ramp, from: 3.141592653589793, to: 0.7853981633974483, duration: 15.0}
  psi3: {type: smooth_ramp, from: 3.141592653589793, to: 0.0, duration: 15.0}

sensors:
  - {name: tip, type: deflection, body: flex}   # u1, u2, u3 of the tip in the flexible link's frame

# Integrator: cvode-bdf at the default tolerances (rtol 1e-8, atol 1e-10). The axial modes
# (982, 2979 rad/s) make the problem stiff; dopri5 is step-limited by them (30 % of its steps
# rejected) and takes about twice the CPU time. Over the first 10 s of the deployment both give
# tip.u2 equal to 4e-10 m (of 0.06 m).
scenarios:
  # Paper eqs. 49-51: 180 -> 90, 45, 0 deg in 15 s (Fig. 4).
  deployment:
    t_end: 30.0
    integrator: cvode-bdf
    output_dt: 0.01
    profiles: &deploy_profiles
      psi1: {type: smooth_ramp, from: 3.141592653589793, to: 1.5707963267948966, duration: 15.0}
      psi2: {type: smooth_ramp, from: 3.141592653589793, to: 0.7853981633974483, duration: 15.0}
      psi3: {type: smooth_ramp, from: 3.141592653589793, to: 0.0, duration: 15.0}
  deployment_no_stiffening:
    t_end: 30.0
    integrator: cvode-bdf
    output_dt: 0.01
    geometric_stiffening: false
    profiles: *deploy_profiles
  # Paper eq. 52: psi1 = 90 deg, psi3 = 0, psi2' from 0 to 6 rad/s in 15 s (Fig. 6).
  spin_up:
    t_end: 30.0
    integrator: cvode-bdf
    output_dt: 0.01
    profiles: &spin_profiles
      psi1: {type: constant, value: 1.5707963267948966}
      psi2: {type: spin_up, rate: 6.0, duration: 15.0}
      psi3: {type: constant, value: 0.0}
  spin_up_no_stiffening:
    t_end: 30.0
    integrator: cvode-bdf
    output_dt: 0.01
    geometric_stiffening: false
    profiles: *spin_profiles
  # Paper eqs. 52-53: the spin-up of joint 2 with link 1 deployed from 90 to 40 deg (Figs. 7, 8).
  spin_up_deploy:
    t_end: 30.0
    integrator: cvode-bdf
    output_dt: 0.01
    profiles: &spin_deploy_profiles
      psi1: {type: smooth_ramp, from: 1.5707963267948966, to: 0.6981317007977318, duration: 15.0}
      psi2: {type: spin_up, rate: 6.0, duration: 15.0}
      psi3: {type: constant, value: 0.0}
  spin_up_deploy_no_stiffening:
    t_end: 30.0
    integrator: cvode-bdf
    output_dt: 0.01
    geometric_stiffening: false
    profiles: *spin_deploy_profiles
