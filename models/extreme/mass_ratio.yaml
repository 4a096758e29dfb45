# Extreme case: a mass ratio of 1e6 between bodies. The double pendulum of models/double_pendulum.yaml
# with a 1000 kg first link and a 1 g second link: b has entries from 1e-3 to 1e3 kg m^2 and a
# condition number near 1e6. The light link is driven hard by the heavy one; nothing dissipates, so
# the energy balance must close to the integrator tolerance (relative to the heavy link's energy).
name: mass_ratio
gravity: [0, 0, -9.81]
bodies:
  - name: heavy
    type: rigid
    mass: 1000.0
    com: [0.5, 0, 0]
    inertia: [0.1, 83.3333333333333, 83.3333333333333]
    points: {tip: [1, 0, 0]}
  - name: light
    type: rigid
    mass: 1.0e-3
    com: [0.5, 0, 0]
    inertia: [1.0e-7, 8.33333333333333e-5, 8.33333333333333e-5]
joints:
  - {name: shoulder, parent: ground, child: heavy, r2: {mode: free, initial: 0.5}}
  - {name: elbow, parent: heavy, child: light, at: tip, r2: {mode: free, initial: 0.3}}
sensors:
  - {name: end, type: position, body: light, at: [1, 0, 0]}
scenarios:
  swing:
    t_end: 10.0
    output_dt: 0.01
    rtol: 1.0e-10
    atol: 1.0e-12
