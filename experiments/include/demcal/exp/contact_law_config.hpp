// Reading contact-law parameters from a YAML node (io::ConfigNode): one place for the keys,
// units and ranges of the linear and linear parallel-bond laws.
#pragma once

#include "demcal/dem/contact_law.hpp"
#include "demcal/io/config_node.hpp"

namespace demcal::exp {

// effective_modulus + kappa (deformability method) or kn + ks (direct), friction,
// normal_damping, shear_damping.
dem::LinearLaw parse_linear_law(const io::ConfigNode& node);

// effective_modulus, kappa, tensile_strength, cohesion, friction_angle, radius_multiplier,
// moment_factor.
dem::ParallelBondLaw parse_bond_law(const io::ConfigNode& node);

}  // namespace demcal::exp
