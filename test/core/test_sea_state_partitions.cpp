// Watershed partitions of a grid spectrum (sea_state_partitions.hpp).
//
// Reference: sampled sums of cos-2s JONSWAP systems on the estimator's default grid (0.25-1.6
// rad/s x 20, 24 directions): each partition of a two-system sea against the same system sampled
// alone on that grid (Hs, Tp, mean direction); one system with a ripple is one partition equal to
// the whole; a system below the energy fraction is merged, and the m0 of the partitions add up
// to the spectrum's; the mirror of a sea gives the mirrored partitions; bad input names the field.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "drift_seakeeping/sea_state_estimator.hpp"
#include "drift_seakeeping/sea_state_partitions.hpp"
#include "test_helpers.hpp"

using namespace drift_seakeeping::core;
using drift_seakeeping_test::errorOf;

namespace {

double degrees(double d) { return d * kPi / 180.0; }

DirectionalGrid estimatorGrid() {
  const SeaStateEstimatorOptions o;
  return makeDirectionalGrid(o.omega_low, o.omega_high, o.frequency_count, o.direction_count);
}

SeaSpectrum system(double hs, double tp, double heading_deg, double spreading) {
  SeaSpectrum sea{hs, tp, degrees(heading_deg)};
  sea.spreading_exponent = spreading;
  return sea;
}

double sumOfFractions(const std::vector<SpectrumPartition>& parts) {
  double sum = 0.0;
  for (const SpectrumPartition& p : parts) sum += p.energy_fraction;
  return sum;
}

}  // namespace

// A swell (Hs 2 m, Tp 14 s, towards 30 deg, s = 8) and a wind sea (Hs 3 m, Tp 7 s, towards 150
// deg, s = 2): 120 deg and 0.45 rad/s apart, two partitions. Each against its system sampled alone
// on the grid: the watershed's boundary gives each partition the other system's tail on its side
// and takes its own beyond it; measured +1.5 and -3.1 % of Hs, 0.1 % of Tp, 2.2 and 0.7 deg, so
// 5 % (Hs, Tp) and 5 deg bound it.
TEST(SeaStatePartitions, TwoSeparatedSystemsAreTwoPartitions) {
  const DirectionalGrid grid = estimatorGrid();
  const SeaSpectrum swell = system(2.0, 14.0, 30.0, 8.0), wind_sea = system(3.0, 7.0, 150.0, 2.0);
  const std::vector<SpectrumPartition> parts =
      partitionSpectrum(grid, sampleDirectionalSpectrum({swell, wind_sea}, grid));
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_NEAR(sumOfFractions(parts), 1.0, 1e-12);
  const SeaSpectrum* alone[2] = {&wind_sea, &swell};  // largest Hs first
  for (int k = 0; k < 2; ++k) {
    const GridSpectrumSummary expected = summariseGridSpectrum(grid, sampleDirectionalSpectrum({*alone[k]}, grid));
    const GridSpectrumSummary& got = parts[k].summary;
    std::printf("partition %d: Hs %.3f (alone %.3f), Tp %.2f (%.2f), direction %.1f (%.1f) deg\n", k,
                got.significant_wave_height, expected.significant_wave_height, got.peak_period,
                expected.peak_period, got.mean_direction * 180.0 / kPi, expected.mean_direction * 180.0 / kPi);
    EXPECT_NEAR(got.significant_wave_height / expected.significant_wave_height, 1.0, 0.05) << k;
    EXPECT_NEAR(got.peak_period / expected.peak_period, 1.0, 0.05) << k;
    EXPECT_NEAR(wrapAngle(got.mean_direction - expected.mean_direction) * 180.0 / kPi, 0.0, 5.0) << k;
  }
}

// One system (Hs 3 m, Tp 10 s, towards 120 deg, s = 4) with a 5 % ripple in direction and
// frequency: its extra maxima have saddles near their peaks, so it stays one partition, equal to
// the whole spectrum's summary.
TEST(SeaStatePartitions, OneSystemWithRipplesIsOnePartition) {
  const DirectionalGrid grid = estimatorGrid();
  Eigen::VectorXd e = sampleDirectionalSpectrum({system(3.0, 10.0, 120.0, 4.0)}, grid);
  for (int i = 0; i < grid.frequencyCount(); ++i)
    for (int d = 0; d < grid.direction_count; ++d)
      e(grid.index(i, d)) *= 1.0 + 0.05 * std::cos(5.0 * grid.direction(d)) * std::cos(3.0 * i);
  const std::vector<SpectrumPartition> parts = partitionSpectrum(grid, e);
  ASSERT_EQ(parts.size(), 1u);
  const GridSpectrumSummary whole = summariseGridSpectrum(grid, e);
  EXPECT_NEAR(parts[0].summary.significant_wave_height, whole.significant_wave_height, 1e-12);
  EXPECT_NEAR(parts[0].summary.mean_direction, whole.mean_direction, 1e-12);
  EXPECT_EQ(parts[0].nodes.size(), static_cast<size_t>(grid.size()));
}

// A third, small system (Hs 0.6 m, Tp 20 s, towards -90 deg: 2.7 % of m0, below the default
// 15 %) far from both in direction: merged into a neighbour, two partitions whose m0 still add up
// to the spectrum's. With the energy fraction at 0 (and a frequency separation of 0.1 rad/s, below
// its 0.13 rad/s from the swell's peak) it is a partition of its own.
TEST(SeaStatePartitions, ASmallSystemIsMergedUnlessTheFractionAllowsIt) {
  const DirectionalGrid grid = estimatorGrid();
  const Eigen::VectorXd e = sampleDirectionalSpectrum(
      {system(2.0, 14.0, 30.0, 8.0), system(3.0, 7.0, 150.0, 2.0), system(0.6, 20.0, -90.0, 10.0)}, grid);
  const std::vector<SpectrumPartition> merged = partitionSpectrum(grid, e);
  EXPECT_EQ(merged.size(), 2u);
  EXPECT_NEAR(sumOfFractions(merged), 1.0, 1e-12);
  PartitionOptions keep_small;
  keep_small.min_energy_fraction = 0.0;
  keep_small.min_frequency_separation = 0.1;
  const std::vector<SpectrumPartition> all = partitionSpectrum(grid, e, keep_small);
  ASSERT_EQ(all.size(), 3u);
  // its skirts lie under the tails of the large systems, which the watershed gives to them (the
  // nodes where a large system's tail is the higher); 20 % of its Hs bounds that
  const SeaSpectrum small = system(0.6, 20.0, -90.0, 10.0);
  const double alone = summariseGridSpectrum(grid, sampleDirectionalSpectrum({small}, grid)).significant_wave_height;
  EXPECT_NEAR(all[2].summary.significant_wave_height / alone, 1.0, 0.2);
  EXPECT_NEAR(wrapAngle(all[2].summary.mean_direction + kPi / 2.0) * 180.0 / kPi, 0.0, 5.0);
}

// Two swells of one period (Tp 12 s) 90 deg apart: one partition by default (systems closer than
// min_frequency_separation in frequency are not told apart: the estimator's lobes), two with the
// separation at 0; the partitions' m0 add up either way.
TEST(SeaStatePartitions, SystemsOfOneFrequencyAreOneUnlessTheSeparationIsZero) {
  const DirectionalGrid grid = estimatorGrid();
  const Eigen::VectorXd e = sampleDirectionalSpectrum({system(2.0, 12.0, 0.0, 10.0), system(2.0, 12.0, 90.0, 10.0)}, grid);
  const std::vector<SpectrumPartition> one = partitionSpectrum(grid, e);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_NEAR(one[0].summary.mean_direction * 180.0 / kPi, 45.0, 1.0);
  PartitionOptions crossing;
  crossing.min_frequency_separation = 0.0;
  const std::vector<SpectrumPartition> two = partitionSpectrum(grid, e, crossing);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(sumOfFractions(two), 1.0, 1e-12);
  // equal systems, but the nodes on the bisector (45 deg) go to one of them: 5 % of Hs measured
  EXPECT_NEAR(two[1].summary.significant_wave_height / two[0].summary.significant_wave_height, 1.0, 0.1);
}

// The mirror image of a sea (theta -> -theta) has the mirrored partitions: same Hs and Tp,
// opposite mean directions (the grid's directions are symmetric about 0).
TEST(SeaStatePartitions, MirroredSeaGivesMirroredPartitions) {
  const DirectionalGrid grid = estimatorGrid();
  const std::vector<SpectrumPartition> port =
      partitionSpectrum(grid, sampleDirectionalSpectrum({system(2.0, 14.0, 30.0, 8.0), system(3.0, 7.0, 150.0, 2.0)}, grid));
  const std::vector<SpectrumPartition> starboard = partitionSpectrum(
      grid, sampleDirectionalSpectrum({system(2.0, 14.0, -30.0, 8.0), system(3.0, 7.0, -150.0, 2.0)}, grid));
  ASSERT_EQ(port.size(), starboard.size());
  for (size_t k = 0; k < port.size(); ++k) {
    EXPECT_NEAR(port[k].summary.significant_wave_height, starboard[k].summary.significant_wave_height, 1e-9);
    EXPECT_NEAR(port[k].summary.peak_period, starboard[k].summary.peak_period, 1e-9);
    EXPECT_NEAR(port[k].summary.mean_direction, -starboard[k].summary.mean_direction, 1e-9);
  }
}

TEST(SeaStatePartitions, BadInputNamesTheField) {
  const DirectionalGrid grid = estimatorGrid();
  EXPECT_NE(errorOf([&] { partitionSpectrum(grid, Eigen::VectorXd::Ones(3)); }).find("size"), std::string::npos);
  PartitionOptions o;
  o.saddle_fraction = 0.0;
  EXPECT_NE(errorOf([&] { partitionSpectrum(grid, Eigen::VectorXd::Ones(grid.size()), o); }).find("saddle_fraction"),
            std::string::npos);
  o = PartitionOptions();
  o.min_energy_fraction = 1.0;
  EXPECT_NE(errorOf([&] { partitionSpectrum(grid, Eigen::VectorXd::Ones(grid.size()), o); }).find("min_energy_fraction"),
            std::string::npos);
  EXPECT_TRUE(partitionSpectrum(grid, Eigen::VectorXd::Zero(grid.size())).empty());
}
