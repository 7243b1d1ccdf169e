// The parametric fit of the sea-state estimator (sea_state_parametric_fit.hpp) on cross-spectra
// computed by the forward model itself (sea_state_forward_model.hpp) from the S-175's RAOs (asm,
// 8 m/s, 5 deg of drift), noise-free:
//  * a single JONSWAP cos-2s sea is recovered from a start 20-25 % and 20 deg off: Hs and Tp to
//    0.5 %, the mean direction to 0.5 deg, s to 5 %. The data are exactly the model of the true
//    parameters on the same grid, so the minimum is the truth; the tolerances cover the stopping
//    rule and the central-difference Jacobian (step 1e-4 in the log parameters);
//  * a swell and a wind sea 60 deg and 0.34 rad/s apart are both recovered (same bounds), and the
//    BIC keeps two partitions;
//  * a single sea fitted from a two-partition start keeps one partition (the second cannot lower
//    the misfit of exact data, so the BIC's penalty decides), with the same bounds;
//  * the equations: crossSpectrumFit's misfit of the true spectrum is 0 (to rounding) and equals
//    |G E - y|^2 for another spectrum computed directly from the model's cross-spectra;
//  * bad options and an empty start are refused.
#include <gtest/gtest.h>

#include <cmath>

#include "drift_seakeeping/conventions.hpp"
#include "drift_seakeeping/sea_state_parametric_fit.hpp"
#include "test_models.hpp"

using namespace drift_seakeeping::core;

namespace {

const std::vector<MotionChannel> kChannels = {kChannelHeave, kChannelRoll, kChannelPitch, kChannelSway, kChannelYaw};
constexpr double kSpeed = 8.0, kBeta = 5.0 * kPi / 180.0, kGravity = 9.81;

double degrees(double radians) { return radians * 180.0 / kPi; }

SeaSpectrum sea(double hs, double tp, double mu_deg, double s) {
  SeaSpectrum p{hs, tp, mu_deg * kPi / 180.0};
  p.spreading_exponent = s;
  return p;
}

// The model and the exact cross-spectra of `truth` on the estimator's default grid.
struct Problem {
  CrossSpectrumModel model;
  std::vector<Eigen::MatrixXcd> measured;
  std::vector<std::size_t> bins;
  std::vector<double> scale;
};

const CrossSpectrumModel& s175Model() {
  static const CrossSpectrumModel model = [] {
    auto& ship = drift_seakeeping_test::s175();
    const RaoFunction raos = modelRaoFunction(ship, StripMethod::kAlternativeStrip, kSpeed, kBeta, kChannels);
    std::vector<double> encounter;
    for (int b = 0; b < 50; ++b) encounter.push_back(0.3 + 0.03 * b);
    return buildCrossSpectrumModel(raos, static_cast<int>(kChannels.size()),
                                   makeDirectionalGrid(0.25, 1.6, 20, 24), encounter, kSpeed, kBeta, kGravity, 0.03);
  }();
  return model;
}

Problem exactProblem(const std::vector<SeaSpectrum>& truth) {
  Problem p;
  p.model = s175Model();
  const Eigen::VectorXd e = sampleDirectionalSpectrum(truth, p.model.grid);
  p.scale.assign(kChannels.size(), 0.0);
  for (std::size_t b = 0; b < p.model.encounter_frequencies.size(); ++b) {
    p.measured.push_back(p.model.crossSpectrum(b, e));
    p.bins.push_back(b);
    for (std::size_t j = 0; j < kChannels.size(); ++j) p.scale[j] += p.measured.back()(j, j).real() * 0.03;
  }
  return p;
}

void expectRecovered(const SeaSpectrum& truth, const SeaSpectrum& fitted) {
  EXPECT_NEAR(fitted.significant_wave_height / truth.significant_wave_height, 1.0, 0.005);
  EXPECT_NEAR(fitted.peak_period / truth.peak_period, 1.0, 0.005);
  EXPECT_NEAR(degrees(wrapAngle(fitted.mean_direction - truth.mean_direction)), 0.0, 0.5);
  EXPECT_NEAR(fitted.spreading_exponent / truth.spreading_exponent, 1.0, 0.05);
}

TEST(ParametricSeaFit, EquationsOfTheExactSpectrumHaveNoMisfit) {
  const std::vector<SeaSpectrum> truth = {sea(3.0, 10.0, 150.0, 6.0)};
  const Problem p = exactProblem(truth);
  const CrossSpectrumFit fit = crossSpectrumFit(p.model, p.measured, p.bins, p.scale);
  EXPECT_EQ(fit.rows, 25 * static_cast<int>(p.bins.size()));
  const Eigen::VectorXd e = sampleDirectionalSpectrum(truth, fit.grid);
  EXPECT_LT(fit.misfit(e), 1e-10 * fit.yy);
  // another spectrum: the misfit equals the weighted squared difference of the cross-spectra
  const Eigen::VectorXd other = sampleDirectionalSpectrum({sea(2.0, 8.0, 120.0, 3.0)}, fit.grid);
  double direct = 0.0;
  for (std::size_t b : p.bins) {
    const Eigen::MatrixXcd diff = p.model.crossSpectrum(b, other) - p.measured[b];
    for (std::size_t j = 0; j < kChannels.size(); ++j)
      for (std::size_t k = j; k < kChannels.size(); ++k) {
        const double w2 = 1.0 / (p.scale[j] * p.scale[k]);
        direct += w2 * (std::norm(diff(j, k).real()) + (k > j ? std::norm(diff(j, k).imag()) : 0.0));
      }
  }
  EXPECT_NEAR(fit.misfit(other) / direct, 1.0, 1e-9);
}

TEST(ParametricSeaFit, RecoversASingleSeaFromAStartFarOff) {
  const SeaSpectrum truth = sea(3.0, 10.0, 150.0, 6.0);
  const Problem p = exactProblem({truth});
  const CrossSpectrumFit fit = crossSpectrumFit(p.model, p.measured, p.bins, p.scale);
  const ParametricSeaFit r = fitParametricSea(fit, {sea(2.3, 12.0, 130.0, 3.0)});
  ASSERT_TRUE(r.valid);
  ASSERT_EQ(r.partitions.size(), 1u);
  expectRecovered(truth, r.partitions[0]);
  EXPECT_LT(r.misfit, 1e-6 * fit.yy);
}

TEST(ParametricSeaFit, RecoversTwoPartitionsAndKeepsBoth) {
  const SeaSpectrum wind = sea(3.0, 8.0, 120.0, 4.0), swell = sea(2.5, 14.0, 180.0, 10.0);
  const Problem p = exactProblem({wind, swell});
  const CrossSpectrumFit fit = crossSpectrumFit(p.model, p.measured, p.bins, p.scale);
  const ParametricSeaFit r = fitParametricSea(fit, {sea(2.5, 8.8, 135.0, 6.0), sea(2.0, 13.0, 170.0, 6.0)});
  ASSERT_TRUE(r.valid);
  ASSERT_EQ(r.partitions.size(), 2u);  // largest Hs first: the wind sea
  expectRecovered(wind, r.partitions[0]);
  expectRecovered(swell, r.partitions[1]);
}

TEST(ParametricSeaFit, ASingleSeaKeepsOnePartition) {
  const SeaSpectrum truth = sea(3.0, 10.0, 150.0, 6.0);
  const Problem p = exactProblem({truth});
  const CrossSpectrumFit fit = crossSpectrumFit(p.model, p.measured, p.bins, p.scale);
  const ParametricSeaFit r = fitParametricSea(fit, {sea(2.8, 10.5, 145.0, 4.0), sea(0.8, 6.0, 60.0, 4.0)});
  ASSERT_TRUE(r.valid);
  ASSERT_EQ(r.partitions.size(), 1u);
  expectRecovered(truth, r.partitions[0]);
}

TEST(ParametricSeaFit, RefusesBadInput) {
  const Problem p = exactProblem({sea(3.0, 10.0, 150.0, 6.0)});
  const CrossSpectrumFit fit = crossSpectrumFit(p.model, p.measured, p.bins, p.scale);
  EXPECT_THROW(fitParametricSea(fit, {}), std::invalid_argument);
  ParametricFitOptions options;
  options.max_partitions = 3;
  EXPECT_THROW(fitParametricSea(fit, {sea(3.0, 10.0, 150.0, 6.0)}, options), std::invalid_argument);
  options = {};
  options.min_spreading = 0.0;
  EXPECT_THROW(fitParametricSea(fit, {sea(3.0, 10.0, 150.0, 6.0)}, options), std::invalid_argument);
  EXPECT_THROW(crossSpectrumFit(p.model, p.measured, p.bins, {1.0}), std::invalid_argument);
}

}  // namespace
