# Extreme case: a long run. A flexible pendulum (a 2 m aluminium strip on a free hinge about world
# y, under gravity, no damping) swings for 1000 s: about 700 swings and 2300 periods of its (kept)
# first bending mode, 14 rad/s. Nothing dissipates, so T + U - W must stay at its initial value: the energy balance
# error must stay bounded (it grows with the integrator's global error, not with the run's length
# times a leak), and the memory of a run that writes its rows to a file must not grow with time.
name: long_run
gravity: [0, 0, -9.81]
options:
  geometric_stiffening: false
bodies:
  - name: strip
    type: beam
    mass_model: lumped
    modal_damping: 0.0   # no damping at all
    modes: {axial: 0, torsion: 0, bending_12: 0, bending_13: 1}
    segments:
      - {length: 2.0, E: 7.0e10, G: 2.7e10, rho: 2700.0, A: 1.0e-4, I2: 1.0e-9, I3: 1.0e-9, elements: 8}
joints:
  - {name: hinge, parent: ground, child: strip, r2: {mode: free, initial: 1.0}}
sensors:
  - {name: tip, type: deflection, body: strip}
scenarios:
  long:
    t_end: 1000.0
    output_dt: 0.1
    rtol: 1.0e-8
    atol: 1.0e-10
