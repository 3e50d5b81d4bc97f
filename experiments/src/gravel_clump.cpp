// The rod template of gravel_clump.hpp and its equal-volume scaling.
#include "demcal/exp/gravel_clump.hpp"

#include <cmath>
#include <stdexcept>

namespace demcal::exp {

GravelTemplate gravel_template(double ar) {
  if (!(ar >= 1.0)) throw std::invalid_argument("gravel aspect ratio must be >= 1");
  GravelTemplate t;
  const int n = 1 + static_cast<int>(std::ceil((ar - 1.0) / 0.5 - 1e-9));
  const double spacing = n > 1 ? (ar - 1.0) / (n - 1) : 0.0;
  for (int k = 0; k < n; ++k) {
    t.shape.centre.push_back({(k - 0.5 * (n - 1)) * spacing, 0.0, 0.0});
    t.shape.radius.push_back(0.5);
  }
  t.props = dem::union_properties(t.shape);
  return t;
}

namespace {
double scale_for(const GravelTemplate& t, double volume) {
  return std::cbrt(volume / t.props.volume);
}
}  // namespace

dem::ClumpShape scaled_shape(const GravelTemplate& t, double volume) {
  const double s = scale_for(t, volume);
  dem::ClumpShape out = t.shape;
  for (dem::Vec3& c : out.centre) c *= s;
  for (double& r : out.radius) r *= s;
  return out;
}

dem::UnionProperties scaled_props(const GravelTemplate& t, double volume) {
  const double s = scale_for(t, volume);
  dem::UnionProperties p = t.props;
  p.volume *= s * s * s;
  p.centroid *= s;
  p.principal *= s * s * s * s * s;
  return p;
}

}  // namespace demcal::exp
