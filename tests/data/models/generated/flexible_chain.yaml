# A serial chain of 5 equal flexible beams (tools/chain/make_chain.py --links 5 --flexible, with
# damping, torsion modes, shear and flexible_tree.yaml's sections), for the generated-code tests: bodies of the same make share their
# generated steps (generator/kanegen_gen/share.py): the outward steps of links 4 and 5 are link 3's,
# and with the column walk as a loop (which the generator takes here: composite.py's
# WALK_UNROLL_RATIO) the inward step of link 3 is link 4's. Links 1 and 2 differ from the others by
# the zeros of the root's planar motion.
name: flexible_chain
gravity: [0, 0, -9.81]
options:
  geometric_stiffening: true

bodies:
  - name: beam1
    type: beam
    mass_model: lumped
    modal_damping: 0.02
    attachment_modes: none
    modes: {axial: 1, torsion: 1, bending_12: 2, bending_13: 2}
    segments:
      - {length: 1.0, E: 7.0e10, G: 2.7e10, rho: 2700.0, A: 1.0e-3, I2: 1.0e-7, I3: 2.0e-7,
         J: 3.0e-7, k2: 2.0, k3: 2.0, elements: 2}
  - name: beam2
    type: beam
    mass_model: lumped
    modal_damping: 0.02
    attachment_modes: none
    modes: {axial: 1, torsion: 1, bending_12: 2, bending_13: 2}
    segments:
      - {length: 1.0, E: 7.0e10, G: 2.7e10, rho: 2700.0, A: 1.0e-3, I2: 1.0e-7, I3: 2.0e-7,
         J: 3.0e-7, k2: 2.0, k3: 2.0, elements: 2}
  - name: beam3
    type: beam
    mass_model: lumped
    modal_damping: 0.02
    attachment_modes: none
    modes: {axial: 1, torsion: 1, bending_12: 2, bending_13: 2}
    segments:
      - {length: 1.0, E: 7.0e10, G: 2.7e10, rho: 2700.0, A: 1.0e-3, I2: 1.0e-7, I3: 2.0e-7,
         J: 3.0e-7, k2: 2.0, k3: 2.0, elements: 2}
  - name: beam4
    type: beam
    mass_model: lumped
    modal_damping: 0.02
    attachment_modes: none
    modes: {axial: 1, torsion: 1, bending_12: 2, bending_13: 2}
    segments:
      - {length: 1.0, E: 7.0e10, G: 2.7e10, rho: 2700.0, A: 1.0e-3, I2: 1.0e-7, I3: 2.0e-7,
         J: 3.0e-7, k2: 2.0, k3: 2.0, elements: 2}
  - name: beam5
    type: beam
    mass_model: lumped
    modal_damping: 0.02
    attachment_modes: none
    modes: {axial: 1, torsion: 1, bending_12: 2, bending_13: 2}
    segments:
      - {length: 1.0, E: 7.0e10, G: 2.7e10, rho: 2700.0, A: 1.0e-3, I2: 1.0e-7, I3: 2.0e-7,
         J: 3.0e-7, k2: 2.0, k3: 2.0, elements: 2}

joints:
  - name: joint1
    parent: ground
    child: beam1
    at: [0, 0, 0]
    r2: {mode: free, initial: 0.1, rate: 0.0}
  - name: joint2
    parent: beam1
    child: beam2
    at: tip
    r2: {mode: free, initial: 0.2, rate: 0.0}
  - name: joint3
    parent: beam2
    child: beam3
    at: tip
    r2: {mode: free, initial: 0.3, rate: 0.0}
  - name: joint4
    parent: beam3
    child: beam4
    at: tip
    r2: {mode: free, initial: 0.4, rate: 0.0}
  - name: joint5
    parent: beam4
    child: beam5
    at: tip
    r2: {mode: free, initial: 0.5, rate: 0.0}

sensors:
  - {name: tip, type: deflection, body: beam5}

scenarios:
  swing:
    t_end: 1.0
    output_dt: 0.01
