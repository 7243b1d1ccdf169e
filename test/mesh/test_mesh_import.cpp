// Mesh hulls through assimp (mesh_import.hpp): the S-175 from its offsets written as STL (ASCII
// and binary) and read back as a `hull: {mesh: ...}` file gives the same hydrostatics and RAOs.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "drift_seakeeping/mesh_export.hpp"
#include "drift_seakeeping/mesh_import.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"

using namespace drift_seakeeping::core;

namespace {

const std::string kS175 = std::string(DS_CONFIG_DIR) + "/s175.yaml";

std::string tempPath(const std::string& name) {
  return (std::filesystem::path(testing::TempDir()) / name).string();
}

// The S-175 hull file with its hull replaced by `mesh: file` (origin: the AP on the waterline,
// where the exported hull frame has its origin), its bilge keels, mass block and water unchanged.
ConfigNode meshHullRoot(const std::string& file) {
  const ConfigNode offsets = loadYamlFile(kS175);
  ConfigNode hull = ConfigNode::map();
  hull.set("bilge_keels", *offsets.at("hull", "").find("bilge_keels"));
  hull.set("name", ConfigNode::string("S-175 mesh"));
  hull.set("mesh", ConfigNode::string(file));
  hull.set("units", ConfigNode::string("m"));
  ConfigNode origin = ConfigNode::list();
  for (int k = 0; k < 3; ++k) origin.push_back(ConfigNode::number(0.0));
  hull.set("origin", std::move(origin));
  hull.set("length_between_perpendiculars", ConfigNode::number(175.0));
  ConfigNode root = ConfigNode::map();
  for (const std::string& key : offsets.keys()) root.set(key, key == "hull" ? hull : *offsets.find(key));
  return root;
}

struct RoundTrip {
  HullDescription offsets, ascii, binary;
};

const RoundTrip& roundTrip() {
  static const RoundTrip r = [] {
    RoundTrip out;
    out.offsets = loadHullDescription(kS175);
    const Hull hull(out.offsets.hull);
    {
      std::ofstream a(tempPath("s175_ascii.stl"));
      writeStlAscii(a, hull.mesh(), "S-175");
      std::ofstream b(tempPath("s175_binary.stl"), std::ios::binary);
      writeStlBinary(b, hull.mesh(), "S-175");
    }
    out.ascii = parseHullDescriptionWithMesh(meshHullRoot(tempPath("s175_ascii.stl")), "");
    out.binary = parseHullDescriptionWithMesh(meshHullRoot(tempPath("s175_binary.stl")), "");
    return out;
  }();
  return r;
}

void expectWithin(double got, double expected, double fraction, const char* what) {
  EXPECT_LE(std::abs(got - expected), fraction * std::abs(expected)) << what << ": " << got << " vs " << expected;
}

}  // namespace

// Hydrostatics of the mesh hull agree with the offsets within 0.1 % (the tolerance; the
// mesh is the offsets' own surface in float32, with the lid re-triangulated as a fan).
TEST(MeshImport, S175StlRoundTripHydrostatics) {
  const RoundTrip& r = roundTrip();
  for (const HullDescription* d : {&r.ascii, &r.binary}) {
    ASSERT_TRUE(d->hull.mesh);
    const SeakeepingModel a(r.offsets), b(*d);
    const Hydrostatics &x = a.hydrostatics(), &y = b.hydrostatics();
    expectWithin(y.volume, x.volume, 1e-3, "volume");
    expectWithin(y.lcb, x.lcb, 1e-3, "LCB");
    expectWithin(y.kb, x.kb, 1e-3, "KB");
    expectWithin(y.waterplane_area, x.waterplane_area, 1e-3, "Awp");
    expectWithin(y.lcf, x.lcf, 1e-3, "LCF");
    expectWithin(y.gm_transverse, x.gm_transverse, 1e-3, "GMt");
    expectWithin(y.gm_longitudinal, x.gm_longitudinal, 1e-3, "GMl");
    expectWithin(y.restoring(kHeave, kHeave), x.restoring(kHeave, kHeave), 1e-3, "C33");
    expectWithin(y.restoring(kRoll, kRoll), x.restoring(kRoll, kRoll), 1e-3, "C44");
    expectWithin(y.restoring(kPitch, kPitch), x.restoring(kPitch, kPitch), 1e-3, "C55");
    expectWithin(d->hull.draft, r.offsets.hull.draft, 1e-6, "draft");
    expectWithin(d->mass.displacement_mass, r.offsets.mass.displacement_mass, 1e-12, "given mass kept");
  }
}

// RAOs of strip and asm at beta = 0 and 5 deg agree within 0.5 % of each mode's peak, roll within
// 0.8 %. The two hulls are not cut alike: the offsets' strips are cuts of the smooth surface
// (docs/theory/SECTIONS.md section 3), the mesh hull's of its triangulation (four mesh stations per
// interval between offsets). Measured: sway, heave, pitch, yaw 0.02-0.13 %; roll, the mode most
// sensitive to the sections near its resonance, 0.47 % (both methods, beta = 0) and 0.58 % (asm,
// 5 deg).
TEST(MeshImport, S175StlRoundTripRaos) {
  const RoundTrip& r = roundTrip();
  SeakeepingOptions options = loadModelOptions(kS175);
  options.strip_count = 24;
  SeakeepingModel a(r.offsets, options), b(r.ascii, options);
  std::vector<double> omegas;
  for (double w = 0.25; w <= 1.3; w += 0.05) omegas.push_back(w);
  for (StripMethod method : {StripMethod::kStrip, StripMethod::kAlternativeStrip})
    for (double drift_deg : {0.0, 5.0}) {
      const ShipCondition c{8.0, drift_deg * kPi / 180.0, 150.0 * kPi / 180.0};
      const MotionSet x = a.motions(method, c, omegas), y = b.motions(method, c, omegas);
      for (int mode = 0; mode < 5; ++mode) {
        double peak = 0.0, worst = 0.0;
        for (size_t k = 0; k < omegas.size(); ++k) {
          peak = std::max(peak, std::abs(x.frequencies[k].amplitude(mode)));
          worst = std::max(worst, std::abs(x.frequencies[k].amplitude(mode) - y.frequencies[k].amplitude(mode)));
        }
        std::printf("%s beta %.0f mode %d: %.3f %% of the peak\n", methodName(method).c_str(), drift_deg, mode + 2,
                    100 * worst / peak);
        EXPECT_LE(worst, (mode == 2 ? 8e-3 : 5e-3) * peak) << methodName(method) << " beta " << drift_deg << " mode " << mode + 2
                                      << ": peak " << peak;
      }
    }
}

TEST(MeshImport, MissingOrUnreadableFileIsNamed) {
  std::string e;
  try {
    parseHullDescriptionWithMesh(meshHullRoot(tempPath("no_such.stl")), "");
  } catch (const ConfigError& error) {
    e = error.what();
  }
  EXPECT_NE(e.find("hull.mesh: no such mesh file"), std::string::npos) << e;
  std::ofstream(tempPath("garbage.stl")) << "this is not a mesh\n";
  e.clear();
  try {
    parseHullDescriptionWithMesh(meshHullRoot(tempPath("garbage.stl")), "");
  } catch (const ConfigError& error) {
    e = error.what();
  }
  EXPECT_NE(e.find("hull.mesh"), std::string::npos) << e;
}

// OBJ and PLY come with assimp: a 20 x 6 x 5 m box drawn in millimetres, y forward, with a draft of
// 2 m, displaces exactly 20 x 6 x 2 = 240 m^3 (the mesh is exact).
TEST(MeshImport, ObjAndPlyBoxInMillimetres) {
  const double v[8][3] = {{0, 0, 0},     {6000, 0, 0},     {0, 20000, 0},     {6000, 20000, 0},
                          {0, 0, 5000},  {6000, 0, 5000},  {0, 20000, 5000},  {6000, 20000, 5000}};
  // outward (counter-clockwise seen from outside) with x to starboard, y forward, z up
  const int f[12][3] = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                        {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  {
    std::ofstream obj(tempPath("box.obj"));
    for (const auto& p : v) obj << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for (const auto& t : f) obj << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    std::ofstream ply(tempPath("box.ply"));
    ply << "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
           "element face 12\nproperty list uchar int vertex_indices\nend_header\n";
    for (const auto& p : v) ply << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
    for (const auto& t : f) ply << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  for (const char* name : {"box.obj", "box.ply"}) {
    const ConfigNode root = parseYamlString(std::string("hull: {mesh: ") + tempPath(name) +
                                            ", units: mm, forward_axis: y, up_axis: z, draft: 2.0}\n"
                                            "mass: {lcg: 10.0, kg: 2.0, radii_of_gyration: {roll: 2.1, pitch: 5.0, yaw: 5.0}}\n");
    const HullDescription d = parseHullDescriptionWithMesh(root, "");
    ASSERT_TRUE(d.hull.mesh) << name;
    EXPECT_NEAR(d.hull.mesh->volumeMoments().volume, 240.0, 1e-9 * 240.0) << name;
    EXPECT_NEAR(d.hull.draft, 2.0, 1e-12) << name;
    EXPECT_NEAR(d.hull.length_between_perpendiculars, 20.0, 1e-9) << name;
  }
}
