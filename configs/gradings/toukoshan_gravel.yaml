# Assumed grading of the Toukoshan Formation gravel (groups A and B of Weng et al. 2013).
#
# The paper (reference/000_dbc77fc1c8f48e95.txt, Fig. 3a) shows its grading only as a curve
# and does not tabulate it. This table was chosen so that it (1) spans the paper's sizes:
# gravel above 4.75 mm up to 51.2 mm diameter, the matrix (< 4.75 mm) lumped into balls of
# 4.7 mm diameter, and (2) reproduces the paper's ball count at full scale: a 305 mm x 610 mm
# specimen at porosity 0.20 gives 194,232 balls in the paper; this curve gives about 197,500
# (expected value; the seeded sample is tested within 10 %). The matrix fraction (24 % by
# mass) is the one free choice that fixes the count; the gravel part is log-linear between
# the sieve sizes, typical of the well-graded gravels of central Taiwan.
name: toukoshan_gravel
matrix_cut: 4.75 mm
matrix_ball_diameter: 4.7 mm
# Percent passing by mass against sieve diameter; within a sieve interval, diameters are
# log-uniformly distributed by mass.
curve:
  - {diameter: 4.75 mm, passing: 24}
  - {diameter: 9.5 mm, passing: 36}
  - {diameter: 19.0 mm, passing: 56}
  - {diameter: 25.4 mm, passing: 69}
  - {diameter: 38.1 mm, passing: 85}
  - {diameter: 51.2 mm, passing: 100}
