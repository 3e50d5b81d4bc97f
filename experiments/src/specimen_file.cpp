#include "demcal/exp/specimen_file.hpp"

#include <sstream>
#include <stdexcept>

#include "demcal/io/hdf5_file.hpp"

namespace demcal::exp {
namespace {

constexpr const char* kFormat = "demcal specimen";
constexpr long long kVersion = 1;

std::vector<double> flatten(const std::vector<dem::Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const dem::Vec3& x : v) {
    out.push_back(x.x);
    out.push_back(x.y);
    out.push_back(x.z);
  }
  return out;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

std::vector<std::string> split_lines(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);)
    if (!l.empty()) out.push_back(l);
  return out;
}

}  // namespace

void write_specimen_file(const std::string& path, const Specimen& spec, const std::string& key) {
  io::H5Writer h(path);
  h.write_attr("/", "format", kFormat);
  h.write_attr("/", "version", kVersion);
  h.write_attr("/", "specimen_key", key);
  h.write_attr("/", "gravel_aspect_ratio", spec.gravel_aspect_ratio);
  h.write_attr("/", "cylinder_radius_m", spec.cylinder_radius);
  h.write_attr("/", "height_m", spec.height);
  h.write_attr("/", "porosity", spec.porosity);
  h.write_attr("/", "mean_overlap_ratio", spec.mean_overlap_ratio);
  h.write_attr("/", "d50_m", spec.d50);
  h.write_attr("/", "generation_steps", static_cast<long long>(spec.steps));
  h.write_attr("/", "generation_wall_s", spec.wall_seconds);
  h.write_matrix("balls", "pos_m", spec.pos.size(), 3, flatten(spec.pos));
  h.write_series("balls", "radius_m", spec.radius);
  std::vector<long long> first, members;
  std::vector<double> centroid, orient, volume;
  for (const SpecimenClump& c : spec.clumps) {
    first.push_back(static_cast<long long>(c.first_body));
    members.push_back(static_cast<long long>(c.members));
    centroid.insert(centroid.end(), {c.centroid.x, c.centroid.y, c.centroid.z});
    orient.insert(orient.end(), {c.orient.w, c.orient.x, c.orient.y, c.orient.z});
    volume.push_back(c.volume);
  }
  h.write_int_series("clumps", "first_body", first);
  h.write_int_series("clumps", "members", members);
  h.write_matrix("clumps", "centroid_m", spec.clumps.size(), 3, centroid);
  h.write_matrix("clumps", "orient_wxyz", spec.clumps.size(), 4, orient);
  h.write_series("clumps", "volume_m3", volume);
  h.write_string("", "warnings", join_lines(spec.warnings));
  h.commit();
}

std::shared_ptr<const Specimen> read_specimen_file(const std::string& path,
                                                   const std::string& expected_key) {
  const io::H5Reader h(path);
  const auto bad = [&](const std::string& why) {
    return std::runtime_error("specimen file " + path + ": " + why);
  };
  if (!h.has_attr("/", "format") || h.read_attr_string("/", "format") != kFormat)
    throw bad("not a demcal specimen file (no format attribute \"demcal specimen\")");
  const long long version = h.read_attr_int("/", "version");
  if (version != kVersion)
    throw bad("format version " + std::to_string(version) + ", this build reads version " +
              std::to_string(kVersion));
  const std::string key = h.read_attr_string("/", "specimen_key");
  if (key != expected_key)
    throw bad("it was generated for specimen key \"" + key + "\" but the scene gives \"" +
              expected_key +
              "\" (grading|fidelity|porosity|mu_gen|E_gen|density|seed|safety[|ar][|ds]); "
              "generate it again for this scene or use the scene it was made for");
  auto spec = std::make_shared<Specimen>();
  spec->gravel_aspect_ratio = h.read_attr_double("/", "gravel_aspect_ratio");
  spec->cylinder_radius = h.read_attr_double("/", "cylinder_radius_m");
  spec->height = h.read_attr_double("/", "height_m");
  spec->porosity = h.read_attr_double("/", "porosity");
  spec->mean_overlap_ratio = h.read_attr_double("/", "mean_overlap_ratio");
  spec->d50 = h.read_attr_double("/", "d50_m");
  spec->steps = static_cast<long>(h.read_attr_int("/", "generation_steps"));
  spec->wall_seconds = h.read_attr_double("/", "generation_wall_s");
  const io::Matrix pos = h.read_matrix("balls", "pos_m");
  spec->radius = h.read_series("balls", "radius_m");
  if (pos.cols != 3 || pos.rows != spec->radius.size())
    throw bad("balls/pos_m is " + std::to_string(pos.rows) + " x " + std::to_string(pos.cols) +
              ", expected " + std::to_string(spec->radius.size()) + " x 3 (one row per radius)");
  spec->pos.resize(pos.rows);
  for (std::size_t b = 0; b < pos.rows; ++b) spec->pos[b] = {pos(b, 0), pos(b, 1), pos(b, 2)};
  for (double r : spec->radius)
    if (!(r > 0.0)) throw bad("balls/radius_m holds a radius that is not > 0");
  const std::vector<long long> first = h.read_int_series("clumps", "first_body");
  const std::vector<long long> members = h.read_int_series("clumps", "members");
  const std::vector<double> volume = h.read_series("clumps", "volume_m3");
  const std::size_t nc = first.size();
  const io::Matrix centroid = h.read_matrix("clumps", "centroid_m");
  const io::Matrix orient = h.read_matrix("clumps", "orient_wxyz");
  if (members.size() != nc || volume.size() != nc || (nc > 0 && (centroid.rows != nc ||
                                                                  orient.rows != nc)))
    throw bad("the clumps/ arrays have different lengths");
  for (std::size_t c = 0; c < nc; ++c) {
    if (first[c] < 0 || members[c] < 1 ||
        static_cast<std::size_t>(first[c] + members[c]) > spec->radius.size())
      throw bad("clump " + std::to_string(c) + " names bodies outside the " +
                std::to_string(spec->radius.size()) + " balls");
    SpecimenClump k;
    k.first_body = static_cast<std::size_t>(first[c]);
    k.members = static_cast<std::size_t>(members[c]);
    k.centroid = {centroid(c, 0), centroid(c, 1), centroid(c, 2)};
    k.orient = {orient(c, 0), orient(c, 1), orient(c, 2), orient(c, 3)};
    k.volume = volume[c];
    spec->clumps.push_back(k);
  }
  spec->warnings = split_lines(h.read_string("", "warnings"));
  return spec;
}

}  // namespace demcal::exp
