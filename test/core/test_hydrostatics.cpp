// Hull model and hydrostatics: the mesh is closed, outward and mirror-symmetric; box barge exact;
// Wigley hulls against quadrature of the hull formula; S-175 against VERES.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "drift_seakeeping/hull.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace ds = drift_seakeeping::core;

namespace {

const std::string kConfigDir = DS_CONFIG_DIR;

ds::HullGeometry boxGeometry(double length, double breadth, double draft, double depth) {
  ds::HullGeometry hull;
  hull.name = "box";
  hull.length_between_perpendiculars = length;
  hull.draft = draft;
  for (double x : {0.0, length}) hull.sections.push_back({x, {0.0, 0.5 * breadth, 0.5 * breadth}, {0.0, 0.0, depth}});
  return hull;
}

ds::MassProperties massOf(double m, double lcg, double kg, double r_roll, double r_pitch, double r_yaw) {
  ds::MassProperties mass;
  mass.displacement_mass = m;
  mass.displacement_given = true;
  mass.lcg = lcg;
  mass.kg = kg;
  mass.radius_roll = r_roll;
  mass.radius_pitch = r_pitch;
  mass.radius_yaw = r_yaw;
  return mass;
}

// Journee's Wigley hulls: half-breadth [m] at x from the aft end and z above the base line.
struct Wigley {
  double alpha, length = 3.0, breadth = 0.3, draft = 0.1875;

  double halfBreadth(double x, double z) const {
    const double xi = 2.0 * x / length - 1.0, zeta = (draft - z) / draft;
    const double eta = (1 - zeta * zeta) * (1 - xi * xi) * (1 + 0.2 * xi * xi) +
                       alpha * zeta * zeta * (1 - std::pow(zeta, 8)) * std::pow(1 - xi * xi, 4);
    return std::max(0.0, 0.5 * breadth * eta);
  }

  // Offsets at `stations` uniform stations and `waterlines` keel-clustered waterlines (as the
  // generator script of config/wigley_*.yaml).
  ds::HullGeometry geometry(int stations, int waterlines) const {
    ds::HullGeometry hull;
    hull.name = "Wigley";
    hull.length_between_perpendiculars = length;
    hull.draft = draft;
    for (int i = 0; i < stations; ++i) {
      ds::HullSection section;
      section.x = length * i / (stations - 1);
      for (int j = 0; j < waterlines; ++j) {
        const double z = j + 1 == waterlines ? draft : draft * (1 - std::cos(0.5 * ds::kPi * j / (waterlines - 1)));
        section.z.push_back(z);
        section.y.push_back(halfBreadth(section.x, z));
      }
      hull.sections.push_back(section);
    }
    return hull;
  }
};

// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n; independent of the library).
std::vector<std::pair<double, double>> gaussLegendre(int n) {
  std::vector<std::pair<double, double>> rule;
  for (int i = 1; i <= n; ++i) {
    double x = std::cos(ds::kPi * (i - 0.25) / (n + 0.5)), dp = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double step = p1 / dp;
      x -= step;
      if (std::abs(step) < 1e-15) break;
    }
    rule.emplace_back(x, 2.0 / ((1 - x * x) * dp * dp));
  }
  return rule;
}

// Exact properties of the Wigley formula by 24-point Gauss quadrature in x and z (exact for the
// polynomial integrands: degree <= 40 in xi and <= 11 in zeta; y^3 has degree 24 in xi).
struct WigleyExact {
  double volume = 0, kb = 0, waterplane_area = 0, inertia_transverse = 0, inertia_longitudinal = 0, wetted_surface = 0;
};

WigleyExact wigleyExact(const Wigley& w) {
  const auto rule = gaussLegendre(24);
  WigleyExact e;
  double moment_z = 0.0;
  for (const auto& [sx, wx] : rule) {
    const double x = 0.5 * w.length * (sx + 1), dx = 0.5 * w.length * wx;
    const double y_wl = w.halfBreadth(x, w.draft);
    e.waterplane_area += 2 * y_wl * dx;
    e.inertia_transverse += 2.0 / 3.0 * y_wl * y_wl * y_wl * dx;
    e.inertia_longitudinal += 2 * std::pow(x - 0.5 * w.length, 2) * y_wl * dx;
    for (const auto& [sz, wz] : rule) {
      const double z = 0.5 * w.draft * (sz + 1), dz = 0.5 * w.draft * wz;
      const double y = w.halfBreadth(x, z);
      e.volume += 2 * y * dx * dz;
      moment_z += 2 * y * z * dx * dz;
      const double h = 1e-6;  // surface element sqrt(1 + y_x^2 + y_z^2), central differences
      const double y_x = (w.halfBreadth(x + h, z) - w.halfBreadth(x - h, z)) / (2 * h);
      const double y_z = (w.halfBreadth(x, z + h) - w.halfBreadth(x, z - h)) / (2 * h);
      e.wetted_surface += 2 * std::sqrt(1 + y_x * y_x + y_z * y_z) * dx * dz;
    }
  }
  e.kb = moment_z / e.volume;
  return e;
}

double relative(double value, double reference) { return (value - reference) / reference; }

// Every directed edge of a closed, consistently oriented mesh appears once, and its reverse once.
void expectClosedAndOutward(const ds::Hull& hull) {
  const ds::HullMesh& mesh = hull.mesh();
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  size_t defects = 0;
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find({edge.second, edge.first});
    if (count != 1 || reverse == directed.end() || reverse->second != 1) ++defects;
  }
  EXPECT_EQ(defects, 0u) << hull.name() << ": edges not shared by exactly two oppositely oriented triangles";
  EXPECT_GT(mesh.volumeMoments().volume, 0.0) << hull.name() << ": outward orientation gives a positive volume";
}

// Port vertices are bitwise mirror images of starboard vertices, and the triangles map onto
// mirrored triangles of reversed orientation.
void expectMirrorSymmetric(const ds::Hull& hull) {
  const ds::HullMesh& mesh = hull.mesh();
  std::map<std::tuple<double, double, double>, int> index;
  for (size_t v = 0; v < mesh.vertices.size(); ++v) {
    const auto& p = mesh.vertices[v];
    index[{p.x(), p.y() == 0.0 ? 0.0 : p.y(), p.z()}] = static_cast<int>(v);
  }
  auto mirror = [&](int v) {
    const auto& p = mesh.vertices[v];
    const auto it = index.find({p.x(), p.y() == 0.0 ? 0.0 : -p.y(), p.z()});
    return it == index.end() ? -1 : it->second;
  };
  std::map<std::tuple<int, int, int>, int> triangles;
  auto canonical = [](int a, int b, int c) {  // rotation with the smallest index first
    if (b < a && b < c) return std::make_tuple(b, c, a);
    if (c < a && c < b) return std::make_tuple(c, a, b);
    return std::make_tuple(a, b, c);
  };
  for (const auto& t : mesh.triangles) ++triangles[canonical(t[0], t[1], t[2])];
  size_t missing = 0;
  for (const auto& t : mesh.triangles) {
    const int a = mirror(t[0]), b = mirror(t[1]), c = mirror(t[2]);
    if (a < 0 || b < 0 || c < 0 || !triangles.count(canonical(a, c, b))) ++missing;
  }
  EXPECT_EQ(missing, 0u) << hull.name() << ": triangles without a mirror image";
}

}  // namespace

TEST(HullModel, MeshesAreClosedOutwardAndMirrorSymmetric) {
  for (const char* name : {"s175.yaml", "wigley_i.yaml", "wigley_iii.yaml", "box_barge.yaml"}) {
    const ds::Hull hull(ds::loadHullDescription(kConfigDir + "/" + name).hull);
    expectClosedAndOutward(hull);
    expectMirrorSymmetric(hull);
  }
}

// At an input station the interpolated surface passes through the input points (PCHIP passes
// through its data; the girth resampling includes every input point unless two sections' points
// lie within 1 % of the girth of each other).
TEST(HullModel, SurfacePassesThroughTheOffsetsAtTheStations) {
  const ds::HullDescription d = ds::loadHullDescription(kConfigDir + "/s175.yaml");
  const ds::Hull hull(d.hull);
  for (const ds::HullSection& section : d.hull.sections) {
    const std::vector<Eigen::Vector2d> half = hull.halfSection(section.x);
    for (size_t k = 0; k < section.y.size() && section.z[k] <= d.hull.draft; ++k) {
      double distance = 1e300;  // to the interpolated half-section polygon
      for (size_t m = 0; m + 1 < half.size(); ++m) {
        const Eigen::Vector2d p(section.y[k], section.z[k]), e = half[m + 1] - half[m];
        const double t = e.squaredNorm() > 0 ? std::clamp((p - half[m]).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
        distance = std::min(distance, (half[m] + t * e - p).norm());
      }
      // 2 cm: a merged girth point moves an input point along its polygon by up to 1 % of the
      // girth, which cuts a corner by far less
      EXPECT_LT(distance, 1e-9) << "x = " << section.x << ", point " << k;
    }
    EXPECT_DOUBLE_EQ(half.back().y(), d.hull.draft);
  }
  EXPECT_TRUE(hull.halfSection(hull.xFore() + 1.0).empty());
  EXPECT_DOUBLE_EQ(hull.waterlineHalfBreadth(87.5), 12.7);  // midship waterline, s175_offsets.csv
}

// Box barge L x B x T: every quantity exact (to round-off).
TEST(Hydrostatics, BoxBargeIsExact) {
  const double L = 100, B = 20, T = 5, rho = 1025, g = 9.81;
  const ds::HullDescription d = ds::loadHullDescription(kConfigDir + "/box_barge.yaml");
  const ds::Hull hull(d.hull);
  const ds::Hydrostatics h = ds::computeHydrostatics(hull, d.mass, d.water);
  const double V = L * B * T, tol = 1e-10;
  EXPECT_NEAR(h.volume, V, tol * V);
  EXPECT_NEAR(h.displacement_mass, rho * V, tol * rho * V);
  EXPECT_NEAR(h.lcb, 50.0, tol * L);
  EXPECT_NEAR(h.kb, T / 2, tol * T);
  EXPECT_NEAR(h.waterplane_area, L * B, tol * L * B);
  EXPECT_NEAR(h.lcf, 50.0, tol * L);
  EXPECT_NEAR(h.bm_transverse, B * B / (12 * T), tol);
  EXPECT_NEAR(h.bm_longitudinal, L * L / (12 * T), tol * L);
  EXPECT_NEAR(h.gm_transverse, T / 2 + B * B / (12 * T) - 5.0, tol);
  EXPECT_NEAR(h.gm_longitudinal, T / 2 + L * L / (12 * T) - 5.0, tol * L);
  EXPECT_NEAR(h.wetted_surface, L * B + 2 * L * T + 2 * B * T, tol * L * B);
  EXPECT_NEAR(h.max_waterline_breadth, B, tol);
  EXPECT_NEAR(h.midship_area, B * T, tol * B * T);
  for (double c : {h.block_coefficient, h.midship_coefficient, h.waterplane_coefficient, h.prismatic_coefficient})
    EXPECT_NEAR(c, 1.0, tol);
  // restoring about G = (50, 0, 0): C33 = rho g L B, C44 = rho g V GM_T, C55 = rho g V GM_L
  const auto& C = h.restoring;
  EXPECT_NEAR(C(2, 2), rho * g * L * B, tol * C(2, 2));
  EXPECT_NEAR(C(3, 3), rho * g * V * h.gm_transverse, tol * C(3, 3));
  EXPECT_NEAR(C(4, 4), rho * g * V * h.gm_longitudinal, tol * C(4, 4));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      if (!(i == j && i >= 2 && i <= 4)) {
        EXPECT_NEAR(C(i, j), 0.0, tol * C(4, 4)) << i << "," << j;
      }
  // mass matrix about G
  const double m = rho * V;
  EXPECT_NEAR(h.mass_matrix(0, 0), m, tol * m);
  EXPECT_NEAR(h.mass_matrix(3, 3), m * 7.0 * 7.0, tol * m);
  EXPECT_NEAR(h.mass_matrix(4, 4), m * 25.0 * 25.0, tol * m);
  EXPECT_NEAR(h.mass_matrix(5, 5), m * 26.0 * 26.0, tol * m);
  EXPECT_EQ(h.mass_matrix(3, 5), 0.0);
}

// The same box with G off the centre of buoyancy: the couplings follow the derivation in
// hydrostatics.hpp (x from G: Int (x - x_G) dA = A (x_F - x_G), Int (x - x_G)^2 dA = I_L + A (x_F - x_G)^2).
TEST(Hydrostatics, RestoringAboutAnOffsetCentreOfGravity) {
  const double L = 100, B = 20, T = 5, rho = 1025, g = 9.81, xg = 40.0, kg = 7.0;
  const ds::Hull hull(boxGeometry(L, B, T, 10));
  const ds::Water water;
  const ds::Hydrostatics h = ds::computeHydrostatics(hull, massOf(rho * L * B * T, xg, kg, 7, 25, 25), water);
  const double V = L * B * T, A = L * B, zb = -T / 2, zg = kg - T, tol = 1e-10;
  const auto& C = h.restoring;
  EXPECT_NEAR(C(2, 4), -rho * g * A * (50.0 - xg), tol * rho * g * A * L);
  EXPECT_NEAR(C(4, 2), C(2, 4), tol * rho * g * A * L);
  EXPECT_NEAR(C(3, 3), rho * g * (L * B * B * B / 12 + V * (zb - zg)), tol * rho * g * V * B);
  EXPECT_NEAR(C(4, 4), rho * g * (B * L * L * L / 12 + A * std::pow(50.0 - xg, 2) + V * (zb - zg)), tol * C(4, 4));
  EXPECT_NEAR(C(3, 5), -rho * g * V * (50.0 - xg), tol * rho * g * V * L);
  EXPECT_EQ(C(5, 3), 0.0);  // a roll moment from yaw, but no yaw moment from roll
  EXPECT_NEAR(h.gm_transverse, T / 2 + B * B / (12 * T) - kg, 1e-10);
}

// Wigley hulls built in code from the formula against 24-point Gauss quadrature of the formula
// itself. The hull model takes the offsets as polygons (chords between the given points) and
// interpolates along x, so the discrete values differ from the formula by a discretisation error
// of O(h^2); the tolerances are about three times the errors observed with 61 x 41 offsets
// (volume -0.03 %), and a coarser table must be measurably worse (convergence).
TEST(Hydrostatics, WigleyHullsMatchTheFormula) {
  for (double alpha : {1.0, 0.0}) {
    const Wigley wigley{alpha};
    const WigleyExact exact = wigleyExact(wigley);
    const ds::Hull hull(wigley.geometry(61, 41));
    const ds::Water fresh{1000.0, 9.81, 1.14e-6};
    const ds::Hydrostatics h =
        ds::computeHydrostatics(hull, massOf(1000.0 * exact.volume, 1.5, 0.1, 0.1, 0.75, 0.75), fresh);
    std::printf(
        "Wigley alpha=%g: V %.7f (exact %.7f, %+.4f %%), KB %+.4f %%, Awp %+.4f %%, I_T %+.4f %%, I_L %+.4f %%, "
        "S %+.3f %%\n",
        alpha, h.volume, exact.volume, 100 * relative(h.volume, exact.volume), 100 * relative(h.kb, exact.kb),
        100 * relative(h.waterplane_area, exact.waterplane_area),
        100 * relative(h.waterplane_inertia_transverse, exact.inertia_transverse),
        100 * relative(h.waterplane_inertia_longitudinal, exact.inertia_longitudinal),
        100 * relative(h.wetted_surface, exact.wetted_surface));
    EXPECT_NEAR(relative(h.volume, exact.volume), 0.0, 1e-3);
    EXPECT_NEAR(relative(h.kb, exact.kb), 0.0, 5e-4);
    EXPECT_NEAR(relative(h.waterplane_area, exact.waterplane_area), 0.0, 3e-4);
    EXPECT_NEAR(relative(h.waterplane_inertia_transverse, exact.inertia_transverse), 0.0, 2e-3);
    EXPECT_NEAR(relative(h.waterplane_inertia_longitudinal, exact.inertia_longitudinal), 0.0, 1e-3);
    EXPECT_NEAR(relative(h.wetted_surface, exact.wetted_surface), 0.0, 5e-3);
    // fore-aft symmetric formula: LCB = LCF = L/2 up to the mesh's diagonal choice (1e-5 L)
    EXPECT_NEAR(h.lcb, 1.5, 3e-5);
    EXPECT_NEAR(h.lcf, 1.5, 3e-5);
    // convergence: 21 x 11 offsets give a clearly larger volume error
    const ds::Hull coarse(wigley.geometry(21, 11));
    const double coarse_error = std::abs(
        relative(ds::computeHydrostatics(coarse, massOf(1, 1.5, 0.1, 0.1, 0.75, 0.75), fresh).volume, exact.volume));
    EXPECT_GT(coarse_error, 2.0 * std::abs(relative(h.volume, exact.volume)));
  }
  // the shipped files are within the 0.1 % stated in them (exact V: I 0.0946234, III 0.0780000 m3)
  for (const auto& [file, volume] :
       {std::pair<const char*, double>{"wigley_i.yaml", wigleyExact(Wigley{1.0}).volume},
        std::pair<const char*, double>{"wigley_iii.yaml", wigleyExact(Wigley{0.0}).volume}}) {
    const ds::HullDescription d = ds::loadHullDescription(kConfigDir + "/" + file);
    const ds::Hydrostatics h = ds::computeHydrostatics(ds::Hull(d.hull), d.mass, d.water);
    EXPECT_NEAR(relative(h.volume, volume), 0.0, 1e-3) << file;
  }
  EXPECT_NEAR(wigleyExact(Wigley{1.0}).volume, 0.0946234, 1e-7);  // the data file's values
  EXPECT_NEAR(wigleyExact(Wigley{0.0}).volume, 0.0780000, 1e-7);
}

// S-175 against the VERES hydrostatics of the same sections (s175_particulars.md, section A:
// input.hyd / input.out). VERES integrates the sections as polygons with linear variation between
// stations; the data's own trapezoid integration gives 24 616 t (+0.03 %). The hull model uses the
// same polygons but a monotone cubic along x (a smooth waterline and sectional-area curve between
// the sparse stations), which is expected to differ by a few tenths of a per cent in volume and
// waterplane area. Tolerances: 0.5 % (volume, Awp), 0.05 m in LCB (0.03 % Lpp), 0.02 m in KB,
// 0.01 m in GMt (KG given, so GMt carries the KB and BMt errors unchanged), 1 % in GMl, 0.003 in
// the coefficients (VERES prints three digits).
TEST(Hydrostatics, S175MatchesVeres) {
  const ds::HullDescription d = ds::loadHullDescription(kConfigDir + "/s175.yaml");
  const ds::Hull hull(d.hull);
  const ds::Hydrostatics h = ds::computeHydrostatics(hull, d.mass, d.water);
  std::printf(
      "S-175: displacement %.1f t (VERES 24609.6, %+.3f %%), LCB %.3f m (84.953), KB %.3f m (5.207), "
      "Awp %.2f m2 (3150.98, %+.3f %%), GMt %.4f m (0.996), GMl %.2f m (204.436, %+.2f %%), Cb %.4f (0.569), "
      "Cw %.4f (0.709), Cm %.4f (0.966), Cp %.4f (0.589)\n",
      h.displacement_mass / 1e3, 100 * relative(h.displacement_mass, 24609.6e3), h.lcb, h.kb, h.waterplane_area,
      100 * relative(h.waterplane_area, 3150.98), h.gm_transverse, h.gm_longitudinal,
      100 * relative(h.gm_longitudinal, 204.436), h.block_coefficient, h.waterplane_coefficient, h.midship_coefficient,
      h.prismatic_coefficient);
  EXPECT_NEAR(relative(h.displacement_mass, 24609.6e3), 0.0, 5e-3);
  EXPECT_NEAR(h.lcb, 84.953, 0.05);
  EXPECT_NEAR(h.kb, 5.207, 0.02);
  EXPECT_NEAR(relative(h.waterplane_area, 3150.98), 0.0, 5e-3);
  EXPECT_NEAR(h.gm_transverse, 0.996, 0.01);
  EXPECT_NEAR(relative(h.gm_longitudinal, 204.436), 0.0, 1e-2);
  EXPECT_NEAR(h.block_coefficient, 0.569, 3e-3);
  EXPECT_NEAR(h.waterplane_coefficient, 0.709, 3e-3);
  EXPECT_NEAR(h.midship_coefficient, 0.966, 3e-3);
  EXPECT_NEAR(h.prismatic_coefficient, 0.589, 3e-3);
  EXPECT_NEAR(h.midship_area, 233.15, 0.005 * 233.15);  // VERES Amid (input.hyd)
  EXPECT_NEAR(h.max_waterline_breadth, 25.4, 1e-12);
  // restoring assembled from these numbers about G (m = rho V would give C44 = rho g V GMt exactly)
  const double rho_g = d.water.density * d.water.gravity;
  EXPECT_NEAR(h.restoring(2, 2), rho_g * h.waterplane_area, 1e-9 * h.restoring(2, 2));
  EXPECT_NEAR(h.restoring(3, 3), rho_g * h.volume * h.gm_transverse, 1e-9 * h.restoring(3, 3));
  EXPECT_NEAR(h.restoring(2, 4), -rho_g * h.waterplane_area * (h.lcf - d.mass.lcg), 1e-6 * std::abs(h.restoring(2, 4)));
  EXPECT_NEAR(h.restoring(3, 5), -rho_g * h.volume * (h.lcb - d.mass.lcg), 1e-6 * rho_g * h.volume);
  // a symmetric hull: no heave-roll, roll-pitch or pitch-yaw coupling
  for (auto [i, j] : {std::pair<int, int>{2, 3}, {3, 4}, {4, 5}})
    EXPECT_NEAR(h.restoring(i, j), 0.0, 1e-12 * h.restoring(4, 4)) << i << "," << j;
}

// The waterplane area is the derivative of the displaced volume with the draft, and the LCF
// follows from the derivative of the longitudinal moment: central differences of the volume of
// hulls floating at T +- 0.2 m (independent meshes) check the waterplane integration and C33.
// Tolerance 0.3 %: the O(dT^2) difference error and the different girth sampling at each draft.
TEST(Hydrostatics, WaterplaneIsTheDerivativeOfTheVolume) {
  const ds::HullDescription d = ds::loadHullDescription(kConfigDir + "/s175.yaml");
  const ds::Hydrostatics h = ds::computeHydrostatics(ds::Hull(d.hull), d.mass, d.water);
  const double dt = 0.2;
  ds::HullGeometry deeper = d.hull, shallower = d.hull;
  deeper.draft += dt;
  shallower.draft -= dt;
  const ds::Hydrostatics up = ds::computeHydrostatics(ds::Hull(deeper), d.mass, d.water);
  const ds::Hydrostatics down = ds::computeHydrostatics(ds::Hull(shallower), d.mass, d.water);
  const double area = (up.volume - down.volume) / (2 * dt);
  const double lcf = (up.volume * up.lcb - down.volume * down.lcb) / (2 * dt) / area;
  EXPECT_NEAR(relative(area, h.waterplane_area), 0.0, 3e-3);
  EXPECT_NEAR(lcf, h.lcf, 0.003 * 175.0);
}
