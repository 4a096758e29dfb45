# Extreme case: orientation through the singularity of an angle set. A free rigid body on three free
# rotations (Euler parameters) with principal inertias 1, 2, 3 kg m^2 spun about its intermediate
# axis n2 (1 rad/s) with a small disturbance about n1 and n3: the intermediate-axis instability
# makes it tumble and flip (Dzhanibekov effect). The spin about n2 passes pitch = 90 deg of a 1-2-3
# angle sequence at t ~ 1.57 s (R_WB(0,2) = sin(pitch) = 1), where angle rates are undefined; the
# Euler parameters carry the motion through. Nothing acts on the body: its kinetic energy and the
# norm of the quaternion must stay constant to the integrator's tolerance.
name: tumbling_body
gravity: [0, 0, 0]
bodies:
  - {name: body, type: rigid, mass: 1.0, inertia: [1.0, 2.0, 3.0]}
joints:
  - name: free
    parent: ground
    child: body
    r1: {mode: free, rate: 0.001}
    r2: {mode: free, rate: 1.0}
    r3: {mode: free, rate: 0.001}
scenarios:
  tumble:
    t_end: 40.0
    output_dt: 0.01
    rtol: 1.0e-10
    atol: 1.0e-12
