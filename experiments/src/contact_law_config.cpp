// Contact laws from YAML, shared by the triaxial scenes and `dem run` scenes: the linear law
// (deformability method or direct stiffness) and the parallel bond, validated with paths.
#include "demcal/exp/contact_law_config.hpp"

#include <numbers>

#include "demcal/io/units.hpp"

namespace demcal::exp {

using io::Dim;
using io::Range;

dem::LinearLaw parse_linear_law(const io::ConfigNode& n) {
  dem::LinearLaw law;
  if (n.has("kn") || n.has("ks")) {
    law.direct_stiffness = true;
    law.kn_direct = n.quantity("kn", Dim::Stiffness, Range::positive());
    law.ks_direct = n.quantity("ks", Dim::Stiffness, Range::non_negative());
    if (n.has("effective_modulus"))
      n.diagnostics().error(n.path_of("effective_modulus"),
                            "give either kn and ks or effective_modulus and kappa, not both");
  } else {
    law.effective_modulus = n.quantity("effective_modulus", Dim::Pressure, Range::positive());
    law.kappa = n.number_or("kappa", 1.0, Range::positive());
  }
  law.friction = n.number("friction", Range::non_negative());
  law.beta_n = n.number_or("normal_damping", 0.0, Range::closed(0.0, 0.999));
  law.beta_s = n.number_or("shear_damping", 0.0, Range::closed(0.0, 0.999));
  return law;
}

dem::ParallelBondLaw parse_bond_law(const io::ConfigNode& b) {
  dem::ParallelBondLaw bond;
  bond.effective_modulus = b.quantity("effective_modulus", Dim::Pressure, Range::positive());
  bond.kappa = b.number_or("kappa", 1.0, Range::positive());
  bond.tensile_strength = b.quantity("tensile_strength", Dim::Pressure, Range::positive());
  bond.cohesion = b.quantity("cohesion", Dim::Pressure, Range::positive());
  bond.friction_angle = b.quantity_or("friction_angle", Dim::Angle, 0.0,
                                      Range{0.0, std::numbers::pi / 2, false, true});
  bond.radius_multiplier = b.number_or("radius_multiplier", 1.0, Range{0.0, 1.0, true, false});
  bond.moment_factor = b.number_or("moment_factor", 1.0, Range::closed(0.0, 1.0));
  return bond;
}

}  // namespace demcal::exp
