// Mass properties of a union of spheres: a midpoint rule across columns with each column's
// chord set integrated exactly, then the principal frame from the inertia tensor (Eigen).
#include "demcal/dem/clumps.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "demcal/dem/errors.hpp"

namespace demcal::dem {

namespace {

// Moments of a z-interval [a, b]: length, int z, int z^2.
struct ZMoments {
  double m0 = 0, m1 = 0, m2 = 0;
  void add(double a, double b) {
    m0 += b - a;
    m1 += 0.5 * (b * b - a * a);
    m2 += (b * b * b - a * a * a) / 3.0;
  }
};

}  // namespace

UnionProperties union_properties(const ClumpShape& shape, int columns) {
  const std::size_t n = shape.centre.size();
  if (n == 0 || shape.radius.size() != n)
    throw DemError(DemError::Kind::Setup, "a clump shape needs one radius per member sphere");
  Vec3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), 0},
      hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(), 0};
  for (std::size_t k = 0; k < n; ++k) {
    const double r = shape.radius[k];
    if (!(r > 0.0)) throw DemError(DemError::Kind::Setup, "clump member radius must be > 0");
    lo.x = std::min(lo.x, shape.centre[k].x - r);
    lo.y = std::min(lo.y, shape.centre[k].y - r);
    hi.x = std::max(hi.x, shape.centre[k].x + r);
    hi.y = std::max(hi.y, shape.centre[k].y + r);
  }
  const int nc = std::max(columns, 8);
  const double hx = (hi.x - lo.x) / nc, hy = (hi.y - lo.y) / nc;
  // Accumulators: V, int x, int y, int z, int x^2, y^2, z^2, xy, xz, yz.
  double s[10] = {};
  std::vector<std::pair<double, double>> chords;
  chords.reserve(n);
  for (int ix = 0; ix < nc; ++ix) {
    const double x = lo.x + (ix + 0.5) * hx;
    for (int iy = 0; iy < nc; ++iy) {
      const double y = lo.y + (iy + 0.5) * hy;
      chords.clear();
      for (std::size_t k = 0; k < n; ++k) {
        const double dx = x - shape.centre[k].x, dy = y - shape.centre[k].y;
        const double h2 = shape.radius[k] * shape.radius[k] - dx * dx - dy * dy;
        if (h2 <= 0.0) continue;
        const double h = std::sqrt(h2);
        chords.emplace_back(shape.centre[k].z - h, shape.centre[k].z + h);
      }
      if (chords.empty()) continue;
      std::sort(chords.begin(), chords.end());
      ZMoments z;
      double a = chords[0].first, b = chords[0].second;
      for (std::size_t c = 1; c < chords.size(); ++c) {
        if (chords[c].first > b) {
          z.add(a, b);
          a = chords[c].first;
        }
        b = std::max(b, chords[c].second);
      }
      z.add(a, b);
      const double A = hx * hy;
      s[0] += A * z.m0;
      s[1] += A * x * z.m0;
      s[2] += A * y * z.m0;
      s[3] += A * z.m1;
      // The column's own width: int over the cell of x^2 is h^2 (x_c^2 + h^2 / 12).
      s[4] += A * (x * x + hx * hx / 12.0) * z.m0;
      s[5] += A * (y * y + hy * hy / 12.0) * z.m0;
      s[6] += A * z.m2;
      s[7] += A * x * y * z.m0;
      s[8] += A * x * z.m1;
      s[9] += A * y * z.m1;
    }
  }
  UnionProperties p;
  p.volume = s[0];
  const Vec3 c{s[1] / s[0], s[2] / s[0], s[3] / s[0]};
  p.centroid = c;
  // Second moments about the centroid, then the inertia tensor I = int (r^2 1 - r r^T).
  const double xx = s[4] - s[0] * c.x * c.x, yy = s[5] - s[0] * c.y * c.y,
               zz = s[6] - s[0] * c.z * c.z;
  const double xy = s[7] - s[0] * c.x * c.y, xz = s[8] - s[0] * c.x * c.z,
               yz = s[9] - s[0] * c.y * c.z;
  Eigen::Matrix3d I;
  I << yy + zz, -xy, -xz, -xy, xx + zz, -yz, -xz, -yz, xx + yy;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d axes = eig.eigenvectors();  // columns: principal axes in the shape frame
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  const Eigen::Quaterniond q(axes);
  p.axes = normalized(Quat{q.w(), q.x(), q.y(), q.z()});
  p.principal = {eig.eigenvalues()(0), eig.eigenvalues()(1), eig.eigenvalues()(2)};
  return p;
}

}  // namespace demcal::dem
