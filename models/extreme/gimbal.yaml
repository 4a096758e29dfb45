# Extreme case: a 2-angle joint near and at its gimbal configuration. A rigid body on a joint with
# rotation order 1-2-3: r1 and r3 free, r2 held by a constant profile. With r2 = beta the axis of r3
# is R1 R2 n3, whose angle with n1 (the axis of r1) is 90 deg - beta: at beta = 90 deg both axes
# coincide, the two free speeds give the same angular velocity, and b is singular. Near it
# (beta = 90 deg - 1e-3) b is ill-conditioned (condition number ~ 1 / cos^2 beta ~ 1e6) but the run
# completes and reports cond(b); at it, the run stops with the diagnosis "b singular" at t = 0.
name: gimbal
gravity: [0, 0, 0]
bodies:
  - {name: body, type: rigid, mass: 1.0, inertia: [1.0, 1.5, 2.0]}
joints:
  - name: gimbal
    parent: ground
    child: body
    rotation_order: [1, 2, 3]
    r1: {mode: free, rate: 1.0}
    r2: {mode: prescribed, profile: pitch}
    r3: {mode: free, rate: 0.5}
profiles:
  pitch: {type: constant, value: 0.0}
scenarios:
  near_gimbal:   # beta = pi/2 - 1e-3
    t_end: 5.0
    output_dt: 0.01
    rtol: 1.0e-10
    atol: 1.0e-12
    profiles: {pitch: {type: constant, value: 1.5697963267948966}}
  at_gimbal:     # beta = pi/2
    t_end: 5.0
    output_dt: 0.01
    profiles: {pitch: {type: constant, value: 1.5707963267948966}}
