// Operability polar (see operability.hpp).
#include "drift_seakeeping/operability.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "drift_seakeeping/method_limits.hpp"
#include "drift_seakeeping/model_options.hpp"
#include "drift_seakeeping/motion_spread.hpp"

#include "drift_seakeeping/request_limits.hpp"

namespace drift_seakeeping::core {
namespace {

void markUncertainCells(SeakeepingModel& model, const std::vector<ResponsePoint>& points,
                        const std::vector<Criterion>& criteria, const OperabilityRequest& request,
                        OperabilityPolar& polar, const CancellationToken* cancel);

}  // namespace

SeakeepingSetup parseSeakeepingSetup(const ConfigNode& root, const HullDescription& description) {
  SeakeepingSetup setup;
  const ConfigNode* points = root.isMap() ? root.find("points") : nullptr;
  if (points && !points->isNull()) setup.points = parseResponsePoints(*points, "points");
  const ConfigNode* operability = root.isMap() ? root.find("operability") : nullptr;
  if (operability && !operability->isNull()) {
    requireMap(*operability, "operability");
    operability->requireOnlyKeys({"service_speed"}, "operability");
    setup.service_speed = numberAt(*operability, "service_speed", "operability");
    requirePositive(setup.service_speed, "operability.service_speed", " m/s");
  }
  setup.criteria = parseCriteria(root.isMap() ? root.find("criteria") : nullptr, "criteria", setup.points, description);
  return setup;
}

OperabilityGrid defaultOperabilityGrid(double service_speed, int speed_count) {
  if (!(service_speed > 0.0) || !std::isfinite(service_speed))
    throw std::invalid_argument("grid.speeds: no service speed to span (operability.service_speed must be > 0 m/s)");
  if (speed_count < 1) throw std::invalid_argument("grid.speeds: speed_count must be at least 1");
  OperabilityGrid grid;
  for (int h = 0; h < 36; ++h) grid.headings.push_back(h * 10.0 * kPi / 180.0);
  for (int s = 0; s < speed_count; ++s)
    grid.speeds.push_back(speed_count == 1 ? service_speed : service_speed * s / (speed_count - 1));
  return grid;
}

void validateOperabilityRequest(const OperabilityRequest& r) {
  if (r.grid.headings.empty()) throw std::invalid_argument("grid.headings: empty");
  if (r.grid.speeds.empty()) throw std::invalid_argument("grid.speeds: empty");
  for (double h : r.grid.headings)
    if (!std::isfinite(h)) throw std::invalid_argument("grid.headings: must be finite, got " + numberText(h));
  for (double u : r.grid.speeds)
    if (!std::isfinite(u) || u < 0.0) throw std::invalid_argument("grid.speeds: must be finite and >= 0 m/s, got " + numberText(u));
  checkDriftAngleRange(r.drift_angle);
  if (!r.drift_per_heading.empty()) {
    if (r.drift_per_heading.size() != r.grid.headings.size())
      throw std::invalid_argument("drift_per_heading: " + std::to_string(r.drift_per_heading.size()) +
                                  " values for " + std::to_string(r.grid.headings.size()) + " headings");
    for (double beta : r.drift_per_heading) checkDriftAngleRange(beta);
  }
}

void checkOperabilityRequest(const SeakeepingModel& model, const OperabilityRequest& r) {
  validateOperabilityRequest(r);
  const RequestLimits& limits = model.options().limits;
  const size_t cells = r.grid.headings.size() * r.grid.speeds.size();
  if (cells > limits.max_operability_cells)
    throw std::invalid_argument("grid: " + std::to_string(r.grid.headings.size()) + " headings x " +
                                std::to_string(r.grid.speeds.size()) + " speeds = " + std::to_string(cells) +
                                " cells, at most " + std::to_string(limits.max_operability_cells) + " are allowed");
  const HullDescription& d = model.description();
  for (size_t i = 0; i < r.grid.speeds.size(); ++i)
    checkSpeed(r.grid.speeds[i], d.hull.length_between_perpendiculars, d.water.gravity, limits,
               "grid.speeds[" + std::to_string(i) + "]");
  for (size_t i = 0; i < r.grid.headings.size(); ++i)
    checkAngle(r.grid.headings[i], "grid.headings[" + std::to_string(i) + "]");
  if (r.drift_per_heading.empty()) checkDriftAngle(r.method, r.drift_angle, limits);
  for (size_t i = 0; i < r.drift_per_heading.size(); ++i)
    checkDriftAngle(r.method, r.drift_per_heading[i], limits, "drift_per_heading[" + std::to_string(i) + "]");
}

OperabilityPolar operabilityPolar(SeakeepingModel& model, const std::vector<ResponsePoint>& points,
                                  const std::vector<Criterion>& criteria, const OperabilityRequest& request,
                                  const CancellationToken* cancel) {
  checkOperabilityRequest(model, request);
  if (criteria.empty()) throw std::invalid_argument("criteria: empty");
  OperabilityPolar polar;
  polar.headings = request.grid.headings;
  polar.speeds = request.grid.speeds;
  for (const Criterion& c : criteria) {
    polar.criterion_names.push_back(c.name);
    polar.criterion_points.push_back(c.point);
    polar.limits.push_back(c.limit);
  }
  const size_t cells = polar.headings.size() * polar.speeds.size();
  // each cell meets its (U, mu, omega) once per polar, more of them than a lattice node memoises:
  // recall the predictions' node results, do not replace them
  PointSeaOptions sea_options = request.sea_options;
  sea_options.lattice_memo = NodeMemo::kRecallOnly;
  sea_options.before_model_call = request.before_model_call;
  polar.ratios.resize(cells * criteria.size());
  polar.values.resize(cells * criteria.size());
  polar.worst_ratio.resize(cells);
  polar.worst_criterion.resize(cells);
  polar.operable.resize(cells);
  for (size_t h = 0; h < polar.headings.size(); ++h) {
    SeaSpectrum sea = request.sea;
    sea.mean_direction = polar.headings[h];
    for (size_t s = 0; s < polar.speeds.size(); ++s) {
      ShipCondition condition;
      condition.speed = polar.speeds[s];
      condition.drift_angle = request.drift_per_heading.empty() ? request.drift_angle : request.drift_per_heading[h];
      condition.wave_heading = sea.mean_direction;
      const PointSeaResponse response =
          pointSeaResponse(model, request.method, condition, sea, points, sea_options, cancel,
                           request.formulation ? &*request.formulation : nullptr);
      const std::vector<CriterionResult> results = evaluateCriteria(criteria, response);
      const size_t cell = polar.cell(h, s);
      for (size_t c = 0; c < results.size(); ++c) {
        polar.ratios[cell * criteria.size() + c] = results[c].ratio;
        polar.values[cell * criteria.size() + c] = results[c].value;
      }
      const auto first = polar.ratios.begin() + static_cast<long>(cell * criteria.size());
      const auto worst = std::max_element(first, first + static_cast<long>(criteria.size()));
      polar.worst_ratio[cell] = *worst;
      polar.worst_criterion[cell] = static_cast<int>(worst - first);
      polar.operable[cell] = *worst <= 1.0;
    }
  }
  if (request.mark_uncertain) markUncertainCells(model, points, criteria, request, polar, cancel);
  return polar;
}

namespace {

// The polar of each variant of the uncertainty band (spreadVariants) other than the request's own
// formulation; a cell is uncertain when some variant's verdict differs from the request's. A
// variant whose request limits refuse the grid (e.g. its drift-angle limit) is left out.
void markUncertainCells(SeakeepingModel& model, const std::vector<ResponsePoint>& points,
                        const std::vector<Criterion>& criteria, const OperabilityRequest& request,
                        OperabilityPolar& polar, const CancellationToken* cancel) {
  polar.uncertain.assign(polar.operable.size(), false);
  const SeakeepingOptions own =
      request.formulation ? withFormulation(model.options(), *request.formulation) : model.options();
  for (const SpreadVariant& v : spreadVariants()) {
    if (v.method == request.method &&
        modelOptionsHash(withFormulation(model.options(), v.formulation)) == modelOptionsHash(own))
      continue;  // the request itself
    OperabilityRequest variant = request;
    variant.method = v.method;
    variant.formulation = v.formulation;
    variant.mark_uncertain = false;
    OperabilityPolar other;
    try {
      other = operabilityPolar(model, points, criteria, variant, cancel);
    } catch (const std::invalid_argument&) {
      continue;
    }
    for (size_t cell = 0; cell < polar.operable.size(); ++cell)
      if (other.operable[cell] != polar.operable[cell]) polar.uncertain[cell] = true;
  }
}

double wrapPositive(double angle) {
  const double a = std::fmod(angle, 2.0 * kPi);
  return a < 0.0 ? a + 2.0 * kPi : a;
}

}  // namespace

std::vector<HeadingSector> operableSectors(const OperabilityPolar& polar, size_t speed) {
  const size_t n = polar.headings.size();
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return wrapPositive(polar.headings[a]) < wrapPositive(polar.headings[b]); });
  auto heading = [&](size_t k) { return wrapPositive(polar.headings[order[k]]); };
  auto ok = [&](size_t k) { return static_cast<bool>(polar.operable[polar.cell(order[k], speed)]); };
  std::vector<HeadingSector> sectors;
  for (size_t k = 0; k < n; ++k) {
    if (!ok(k) || (k > 0 && ok(k - 1))) continue;
    size_t end = k;
    while (end + 1 < n && ok(end + 1)) ++end;
    sectors.push_back({heading(k), heading(end)});
  }
  // Join the last and first sectors through 0 when the grid closes the circle with its own step.
  if (sectors.size() > 1 && n > 1 && ok(0) && ok(n - 1)) {
    const double step = heading(1) - heading(0);
    const double gap = 2.0 * kPi - heading(n - 1) + heading(0);
    if (std::abs(gap - step) < 1e-6) {
      sectors.front().first = sectors.back().first;
      sectors.pop_back();
    }
  }
  return sectors;
}

size_t nearestHeadingIndex(const std::vector<double>& headings, double heading) {
  size_t best = 0;
  for (size_t i = 1; i < headings.size(); ++i)
    if (std::abs(wrapAngle(headings[i] - heading)) < std::abs(wrapAngle(headings[best] - heading))) best = i;
  return best;
}

size_t nearestSpeedIndex(const std::vector<double>& speeds, double speed) {
  size_t best = 0;
  for (size_t i = 1; i < speeds.size(); ++i)
    if (std::abs(speeds[i] - speed) < std::abs(speeds[best] - speed)) best = i;
  return best;
}

}  // namespace drift_seakeeping::core
