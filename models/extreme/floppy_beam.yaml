# Extreme case: a very flexible beam whose deflection leaves the small-deformation range. A 1 m
# cantilever clamped to the ground, sagging under gravity: EI = 0.7 N m^2 and q = rho A g = 2.65 N/m
# give a static tip deflection q L^4 / (8 EI) = 0.47 m, 47 % of its length, and released from the
# straight shape it overshoots that. The modal (linear) model is valid for small deflections only:
# the run must stop when the tip deflection passes the limit (default 0.1 of the length), saying so
# with the time, and keep the rows computed up to then (<stem>.partial.csv).
name: floppy_beam
gravity: [0, 0, -9.81]
options:
  geometric_stiffening: false
bodies:
  - name: beam
    type: beam
    modes: {axial: 0, torsion: 0, bending_12: 0, bending_13: 3}
    segments:
      - {length: 1.0, E: 7.0e9, G: 2.7e10, rho: 2700.0, A: 1.0e-4, I2: 1.0e-10, I3: 1.0e-10, elements: 10}
joints:
  - {name: clamp, parent: ground, child: beam}
sensors:
  - {name: tip, type: deflection, body: beam}
scenarios:
  sag:
    t_end: 2.0
    output_dt: 0.001
