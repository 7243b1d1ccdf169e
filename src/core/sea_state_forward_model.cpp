// Cross-spectra of the motions from a directional spectrum (sea_state_forward_model.hpp).
#include "drift_seakeeping/sea_state_forward_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "drift_seakeeping/conventions.hpp"

namespace drift_seakeeping::core {

std::vector<DopplerRoot> dopplerRoots(double encounter_frequency, double a) {
  const double we = encounter_frequency;
  if (!(we > 0.0) || !std::isfinite(a)) throw std::invalid_argument("dopplerRoots: omega_e must be > 0");
  std::vector<DopplerRoot> roots;
  auto add = [&](double omega, bool overtaking) {
    if (omega > 0.0 && std::isfinite(omega)) roots.push_back({omega, std::abs(1.0 - 2.0 * a * omega), overtaking});
  };
  if (a == 0.0) {
    add(we, false);
    return roots;
  }
  // branch omega - a omega^2 = +omega_e
  const double disc = 1.0 - 4.0 * a * we;
  if (disc >= 0.0) {
    const double q = 1.0 + std::sqrt(disc);
    add(2.0 * we / q, false);          // the root continuing omega = omega_e at a = 0
    if (a > 0.0) add(q / (2.0 * a), false);  // the second root below the caustic
  }
  // branch omega - a omega^2 = -omega_e (overtaking waves): a positive root only for a > 0
  if (a > 0.0) add((1.0 + std::sqrt(1.0 + 4.0 * a * we)) / (2.0 * a), true);
  std::sort(roots.begin(), roots.end(), [](const DopplerRoot& x, const DopplerRoot& y) { return x.omega < y.omega; });
  return roots;
}

double DirectionalGrid::directionStep() const { return 2.0 * kPi / direction_count; }
double DirectionalGrid::direction(int d) const { return wrapAngle(2.0 * kPi * d / direction_count); }

DirectionalGrid makeDirectionalGrid(double low, double high, int frequency_count, int direction_count) {
  if (!(low > 0.0) || !(high > low)) throw std::invalid_argument("grid: need 0 < low < high");
  if (frequency_count < 2 || direction_count < 2) throw std::invalid_argument("grid: need >= 2 nodes each way");
  DirectionalGrid g;
  for (int i = 0; i < frequency_count; ++i) g.frequencies.push_back(low + (high - low) * i / (frequency_count - 1));
  g.direction_count = direction_count;
  return g;
}

Eigen::VectorXd sampleDirectionalSpectrum(const std::vector<SeaSpectrum>& partitions, const DirectionalGrid& grid) {
  Eigen::VectorXd e = Eigen::VectorXd::Zero(grid.size());
  const double dtheta = grid.directionStep();
  for (const SeaSpectrum& p : partitions) {
    std::vector<double> share(grid.direction_count, 0.0);  // mean of D over each bin [1/rad]
    if (p.spreading_exponent == 0.0) {
      const int d = static_cast<int>(std::lround(wrapAngle(p.mean_direction) / dtheta) + grid.direction_count) %
                    grid.direction_count;
      share[d] = 1.0 / dtheta;
    } else {
      for (int d = 0; d < grid.direction_count; ++d) {
        double sum = 0.0;
        for (int s = 0; s < 32; ++s)
          sum += spreadingFunction(p.spreading_exponent,
                                   grid.direction(d) + dtheta * ((s + 0.5) / 32.0 - 0.5) - p.mean_direction);
        share[d] = sum / 32.0;
      }
    }
    for (int d = 0; d < grid.direction_count; ++d)
      for (int i = 0; i < grid.frequencyCount(); ++i)
        e(grid.index(i, d)) += spectralDensity(p, grid.frequencies[i]) * share[d];
  }
  return e;
}

double gridZerothMoment(const DirectionalGrid& grid, const Eigen::VectorXd& spectrum) {
  const int nf = grid.frequencyCount();
  double m0 = 0.0;
  for (int d = 0; d < grid.direction_count; ++d)
    for (int i = 0; i < nf; ++i)
      m0 += spectrum(grid.index(i, d)) * ((i == 0 || i == nf - 1) ? 0.5 : 1.0);
  return m0 * grid.frequencyStep() * grid.directionStep();
}

GridSpectrumSummary summariseGridSpectrum(const DirectionalGrid& grid, const Eigen::VectorXd& spectrum) {
  GridSpectrumSummary out;
  const int nf = grid.frequencyCount();
  out.significant_wave_height = 4.0 * std::sqrt(std::max(0.0, gridZerothMoment(grid, spectrum)));
  std::vector<double> s(nf, 0.0);
  double c = 0.0, sn = 0.0, total = 0.0;
  for (int d = 0; d < grid.direction_count; ++d) {
    double e_d = 0.0;
    for (int i = 0; i < nf; ++i) {
      const double v = spectrum(grid.index(i, d)) * grid.directionStep();
      s[i] += v;
      e_d += v * ((i == 0 || i == nf - 1) ? 0.5 : 1.0);
    }
    c += e_d * std::cos(grid.direction(d));
    sn += e_d * std::sin(grid.direction(d));
    total += e_d;
  }
  const int peak = static_cast<int>(std::max_element(s.begin(), s.end()) - s.begin());
  double omega_peak = grid.frequencies[peak];
  if (peak > 0 && peak + 1 < nf) {  // vertex of the parabola through the three nodes
    const double den = s[peak - 1] - 2.0 * s[peak] + s[peak + 1];
    if (den < 0.0) omega_peak += 0.5 * (s[peak - 1] - s[peak + 1]) / den * grid.frequencyStep();
  }
  out.peak_period = 2.0 * kPi / omega_peak;
  out.mean_direction = wrapAngle(std::atan2(sn, c));
  const double resultant = total > 0.0 ? std::hypot(c, sn) / total : 0.0;
  out.directional_spread = std::sqrt(std::max(0.0, 2.0 * (1.0 - resultant)));
  return out;
}

Eigen::MatrixXcd CrossSpectrumModel::crossSpectrum(std::size_t bin, const Eigen::VectorXd& spectrum) const {
  const Eigen::VectorXcd v = kernels.at(bin) * spectrum.cast<std::complex<double>>();
  Eigen::MatrixXcd out(channels, channels);
  for (int j = 0; j < channels; ++j)
    for (int k = 0; k < channels; ++k) out(j, k) = v(j * channels + k);
  return out;
}

namespace {

// Gauss-Legendre nodes and weights on [-1, 1].
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 1.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) p1 = z, p0 = 1.0;
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

}  // namespace

std::vector<std::pair<double, double>> encounterBinPreimage(double low, double high, double a, double omega_min,
                                                            double omega_max) {
  std::vector<double> cuts = {omega_min, omega_max};
  for (double level : {low, high})
    if (level > 0.0)
      for (const DopplerRoot& r : dopplerRoots(level, a)) cuts.push_back(r.omega);
  if (a > 0.0) {
    cuts.push_back(0.5 / a);  // the caustic's turning point
    cuts.push_back(1.0 / a);  // omega_e = 0
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<double, double>> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double x0 = std::max(cuts[i], omega_min), x1 = std::min(cuts[i + 1], omega_max);
    if (!(x1 > x0)) continue;
    const double mid = 0.5 * (x0 + x1);
    const double g = std::abs(mid - a * mid * mid);
    if (g < low || g > high) continue;
    if (!out.empty() && out.back().second >= x0) out.back().second = x1;  // contiguous
    else out.emplace_back(x0, x1);
  }
  return out;
}

CrossSpectrumModel buildCrossSpectrumModel(const RaoFunction& raos, int channel_count, const DirectionalGrid& grid,
                                           const std::vector<double>& encounter_frequencies, double speed,
                                           double drift_angle, double gravity, double bandwidth,
                                           int points_per_piece) {
  if (!(bandwidth > 0.0)) throw std::invalid_argument("bandwidth must be > 0");
  if (points_per_piece < 1) throw std::invalid_argument("points_per_piece must be >= 1");
  CrossSpectrumModel m;
  m.grid = grid;
  m.encounter_frequencies = encounter_frequencies;
  m.channels = channel_count;
  const int c2 = channel_count * channel_count;
  m.kernels.assign(encounter_frequencies.size(), Eigen::MatrixXcd::Zero(c2, grid.size()));
  const double low = grid.frequencies.front(), high = grid.frequencies.back(), step = grid.frequencyStep();
  const int nf = grid.frequencyCount();
  const double dtheta = grid.directionStep();
  std::vector<double> gx, gw;
  gaussLegendre(points_per_piece, gx, gw);
  for (int d = 0; d < grid.direction_count; ++d) {
    const double theta = grid.direction(d);
    const double a = speed * std::cos(theta - drift_angle) / gravity;
    struct Use {
      std::size_t bin;
      int node;          // lower grid node of the piece
      double t, weight;  // hat coordinate in [0, 1]; dtheta * Gauss weight * length / bandwidth
    };
    std::vector<Use> uses;
    std::vector<double> omegas;
    for (std::size_t b = 0; b < encounter_frequencies.size(); ++b) {
      const double lo = std::max(1e-9, encounter_frequencies[b] - 0.5 * bandwidth);
      const double hi = encounter_frequencies[b] + 0.5 * bandwidth;
      for (const auto& [x0, x1] : encounterBinPreimage(lo, hi, a, low, high)) {
        // pieces between grid nodes (the spectrum is linear on each)
        int i = std::min(nf - 2, static_cast<int>(std::floor((x0 - low) / step)));
        double start = x0;
        while (start < x1 && i <= nf - 2) {
          const double end = std::min(x1, grid.frequencies[i + 1]);
          if (end > start) {
            for (int q = 0; q < points_per_piece; ++q) {
              const double omega = 0.5 * (start + end) + 0.5 * (end - start) * gx[q];
              const double t = std::clamp((omega - grid.frequencies[i]) / step, 0.0, 1.0);
              uses.push_back({b, i, t, dtheta * 0.5 * (end - start) * gw[q] / bandwidth});
              omegas.push_back(omega);
            }
          }
          start = end;
          ++i;
        }
      }
    }
    if (uses.empty()) continue;
    const Eigen::MatrixXcd h = raos(theta, omegas);
    if (h.rows() != channel_count || h.cols() != static_cast<Eigen::Index>(omegas.size()))
      throw std::invalid_argument("raos: wrong size");
    for (std::size_t u = 0; u < uses.size(); ++u) {
      Eigen::MatrixXcd& k = m.kernels[uses[u].bin];
      const int i = uses[u].node;
      const double t = uses[u].t;
      for (int j = 0; j < channel_count; ++j)
        for (int l = 0; l < channel_count; ++l) {
          const std::complex<double> v = h(j, u) * std::conj(h(l, u)) * uses[u].weight;
          k(j * channel_count + l, grid.index(i, d)) += (1.0 - t) * v;
          k(j * channel_count + l, grid.index(i + 1, d)) += t * v;
        }
    }
  }
  return m;
}

CrossSpectrumModel buildWelchCrossSpectrumModel(const RaoFunction& raos, int channel_count,
                                                const DirectionalGrid& grid,
                                                const std::vector<double>& encounter_frequencies, double speed,
                                                double drift_angle, double gravity, double bandwidth,
                                                int segment_samples, int subdivisions, int reach) {
  if (subdivisions < 1 || reach < 0) throw std::invalid_argument("subdivisions >= 1, reach >= 0");
  if (encounter_frequencies.empty()) throw std::invalid_argument("no encounter frequencies");
  const double first = encounter_frequencies.front();
  for (std::size_t b = 0; b < encounter_frequencies.size(); ++b)
    if (std::abs(encounter_frequencies[b] - first - b * bandwidth) > 1e-9 * bandwidth * (b + 1))
      throw std::invalid_argument("encounter_frequencies must be spaced by bandwidth");
  // sub-bins on one grid shared by all bins: offsets (in bins, from the first bin) of their centres
  const double sub = 1.0 / subdivisions;
  const double start = -(reach + 0.5) + 0.5 * sub;
  const int per_bin = (2 * reach + 1) * subdivisions;
  const int count = static_cast<int>(encounter_frequencies.size() - 1) * subdivisions + per_bin;
  std::vector<double> centres;
  for (int j = 0; j < count; ++j) centres.push_back(std::abs(first + (start + j * sub) * bandwidth));  // folded at 0
  // K over each sub-bin of one bin (4-point Gauss-Legendre)
  static const double gx[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563, 0.8611363115940526};
  static const double gw[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461, 0.3478548451374538};
  std::vector<double> weight(per_bin, 0.0);
  for (int j = 0; j < per_bin; ++j)
    for (int q = 0; q < 4; ++q)
      weight[j] += 0.5 * sub * gw[q] * welchSpectralWindow(segment_samples, start + j * sub + 0.5 * sub * gx[q]);
  const CrossSpectrumModel base = buildCrossSpectrumModel(raos, channel_count, grid, centres, speed, drift_angle,
                                                          gravity, bandwidth * sub, 1);
  CrossSpectrumModel m;
  m.grid = grid;
  m.encounter_frequencies = encounter_frequencies;
  m.channels = channel_count;
  m.kernels.assign(encounter_frequencies.size(), Eigen::MatrixXcd::Zero(channel_count * channel_count, grid.size()));
  for (std::size_t b = 0; b < encounter_frequencies.size(); ++b)
    for (int j = 0; j < per_bin; ++j) m.kernels[b] += weight[j] * base.kernels[b * subdivisions + j];
  return m;
}

}  // namespace drift_seakeeping::core
