# Extreme case: near-zero modal damping. The flexible pendulum of long_run.yaml with a damping ratio
# of 1e-9 on every kept mode: the damping forces are 1e-9 of the stiffness forces, far below the
# integrator's tolerance. The damping power enters the balance T + U - W, so it must still close,
# and the damping must only remove energy (W_damping <= 0 to rounding).
name: light_damping
gravity: [0, 0, -9.81]
options:
  geometric_stiffening: false
bodies:
  - name: strip
    type: beam
    mass_model: lumped
    modal_damping: 1.0e-9
    modes: {axial: 0, torsion: 0, bending_12: 0, bending_13: 2}
    segments:
      - {length: 2.0, E: 7.0e10, G: 2.7e10, rho: 2700.0, A: 1.0e-4, I2: 1.0e-9, I3: 1.0e-9, elements: 8}
joints:
  - {name: hinge, parent: ground, child: strip, r2: {mode: free, initial: 1.0}}
sensors:
  - {name: tip, type: deflection, body: strip}
scenarios:
  swing:
    t_end: 20.0
    output_dt: 0.01
    rtol: 1.0e-8
    atol: 1.0e-10
