# Extreme case: spin far above the first bending frequency. The Kane beam (models/kane_beam.yaml,
# first bending frequency 3.80 rad/s at rest) spun up to 3 and 10 times that frequency. With
# geometric stiffening the centrifugal tension raises the bending frequencies above the spin rate,
# so the run must stay bounded, with its energy balance closing to the integrator tolerance; the
# axial modes (760, 2300 rad/s) carry a tension of up to rho A Omega^2 L^2 / 2 = 8.7e4 N at 38 rad/s.
name: overspin
gravity: [0, 0, 0]
options:
  geometric_stiffening: true
bodies:
  - {name: hub, type: rigid, mass: 1.0, inertia: [0.01, 0.01, 0.01]}
  - name: beam
    type: beam
    mass_model: lumped
    modes: {axial: 2, torsion: 0, bending_12: 3, bending_13: 3}
    segments:
      - {length: 10.0, E: 7.0e10, G: 2.7e10, rho: 3000.0, A: 4.0e-4, I2: 2.0e-7, I3: 2.0e-7,
         J: 4.0e-7, elements: 10}
joints:
  - {name: hub_joint, parent: ground, child: hub, r3: {mode: prescribed, profile: hub_angle}}
  - {name: clamp, parent: hub, child: beam}
profiles:
  # The hub starts at the full rate (q = rate t) and then accelerates slowly (0.1 rad/s^2), which
  # excites the in-plane bending: a spin-up at the paper's angular acceleration to these rates would
  # bend the beam past the small-deformation limit by its angular acceleration alone.
  hub_angle: {type: polynomial, coefficients: [0.0, 11.397, 0.05]}
sensors:
  - {name: tip, type: deflection, body: beam}
scenarios:
  spin_3x:   # 3 x 3.799 rad/s
    t_end: 10.0
    output_dt: 0.01
    profiles: {hub_angle: {type: polynomial, coefficients: [0.0, 11.397, 0.05]}}
  spin_10x:  # 10 x 3.799 rad/s
    t_end: 10.0
    output_dt: 0.01
    profiles: {hub_angle: {type: polynomial, coefficients: [0.0, 37.99, 0.05]}}
  # Without stiffening the same spin makes the bending stiffness negative (omega_0^2 - Omega^2 < 0):
  # the deflection grows exponentially until the small-deformation monitor stops the run.
  spin_10x_no_stiffening:
    t_end: 10.0
    output_dt: 0.01
    geometric_stiffening: false
    profiles: {hub_angle: {type: polynomial, coefficients: [0.0, 37.99, 0.05]}}
