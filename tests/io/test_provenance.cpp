// Provenance against the generated build_info and its HDF5 round trip.
#include <gtest/gtest.h>

#include "demcal/io/build_info.hpp"
#include "demcal/io/hdf5_file.hpp"
#include "demcal/io/provenance.hpp"
#include "temp_dir.hpp"

namespace demcal::io {
namespace {

TEST(Provenance, VersionLineFormat) {
  EXPECT_EQ(version_line("calibrate"), std::string("demcal calibrate ") + build_info::version +
                                           " (git " + build_info::git_revision + ", " +
                                           build_info::build_type + ", " + build_info::compiler +
                                           ")");
  EXPECT_EQ(version_line("calibrate").rfind("demcal calibrate 0.1.0 (git ", 0), 0u);
}

TEST(Provenance, RoundTripsThroughHdf5) {
  const char* argv[] = {"calibrate", "--config", "my scene.yaml", "it's"};
  Provenance p = make_provenance("calibrate", 4, argv);
  EXPECT_EQ(p.command_line, "calibrate --config 'my scene.yaml' 'it'\\''s'");
  EXPECT_NE(p.library_versions.find("yaml-cpp"), std::string::npos);
  EXPECT_NE(p.library_versions.find("HDF5 1."), std::string::npos);
  EXPECT_EQ(p.git_revision, build_info::git_revision);
  EXPECT_EQ(p.started_utc.size(), 20u);
  p.seed = 12345;
  p.input_yaml = "seed: 12345\nmaterials: {}\n";
  p.library_versions += ", Ceres 2.1.0";

  testing::TempDir tmp;
  const std::string file = tmp.file("p.h5");
  {
    H5Writer w(file);
    write_provenance(w, "provenance", p);
    w.commit();
  }
  H5Reader r(file);
  Provenance q = read_provenance(r, "provenance");
  EXPECT_EQ(q.program, p.program);
  EXPECT_EQ(q.git_revision, p.git_revision);
  EXPECT_EQ(q.build_type, p.build_type);
  EXPECT_EQ(q.compiler, p.compiler);
  EXPECT_EQ(q.input_yaml, p.input_yaml);
  EXPECT_EQ(q.command_line, p.command_line);
  EXPECT_EQ(q.seed, 12345);
  EXPECT_EQ(q.library_versions, p.library_versions);
  EXPECT_EQ(q.started_utc, p.started_utc);
  EXPECT_EQ(r.read_attr_string("provenance", "version_line"), version_line("calibrate"));
}

}  // namespace
}  // namespace demcal::io
