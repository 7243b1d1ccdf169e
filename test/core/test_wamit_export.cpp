// WAMIT-format export (wamit_export.hpp, docs/reference/INTEROP.md) and STL export (mesh_export.hpp).
//
// The files are read back by a small reader written here from the WAMIT User Manual v7.4 (chapter
// 3 and sections 5.2, 5.6, 6.1), independently of the writer: it knows only the column order and
// the manual's non-dimensional forms, and recovers the dimensional values of the model.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <complex>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <fstream>
#include <map>
#include <set>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "drift_seakeeping/mesh_export.hpp"
#include "drift_seakeeping/radiation_limits.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/wamit_export.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "test_helpers.hpp"

using namespace drift_seakeeping::core;

namespace {

// ---- independent reader (WAMIT manual v7.4) --------------------------------------------------
// 1-based mode indices as in the files; rotational modes are 4, 5, 6.
int rotational(int mode) { return mode >= 4 ? 1 : 0; }

// `limit_columns`: the width of the .1 rows with PER = -1 (zero frequency) and PER = 0 (infinite
// frequency), which hold the added mass only (manual 5.2; OpenFAST HydroDyn reads them so).
std::vector<std::vector<double>> numericRows(const std::string& path, size_t columns, size_t limit_columns = 0) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::vector<std::vector<double>> rows;
  std::string text;
  while (std::getline(in, text)) {
    std::istringstream s(text);
    std::vector<double> row;
    double v;
    while (s >> v) row.push_back(v);
    const bool limit = limit_columns > 0 && !row.empty() && row[0] <= 0.0;
    EXPECT_EQ(row.size(), limit ? limit_columns : columns) << path << ": " << text;
    rows.push_back(row);
  }
  return rows;
}

struct Key {
  double period;
  double heading_deg;
  int mode;
  bool operator<(const Key& o) const {
    if (period != o.period) return period < o.period;
    if (heading_deg != o.heading_deg) return heading_deg < o.heading_deg;
    return mode < o.mode;
  }
};

// .3/.4 rows: PER BETA I Mod Pha Re Im -> dimensional complex value (scale = 1 / nondimensional unit)
std::map<Key, std::complex<double>> complexRows(const std::string& path, const std::function<double(int)>& unit) {
  std::map<Key, std::complex<double>> out;
  for (const auto& r : numericRows(path, 7)) {
    const int mode = static_cast<int>(r[2]);
    const std::complex<double> value(r[5], r[6]);
    // Mod and Pha [deg] describe the same number (manual eq. 3.1: Re{(U + iV) e^{i w t}} = W cos(w t + delta))
    EXPECT_NEAR(std::abs(value), r[3], 1e-8 * std::max(1.0, r[3])) << path;
    if (r[3] > 1e-12) EXPECT_NEAR(std::remainder(std::arg(value) * 180.0 / kPi - r[4], 360.0), 0.0, 1e-4) << path;
    out[{r[0], r[1], mode}] = value * unit(mode);
  }
  return out;
}

double relativeError(double got, double expected, double scale) { return std::abs(got - expected) / scale; }

// ---- the exported case -----------------------------------------------------------------------
const HullDescription& s175() {
  static const HullDescription d = loadHullDescription(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  return d;
}

SeakeepingOptions quickOptions() {
  SeakeepingOptions o = loadModelOptions(std::string(DS_CONFIG_DIR) + "/s175.yaml");
  o.strip_count = 20;
  o.frequency_step = 0.0;  // every frequency solved exactly: the heading-independence check is exact
  return o;
}

struct Exported {
  WamitExport data;
  std::string base;
  std::unique_ptr<SeakeepingModel> model;
  WamitRequest request;
};

const Exported& exported() {
  static const Exported e = [] {
    Exported out;
    out.model = std::make_unique<SeakeepingModel>(s175(), quickOptions());
    out.request.method = StripMethod::kAlternativeStrip;
    out.request.speed = 6.0;
    out.request.drift_angle = 5.0 * kPi / 180.0;
    out.request.headings = {150.0 * kPi / 180.0, kPi};
    out.request.omegas = {0.35, 0.5, 0.65, 0.8};
    out.request.ulen = 175.0;  // ULEN = Lpp: every exponent of the scaling matters
    out.data = computeWamitExport(*out.model, out.request);
    const std::string dir = (std::filesystem::path(testing::TempDir()) / "wamit_export").string();
    writeWamitFileSet(dir, "s175", out.data);
    out.base = dir + "/s175";
    return out;
  }();
  return e;
}

}  // namespace

// .1: recovered A = Abar rho L^k, B = Bbar rho omega L^k (omega = 2 pi / PER) equal the exported
// dimensional coefficients to 1e-6 of the matrix scale (10 significant digits are written).
TEST(WamitExport, RadiationFileRecoversDimensionalCoefficients) {
  const Exported& e = exported();
  const double rho = s175().water.density, L = e.request.ulen;
  const auto all_rows = numericRows(e.base + ".1", 5, 4);
  ASSERT_EQ(all_rows.size(), (e.data.radiation.size() + 2) * 25);
  // the limit rows first, as WAMIT writes them: PER = -1 (the lowest frequency's added mass as
  // the zero-frequency stand-in), then PER = 0 (the infinite-frequency added mass)
  for (size_t r = 0; r < 50; ++r) {
    const bool zero = r < 25;
    EXPECT_EQ(all_rows[r][0], zero ? -1.0 : 0.0);
    const Matrix6d& expected =
        zero ? e.data.radiation.front().added_mass : infiniteFrequencyAddedMass(*e.model, e.request.method, e.request.drift_angle);
    const int i = static_cast<int>(all_rows[r][1]), j = static_cast<int>(all_rows[r][2]);
    const double a = all_rows[r][3] * rho * std::pow(L, 3 + rotational(i) + rotational(j));
    const double scale = std::sqrt(std::abs(expected(i - 1, i - 1) * expected(j - 1, j - 1))) + 1.0;
    EXPECT_LT(relativeError(a, expected(i - 1, j - 1), scale), 1e-6) << (zero ? "A(0)" : "A(inf)") << i << j;
  }
  const std::vector<std::vector<double>> rows(all_rows.begin() + 50, all_rows.end());
  for (size_t r = 0; r < rows.size(); ++r) {
    const HydrodynamicsAtFrequency& f = e.data.radiation[r / 25];
    const double omega = 2.0 * kPi / rows[r][0];
    EXPECT_NEAR(omega, f.omega, 1e-9 * f.omega);
    const int i = static_cast<int>(rows[r][1]), j = static_cast<int>(rows[r][2]);
    const double k = 3 + rotational(i) + rotational(j);
    const double a = rows[r][3] * rho * std::pow(L, k), b = rows[r][4] * rho * omega * std::pow(L, k);
    const double a_scale = std::sqrt(std::abs(f.added_mass(i - 1, i - 1) * f.added_mass(j - 1, j - 1))) + 1.0;
    const double b_scale = std::sqrt(std::abs(f.damping(i - 1, i - 1) * f.damping(j - 1, j - 1))) + 1.0;
    EXPECT_LT(relativeError(a, f.added_mass(i - 1, j - 1), a_scale), 1e-6) << "A" << i << j;
    EXPECT_LT(relativeError(b, f.damping(i - 1, j - 1), b_scale), 1e-6) << "B" << i << j;
  }
  // periods decrease down the file (BEMRosetta tells periods from frequencies this way)
  EXPECT_GT(rows.front()[0], rows.back()[0]);
}

// The .1 rows come from the beam heading, where omega_e = omega. Strip-theory coefficients depend
// on the heading only through omega_e, so a head-sea computation at the wave frequency with the same
// omega_e gives the same A and B: omega = (1 - sqrt(1 - 4 U' omega_e / g)) g / (2 U') with
// U' = U cos(mu - beta) (deep-water encounter relation solved for omega).
TEST(WamitExport, RadiationCoefficientsDependOnEncounterFrequencyOnly) {
  const Exported& e = exported();
  const double g = s175().water.gravity;
  const ShipCondition head{e.request.speed, e.request.drift_angle, kPi};
  const double u = e.request.speed * std::cos(head.wave_heading - head.drift_angle);  // < 0: head seas
  for (const HydrodynamicsAtFrequency& target : e.data.radiation) {
    const double omega = (1.0 - std::sqrt(1.0 - 4.0 * u * target.omega / g)) * g / (2.0 * u);
    const HydrodynamicsAtFrequency f = e.model->coefficients(e.request.method, head, {omega}).frequencies[0];
    ASSERT_NEAR(f.encounter_frequency, target.omega, 1e-9);
    EXPECT_LT((f.added_mass - target.added_mass).norm(), 1e-6 * target.added_mass.norm());
    EXPECT_LT((f.damping - target.damping).norm(), 1e-6 * target.damping.norm());
  }
}

// .3 and .4: X = Xbar rho g A L^m, xi = xibar A / L^n recover the forces of `coefficients` and the
// RAOs of `motions` (what the CLI prints) for every wave period and heading, to 1e-6.
TEST(WamitExport, ExcitationAndMotionFilesRecoverCliValues) {
  const Exported& e = exported();
  const double rho_g = s175().water.density * s175().water.gravity, L = e.request.ulen;
  const auto forces = complexRows(e.base + ".3", [&](int mode) { return rho_g * std::pow(L, 2 + rotational(mode)); });
  const auto motions = complexRows(e.base + ".4", [&](int mode) { return std::pow(L, -rotational(mode)); });
  ASSERT_EQ(forces.size(), e.request.omegas.size() * e.request.headings.size() * 5);
  ASSERT_EQ(motions.size(), forces.size());
  for (double heading : e.request.headings) {
    const ShipCondition c{e.request.speed, e.request.drift_angle, heading};
    const CoefficientSet set = e.model->coefficients(e.request.method, c, e.request.omegas);
    const MotionSet raos = e.model->motions(e.request.method, c, e.request.omegas);
    for (size_t k = 0; k < e.request.omegas.size(); ++k) {
      // find the row by its printed period and heading (as a reader would)
      const double period = 2.0 * kPi / e.request.omegas[k];
      const double heading_deg = heading * 180.0 / kPi;
      for (int mode = 2; mode <= 6; ++mode) {
        auto match = [&](const std::map<Key, std::complex<double>>& rows) {
          for (const auto& row : rows)
            if (std::abs(row.first.period - period) < 1e-7 * period &&
                std::abs(row.first.heading_deg - heading_deg) < 1e-5 && row.first.mode == mode)
              return row.second;
          ADD_FAILURE() << "no row for period " << period << " heading " << heading_deg << " mode " << mode;
          return std::complex<double>();
        };
        const std::complex<double> f = set.frequencies[k].exciting_force(mode - 1);
        const std::complex<double> xi = raos.frequencies[k].amplitude(mode - 2);
        const double f_scale = set.frequencies[k].exciting_force.cwiseAbs().maxCoeff();
        EXPECT_LT(std::abs(match(forces) - f) / f_scale, 1e-6) << "F" << mode << " omega " << e.request.omegas[k];
        EXPECT_LT(std::abs(match(motions) - xi), 1e-6 * std::max(std::abs(xi), 1e-3))
            << "xi" << mode << " omega " << e.request.omegas[k];
      }
    }
  }
}

// With the surge mode (formulation.surge: slender_body) surge is mode 1 of every file: 36 .1 rows
// per frequency, 6 .3 and .4 rows per frequency and heading, IMODE(1) = 1 in the .pot; the surge
// rows recover the model's A11, F1 and surge RAO (to the 10 written digits).
TEST(WamitExport, SurgeModeWritesSurgeRows) {
  SeakeepingOptions options = quickOptions();
  options.surge = SurgeMode::kSlenderBody;
  SeakeepingModel model(s175(), options);
  WamitRequest request;
  request.method = StripMethod::kStrip;
  request.headings = {kPi};
  request.omegas = {0.4, 0.6};
  const WamitExport data = computeWamitExport(model, request);
  ASSERT_TRUE(data.surge);
  const std::string dir = (std::filesystem::path(testing::TempDir()) / "wamit_export_surge").string();
  writeWamitFileSet(dir, "s175", data);
  const double rho = s175().water.density, rho_g = rho * s175().water.gravity;
  const auto radiation = numericRows(dir + "/s175.1", 5, 4);
  ASSERT_EQ(radiation.size(), (data.radiation.size() + 2) * 36);
  const auto forces = complexRows(dir + "/s175.3", [&](int) { return rho_g; });  // ULEN 1 m
  const auto motions = complexRows(dir + "/s175.4", [](int) { return 1.0; });
  ASSERT_EQ(forces.size(), request.omegas.size() * 6);
  const CoefficientSet set = model.coefficients(request.method, {0.0, 0.0, kPi}, request.omegas);
  const MotionSet raos = model.motions(request.method, {0.0, 0.0, kPi}, request.omegas);
  for (size_t k = 0; k < request.omegas.size(); ++k) {
    const double period = 2.0 * kPi / request.omegas[k];
    for (const auto& [key, value] : forces)
      if (key.mode == 1 && std::abs(key.period - period) < 1e-7 * period)
        EXPECT_LT(std::abs(value - set.frequencies[k].exciting_force(kSurge)), 1e-6 * std::abs(value)) << k;
    for (const auto& [key, value] : motions)
      if (key.mode == 1 && std::abs(key.period - period) < 1e-7 * period)
        EXPECT_LT(std::abs(value - raos.frequencies[k].surge), 1e-6 * std::abs(value)) << k;
  }
  int surge_rows = 0;
  for (const auto& row : radiation)
    if (row[1] == 1.0 && row[2] == 1.0 && row[0] > 0.0) {
      const double omega = 2.0 * kPi / row[0];
      for (const HydrodynamicsAtFrequency& f : data.radiation)
        if (std::abs(f.omega - omega) < 1e-9 * omega) {
          EXPECT_LT(std::abs(row[3] * rho - f.added_mass(kSurge, kSurge)), 1e-6 * f.added_mass(kSurge, kSurge));
          ++surge_rows;
        }
    }
  EXPECT_EQ(surge_rows, static_cast<int>(data.radiation.size()));
  std::ifstream pot(dir + "/s175.pot");
  const std::string text((std::istreambuf_iterator<char>(pot)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find(" 1 1 1 1 1 1   IMODE(1-6)"), std::string::npos) << text;
}

// .hst: C = Cbar rho g L^k (k = 2, 3, 4) recovers the restoring matrix about G; all 36 entries.
TEST(WamitExport, RestoringFileRecoversHydrostatics) {
  const Exported& e = exported();
  const double rho_g = s175().water.density * s175().water.gravity, L = e.request.ulen;
  const auto rows = numericRows(e.base + ".hst", 3);
  ASSERT_EQ(rows.size(), 36u);
  const Matrix6d& c = e.model->hydrostatics().restoring;
  for (const auto& r : rows) {
    const int i = static_cast<int>(r[0]), j = static_cast<int>(r[1]);
    const double value = r[2] * rho_g * std::pow(L, 2 + rotational(i) + rotational(j));
    EXPECT_LT(std::abs(value - c(i - 1, j - 1)), 1e-6 * std::abs(c(i - 1, i - 1)) + 1e-9) << "C" << i << j;
  }
  // C33 / (rho g) is the waterplane area [m^2]
  EXPECT_NEAR(c(kHeave, kHeave) / rho_g, e.model->hydrostatics().waterplane_area,
              1e-9 * e.model->hydrostatics().waterplane_area);
}

// .gdf: the panels (body axes at G, XBODY(3) = KG - T from the .pot) enclose with the free
// surface the displaced volume: V = Int Z n_Z dS over the wetted panels, n the normal of WAMIT's
// vertex order (anticlockwise seen from the fluid, so n points into the fluid: a wrong order gives
// -V); the lid Z = 0 adds nothing. Same triangles, 10 digits: 1e-7. (A real WAMIT GDF, bemio's
// sphere.gdf, has its first bottom panel's normal pointing down, into the fluid, too.)
TEST(WamitExport, GeometryFileEnclosesTheDisplacedVolume) {
  const Exported& e = exported();
  std::ifstream pot(e.base + ".pot");
  std::string text;
  double xbody_z = std::nan("");
  while (std::getline(pot, text))
    if (text.find("XBODY") != std::string::npos) {
      std::istringstream s(text);
      double x, y;
      s >> x >> y >> xbody_z;
    }
  EXPECT_NEAR(xbody_z, s175().mass.kg - s175().hull.draft, 1e-9);
  std::ifstream gdf(e.base + ".gdf");
  std::getline(gdf, text);  // title
  double ulen, gravity;
  gdf >> ulen >> gravity;
  std::getline(gdf, text);
  int isx, isy, panels;
  gdf >> isx >> isy;
  std::getline(gdf, text);
  gdf >> panels;
  EXPECT_EQ(ulen, e.request.ulen);
  EXPECT_EQ(gravity, s175().water.gravity);
  EXPECT_EQ(isx, 0);
  EXPECT_EQ(isy, 0);
  double volume = 0.0;
  for (int p = 0; p < panels; ++p) {
    Eigen::Vector3d v[4];
    for (auto& vertex : v) {
      gdf >> vertex.x() >> vertex.y() >> vertex.z();
      vertex.z() += xbody_z;  // global Z
    }
    // quadrilateral as two triangles (0,1,2) and (0,2,3); vertices anticlockwise seen from the fluid
    for (const auto& t : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
      const Eigen::Vector3d area = 0.5 * (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]);
      const double z_mean = (v[t[0]].z() + v[t[1]].z() + v[t[2]].z()) / 3.0;
      EXPECT_LE(z_mean, 1e-9);
      volume += z_mean * area.z();
    }
  }
  ASSERT_TRUE(gdf.good());
  EXPECT_NEAR(volume, e.model->hydrostatics().volume, 1e-7 * e.model->hydrostatics().volume);
}

// The published layout: WAMIT User Manual v7.4 section 5.6 gives the .hst rows as "I J C(I,J)"
// with C = Cbar rho g L^k. Three rows of a real WAMIT .hst (WEC-Sim/bemio,
// tutorials/wamit/sphere/sphere.hst: a sphere of radius 5 m, ULEN = 1) read with the same reader:
// C(3,3) is rho g times the waterplane area pi r^2 = 78.54 m^2 (0.05 %: the panels are chords).
TEST(WamitExport, PublishedWamitHstLayoutReadsAsWaterplaneArea) {
  const std::string excerpt = "     3     3   7.851352E+01\n     3     4  -2.195940E-02\n     4     4   5.232158E+02\n";
  const std::string path = (std::filesystem::path(testing::TempDir()) / "sphere_excerpt.hst").string();
  std::ofstream(path) << excerpt;
  const auto rows = numericRows(path, 3);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][0], 3);
  EXPECT_EQ(rows[0][1], 3);
  const double area = rows[0][2] * std::pow(1.0, 2);  // Cbar(3,3) L^2
  EXPECT_NEAR(area, kPi * 25.0, 5e-4 * kPi * 25.0);
  // our file has the same three-column layout and mode numbering (1-based, row-major)
  const auto ours = numericRows(exported().base + ".hst", 3);
  EXPECT_EQ(ours[14][0], 3);
  EXPECT_EQ(ours[14][1], 3);
  EXPECT_EQ(ours[15][1], 4);
}

// WAMIT .1/.3/.4 column order from the manual (section 5.2) checked on our files: PER [s] > 0,
// BETA [deg], integer mode indices 2..6 (no surge), Mod >= 0.
TEST(WamitExport, NumericFilesFollowTheManualColumnOrder) {
  const Exported& e = exported();
  for (const auto& r : numericRows(e.base + ".1", 5, 4)) {
    EXPECT_TRUE(r[0] > 0.0 || r[0] == 0.0 || r[0] == -1.0) << r[0];
    EXPECT_GE(r[1], 2);
    EXPECT_LE(r[2], 6);
    EXPECT_EQ(r[1], std::floor(r[1]));
  }
  for (const char* ext : {".3", ".4"})
    for (const auto& r : numericRows(e.base + ext, 7)) {
      EXPECT_GT(r[0], 0.0);
      EXPECT_TRUE(std::abs(r[1] - 150.0) < 1e-9 || std::abs(r[1] - 180.0) < 1e-9) << r[1];
      EXPECT_GE(r[2], 2);
      EXPECT_GE(r[3], 0.0);
    }
}

// Encounter periods: one heading, and the .1, .3 and .4 files share one period grid (2 pi/|omega_e|),
// the set a zero-speed reader (BEMRosetta) expects; values unchanged, only the first column.
TEST(WamitExport, EncounterPeriodsShareOneGrid) {
  const Exported& e = exported();
  WamitRequest r = e.request;
  r.headings = {150.0 * kPi / 180.0};
  r.periods = WamitPeriods::kEncounter;
  const WamitExport data = computeWamitExport(*e.model, r);
  std::ostringstream one, three;
  writeWamitRadiation(one, data);
  writeWamitExcitation(three, data);
  auto periods = [](const std::string& text) {
    std::set<double> out;
    std::istringstream in(text);
    std::string row;
    while (std::getline(in, row)) out.insert(std::stod(row));
    return out;
  };
  std::set<double> p1 = periods(one.str());
  const std::set<double> p3 = periods(three.str());
  // other than the zero and infinite frequency rows (HydroDyn's condition on .1 and .3)
  ASSERT_EQ(p1.erase(-1.0) + p1.erase(0.0), 2u);
  ASSERT_EQ(p1.size(), r.omegas.size());
  EXPECT_EQ(p1, p3);
  for (const HydrodynamicsAtFrequency& f : data.headings.front().forces)
    EXPECT_EQ(p1.count(std::stod([&] {
                char t[32];
                std::snprintf(t, sizeof(t), "%16.9E", 2.0 * kPi / std::abs(f.encounter_frequency));
                return std::string(t);
              }())),
              1u);
}

TEST(WamitExport, BadRequestsNameTheField) {
  SeakeepingModel& model = *exported().model;
  auto error = [&](WamitRequest r) { return drift_seakeeping_test::errorOf([&] { computeWamitExport(model, r); }); };
  WamitRequest r;
  r.omegas = {0.5};
  r.ulen = 0.0;
  EXPECT_NE(error(r).find("ulen"), std::string::npos) << error(r);
  r.ulen = 1.0;
  r.periods = WamitPeriods::kEncounter;
  r.headings = {kPi, 0.5 * kPi};
  EXPECT_NE(error(r).find("headings"), std::string::npos) << error(r);
  r.periods = WamitPeriods::kWave;
  r.omegas = {0.5, -1.0};
  EXPECT_NE(error(r).find("omega"), std::string::npos) << error(r);
}

// A frequency whose encounter frequency the sections cannot resolve at one of the headings is
// left out of every file and listed in .info rather than refusing the whole set; the .info states
// the limit rows and the Kramers-Kronig residual.
TEST(WamitExport, UnresolvedFrequenciesAreLeftOutAndListed) {
  const Exported& e = exported();
  WamitRequest r = e.request;
  const double highest = e.model->maxEncounterFrequency();
  r.omegas = {0.5, 0.8, 1.4, 1.6};  // at U = 6 m/s, mu = 180 deg: omega_e of 1.6 rad/s is 3.17 rad/s
  ASSERT_GT(std::abs(e.model->encounterFrequency(r.method, {r.speed, r.drift_angle, kPi}, 1.6)), highest);
  ASSERT_LT(std::abs(e.model->encounterFrequency(r.method, {r.speed, r.drift_angle, kPi}, 1.4)), highest);
  const WamitExport data = computeWamitExport(*e.model, r);
  EXPECT_EQ(data.unresolved_omegas, (std::vector<double>{1.6}));
  ASSERT_EQ(data.radiation.size(), 3u);
  EXPECT_EQ(data.headings.front().forces.size(), 3u);
  std::ostringstream info;
  writeWamitInfo(info, data);
  EXPECT_NE(info.str().find("unresolved_omegas_rad_per_s: 1.6\n"), std::string::npos) << info.str();
  EXPECT_NE(info.str().find("kramers_kronig_residual: "), std::string::npos);
  EXPECT_NE(info.str().find("limit_rows_1: PER = 0 the infinite-frequency added mass"), std::string::npos);
  r.omegas = {2.0, 2.5};  // none resolved in head seas
  EXPECT_NE(drift_seakeeping_test::errorOf([&] { computeWamitExport(*e.model, r); }).find("resolve"), std::string::npos);
}

// ---- STL -----------------------------------------------------------------------------------------
namespace {

std::vector<Eigen::Vector3d> asciiStlVertices(const std::string& text) {
  std::istringstream in(text);
  std::vector<Eigen::Vector3d> out;
  std::string word;
  while (in >> word)
    if (word == "vertex") {
      Eigen::Vector3d v;
      in >> v.x() >> v.y() >> v.z();
      out.push_back(v);
    }
  return out;
}

std::vector<Eigen::Vector3d> binaryStlVertices(const std::string& bytes) {
  std::uint32_t count;
  std::memcpy(&count, bytes.data() + 80, 4);  // little-endian host assumed (x86, arm)
  EXPECT_EQ(bytes.size(), 84u + 50u * count);
  std::vector<Eigen::Vector3d> out;
  for (std::uint32_t t = 0; t < count; ++t)
    for (int corner = 0; corner < 3; ++corner) {
      float xyz[3];
      std::memcpy(xyz, bytes.data() + 84 + 50 * t + 12 * (corner + 1), 12);
      out.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  return out;
}

double enclosedVolume(const std::vector<Eigen::Vector3d>& v) {
  double volume = 0.0;
  for (size_t t = 0; t + 2 < v.size(); t += 3) volume += v[t].dot(v[t + 1].cross(v[t + 2])) / 6.0;
  return volume;
}

}  // namespace

// The STL of the hull encloses the hydrostatic volume (divergence theorem on the facets read
// back): ASCII with 10 digits to 1e-8, binary float32 (6e-8 relative per coordinate) to 1e-6.
TEST(StlExport, AsciiAndBinaryEncloseTheDisplacedVolume) {
  const Hull hull(s175().hull);
  const double volume = exported().model->hydrostatics().volume;
  std::ostringstream ascii, binary;
  writeStlAscii(ascii, hull.mesh(), "S-175");
  writeStlBinary(binary, hull.mesh(), "S-175");
  const auto a = asciiStlVertices(ascii.str());
  const auto b = binaryStlVertices(binary.str());
  ASSERT_EQ(a.size(), 3 * hull.mesh().triangles.size());
  ASSERT_EQ(b.size(), a.size());
  EXPECT_NEAR(enclosedVolume(a), volume, 1e-8 * volume);
  EXPECT_NEAR(enclosedVolume(b), volume, 1e-6 * volume);
  EXPECT_NE(binary.str().rfind("solid", 0), 0u);  // a binary header must not look like ASCII
}
