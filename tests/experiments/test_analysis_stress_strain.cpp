// Tests of stress_strain.hpp against the paper's Eqs. 2-3 written out in full (reference:
// /work/shared/reference/000_dbc77fc1c8f48e95.txt, Eqs. 2-4) and against isotropic elasticity.
#include <gtest/gtest.h>

#include <cmath>

#include "demcal/exp/analysis/stress_strain.hpp"

namespace demcal::exp::analysis {
namespace {

TEST(AnalysisStressStrain, InvariantsOfAnAxisymmetricState) {
  const double s1 = 3.0e6, s3 = 0.8e6;
  EXPECT_DOUBLE_EQ(deviator_stress(s1, s3), 2.2e6);
  EXPECT_DOUBLE_EQ(mean_stress(s1, s3), (3.0e6 + 1.6e6) / 3.0);
  EXPECT_DOUBLE_EQ(first_invariant(s1, s3), 4.6e6);
  // Eq. 2 with sigma_2 = sigma_3.
  const double eq2 =
      std::sqrt((s1 - s3) * (s1 - s3) + 0.0 + (s3 - s1) * (s3 - s1)) / std::sqrt(6.0);
  EXPECT_NEAR(sqrt_j2(s1, s3), eq2, 1e-9);
}

TEST(AnalysisStressStrain, ShearStrainIsEq3ForEqualLateralStrains) {
  const double e1 = 0.031, er = -0.012;
  const double eq3 = 2.0 / std::sqrt(6.0) * std::sqrt(2.0 * (e1 - er) * (e1 - er));
  EXPECT_NEAR(shear_strain_gamma(e1, er), eq3, 1e-15);
  EXPECT_NEAR(deviatoric_strain(e1, er), 2.0 / 3.0 * 0.043, 1e-15);
}

// Isotropic elasticity: sigma_1 - sigma_3 = 2 G (eps_1 - eps_r), so Eq. 6
// G = sqrt(J2) / (2 sqrt(J2^e)) = sqrt(J2) / gamma and q = 3 G eps_s.
TEST(AnalysisStressStrain, Eq6IsTheShearModulus) {
  const double G = 150e6, e1 = 2e-3, er = -0.5e-3, s3 = 0.4e6;
  const double s1 = s3 + 2.0 * G * (e1 - er);
  EXPECT_NEAR(sqrt_j2(s1, s3) / shear_strain_gamma(e1, er), G, 1e-6);
  EXPECT_NEAR(deviator_stress(s1, s3) / (3.0 * deviatoric_strain(e1, er)), G, 1e-6);
}

TEST(AnalysisStressStrain, SeriesHelpersMapEverySample) {
  TriaxialSeries s;
  s.eps_1 = {0.0, 0.01};
  s.eps_r = {0.0, -0.002};
  s.sigma_1 = {1e5, 5e5};
  s.sigma_3 = {1e5, 1e5};
  EXPECT_EQ(deviator_stress(s)[1], 4e5);
  EXPECT_NEAR(mean_stress(s)[1], 7e5 / 3.0, 1e-9);
  EXPECT_NEAR(shear_strain_gamma(s)[1], 2.0 / std::sqrt(3.0) * 0.012, 1e-15);
  EXPECT_EQ(sqrt_j2(s).size(), 2u);
  EXPECT_EQ(first_invariant(s)[0], 3e5);
  EXPECT_NEAR(deviatoric_strain(s)[1], 0.008, 1e-15);
}

}  // namespace
}  // namespace demcal::exp::analysis
