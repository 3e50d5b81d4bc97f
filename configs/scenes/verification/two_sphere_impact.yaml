# Two equal spheres, head-on, linear model, no damping: a `dem run` verification case.
# Reference (Hertz-free linear spring, e.g. Thornton & Ning 1998 for the method):
#   kn = pi r^2 E* / (R1 + R2) = 1.5708e6 N/m, m_eff = m / 2 = 5.236e-3 kg,
#   contact duration t_c = pi sqrt(m_eff / kn) = 1.814e-4 s, restitution e = 1 (beta_n = 0);
#   with normal_damping beta, e = exp(-beta pi / sqrt(1 - beta^2)).
# Read vx of bodies 0 and 1 before and after the contact in bodies.csv (velocities are at
# the half step) and count the contact steps; energies.csv holds kinetic + strain energy.
name: two_sphere_impact
description: two equal spheres meet head-on at 1 m/s closing speed; linear law, no damping

numerics:
  local_damping: 0
  threads: 1         # one or two balls: thread start-up would cost more than the work
  fixed_dt: 0.1 us   # t_c / 1800

contacts:
  ball_ball: {model: linear, effective_modulus: 100 MPa, kappa: 1, friction: 0, normal_damping: 0}

bodies:
  - {position: ["-10.1 mm", "0 m", "0 m"], radius: 10 mm, density: 2500 kg/m3,
     velocity: ["0.5 m/s", "0 m/s", "0 m/s"], spin: ["0 rad/s", "0 rad/s", "0 rad/s"]}
  - {position: ["10.1 mm", "0 m", "0 m"], radius: 10 mm, density: 2500 kg/m3,
     velocity: ["-0.5 m/s", "0 m/s", "0 m/s"]}

stages:
  - name: impact
    time: 2 ms
    stop: {separated: true}

output:
  every: 10
  bodies: [0, 1]
  energies: true
