// Round trip of triaxial_series_io.hpp through a real HDF5 file. Reference: the record itself
// (bitwise equality of every value written) and stress_strain.hpp for the derived series.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "demcal/exp/analysis/stress_strain.hpp"
#include "demcal/exp/analysis/triaxial_series_io.hpp"
#include "test_analysis_synthetic.hpp"

namespace demcal::exp::analysis {
namespace {

TEST(AnalysisSeriesIo, RoundTripWithLoopsAndDerivedSeries) {
  TriaxialSeries s =
      testing::curve_series([](double e) { return 1e8 * e; }, 0.01, 1e-3, 0.4e6, 1e3, 3);
  s.loops.push_back({3, 5, 7});
  s.loops.push_back({8, 9, 10});
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("demcal_test_series_io_" + std::to_string(::getpid()) + ".h5"))
                               .string();
  {
    io::H5Writer w(path);
    write_series(w, "tests/s3_0.4MPa", s);
    w.commit();
  }
  const io::H5Reader r(path);
  const TriaxialSeries back = read_series(r, "tests/s3_0.4MPa");
  EXPECT_EQ(back.sigma_3_target, s.sigma_3_target);
  EXPECT_EQ(back.time, s.time);
  EXPECT_EQ(back.eps_1, s.eps_1);
  EXPECT_EQ(back.eps_r, s.eps_r);
  EXPECT_EQ(back.eps_v, s.eps_v);
  EXPECT_EQ(back.sigma_1, s.sigma_1);
  EXPECT_EQ(back.sigma_3, s.sigma_3);
  ASSERT_EQ(back.loops.size(), 2u);
  EXPECT_EQ(back.loops[1].unload_begin, 8u);
  EXPECT_EQ(back.loops[0].reload_begin, 5u);
  EXPECT_EQ(back.loops[0].reload_end, 7u);
  EXPECT_EQ(r.read_series("tests/s3_0.4MPa", "q"), deviator_stress(s));
  EXPECT_EQ(r.read_series("tests/s3_0.4MPa", "gamma"), shear_strain_gamma(s));
  EXPECT_TRUE(r.exists("tests/s3_0.4MPa/sqrt_J2"));
  EXPECT_TRUE(r.exists("tests/s3_0.4MPa/p"));
  EXPECT_EQ(r.read_attr_string("tests/s3_0.4MPa", "conventions"), series_conventions);
  std::remove(path.c_str());
}

TEST(AnalysisSeriesIo, NoLoopsRoundTrip) {
  const TriaxialSeries s =
      testing::curve_series([](double e) { return 5e7 * e; }, 0.002, 1e-3, 0.2e6, 0.0, 1);
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("demcal_test_series_io_b_" + std::to_string(::getpid()) + ".h5"))
                               .string();
  {
    io::H5Writer w(path);
    write_series(w, "t", s);
    w.commit();
  }
  const TriaxialSeries back = read_series(io::H5Reader(path), "t");
  EXPECT_TRUE(back.loops.empty());
  EXPECT_EQ(back.sigma_1, s.sigma_1);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace demcal::exp::analysis
