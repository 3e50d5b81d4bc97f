// Particle snapshots of the shearing stage (TriaxialRequest::snapshot_every) and their files
// for ParaView. References: the request's contract (triaxial.hpp: one every N samples plus the
// start and the end of shearing; none and no cost when 0, DESIGN.md §4 "a scene pays only for
// what it uses") and write_snapshots' layout (triaxial_output.hpp).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "demcal/exp/triaxial_output.hpp"
#include "demcal/io/atomic_file.hpp"
#include "demcal/io/hdf5_file.hpp"
#include "test_triaxial_helpers.hpp"

namespace demcal::exp {
namespace {

namespace fs = std::filesystem;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(TriaxialSnapshots, TakenWrittenAndReadable) {
  const Scene scene = testing::group_b();
  const auto spec = testing::cached_specimen(scene);
  const TriaxialResult r =
      run_triaxial(scene, {.sigma_3 = 0.4e6, .stop_after_peak = true, .snapshot_every = 50}, spec);
  ASSERT_TRUE(r.ok) << r.failure;
  const std::size_t samples = r.series.size();
  ASSERT_GE(r.snapshots.size(), 2u);
  // Start, one per 50 samples, and the end unless the last sample was already one.
  EXPECT_EQ(r.snapshots.size(), 1 + samples / 50 + (samples % 50 != 0 ? 1 : 0));
  EXPECT_EQ(r.snapshots.front().time, 0.0);
  EXPECT_EQ(r.snapshots.front().eps_1, 0.0);
  EXPECT_EQ(r.snapshots.back().time, r.series.time.back());
  EXPECT_EQ(r.snapshots.back().eps_1, r.series.eps_1.back());
  for (std::size_t k = 1; k < r.snapshots.size(); ++k)
    EXPECT_GT(r.snapshots[k].time, r.snapshots[k - 1].time);
  const std::size_t balls = static_cast<std::size_t>(r.summary.balls);
  for (const ParticleSnapshot& sn : r.snapshots) {
    ASSERT_EQ(sn.balls(), balls);
    ASSERT_EQ(sn.xyz.size(), 3 * balls);
    ASSERT_EQ(sn.speed.size(), balls);
    for (float v : sn.xyz) ASSERT_TRUE(std::isfinite(v));
    for (float v : sn.speed) ASSERT_TRUE(std::isfinite(v) && v >= 0);
    for (float v : sn.radius) ASSERT_GT(v, 0.0f);
  }

  const fs::path dir =
      fs::temp_directory_path() / ("demcal_snapshots_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_triaxial_results(dir.string(), scene, {r}, io::Provenance{});
  const std::string stem = test_group(0.4e6).substr(7) + "_snapshots";  // s3_0400kPa_snapshots
  const std::string h5_file = (dir / (stem + ".h5")).string();
  const std::string xdmf_file = (dir / (stem + ".xdmf")).string();
  ASSERT_TRUE(fs::exists(h5_file));
  ASSERT_TRUE(fs::exists(xdmf_file));

  // The h5 file: positions N x 3, bitwise the floats taken.
  io::H5Reader h5(h5_file);
  EXPECT_EQ(h5.list("/snapshots").size(), r.snapshots.size());
  const std::size_t last = r.snapshots.size() - 1;
  const std::string g = "/snapshots/" + std::to_string(last);
  const io::Matrix pos = h5.read_matrix(g, "position");
  ASSERT_EQ(pos.rows, balls);
  ASSERT_EQ(pos.cols, 3u);
  for (std::size_t i = 0; i < pos.data.size(); ++i)
    ASSERT_EQ(pos.data[i], static_cast<double>(r.snapshots[last].xyz[i]));
  EXPECT_EQ(h5.read_series(g, "radius").size(), balls);
  EXPECT_EQ(h5.read_series(g, "speed").size(), balls);
  EXPECT_EQ(h5.read_attr_double(g, "eps_1"), r.snapshots[last].eps_1);
  EXPECT_EQ(h5.read_attr_double(g, "time"), r.snapshots[last].time);
  EXPECT_EQ(h5.read_attr_int(g, "balls"), r.summary.balls);
  EXPECT_EQ(
      io::H5Reader((dir / "results.h5").string()).read_attr_string(test_group(0.4e6), "snapshots"),
      stem + ".xdmf");

  // The XDMF file: a temporal collection of one Polyvertex grid per snapshot pointing at the
  // h5 file by its relative name.
  const std::string x = io::read_text_file(xdmf_file);
  EXPECT_EQ(x.rfind("<?xml", 0), 0u);
  EXPECT_NE(x.find("<Xdmf Version=\"3.0\""), std::string::npos);
  EXPECT_NE(x.find("GridType=\"Collection\" CollectionType=\"Temporal\""), std::string::npos);
  EXPECT_EQ(count(x, "TopologyType=\"Polyvertex\""), r.snapshots.size());
  EXPECT_EQ(count(x, "<Time Value="), r.snapshots.size());
  EXPECT_EQ(count(x, "NumberOfElements=\"" + std::to_string(balls) + "\""), r.snapshots.size());
  EXPECT_NE(x.find("Dimensions=\"" + std::to_string(balls) + " 3\""), std::string::npos);
  EXPECT_NE(x.find(">" + stem + ".h5:/snapshots/0/position</DataItem>"), std::string::npos);
  EXPECT_NE(x.find(">" + stem + ".h5:" + g + "/speed</DataItem>"), std::string::npos);
  EXPECT_EQ(count(x, "<Attribute Name=\"radius\""), r.snapshots.size());
  EXPECT_EQ(count(x, "<Grid"), count(x, "</Grid>"));
  EXPECT_EQ(count(x, "<Attribute"), count(x, "</Attribute>"));
  EXPECT_NE(x.find("</Xdmf>"), std::string::npos);
  // Well-formed XML, when xmllint is installed.
  if (std::system("command -v xmllint > /dev/null 2>&1") == 0) {
    EXPECT_EQ(std::system(("xmllint --noout '" + xdmf_file + "'").c_str()), 0);
  }
  fs::remove_all(dir);
}

TEST(TriaxialSnapshots, NoneWhenOff) {
  const Scene scene = testing::group_b();
  const auto spec = testing::cached_specimen(scene);
  const TriaxialResult r = run_triaxial(scene, {.sigma_3 = 0.4e6, .stop_after_peak = true}, spec);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_TRUE(r.snapshots.empty());
  // Taking snapshots only reads the balls: the same run with them is bitwise the same test.
  const TriaxialResult with =
      run_triaxial(scene, {.sigma_3 = 0.4e6, .stop_after_peak = true, .snapshot_every = 7}, spec);
  ASSERT_TRUE(with.ok) << with.failure;
  EXPECT_FALSE(with.snapshots.empty());
  EXPECT_EQ(with.series.sigma_1, r.series.sigma_1);
  EXPECT_EQ(with.series.eps_v, r.series.eps_v);
  EXPECT_EQ(with.summary.steps, r.summary.steps);
  const fs::path dir =
      fs::temp_directory_path() / ("demcal_no_snapshots_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  write_triaxial_results(dir.string(), scene, {r}, io::Provenance{});
  EXPECT_TRUE(fs::exists(dir / "results.h5"));
  EXPECT_FALSE(fs::exists(dir / (test_group(0.4e6).substr(7) + "_snapshots.h5")));
  EXPECT_FALSE(fs::exists(dir / (test_group(0.4e6).substr(7) + "_snapshots.xdmf")));
  EXPECT_FALSE(
      io::H5Reader((dir / "results.h5").string()).has_attr(test_group(0.4e6), "snapshots"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace demcal::exp
