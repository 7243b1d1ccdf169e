// WAMIT-format export of one condition (see wamit_export.hpp and docs/reference/INTEROP.md).
#include "drift_seakeeping/wamit_export.hpp"

#include <algorithm>
#include <array>
#include <complex>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numeric>
#include <ostream>
#include <set>
#include <stdexcept>
#include <utility>

#include "drift_seakeeping/drift_method.hpp"

namespace drift_seakeeping::core {
namespace {

// The first mode written: surge with the surge mode, else sway (5-DOF strip theory, IMODE(1) = 0).
int firstWrittenDof(const WamitExport& data) { return data.surge ? kSurge : kSway; }

int rotationalCount(int i, int j) { return (i >= kRoll ? 1 : 0) + (j >= kRoll ? 1 : 0); }

double degrees(double radians) { return radians * 180.0 / kPi; }

// One line of text with printf formatting.
template <class... Args>
void line(std::ostream& out, const char* format, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer), format, args...);
  out << buffer << '\n';
}

void writeComplexRow(std::ostream& out, double period, double heading_deg, int dof, std::complex<double> value) {
  line(out, "%16.9E %12.6f %4d %16.9E %12.6f %16.9E %16.9E", period, heading_deg, dof + 1, std::abs(value),
       degrees(std::arg(value)), value.real(), value.imag());
}

// Frequencies kept: those not flagged near zero encounter in any heading.
std::vector<size_t> keptIndices(const std::vector<WamitHeading>& headings) {
  std::vector<size_t> kept;
  const size_t n = headings.front().forces.size();
  for (size_t i = 0; i < n; ++i) {
    bool flagged = false;
    for (const WamitHeading& h : headings) flagged = flagged || h.forces[i].near_zero_encounter;
    if (!flagged) kept.push_back(i);
  }
  return kept;
}

template <class T>
std::vector<T> select(const std::vector<T>& values, const std::vector<size_t>& indices) {
  std::vector<T> out;
  for (size_t i : indices) out.push_back(values[i]);
  return out;
}

void validateRequest(const WamitRequest& r) {
  if (r.omegas.empty()) throw std::invalid_argument("omega: at least one wave frequency is needed");
  for (double omega : r.omegas)
    if (!std::isfinite(omega) || omega <= 0.0)
      throw std::invalid_argument("omega: frequencies must be finite and > 0 rad/s, got " + std::to_string(omega));
  if (!std::isfinite(r.ulen) || r.ulen <= 0.0)
    throw std::invalid_argument("ulen: must be a finite length > 0 m, got " + std::to_string(r.ulen));
  if (r.headings.empty()) throw std::invalid_argument("headings: at least one wave heading is needed");
  if (r.periods == WamitPeriods::kEncounter && r.headings.size() != 1)
    throw std::invalid_argument("headings: encounter periods need exactly one heading (each heading has its own "
                                "encounter-frequency grid)");
  std::set<double> distinct(r.headings.begin(), r.headings.end());
  if (distinct.size() != r.headings.size()) throw std::invalid_argument("headings: values must be distinct");
}

// Radiation coefficients at omega_e = each of `encounter`: at the heading perpendicular to the
// method's encounter drift angle (DriftMethod::encounterDriftAngle: the track, or the ship's x
// axis for a method that ignores the drift) omega_e = omega - k U cos(mu - beta) = omega exactly.
std::vector<HydrodynamicsAtFrequency> radiationAt(SeakeepingModel& model, const WamitRequest& r,
                                                  const std::vector<double>& encounter) {
  const double track = driftMethod(r.method).encounterDriftAngle(r.drift_angle);
  const ShipCondition beam{r.speed, r.drift_angle, track + 0.5 * kPi};
  std::vector<HydrodynamicsAtFrequency> rows = model.coefficients(r.method, beam, encounter).frequencies;
  for (HydrodynamicsAtFrequency& f : rows) {
    if (std::abs(f.encounter_frequency - f.omega) > 1e-9 * f.omega)
      throw std::logic_error("WAMIT export: omega_e differs from omega at the beam heading");
    f.exciting_force.setZero();  // a beam-sea force is not part of the .1 file
  }
  return rows;
}

}  // namespace

int wamitRadiationExponent(int i, int j) { return 3 + rotationalCount(i, j); }
int wamitRestoringExponent(int i, int j) { return 2 + rotationalCount(i, j); }
int wamitForceExponent(int i) { return i >= kRoll ? 3 : 2; }
int wamitMotionExponent(int i) { return i >= kRoll ? 1 : 0; }

double wamitExcitationPeriod(const WamitExport& data, double omega, double encounter_frequency) {
  const double frequency = data.periods == WamitPeriods::kWave ? omega : std::abs(encounter_frequency);
  return 2.0 * kPi / frequency;
}

std::vector<double> defaultWamitFrequencies(const SeakeepingModel& model) {
  const double highest = model.maxEncounterFrequency(), step = highest / 60.0;
  std::vector<double> omegas;
  for (int n = 2; n <= 60; ++n) omegas.push_back(std::min(n * step, highest));
  return omegas;
}

WamitExport computeWamitExport(SeakeepingModel& model, const WamitRequest& request) {
  validateRequest(request);
  WamitRequest r = request;
  std::sort(r.omegas.begin(), r.omegas.end());
  std::sort(r.headings.begin(), r.headings.end());  // the .pot wants increasing headings
  WamitExport out;
  out.hull_name = model.description().hull.name;
  out.method = r.method;
  out.speed = r.speed;
  out.drift_angle = r.drift_angle;
  out.ulen = r.ulen;
  out.water = model.description().water;
  out.periods = r.periods;
  out.reference_point = {model.description().mass.lcg, 0.0, model.centreOfGravityHeight()};
  out.restoring = model.hydrostatics().restoring;
  out.mass = model.hydrostatics().mass_matrix;
  out.mesh = model.hull().mesh();
  out.surge = model.options().surge == SurgeMode::kSlenderBody;
  // frequencies whose encounter frequency (at any heading, and for the .1 rows of kWave the
  // frequency itself) the sections resolve; the others are listed in .info
  std::vector<double> resolved;
  for (double omega : r.omegas) {
    bool ok = r.periods == WamitPeriods::kEncounter || omega <= model.maxEncounterFrequency();
    for (double heading : r.headings) {
      const ShipCondition condition{r.speed, r.drift_angle, heading};
      checkShipCondition(condition);
      ok = ok && !model.resolvedFrequencies(r.method, condition, {omega}).empty();
    }
    (ok ? resolved : out.unresolved_omegas).push_back(omega);
  }
  if (resolved.empty())
    throw std::invalid_argument("omega: no frequency meets the ship at an encounter frequency the sections resolve "
                                "(at most " + std::to_string(model.maxEncounterFrequency()) + " rad/s)");
  r.omegas = resolved;
  for (double heading : r.headings) {
    const ShipCondition condition{r.speed, r.drift_angle, heading};
    checkShipCondition(condition);
    WamitHeading h;
    h.heading = heading;
    h.forces = model.coefficients(r.method, condition, r.omegas).frequencies;
    h.motions = model.motions(r.method, condition, r.omegas).frequencies;
    out.headings.push_back(std::move(h));
  }
  const std::vector<size_t> kept = keptIndices(out.headings);
  for (size_t i = 0; i < r.omegas.size(); ++i)
    if (std::find(kept.begin(), kept.end(), i) == kept.end()) out.skipped_omegas.push_back(r.omegas[i]);
  if (kept.empty()) throw std::invalid_argument("omega: every frequency is too close to zero encounter frequency");
  for (WamitHeading& h : out.headings) {
    h.forces = select(h.forces, kept);
    h.motions = select(h.motions, kept);
  }
  // .1 grid: the wave frequencies themselves, or the encounter frequencies of the one heading
  std::vector<double> encounter;
  for (const HydrodynamicsAtFrequency& f : out.headings.front().forces)
    encounter.push_back(r.periods == WamitPeriods::kWave ? f.omega : std::abs(f.encounter_frequency));
  std::vector<size_t> order(encounter.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return encounter[a] < encounter[b]; });
  for (WamitHeading& h : out.headings) {  // periods decreasing in every file
    h.forces = select(h.forces, order);
    h.motions = select(h.motions, order);
  }
  out.radiation = radiationAt(model, r, select(encounter, order));
  out.infinite_frequency_added_mass = infiniteFrequencyAddedMass(model, r.method, r.drift_angle);
  out.zero_frequency_added_mass = out.radiation.front().added_mass;
  out.zero_frequency_stand_in = out.radiation.front().omega;
  if (out.radiation.size() >= 3) {
    std::vector<double> omegas;
    std::vector<Matrix6d> added_mass, damping;
    for (const HydrodynamicsAtFrequency& f : out.radiation) {
      omegas.push_back(f.omega);
      added_mass.push_back(f.added_mass);
      damping.push_back(f.damping);
    }
    out.kramers_kronig = kramersKronigResidual(omegas, added_mass, damping, out.infinite_frequency_added_mass);
  }
  return out;
}

void writeWamitRadiation(std::ostream& out, const WamitExport& data) {
  const double rho = data.water.density;
  // the limits first, as WAMIT writes them: PER = -1 (zero frequency), PER = 0 (infinite), added
  // mass only
  for (const auto& [period, added_mass] :
       {std::pair{-1.0, &data.zero_frequency_added_mass}, std::pair{0.0, &data.infinite_frequency_added_mass}})
    for (int i = firstWrittenDof(data); i < 6; ++i)
      for (int j = firstWrittenDof(data); j < 6; ++j)
        line(out, "%16.9E %4d %4d %16.9E", period, i + 1, j + 1,
             (*added_mass)(i, j) / (rho * std::pow(data.ulen, wamitRadiationExponent(i, j))));
  for (const HydrodynamicsAtFrequency& f : data.radiation) {
    const double omega = f.omega;  // == omega_e
    for (int i = firstWrittenDof(data); i < 6; ++i)
      for (int j = firstWrittenDof(data); j < 6; ++j) {
        const double scale = rho * std::pow(data.ulen, wamitRadiationExponent(i, j));
        line(out, "%16.9E %4d %4d %16.9E %16.9E", 2.0 * kPi / omega, i + 1, j + 1, f.added_mass(i, j) / scale,
             f.damping(i, j) / (scale * omega));
      }
  }
}

void writeWamitExcitation(std::ostream& out, const WamitExport& data) {
  const double rho_g = data.water.density * data.water.gravity;
  const size_t n = data.headings.front().forces.size();
  for (size_t k = 0; k < n; ++k)
    for (const WamitHeading& h : data.headings) {
      const HydrodynamicsAtFrequency& f = h.forces[k];
      const double period = wamitExcitationPeriod(data, f.omega, f.encounter_frequency);
      for (int i = firstWrittenDof(data); i < 6; ++i)
        writeComplexRow(out, period, degrees(h.heading), i,
                        f.exciting_force(i) / (rho_g * std::pow(data.ulen, wamitForceExponent(i))));
    }
}

void writeWamitMotions(std::ostream& out, const WamitExport& data) {
  const size_t n = data.headings.front().motions.size();
  for (size_t k = 0; k < n; ++k)
    for (const WamitHeading& h : data.headings) {
      const FrequencyMotions& m = h.motions[k];
      const double period = wamitExcitationPeriod(data, m.omega, m.encounter_frequency);
      for (int i = firstWrittenDof(data); i < 6; ++i)  // amplitude holds sway..yaw, surge apart
        writeComplexRow(out, period, degrees(h.heading), i,
                        (i == kSurge ? m.surge : m.amplitude(i - 1)) * std::pow(data.ulen, wamitMotionExponent(i)));
    }
}

void writeWamitRestoring(std::ostream& out, const WamitExport& data) {
  const double rho_g = data.water.density * data.water.gravity;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      line(out, "%5d %5d %16.9E", i + 1, j + 1,
           data.restoring(i, j) / (rho_g * std::pow(data.ulen, wamitRestoringExponent(i, j))));
}

void writeWamitGeometry(std::ostream& out, const WamitExport& data) {
  const HullMesh& mesh = data.mesh;
  std::vector<size_t> wetted;
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    if (mesh.kinds[t] != HullFaceKind::kLid) wetted.push_back(t);
  line(out, "%s wetted hull from drift_seakeeping; body axes x fwd, y port, z up, origin G [m]", data.hull_name.c_str());
  line(out, "%.9g %.9g   ULEN GRAV", data.ulen, data.water.gravity);
  line(out, "0 0   ISX ISY");
  line(out, "%zu", wetted.size());
  for (size_t t : wetted) {
    const std::array<int, 3>& tri = mesh.triangles[t];
    for (int corner : {0, 1, 2, 2}) {  // a triangle is a panel with two coincident vertices
      const Eigen::Vector3d p = mesh.vertices[tri[corner]] - data.reference_point;
      line(out, "%16.9E %16.9E %16.9E", p.x(), p.y(), p.z());
    }
  }
}

void writeWamitPotentialControl(std::ostream& out, const WamitExport& data, const std::string& gdf_name) {
  std::vector<double> periods;
  for (const HydrodynamicsAtFrequency& f : data.headings.front().forces)
    periods.push_back(wamitExcitationPeriod(data, f.omega, f.encounter_frequency));
  std::sort(periods.begin(), periods.end());
  line(out, "%s from drift_seakeeping (zero-speed WAMIT run on the same hull)", data.hull_name.c_str());
  line(out, " -1.0   HBOT (infinite depth)");
  line(out, " 1 1   IRAD IDIFF");
  line(out, " %zu   NPER", periods.size());
  std::string list;
  for (double p : periods) {
    char text[32];
    std::snprintf(text, sizeof(text), " %.9g", p);
    list += text;
  }
  line(out, "%s", list.c_str());
  line(out, " %zu   NBETA", data.headings.size());
  list.clear();
  for (const WamitHeading& h : data.headings) {
    char text[32];
    std::snprintf(text, sizeof(text), " %.9g", degrees(h.heading));
    list += text;
  }
  line(out, "%s", list.c_str());
  line(out, " 1   NBODY");
  line(out, "%s", gdf_name.c_str());
  line(out, " 0.0 0.0 %.9g 0.0   XBODY(1-4)", data.reference_point.z());
  line(out, " %d 1 1 1 1 1   IMODE(1-6)", data.surge ? 1 : 0);
}

void writeWamitInfo(std::ostream& out, const WamitExport& data) {
  const bool wave = data.periods == WamitPeriods::kWave;
  out << "# drift_seakeeping WAMIT-format export (docs/reference/INTEROP.md)\n";
  line(out, "hull: %s", data.hull_name.c_str());
  line(out, "method: %s", methodName(data.method).c_str());
  line(out, "speed_m_per_s: %.9g", data.speed);
  line(out, "drift_angle_deg: %.9g   # atan2(v, u), > 0 moving towards port", degrees(data.drift_angle));
  line(out, "ulen_m: %.9g", data.ulen);
  line(out, "rho_kg_per_m3: %.9g", data.water.density);
  line(out, "gravity_m_per_s2: %.9g", data.water.gravity);
  line(out, "reference_point: G, at x = %.9g m from the AP, y = 0, z = %.9g m above the still waterline",
       data.reference_point.x(), data.reference_point.z());
  out << "body_axes: x forward, y to port, z up (WAMIT body axes), origin at G; XBODY = (0, 0, KG - T, 0)\n"
         "time_factor: exp(+i omega_e t), phases in degrees leading the incident-wave crest above G\n"
         "wave_heading: BETA from +x to the direction the waves travel, counter-clockwise [deg]\n";
  line(out, "modes_written: %s", data.surge ? "1 surge, 2 sway, 3 heave, 4 roll, 5 pitch, 6 yaw (formulation.surge: slender_body)"
                                             : "2 sway, 3 heave, 4 roll, 5 pitch, 6 yaw (no surge: IMODE(1) = 0)");
  out << "period_column_1: encounter period 2 pi / omega_e [s]; Bbar uses omega_e\n";
  line(out, "period_column_3: %s", wave ? "wave period 2 pi / omega [s]" : "encounter period 2 pi / |omega_e| [s]");
  line(out, "period_column_4: %s", wave ? "wave period 2 pi / omega [s]" : "encounter period 2 pi / |omega_e| [s]");
  line(out, "limit_rows_1: PER = 0 the infinite-frequency added mass (phi = 0 on the free surface, integrated "
            "along the strips); PER = -1 the added mass at omega_e = %.9g rad/s, the lowest of the grid (strip theory's "
            "heave and pitch added mass grow like ln(1/omega) as omega -> 0)",
       data.zero_frequency_stand_in);
  if (data.kramers_kronig.mode >= 0)
    line(out, "kramers_kronig_residual: %.4f   # max |A(omega) - A(inf) - KK(B)| / range(A_jj), mode %d at %.9g rad/s",
         data.kramers_kronig.relative, data.kramers_kronig.mode + 1, data.kramers_kronig.omega);
  out << "damping_1: potential (wave) damping only; the .4 motions also include the viscous roll damping below\n"
         "forward_speed: WAMIT has no speed; the .1 rows are the speed- and drift-dependent coefficients at\n"
         "  omega_e, the .3/.4 rows the responses to a wave of the stated period and heading\n";
  line(out, "mass_kg: %.9g", data.mass(0, 0));
  line(out, "inertia_kg_m2: %.9g %.9g %.9g   # roll, pitch, yaw about G", data.mass(3, 3), data.mass(4, 4),
       data.mass(5, 5));
  out << "skipped_omegas_rad_per_s:";
  for (double w : data.skipped_omegas) out << ' ' << w;
  out << "\nunresolved_omegas_rad_per_s:";
  for (double w : data.unresolved_omegas) out << ' ' << w;
  out << "\n# period_s heading_deg omega omega_e roll_viscous_damping_N_m_s_per_rad\n";
  const size_t n = data.headings.front().motions.size();
  for (size_t k = 0; k < n; ++k)
    for (const WamitHeading& h : data.headings) {
      const FrequencyMotions& m = h.motions[k];
      line(out, "roll_damping: %.9E %.6f %.9g %.9g %.9E", wamitExcitationPeriod(data, m.omega, m.encounter_frequency),
           degrees(h.heading), m.omega, m.encounter_frequency, m.roll_viscous_damping);
    }
}

std::vector<std::string> writeWamitFileSet(const std::string& directory, const std::string& base,
                                           const WamitExport& data) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) throw std::runtime_error("--out: cannot create directory " + directory + ": " + error.message());
  std::vector<std::string> paths;
  auto write = [&](const std::string& ext, const std::function<void(std::ostream&)>& writer) {
    const std::string path = (fs::path(directory) / (base + "." + ext)).string();
    std::ofstream file(path);
    if (!file) throw std::runtime_error("cannot write " + path);
    writer(file);
    if (!file) throw std::runtime_error("error while writing " + path);
    paths.push_back(path);
  };
  write("1", [&](std::ostream& o) { writeWamitRadiation(o, data); });
  write("3", [&](std::ostream& o) { writeWamitExcitation(o, data); });
  write("4", [&](std::ostream& o) { writeWamitMotions(o, data); });
  write("hst", [&](std::ostream& o) { writeWamitRestoring(o, data); });
  write("gdf", [&](std::ostream& o) { writeWamitGeometry(o, data); });
  write("pot", [&](std::ostream& o) { writeWamitPotentialControl(o, data, base + ".gdf"); });
  write("info", [&](std::ostream& o) { writeWamitInfo(o, data); });
  return paths;
}

}  // namespace drift_seakeeping::core
