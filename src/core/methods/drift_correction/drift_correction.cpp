// First-order lateral-drift terms (see drift_correction.hpp for the formulation).
#include "drift_seakeeping/methods/drift_correction/drift_correction.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "drift_seakeeping/green_function.hpp"
#include "drift_seakeeping/quadrature.hpp"

namespace drift_seakeeping::core {
namespace {

using cd = std::complex<double>;
using Eigen::Vector2d;

// The integrand G(P; eta) dphi0/deta oscillates like exp(-2iK eta), a full period per half wave
// length. By the Gauss remainder (Abramowitz and Stegun 25.4.30) for exp(2iK eta) over a segment
// of length L, i.e. exp(i KL t) on [-1, 1], 6 points resolve half a wave length (KL = pi) to
// 1.4e-6 and 12 points 1.5 wave lengths (KL = 3 pi) to 7e-8 of the segment length: the graded
// segments near the body use the first, the long uniform ones further out the second, 8 instead of
// 12 points per wave length.
const GaussLegendreRule& shortSegmentRule() {
  static const GaussLegendreRule rule = gaussLegendreRule(6);
  return rule;
}
const GaussLegendreRule& longSegmentRule() {
  static const GaussLegendreRule rule = gaussLegendreRule(12);
  return rule;
}
constexpr double kShortSegment = 0.5;  // [wave lengths]: longest segment of the 6-point rule
constexpr double kLongSegment = 1.5;   // [wave lengths]: longest segment of the 12-point rule

// Quadrature of the free surface outside the body: Gauss points and weights, and the two outer
// ends beyond which the far-field forms are integrated in closed form.
struct FreeSurfaceQuadrature {
  std::vector<double> eta, weight;
  double outer_minus = 0.0, outer_plus = 0.0;
};

void addGaussSegment(FreeSurfaceQuadrature& q, double a, double b, const GaussLegendreRule& rule) {
  for (size_t i = 0; i < rule.nodes.size(); ++i) {
    q.eta.push_back(0.5 * (a + b) + 0.5 * (b - a) * rule.nodes[i]);
    q.weight.push_back(0.5 * (b - a) * rule.weights[i]);
  }
}

// Bounds of one graded run, which bound the quadrature (and the cost and memory of a cross-flow
// solve) by construction, whatever the wave length or the options: at most kMaxUniformSegments
// segments of the largest size (the largest size is raised to length / kMaxUniformSegments when
// kLongSegment wave lengths are shorter) and no segment below length / kMaxSegmentsPerRun. Inside
// the request limits (request_limits.hpp) an S-175 run has at most ~12 uniform segments, so the
// bounds only coarsen waves shorter than the sections resolve anyway.
constexpr double kMaxUniformSegments = 256.0;
constexpr double kMaxSegmentsPerRun = 8192.0;

// Segments from `start` over `length` in direction `sign`, graded from `first` by `growth` up to
// kLongSegment wave lengths, within the bounds above; each with the rule its length needs.
void addGradedRun(FreeSurfaceQuadrature& q, double start, double length, double sign, double first, double growth,
                  double wave_length) {
  if (!(length > 0.0) || !(first > 0.0) || !(wave_length > 0.0)) return;
  const double largest = std::max(kLongSegment * wave_length, length / kMaxUniformSegments);
  const double shortest = length / kMaxSegmentsPerRun;
  double covered = 0.0, h = first;
  while (covered < length - 1e-12 * length) {
    const double step = std::min(std::max(std::min(h, largest), shortest), length - covered);
    const double a = start + sign * covered, b = start + sign * (covered + step);
    addGaussSegment(q, std::min(a, b), std::max(a, b),
                    step <= kShortSegment * wave_length ? shortSegmentRule() : longSegmentRule());
    covered += step;
    h *= growth;
  }
}

FreeSurfaceQuadrature freeSurfaceQuadrature(const SectionPanels& panels, double wavenumber,
                                            const FreeSurfaceQuadratureOptions& options) {
  if (!(options.first_step > 0.0) || !(options.growth >= 1.0) || !(options.extent > 0.0) ||
      !std::isfinite(options.first_step + options.growth + options.extent))
    throw std::invalid_argument("free-surface quadrature: first_step and extent must be > 0 and growth >= 1");
  std::vector<double> ends;  // waterline points of the surface-piercing pieces, in pairs
  double lo = panels.vertices.front().x(), hi = lo;
  for (const auto& v : panels.vertices) {
    if (v.y() == 0.0) ends.push_back(v.x());
    lo = std::min(lo, v.x());
    hi = std::max(hi, v.x());
  }
  std::sort(ends.begin(), ends.end());
  // a fully submerged section (e.g. a bulb cut off by an oblique plane): the whole free surface
  // is water, integrated outwards from above the section's centre
  if (ends.empty()) ends = {0.5 * (lo + hi), 0.5 * (lo + hi)};
  const double breadth = std::max(ends.back() - ends.front(), hi - lo);
  const double wave_length = 2.0 * kPi / wavenumber;
  // Gauss rules by segment length (shortSegmentRule, longSegmentRule); the local near fields
  // decay like 1/eta^2 (FreeSurfaceQuadratureOptions)
  const double first = options.first_step * breadth, growth = options.growth;
  const double extent = std::max(options.extent * wave_length, options.extent * breadth);
  FreeSurfaceQuadrature q;
  addGradedRun(q, ends.front(), extent, -1.0, first, growth, wave_length);
  addGradedRun(q, ends.back(), extent, +1.0, first, growth, wave_length);
  for (size_t i = 1; i + 1 < ends.size(); i += 2) {  // water between pieces: graded from both sides
    const double half = 0.5 * (ends[i + 1] - ends[i]);
    addGradedRun(q, ends[i], half, +1.0, first, growth, wave_length);
    addGradedRun(q, ends[i + 1], half, -1.0, first, growth, wave_length);
  }
  q.outer_minus = ends.front() - extent;
  q.outer_plus = ends.back() + extent;
  return q;
}

// exp(-Z) for Z = K (-y + i |eta - x|) between a point (x, y) and a free-surface point (eta, 0),
// as a product of per-point factors: exp(K y) exp(-+ i K x) and exp(+- i K eta), the sign that
// of eta - x (no exponential or sine per pair; FORMULATION.md §2.2 writes exp(-Z) the same way).
struct SeparableExponential {
  double decay;        // exp(K y)
  cd exp_i_k_x;        // exp(i K x)
  double x;
  // exp(K y - i K |eta - x|) from exp(i K eta)
  cd at(double eta, cd exp_i_k_eta) const {
    return eta > x ? decay * exp_i_k_x * std::conj(exp_i_k_eta) : decay * std::conj(exp_i_k_x) * exp_i_k_eta;
  }
};

SeparableExponential separableExponential(const Vector2d& point, double K) {
  return {std::exp(K * point.y()), std::polar(1.0, K * point.x()), point.x()};
}

// 1/Z without the library's scaled complex division (|Z| is far from under- or overflow here).
inline cd reciprocal(cd z) { return std::conj(z) / std::norm(z); }

// f(Z) and exp(-Z) without f + ln Z: ln Z is only needed by the power series, used for |Z| <= 4
// (exponential_integral.hpp); computed for |Z|^2 <= 17 to stay clear of that bound.
WaveFunctionTerms waveTermsWithoutLog(cd z, cd exp_minus_z) {
  return waveFunctionTermsGiven(z, std::norm(z) <= 17.0 ? logFirstQuadrant(z) : cd(0.0), exp_minus_z);
}

// phi0 and d(phi0)/dy at a free-surface point P for potentials `phi` with normal velocities `q`
// on the panels (one column per problem), from Green's representation
// 2 pi phi(P) = sum_p [ q_p int G ds - phi_p int dG/dn ds ], differentiated with respect to y_P
// through the panel end values: d/dy_P int G ds = -t_y [G]_A^B - n_y int dG/dn ds and
// d/dy_P int dG/dn ds = -t_y [dG/dn]_A^B + n_y [dG/ds]_A^B (G harmonic in Q). f is evaluated once
// per vertex, with exp(-Z) from the vertices' separable factors; the Rankine parts vanish for P
// on z = 0.
// The wave terms of G between a free-surface point (eta, 0) and every panel vertex.
struct VertexWaveTerms {
  std::vector<WaveFunctionTerms> terms;
  std::vector<cd> value;      // -2 Re f + 2 pi i exp(-Z)
  std::vector<cd> df;         // f' = -f - 1/Z
  std::vector<double> side;   // sgn(eta - x_v)
};

// `with_potential`: also f + ln Z, which only the potential's panel integrals need (the slope
// needs f, f' and exp(-Z)); without it ln Z is computed only where the power series needs it.
VertexWaveTerms vertexWaveTerms(const SectionPanels& p, double K,
                                const std::vector<SeparableExponential>& vertex_exponentials, double eta,
                                bool with_potential = true) {
  const size_t vertices = p.vertices.size();
  const cd exp_i_k_eta = std::polar(1.0, K * eta);
  VertexWaveTerms out;
  out.terms.resize(vertices);
  out.value.resize(vertices);
  out.df.resize(vertices);
  out.side.resize(vertices);
  for (size_t v = 0; v < vertices; ++v) {
    const cd z(-K * p.vertices[v].y(), K * std::abs(eta - p.vertices[v].x()));
    const cd exp_minus_z = vertex_exponentials[v].at(eta, exp_i_k_eta);
    out.terms[v] = with_potential ? waveFunctionTermsGiven(z, logFirstQuadrant(z), exp_minus_z)
                                  : waveTermsWithoutLog(z, exp_minus_z);
    out.value[v] = -2.0 * out.terms[v].f.real() + cd(0.0, 2.0 * kPi) * out.terms[v].exp_minus_z;
    out.df[v] = -out.terms[v].f - reciprocal(z);
    out.side[v] = eta - p.vertices[v].x() < 0.0 ? -1.0 : 1.0;
  }
  return out;
}

// The terms at -eta of a section that is its own mirror image (vertex v at (-x, y) is
// vertex_mirror[v]): Z is the same as at (eta, mirror vertex), the side flips.
VertexWaveTerms mirroredWaveTerms(const VertexWaveTerms& at_eta, const std::vector<int>& vertex_mirror) {
  VertexWaveTerms out = at_eta;
  for (size_t v = 0; v < vertex_mirror.size(); ++v) {
    const int m = vertex_mirror[v];
    out.terms[v] = at_eta.terms[m];
    out.value[v] = at_eta.value[m];
    out.df[v] = at_eta.df[m];
    out.side[v] = -at_eta.side[m];
  }
  return out;
}

// phi0 and d(phi0)/dy at a free-surface point P = (eta, 0) for potentials `phi` with normal
// velocities `q` on the panels (one column per problem), from Green's representation
// 2 pi phi(P) = sum_p [ q_p int G ds - phi_p int dG/dn ds ], differentiated with respect to y_P
// through the panel end values: d/dy_P int G ds = -t_y [G]_A^B - n_y int dG/dn ds and
// d/dy_P int dG/dn ds = -t_y [dG/dn]_A^B + n_y [dG/ds]_A^B (G harmonic in Q). f is evaluated once
// per vertex (`w`); the Rankine parts vanish for P on z = 0. `potential` may be null (only the
// slope is wanted: `w` then needs no f + ln Z).
void freeSurfacePotential(const SectionSolver& solver, double K, const Eigen::MatrixXcd& phi, const Eigen::MatrixXcd& q,
                          const VertexWaveTerms& w, double eta, Eigen::VectorXcd* potential, Eigen::VectorXcd& slope) {
  const SectionPanels& p = solver.panels();
  const Vector2d point(eta, 0.0);
  // Derivative along the unit vector e (with respect to Q) of the Green function for the field
  // point P on the free surface: there ln r - ln r1 vanishes with its gradient, so only the wave
  // part -2 Re f(Z) + 2 pi i exp(-Z) remains, with dZ/de = K (-i s e_y - e_z), s = sgn(y_P - y_Q).
  auto along = [&](int v, const Vector2d& e) {
    const cd dz = K * cd(-e.y(), -w.side[v] * e.x());
    return -2.0 * (w.df[v] * dz).real() - cd(0.0, 2.0 * kPi) * w.terms[v].exp_minus_z * dz;
  };
  const int problems = static_cast<int>(phi.cols());
  if (potential) *potential = Eigen::VectorXcd::Zero(problems);
  slope = Eigen::VectorXcd::Zero(problems);
  for (int j = 0; j < p.panelCount(); ++j) {
    const int a = p.start[j], b = p.end[j];
    const Vector2d& t = p.tangents[j];
    const Vector2d& n = p.normals[j];
    const PanelIntegral integral = wavePanelIntegral(point, p.vertices[a], p.vertices[b], w.terms[a], w.terms[b], K);
    const cd d_value = -t.x() * (w.value[b] - w.value[a]) - n.x() * integral.normal_derivative;
    const cd d_normal = -t.x() * (along(b, n) - along(a, n)) + n.x() * (along(b, t) - along(a, t));
    if (potential)
      for (int c = 0; c < problems; ++c) (*potential)(c) += q(j, c) * integral.value - phi(j, c) * integral.normal_derivative;
    for (int c = 0; c < problems; ++c) slope(c) += q(j, c) * d_value - phi(j, c) * d_normal;
  }
  if (potential) *potential /= 2.0 * kPi;
  slope /= 2.0 * kPi;
}

// Index of the mirror image (-x, y) of every point in the same list, or an empty vector when a
// point has none within `tolerance` [m] (an unsymmetrical section: no mirror shortcut).
std::vector<int> mirrorIndices(const std::vector<Vector2d>& points, double tolerance) {
  // by (x, y) and by (-x, y): the i-th of one order is the mirror image of the i-th of the other
  std::vector<int> by_x(points.size()), by_minus_x(points.size());
  for (size_t i = 0; i < points.size(); ++i) by_x[i] = by_minus_x[i] = static_cast<int>(i);
  std::sort(by_x.begin(), by_x.end(), [&](int a, int b) {
    return points[a].x() != points[b].x() ? points[a].x() < points[b].x() : points[a].y() < points[b].y();
  });
  std::sort(by_minus_x.begin(), by_minus_x.end(), [&](int a, int b) {
    return points[a].x() != points[b].x() ? points[a].x() > points[b].x() : points[a].y() < points[b].y();
  });
  std::vector<int> mirror(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    const Vector2d& a = points[by_x[i]];
    const Vector2d& b = points[by_minus_x[i]];
    if (std::abs(a.x() + b.x()) > tolerance || std::abs(a.y() - b.y()) > tolerance) return {};
    mirror[by_x[i]] = by_minus_x[i];
  }
  for (size_t i = 0; i < points.size(); ++i)
    if (mirror[mirror[i]] != static_cast<int>(i)) return {};
  return mirror;
}

// Mirror maps of a section symmetric about x = 0 (vertices, field points, free-surface quadrature
// points with equal weights); empty when it is not: every strip at zero drift of a ship hull is.
// A mirror pair has the same Z in every wave term of G, so each f is evaluated once per pair.
struct SectionMirror {
  std::vector<int> vertex, row, point;
  bool symmetric() const { return !point.empty(); }
};

SectionMirror sectionMirror(const SectionSolver& solver, const std::vector<double>& eta, const std::vector<double>& weight) {
  const SectionPanels& p = solver.panels();
  double scale = 1.0;
  for (const Vector2d& v : p.vertices) scale = std::max(scale, std::abs(v.x()));
  const double tolerance = 1e-10 * scale;  // [m]: Z moves by K * 1e-10 B, far below the quadrature error
  SectionMirror m;
  m.vertex = mirrorIndices(p.vertices, tolerance);
  if (m.vertex.empty()) return {};
  std::vector<Vector2d> field(solver.fieldPointCount());
  for (int r = 0; r < solver.fieldPointCount(); ++r) field[r] = solver.fieldPoint(r);
  m.row = mirrorIndices(field, tolerance);
  if (m.row.empty()) return {};
  std::vector<Vector2d> surface;
  for (double e : eta) surface.emplace_back(e, 0.0);
  m.point = mirrorIndices(surface, tolerance);
  for (size_t k = 0; k < m.point.size(); ++k)
    if (std::abs(weight[m.point[k]] - weight[k]) > 1e-10 * weight[k]) return {};
  return m;
}

std::vector<SeparableExponential> vertexExponentials(const SectionPanels& p, double K) {
  std::vector<SeparableExponential> out;
  for (const Vector2d& v : p.vertices) out.push_back(separableExponential(v, K));
  return out;
}

// Panel neighbours along each piece (-1 at the waterline ends of open pieces).
void panelNeighbours(const SectionPanels& p, std::vector<int>& previous, std::vector<int>& next) {
  const int n = p.panelCount();
  std::vector<int> starting_at(p.vertices.size(), -1);
  for (int j = 0; j < n; ++j) starting_at[p.start[j]] = j;
  previous.assign(n, -1);
  next.assign(n, -1);
  for (int j = 0; j < n; ++j) {
    next[j] = starting_at[p.end[j]];
    if (next[j] >= 0) previous[next[j]] = j;
  }
}

// d/ds at panel j from its neighbours' mid-points (one-sided at waterline ends) as a difference
// (values(ahead) - values(behind)) * factor; factor 0 for a lone panel.
struct SlopeStencil {
  int behind, ahead;
  double factor;
};

SlopeStencil slopeStencil(const SectionPanels& p, const std::vector<int>& previous, const std::vector<int>& next, int j) {
  const int a = previous[j] >= 0 ? previous[j] : j;
  const int b = next[j] >= 0 ? next[j] : j;
  double distance = 0.0;
  if (a != j) distance += 0.5 * (p.lengths[a] + p.lengths[j]);
  if (b != j) distance += 0.5 * (p.lengths[b] + p.lengths[j]);
  return {a, b, distance > 0.0 ? 1.0 / distance : 0.0};
}

cd contourSlope(const SectionPanels& p, const std::vector<int>& previous, const std::vector<int>& next,
                const Eigen::VectorXcd& values, int j) {
  const SlopeStencil d = slopeStencil(p, previous, next, j);
  return (values(d.ahead) - values(d.behind)) * d.factor;
}

// A waterline end of the contour: its end panel, the neighbour along the piece (-1: none) and the
// sign of the end in [phi_D psi]_{y_s}^{y_p}: +1 at a starboard end (no previous panel), -1 at a
// port end (no next panel). In panel order.
struct WaterlineEnd {
  int panel, neighbour;
  double sign;
};

std::vector<WaterlineEnd> waterlineEnds(const SectionPanels& p, const std::vector<int>& previous,
                                        const std::vector<int>& next) {
  std::vector<WaterlineEnd> ends;
  for (int j = 0; j < p.panelCount(); ++j) {
    if (previous[j] < 0 && p.vertices[p.start[j]].y() == 0.0) ends.push_back({j, next[j], +1.0});
    if (next[j] < 0 && p.vertices[p.end[j]].y() == 0.0) ends.push_back({j, previous[j], -1.0});
  }
  return ends;
}

// Weights of the panel values that give the value at the waterline end: linear extrapolation from
// the mid-points of the end panel and its neighbour (constant panels carry the mid-point value,
// half a panel from the waterline).
std::vector<std::pair<int, double>> waterlineWeights(const SectionPanels& p, const WaterlineEnd& end) {
  if (end.neighbour < 0) return {{end.panel, 1.0}};
  const double spacing = 0.5 * (p.lengths[end.panel] + p.lengths[end.neighbour]);
  const double r = 0.5 * p.lengths[end.panel] / spacing;
  return {{end.panel, 1.0 + r}, {end.neighbour, -r}};
}

cd atWaterline(const SectionPanels& p, const WaterlineEnd& end, const Eigen::VectorXcd& values) {
  cd sum = 0.0;
  for (const auto& [panel, weight] : waterlineWeights(p, end)) sum += weight * values(panel);
  return sum;
}

// The waterline line terms of the lateral Tuck theorem, [n_l t_y phi_j] over the contour in panel
// order (f(last) - f(first) = -sum over the ends of sign * f), with n_l and t_y of the end panel
// and phi_j extrapolated to the waterline; zero on wall-sided sections (t_y = 0 there).
Matrix3cd waterlineLineTerms(const SectionSolver& solver, const Eigen::MatrixXcd& potentials) {
  const SectionPanels& p = solver.panels();
  const auto& normals = solver.generalisedNormals();
  std::vector<int> previous, next;
  panelNeighbours(p, previous, next);
  Matrix3cd out = Matrix3cd::Zero();
  for (const WaterlineEnd& e : waterlineEnds(p, previous, next))
    for (int j = 0; j < 3; ++j) {
      const cd value = atWaterline(p, e, potentials.col(j));
      for (int l = 0; l < 3; ++l) out(l, j) -= e.sign * normals(e.panel, l) * p.tangents[e.panel].x() * value;
    }
  return out;
}

// The real matrix F of diffractionFunctionals(): rows 0-2 the weights of sum_j n_l t_y
// contourSlope_j L_j, then one row per waterline end.
Eigen::MatrixXd functionalWeights(const SectionSolver& solver) {
  const SectionPanels& p = solver.panels();
  const auto& normals = solver.generalisedNormals();
  std::vector<int> previous, next;
  panelNeighbours(p, previous, next);
  const std::vector<WaterlineEnd> ends = waterlineEnds(p, previous, next);
  Eigen::MatrixXd f = Eigen::MatrixXd::Zero(3 + static_cast<int>(ends.size()), p.panelCount());
  for (int j = 0; j < p.panelCount(); ++j) {  // contourSlope() as weights
    const SlopeStencil d = slopeStencil(p, previous, next, j);
    for (int l = 0; l < 3; ++l) {
      const double c = normals(j, l) * p.tangents[j].x() * p.lengths[j] * d.factor;
      f(l, d.ahead) += c;
      f(l, d.behind) -= c;
    }
  }
  for (size_t e = 0; e < ends.size(); ++e)
    for (const auto& [panel, weight] : waterlineWeights(p, ends[e])) f(3 + static_cast<int>(e), panel) += weight;
  return f;
}

}  // namespace

FreeSurfaceValues freeSurfaceValues(const SectionSolver& solver, const SectionHydrodynamics& zeroth, double eta) {
  Eigen::VectorXcd potential, slope;
  const double K = zeroth.wavenumber;
  freeSurfacePotential(solver, K, zeroth.potentials, solver.generalisedNormals().cast<cd>(),
                       vertexWaveTerms(solver.panels(), K, vertexExponentials(solver.panels(), K), eta), eta, &potential,
                       slope);
  FreeSurfaceValues out;
  out.potential = potential;
  out.slope = slope;
  return out;
}

Eigen::MatrixXcd crossFlowPotentials(const SectionSolver& solver, const SectionSolver::Factorisation& factorisation,
                                     const Eigen::MatrixXcd& potentials, const Eigen::MatrixXcd& normal_velocities,
                                     Eigen::MatrixXcd* free_surface_product, const FreeSurfaceQuadratureOptions& quadrature) {
  const SectionPanels& p = solver.panels();
  const double K = factorisation.wavenumber;
  const FreeSurfaceQuadrature q = freeSurfaceQuadrature(p, K, quadrature);
  const int points = static_cast<int>(q.eta.size());
  const int problems = static_cast<int>(potentials.cols());
  // a symmetric section evaluates f once per mirror pair of points (SectionMirror)
  const SectionMirror mirror = sectionMirror(solver, q.eta, q.weight);
  // phi0 on the free surface only for the reciprocal product (a check); the forcing needs its slope
  const bool with_potential = free_surface_product != nullptr;
  std::vector<Eigen::VectorXcd> phi(points), dphi(points);
  const std::vector<SeparableExponential> vertex_exponentials = vertexExponentials(p, K);
  for (int k = 0; k < points; ++k) {
    if (mirror.symmetric() && mirror.point[k] < k) continue;  // done with its partner
    const VertexWaveTerms w = vertexWaveTerms(p, K, vertex_exponentials, q.eta[k], with_potential);
    freeSurfacePotential(solver, K, potentials, normal_velocities, w, q.eta[k], with_potential ? &phi[k] : nullptr,
                         dphi[k]);
    if (!mirror.symmetric() || mirror.point[k] == k) continue;
    const int m = mirror.point[k];
    freeSurfacePotential(solver, K, potentials, normal_velocities, mirroredWaveTerms(w, mirror.vertex), q.eta[m],
                         with_potential ? &phi[m] : nullptr, dphi[m]);
  }
  std::vector<cd> exp_i_k_eta(points);
  for (int k = 0; k < points; ++k) exp_i_k_eta[k] = std::polar(1.0, K * q.eta[k]);
  Eigen::VectorXcd kochin_plus, kochin_minus;
  kochinOf(p, K, potentials, normal_velocities, kochin_plus, kochin_minus);
  // right-hand side -2i int_FS G(P; eta, 0) dphi0/deta deta at every field point, with the
  // closed-form far-field tails (Abel sums) beyond the outer ends
  const int rows = solver.fieldPointCount();
  // G(P_r; eta_k, 0): the Rankine parts cancel for a source on z = 0; equal for mirror pairs
  Eigen::MatrixXcd green(rows, points);
  for (int r = 0; r < rows; ++r) {
    if (mirror.symmetric() && mirror.row[r] < r) continue;
    const Vector2d point = solver.fieldPoint(r);
    const SeparableExponential exponential = separableExponential(point, K);
    for (int k = 0; k < points; ++k) {
      const cd z(-K * point.y(), K * std::abs(point.x() - q.eta[k]));
      const WaveFunctionTerms t = waveTermsWithoutLog(z, exponential.at(q.eta[k], exp_i_k_eta[k]));
      green(r, k) = -2.0 * t.f.real() + cd(0.0, 2.0 * kPi) * t.exp_minus_z;
    }
    if (mirror.symmetric() && mirror.row[r] != r)
      for (int k = 0; k < points; ++k) green(mirror.row[r], mirror.point[k]) = green(r, k);
  }
  // the quadrature as one product: sum_k G(P_r; eta_k) w_k dphi0/deta(eta_k)
  Eigen::MatrixXcd weighted_slopes(points, problems);
  for (int k = 0; k < points; ++k) weighted_slopes.row(k) = q.weight[k] * dphi[k].transpose();
  Eigen::MatrixXcd rhs = green * weighted_slopes;
  for (int r = 0; r < rows; ++r) {
    const Vector2d point = solver.fieldPoint(r);
    const cd tail_plus = kPi * std::exp(cd(K * point.y(), K * point.x() - 2.0 * K * q.outer_plus));
    const cd tail_minus = -kPi * std::exp(cd(K * point.y(), -K * point.x() + 2.0 * K * q.outer_minus));
    rhs.row(r) += (tail_plus * kochin_plus + tail_minus * kochin_minus).transpose();
  }
  rhs *= cd(0.0, -2.0);
  if (free_surface_product) {  // int_FS phi0_l dphi0_j/deta deta with its Abel tails, for the reciprocal check
    Eigen::MatrixXcd& product = *free_surface_product;
    product = Eigen::MatrixXcd::Zero(problems, problems);
    for (int k = 0; k < points; ++k) product += q.weight[k] * phi[k] * dphi[k].transpose();
    product += 0.5 * std::exp(cd(0.0, -2.0 * K * q.outer_plus)) * kochin_plus * kochin_plus.transpose();
    product -= 0.5 * std::exp(cd(0.0, 2.0 * K * q.outer_minus)) * kochin_minus * kochin_minus.transpose();
  }
  return solver.solveRows(factorisation, rhs);
}

CrossFlowSolution solveCrossFlow(const SectionSolver& solver, const SectionSolver::Factorisation& factorisation,
                                 const SectionHydrodynamics& zeroth, const Water& water,
                                 const FreeSurfaceQuadratureOptions& quadrature, bool reciprocal_check) {
  Eigen::MatrixXcd free_surface_product;
  CrossFlowSolution out;
  out.potentials = crossFlowPotentials(solver, factorisation, zeroth.potentials, solver.generalisedNormals().cast<cd>(),
                                       reciprocal_check ? &free_surface_product : nullptr, quadrature);
  out.coefficients = solver.pressureForceCoefficients(out.potentials, water.density);
  // reciprocal form: z1_lj = 2 i rho int_FS phi0_l dphi0_j/deta deta (+ far-field tails)
  if (reciprocal_check) out.reciprocal_coefficients = cd(0.0, 2.0 * water.density) * free_surface_product;
  return out;
}

Matrix3cd convectivePressureCoefficients(const SectionSolver& solver, const SectionHydrodynamics& zeroth,
                                         const Water& water) {
  const SectionPanels& p = solver.panels();
  const auto& normals = solver.generalisedNormals();
  std::vector<int> previous, next;
  panelNeighbours(p, previous, next);
  Matrix3cd out = Matrix3cd::Zero();
  for (int m = 0; m < 3; ++m) {
    const Eigen::VectorXcd potential = zeroth.potentials.col(m);
    for (int j = 0; j < p.panelCount(); ++j) {
      // d(phi)/dy = t_y d(phi)/ds + n_y d(phi)/dn on the contour
      const cd dy = p.tangents[j].x() * contourSlope(p, previous, next, potential, j) + p.normals[j].x() * normals(j, m);
      for (int l = 0; l < 3; ++l) out(l, m) += normals(j, l) * dy * p.lengths[j];
    }
  }
  return cd(0.0, -water.density / zeroth.wavenumber) * out;
}

Matrix3cd lateralTuckCoefficients(const SectionSolver& solver, const SectionHydrodynamics& zeroth, const Water& water,
                                  bool line_terms) {
  // int n_l dphi_j/dy ds -> -delta_l4 int n_3 phi_j ds + [n_l t_y phi_j] (DRIFT_METHODS.md), per
  // unit tau times -(i rho/K): the roll row -(i/K) z_3j and the waterline line terms
  const Matrix3cd z = zeroth.complexCoefficients();
  Matrix3cd out = Matrix3cd::Zero();
  out.row(kSectionRoll) = cd(0.0, -1.0 / zeroth.wavenumber) * z.row(kSectionHeave);
  if (!line_terms) return out;
  return out + cd(0.0, -water.density / zeroth.wavenumber) * waterlineLineTerms(solver, zeroth.potentials);
}

Eigen::MatrixXcd diffractionFunctionals(const SectionSolver& solver, const SectionSolver::Factorisation& factorisation) {
  // F M with M = solveRows(f, source): phi = M dphi/dn
  return functionalWeights(solver).cast<cd>() * solver.solveRows(factorisation, factorisation.source);
}

SectionFrequencyData solveFirstOrderNode(const SectionSolver& solver, double omega, const Water& water,
                                         const DriftCorrectionTerms& terms) {
  const SectionSolver::Factorisation f = solver.factorise(deepWaterWavenumber(omega, water.gravity));
  const SectionHydrodynamics zeroth = solver.solve(f, omega, water);
  SectionFrequencyData out = radiationNodeData(zeroth);
  out.first_order_potentials = PanelPotentials::Zero(zeroth.potentials.rows(), 3);
  out.diffraction_functionals = diffractionFunctionals(solver, f);
  if (terms.free_surface_cross_flow) {
    // the lattice node needs the coefficients and potentials, not the reciprocal check
    const CrossFlowSolution cross = solveCrossFlow(solver, f, zeroth, water, terms.quadrature, false);
    out.first_order_coefficients += cross.coefficients;
    out.cross_flow_coefficients = cross.coefficients;
    out.first_order_potentials = cross.potentials;
  }
  if (terms.roll_body_condition)  // phi4 -> phi4 + (i tau/K) phi3
    out.first_order_coefficients.col(kSectionRoll) += cd(0.0, 1.0 / zeroth.wavenumber) * out.coefficients.col(kSectionHeave);
  if (terms.convective_pressure)
    out.first_order_coefficients += terms.lateral_tuck_form ? lateralTuckCoefficients(solver, zeroth, water, terms.lateral_tuck_line_terms)
                                                            : convectivePressureCoefficients(solver, zeroth, water);
  return out;
}

FirstOrderDiffraction firstOrderDiffraction(const SectionSolver& solver, const SectionFrequencyData& data, double k,
                                            double wave_heading, double omega, double encounter_frequency,
                                            const Water& water) {
  const SectionPanels& p = solver.panels();
  const auto& normals = solver.generalisedNormals();
  const int n = p.panelCount();
  const double omega_e = encounter_frequency;
  const PanelPotentials phi0 = atSignedFrequency(data.potentials, omega_e);
  const PanelPotentials phi1 = firstOrderAtSignedFrequency(data.first_order_potentials, omega_e);

  // incident wave per metre of amplitude, phi_I = (i g/omega) exp(kz - i k s sin mu): normal
  // derivative averaged over each panel
  const Eigen::VectorXcd panel_integrals = incidentWavePanelIntegrals(p, incidentWaveAtVertices(p, k, wave_heading));
  Eigen::VectorXcd incident_normal(n);
  for (int j = 0; j < n; ++j)
    incident_normal(j) = cd(0.0, water.gravity / omega) * k * cd(p.normals[j].y(), -p.normals[j].x() * std::sin(wave_heading)) *
                         panel_integrals(j) / p.lengths[j];
  // the functionals F phi_D0 = (F M)(-dphi_I/dn); F M at -|omega| is the conjugate of F M at |omega|
  const Eigen::MatrixXcd& functionals = data.diffraction_functionals;
  const Eigen::VectorXcd values = omega_e < 0.0 ? Eigen::VectorXcd((functionals * (-incident_normal.conjugate())).conjugate())
                                                : Eigen::VectorXcd(functionals * (-incident_normal));
  std::vector<int> previous, next;
  panelNeighbours(p, previous, next);
  const std::vector<WaterlineEnd> ends = waterlineEnds(p, previous, next);
  if (values.size() != 3 + static_cast<Eigen::Index>(ends.size()))
    throw std::invalid_argument("first-order diffraction: the section data do not belong to this solver");
  FirstOrderDiffraction out;
  Vector3cd body = Vector3cd::Zero(), waterline = Vector3cd::Zero();
  for (int j = 0; j < n; ++j)
    for (int l = 0; l < 3; ++l) body(l) += phi1(j, l) * incident_normal(j) * p.lengths[j];
  // the free-surface term of the reciprocity ends at the waterline points: +(phi_D psi) at the
  // starboard end of each piece, -(phi_D psi) at the port end
  for (size_t e = 0; e < ends.size(); ++e)
    for (int l = 0; l < 3; ++l) waterline(l) += ends[e].sign * values(3 + e) * atWaterline(p, ends[e], phi0.col(l));
  // stream pressure: d(phi_D)/dy = t_y d(phi_D)/ds + n_y d(phi_D)/dn with d(phi_D)/dn = -dphi_I/dn
  Vector3cd normal_part = Vector3cd::Zero();
  for (int j = 0; j < n; ++j)
    for (int l = 0; l < 3; ++l) normal_part(l) -= normals(j, l) * p.normals[j].x() * incident_normal(j) * p.lengths[j];
  out.stream_pressure = -water.density * water.gravity / omega_e * (values.head<3>() + normal_part);
  // lateral-Tuck form: int n_l dphi_D0/dy ds -> -delta_l4 int n_3 phi_D0 ds + [n_l t_y phi_D0], with
  // int n_3 phi_D0 ds = -int phi0_3 dphi_I/dn ds (Green's identity between phi_D0 and phi0_3 at the
  // same K) and phi_D0 at the waterline ends from the functionals
  cd heave_haskind = 0.0;
  for (int j = 0; j < n; ++j) heave_haskind -= phi0(j, kSectionHeave) * incident_normal(j) * p.lengths[j];
  Vector3cd line = Vector3cd::Zero();
  for (size_t e = 0; e < ends.size(); ++e)
    for (int l = 0; l < 3; ++l)
      line(l) -= ends[e].sign * normals(ends[e].panel, l) * p.tangents[ends[e].panel].x() * values(3 + e);
  out.stream_pressure_tuck_line = -water.density * water.gravity / omega_e * line;
  out.stream_pressure_tuck(kSectionRoll) += water.density * water.gravity / omega_e * heave_haskind;
  out.reciprocal = cd(0.0, omega_e * water.density) * (body - cd(0.0, 2.0) * waterline);
  return out;
}

}  // namespace drift_seakeeping::core
