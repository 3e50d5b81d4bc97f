# A sphere launched sliding (u0 = 1 m/s, no spin) on a plane under gravity: a `dem run`
# verification case. Reference (rigid-body dynamics with Coulomb friction, e.g. Goldsmith
# 1960): the slip decays under mu m g until the sphere rolls without slipping at
# t = 2 u0 / (7 mu g) = 0.0971 s, with speed 5 u0 / 7 = 0.714 m/s and spin 5 u0 / (7 R).
# The ball starts at its static overlap m g / kn (kn = pi R E* = 3.1416e6 N/m, facet rule);
# the plane's normal dashpot settles the small bounce of the resting contact.
# bodies.csv gives vx and wy. The slip velocity at the contact point (r = (0, 0, -R)) is
# vx - R wy; sliding in +x spins the ball up about +y, and it rolls once vx = R wy.
name: sphere_sliding_on_plane
description: sphere sliding at 1 m/s on a frictional plane under gravity until it rolls

numerics:
  local_damping: 0
  threads: 1         # one or two balls: thread start-up would cost more than the work
  fixed_dt: 5 us   # contact period 2 pi sqrt(m / kn) = 3.6e-4 s

gravity: ["0 m/s2", "0 m/s2", "-9.81 m/s2"]

contacts:
  ball_ball: {model: linear, effective_modulus: 100 MPa, friction: 0.3}
  ball_wall: {model: linear, effective_modulus: 100 MPa, kappa: 1, friction: 0.3, normal_damping: 0.7}

bodies:
  - {position: ["0 m", "0 m", "9.9999673 mm"], radius: 10 mm, density: 2500 kg/m3,
     velocity: ["1 m/s", "0 m/s", "0 m/s"]}

walls:
  planes:
    - {name: floor, point: ["0 m", "0 m", "0 m"], normal: [0, 0, 1], area: 1 m2}

stages:
  - name: slide_then_roll
    time: 0.15 s

output:
  every: 100        # 0.5 ms
  bodies: [0]
  walls: true
  energies: true
