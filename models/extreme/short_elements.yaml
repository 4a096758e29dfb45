# Extreme case: very short elements. A 0.2 m strip (1 mm x ~1 mm class section) on a free hinge under
# gravity, cut into 200 elements of 1 mm: element stiffnesses ~ EI / l^3 are 10^6 times those of
# 10 elements, so the finite-element eigenproblem is badly scaled. The modal reduction keeps the two
# lowest bending modes only (45 and 280 rad/s), so the run is not stiff; it must complete with its
# energy balance closed, and the kept frequencies must match those of a coarse mesh (test).
name: short_elements
gravity: [0, 0, -9.81]
options:
  geometric_stiffening: false
bodies:
  - name: strip
    type: beam
    modes: {axial: 0, torsion: 0, bending_12: 0, bending_13: 2}
    segments:
      - {length: 0.2, E: 7.0e10, G: 2.7e10, rho: 2700.0, A: 1.0e-5, I2: 1.0e-13, I3: 1.0e-13, elements: 200}
joints:
  - {name: hinge, parent: ground, child: strip, r2: {mode: free, initial: 0.8}}
sensors:
  - {name: tip, type: deflection, body: strip}
scenarios:
  swing:
    t_end: 2.0
    output_dt: 0.01
