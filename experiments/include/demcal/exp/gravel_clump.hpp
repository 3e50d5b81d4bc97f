// The gravel shapes of the aspect-ratio study (the paper's Table 3): equal-volume clumps
// that replace the gravel balls of a specimen. The template is a rod of equal, overlapping
// spheres on one axis: sphere diameter S, tip-to-tip length L = AR * S, N = 1 + ceil((AR - 1)
// / 0.5) spheres at equal spacing (AR - 1) S / (N - 1) <= S / 2, so the surface never pinches
// to a neck thinner than 0.87 S. AR 1.0 is one sphere (the ball itself), AR 1.2 two spheres
// 0.2 S apart, AR 2.0 three spheres S / 2 apart. Each clump is scaled so its union volume
// equals the volume of the ball it replaces (Table 3's L x S are then matched in ratio, not in
// millimetres: the paper's three shapes of "the same volume" differ in volume as listed).
#pragma once

#include "demcal/dem/clumps.hpp"

namespace demcal::exp {

struct GravelTemplate {
  dem::ClumpShape shape;       // S = 1 m (unit size), centred on the origin along x
  dem::UnionProperties props;  // of the unit shape, per unit density
};

// Throws std::invalid_argument for an aspect ratio below 1.
GravelTemplate gravel_template(double aspect_ratio);

// The shape and properties scaled so the union's volume is `volume` (m^3).
dem::ClumpShape scaled_shape(const GravelTemplate& t, double volume);
dem::UnionProperties scaled_props(const GravelTemplate& t, double volume);

}  // namespace demcal::exp
