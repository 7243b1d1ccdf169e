// Newman's energy relation (energy_relation.hpp, formulation.wave_damping: energy_relation) and
// strip theory against the zero-speed 3D panel reference of the S-175
// (test/data/s175_3d_panel_reference.csv, HAMS; test/data/README.md).
//
// 1. The relation's implementation against closed forms: the long-wave heave limit (a pulsating
//    surface source; also against the 3D reference's own B33 in the longest waves) and a line of
//    point sources, whose heading integral is a sum of Bessel functions J0.
// 2. Evidence: the energy relation on strip theory's own exciting forces against the 3D B44, B55,
//    B66 of the S-175 and the Wigley I; the strip damping against 3D is recorded.
// 3. A regression test of strip theory (default options) against the 3D reference: A33, A55, B33,
//    B55 and the RAO gaps per heading, each bounded by its measured gap rounded up.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "drift_seakeeping/energy_relation.hpp"
#include "drift_seakeeping/model_options.hpp"
#include "drift_seakeeping/seakeeping_model.hpp"
#include "drift_seakeeping/yaml_config.hpp"
#include "panel_reference.hpp"
#include "test_data.hpp"
#include "test_models.hpp"

namespace {

using namespace drift_seakeeping::core;
using drift_seakeeping_test::CsvTable;
using drift_seakeeping_test::dataPath;
using drift_seakeeping_test::readCsv;
using cd = std::complex<double>;

const Water kWater;  // rho 1025, g 9.81: the reference's

// --- 1. the relation against closed forms ---------------------------------------------------

// Long waves: the heave force is rho g Awp in every heading (Froude-Krylov), and the body
// radiates like a pulsating surface source of flux Awp V, whose far field carries the power
// rho omega k (Awp V)^2 / 4 (the wave term 2 pi i k exp(k z) H0(kR) of the Green function), so
// B33 = rho omega^3 Awp^2 / (2 g). Derived independently of Newman's constant; agreement to
// round-off checks k omega / (4 pi rho g^2) and the 2 pi of the heading integral.
TEST(EnergyRelation, LongWaveHeaveIsThePulsatingSourceDamping) {
  const double awp = 3156.9, omega = 0.07;
  const int n = energyRelationHeadingCount(deepWaterWavenumber(omega, kWater.gravity), 175.0);
  Vector6cd x = Vector6cd::Zero();
  x(kHeave) = kWater.density * kWater.gravity * awp;
  const Matrix6d b = energyRelationDamping(std::vector<Vector6cd>(n, x), omega, kWater);
  const double source = kWater.density * std::pow(omega, 3) * awp * awp / (2.0 * kWater.gravity);
  EXPECT_NEAR(b(kHeave, kHeave) / source, 1.0, 1e-12);
  EXPECT_EQ(b(kRoll, kRoll), 0.0);
}

// The same closed form against the 3D panel code's own damping in its longest waves (omega 0.07
// rad/s, kL 0.087): HAMS's B33 is 0.967 of rho omega^3 Awp^2 / (2 g) and its head-sea F3 is 0.985
// of rho g Awp (so 0.970 expected). Tolerance 1 %: |F3| varies by < 0.1 % over the headings in
// such long waves, the mesh's Awp is 0.998 of the package's.
TEST(EnergyRelation, ThreeDimensionalReferenceMeetsItInLongWaves) {
  const CsvTable ref = readCsv(dataPath("s175_3d_panel_reference.csv"));
  for (size_t r = 0; r < ref.rows.size(); ++r) {
    if (ref.number(r, "omega") != 0.07 || ref.number(r, "heading_deg") != 180.0) continue;
    const double omega = 0.07;
    Vector6cd x = Vector6cd::Zero();
    x(kHeave) = cd(ref.number(r, "F3_re"), ref.number(r, "F3_im"));
    const Matrix6d b = energyRelationDamping(std::vector<Vector6cd>(24, x), omega, kWater);
    EXPECT_NEAR(b(kHeave, kHeave) / ref.number(r, "B33"), 1.0, 0.01);
    return;
  }
  FAIL() << "no row at omega 0.07, heading 180";
}

// A line of point sources a_n at x_n (a slender body's heave, its moment arm for pitch):
// X3(mu) = sum a_n exp(i k x_n cos mu), X5(mu) = -sum x_n a_n exp(i k x_n cos mu). Then
// int_0^2pi X_i conj(X_j) dmu = 2 pi sum_nm p_n conj(q_m) J0(k (x_n - x_m)) exactly. At kL = 35
// (the S-175 at 1.4 rad/s) the rule with energyRelationHeadingCount headings must reproduce it to
// 1e-9 (spectral convergence); with a quarter of the headings it must not (the check has teeth).
TEST(EnergyRelation, HeadingQuadratureOfALineOfSourcesIsTheBesselSum) {
  const double length = 175.0, omega = 1.4, k = deepWaterWavenumber(omega, kWater.gravity);
  std::vector<double> xs;
  std::vector<cd> a;
  for (int n = 0; n < 21; ++n) {
    xs.push_back(-0.5 * length + length * n / 20.0);
    a.push_back(cd(1.0 + 0.3 * std::sin(0.7 * n), 0.2 * std::cos(1.3 * n)) * 1e6);
  }
  auto forces = [&](int count) {
    std::vector<Vector6cd> out(count, Vector6cd::Zero());
    for (int h = 0; h < count; ++h) {
      const double mu = 2.0 * kPi * h / count;
      for (size_t n = 0; n < xs.size(); ++n) {
        const cd e = std::exp(cd(0.0, k * xs[n] * std::cos(mu)));
        out[h](kHeave) += a[n] * e;
        out[h](kPitch) -= xs[n] * a[n] * e;
      }
    }
    return out;
  };
  auto exact = [&](int i, int j) {
    cd sum = 0.0;
    for (size_t n = 0; n < xs.size(); ++n)
      for (size_t m = 0; m < xs.size(); ++m) {
        const cd p = i == kHeave ? a[n] : -xs[n] * a[n];
        const cd q = j == kHeave ? a[m] : -xs[m] * a[m];
        sum += p * std::conj(q) * std::cyl_bessel_j(0.0, k * std::abs(xs[n] - xs[m]));
      }
    return k * omega / (4.0 * kPi * kWater.density * kWater.gravity * kWater.gravity) * 2.0 * kPi * sum.real();
  };
  const int count = energyRelationHeadingCount(k, length);
  EXPECT_EQ(count % 4, 0);
  const Matrix6d b = energyRelationDamping(forces(count), omega, kWater);
  for (int i : {kHeave, kPitch})
    for (int j : {kHeave, kPitch}) EXPECT_NEAR(b(i, j) / exact(i, j), 1.0, 1e-9) << i << j;
  const Matrix6d coarse = energyRelationDamping(forces(count / 4), omega, kWater);
  EXPECT_GT(std::abs(coarse(kPitch, kPitch) / exact(kPitch, kPitch) - 1.0), 1e-3);
}

TEST(EnergyRelation, ReplacesTheRotationsRowsAndColumnsOnly) {
  Matrix6d strip = Matrix6d::Constant(1.0), energy = Matrix6d::Constant(2.0);
  const Matrix6d b = withEnergyRelationRotations(strip, energy);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const bool replaced = i != kSurge && j != kSurge && (i >= kRoll || j >= kRoll);
      EXPECT_EQ(b(i, j), replaced ? 2.0 : 1.0) << i << j;
    }
}

// --- the S-175 against the 3D reference -----------------------------------------------------

using Reference = drift_seakeeping_test::PanelReference;
const Reference& reference() { return drift_seakeeping_test::s175PanelReference(); }

// The S-175 with the reference's roll damping rule (5 % of critical) and the given wave damping.
SeakeepingModel& s175With(WaveDamping damping) {
  return drift_seakeeping_test::s175ReferenceModel(damping, &SeakeepingOptions::wave_damping);
}
using drift_seakeeping_test::atRest;

const char* kCoefficient[] = {"B44", "B55", "B66"};
const int kCoefficientDof[] = {kRoll, kPitch, kYaw};

// 2. The energy relation on strip theory's own exciting forces against the 3D damping, ratio
// package / 3D over omega 0.2-1.4 rad/s. Measured: B44 0.79-1.31 (1.02-1.24 at the roll
// resonance, 0.30-0.40 rad/s), B55 0.97-1.48, B66 0.90-1.46; the bounds are these ranges widened
// by 0.03-0.05. The strips' own 2D damping is 15-87 times the 3D value at 0.3 rad/s (B44 87,
// B55 15, B66 65; asserted > 10) and within 10 % above 1 rad/s, where the relation on the strips'
// forces is 8-21 % low for B44 (the table of docs/validation/VALIDATION.md, "3D panel reference").
TEST(EnergyRelation, S175RotationDampingAgainstThreeDimensionalReference) {
  const Reference& ref = reference();
  const std::vector<size_t> rows = ref.rows(180.0, 0.2);
  const std::vector<double> omegas = ref.omegas(rows);
  const CoefficientSet energy = s175With(WaveDamping::kEnergyRelation).coefficients(StripMethod::kStrip, atRest(180.0), omegas);
  const CoefficientSet strip = s175With(WaveDamping::kStrip).coefficients(StripMethod::kStrip, atRest(180.0), omegas);
  const double low[] = {0.75, 0.93, 0.87}, high[] = {1.35, 1.52, 1.50};
  const double resonance_low = 0.97, resonance_high = 1.29;  // B44, omega 0.30-0.40
  std::printf("omega  B44 energy strip  B55 energy strip  B66 energy strip  (package / 3D)\n");
  for (size_t i = 0; i < rows.size(); ++i) {
    std::printf("%.2f", omegas[i]);
    for (int c = 0; c < 3; ++c) {
      const int d = kCoefficientDof[c];
      const double hams = ref.table.number(rows[i], kCoefficient[c]);
      const double ratio = energy.frequencies[i].damping(d, d) / hams;
      const double strip_ratio = strip.frequencies[i].damping(d, d) / hams;
      std::printf("   %8.3f %8.3f", ratio, strip_ratio);
      EXPECT_GE(ratio, low[c]) << kCoefficient[c] << " at omega " << omegas[i];
      EXPECT_LE(ratio, high[c]) << kCoefficient[c] << " at omega " << omegas[i];
      if (d == kRoll && omegas[i] >= 0.30 - 1e-9 && omegas[i] <= 0.40 + 1e-9) {
        EXPECT_GE(ratio, resonance_low) << "B44 at omega " << omegas[i];
        EXPECT_LE(ratio, resonance_high) << "B44 at omega " << omegas[i];
      }
      if (std::abs(omegas[i] - 0.30) < 1e-9) EXPECT_GT(strip_ratio, 10.0) << kCoefficient[c];
    }
    std::printf("\n");
  }
}

// The same for the Wigley I (test/data/wigley_i_3d_panel_reference.csv, omega 1.53-10.69 rad/s,
// the S-175's range at equal omega sqrt(L/g)). Measured: B44 0.97-1.09, B55 0.90-1.32, B66
// 0.88-1.53 of 3D, where the strips' are up to 8, 169 and 787 times; bounds widened by 0.03.
TEST(EnergyRelation, WigleyRotationDampingAgainstThreeDimensionalReference) {
  const CsvTable ref = readCsv(dataPath("wigley_i_3d_panel_reference.csv"));
  std::vector<size_t> rows;
  std::vector<double> omegas;
  for (size_t r = 0; r < ref.rows.size(); ++r)
    if (ref.number(r, "heading_deg") == 180.0 && ref.number(r, "omega") > 1.0) {
      rows.push_back(r);
      omegas.push_back(ref.number(r, "omega"));
    }
  ASSERT_GT(rows.size(), 30u);
  const std::string file = std::string(DS_CONFIG_DIR) + "/wigley_i.yaml";
  SeakeepingOptions options = loadModelOptions(file);
  options.wave_damping = WaveDamping::kEnergyRelation;
  SeakeepingModel model(loadHullDescription(file), options);
  const CoefficientSet energy = model.coefficients(StripMethod::kStrip, atRest(180.0), omegas);
  const double low[] = {0.94, 0.87, 0.85}, high[] = {1.12, 1.35, 1.56};
  for (size_t i = 0; i < rows.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const int d = kCoefficientDof[c];
      const double ratio = energy.frequencies[i].damping(d, d) / ref.number(rows[i], kCoefficient[c]);
      EXPECT_GE(ratio, low[c]) << kCoefficient[c] << " at omega " << omegas[i];
      EXPECT_LE(ratio, high[c]) << kCoefficient[c] << " at omega " << omegas[i];
    }
}

// The option changes nothing but the rotations' damping at U = 0: the same added mass, exciting
// forces and B22, B33, B23; and nothing at all at forward speed (Newman's relation is a
// zero-speed result, docs/theory/STRIP_THEORY.md). The damping it gives is symmetric and positive
// semi-definite (a Gram matrix in the replaced rows; B22 and B33 of the strips exceed those of
// the relation at low frequency).
TEST(EnergyRelation, ChangesOnlyTheRotationsDampingAtZeroSpeed) {
  const std::vector<double> omegas = {0.2, 0.25, 0.35, 0.5, 0.8, 1.2};
  for (double heading : {90.0, 150.0}) {
    const CoefficientSet e = s175With(WaveDamping::kEnergyRelation).coefficients(StripMethod::kStrip, atRest(heading), omegas);
    const CoefficientSet s = s175With(WaveDamping::kStrip).coefficients(StripMethod::kStrip, atRest(heading), omegas);
    for (size_t i = 0; i < omegas.size(); ++i) {
      const HydrodynamicsAtFrequency &a = e.frequencies[i], &b = s.frequencies[i];
      EXPECT_EQ(a.added_mass, b.added_mass);
      EXPECT_EQ(a.exciting_force, b.exciting_force);
      const bool same_translations = a.damping.topLeftCorner<3, 3>() == b.damping.topLeftCorner<3, 3>();
      EXPECT_TRUE(same_translations);
      EXPECT_NE(a.damping(kRoll, kRoll), b.damping(kRoll, kRoll));
      // the replaced rows are symmetric; the strips' B23, B32 differ by round-off
      EXPECT_LE((a.damping - a.damping.transpose()).cwiseAbs().maxCoeff(), 1e-12 * a.damping.cwiseAbs().maxCoeff());
      const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(a.damping);
      EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-9 * eig.eigenvalues().maxCoeff()) << "omega " << omegas[i];
    }
  }
  for (StripMethod method : {StripMethod::kStrip, StripMethod::kAlternativeStrip}) {
    ShipCondition moving = atRest(150.0);
    moving.speed = 5.0;
    const CoefficientSet e = s175With(WaveDamping::kEnergyRelation).coefficients(method, moving, omegas);
    const CoefficientSet s = s175With(WaveDamping::kStrip).coefficients(method, moving, omegas);
    const MotionSet em = s175With(WaveDamping::kEnergyRelation).motions(method, moving, omegas);
    const MotionSet sm = s175With(WaveDamping::kStrip).motions(method, moving, omegas);
    for (size_t i = 0; i < omegas.size(); ++i) {
      EXPECT_EQ(e.frequencies[i].damping, s.frequencies[i].damping);
      EXPECT_EQ(em.frequencies[i].amplitude, sm.frequencies[i].amplitude);
    }
  }
}

// --- 3. regression: strip theory against the 3D reference -----------------------------------

// Strip theory as it is today (default options, 5 % critical roll damping like the reference)
// against the 3D reference. The bounds are the measured gaps rounded up to the next 0.5 point
// (RAOs) or percent (coefficients): a change that makes strip theory worse fails here, one that
// improves it should lower the bounds. The 3D-accuracy target (RAOs within 5 % of each peak,
// A33, A55, B33, B55 within 10 % over 0.3-1.4 rad/s) is NOT met yet: heave and pitch are 9-14 %
// of the peak off in head and bow-quartering seas, and the low-frequency B55 is many times 3D.
TEST(StripTheoryAgainstThreeDimensionalReference, S175Regression) {
  SeakeepingModel& model = s175With(WaveDamping::kStrip);
  // coefficients over omega 0.3-1.4: largest |strip - 3D| pointwise in % of 3D, and in % of
  // the 3D peak of that coefficient
  drift_seakeeping_test::expectHeadSeaCoefficientGaps(model, {{"A33", kHeave, kHeave, false, 29.0, 27.0},
                                                              {"A55", kPitch, kPitch, false, 40.0, 37.0},
                                                              {"B33", kHeave, kHeave, true, 76.0, 40.0},
                                                              {"B55", kPitch, kPitch, true, 1394.0, 83.0}});
  // RAOs: bounds on |gap| in % of the 3D peak per heading and mode (0: vanishes by symmetry)
  drift_seakeeping_test::expectRaoGaps(model, {{180.0, {0.0, 9.5, 0.0, 13.0, 0.0}},
                                               {150.0, {4.0, 9.0, 10.5, 13.5, 7.0}},
                                               {120.0, {2.5, 6.0, 8.5, 3.0, 6.0}},
                                               {90.0, {1.0, 2.5, 8.0, 6.0, 16.0}}});
}

}  // namespace
