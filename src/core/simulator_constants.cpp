// Constant coefficients for robot simulators (see simulator_constants.hpp).
#include "drift_seakeeping/simulator_constants.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <stdexcept>

#include "drift_seakeeping/drift_method.hpp"

namespace drift_seakeeping::core {
namespace {

constexpr const char* kModeNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

ShipCondition beamOfTrack(StripMethod method, double speed, double drift_angle) {
  const double track = driftMethod(method).encounterDriftAngle(drift_angle);  // omega_e = omega across it
  return ShipCondition{speed, drift_angle, track + 0.5 * kPi};
}

HydrodynamicsAtFrequency coefficientsAt(SeakeepingModel& model, StripMethod method, const ShipCondition& beam,
                                        double omega) {
  return model.coefficients(method, beam, {omega}).frequencies.front();
}

// omega^2 = C_jj / (M_jj + A_jj(omega)): damped fixed-point iteration from the dry estimate.
double naturalFrequency(SeakeepingModel& model, StripMethod method, const ShipCondition& beam, int j) {
  const double c = model.hydrostatics().restoring(j, j), m = model.hydrostatics().mass_matrix(j, j);
  double omega = std::sqrt(c / m);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const double a = coefficientsAt(model, method, beam, omega).added_mass(j, j);
    const double next = std::sqrt(c / (m + std::max(0.0, a)));
    if (std::abs(next - omega) < 1e-10 * omega) return next;
    omega = 0.5 * (omega + next);
  }
  throw std::runtime_error(std::string("simulator constants: no natural frequency found for ") + kModeNames[j]);
}

void line(std::ostream& out, const char* format, const char* name, double value) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), format, name, value, name);
  out << buffer;
}

void writeTags(std::ostream& out, const SimulatorConstants& c, double sign) {
  const char* mass_tags[6] = {"xDotU", "yDotV", "zDotW", "kDotP", "mDotQ", "nDotR"};
  const char* damping_tags[6] = {"xU", "yV", "zW", "kP", "mQ", "nR"};
  for (int j = 0; j < 6; ++j) line(out, "  <%s>%.9g</%s>\n", mass_tags[j], sign * c.added_mass(j, j));
  for (int j = 0; j < 6; ++j) line(out, "  <%s>%.9g</%s>\n", damping_tags[j], sign * c.damping(j, j));
}

std::string matrixText(const Matrix6d& m) {
  std::string text;
  char buffer[40];
  for (int i = 0; i < 6; ++i) {
    text += "\n        ";
    for (int j = 0; j < 6; ++j) {
      std::snprintf(buffer, sizeof(buffer), " %.9g", m(i, j) + 0.0);  // + 0: no "-0"
      text += buffer;
    }
  }
  return text;
}

}  // namespace

Matrix6d toNedBodyAxes(const Matrix6d& rep103) {
  Eigen::Matrix<double, 6, 1> t;
  t << 1, -1, -1, 1, -1, -1;
  return t.asDiagonal() * rep103 * t.asDiagonal();
}

SimulatorConstants computeSimulatorConstants(SeakeepingModel& model, StripMethod method, double speed,
                                             double drift_angle) {
  const ShipCondition beam = beamOfTrack(method, speed, drift_angle);
  checkShipCondition(beam);
  SimulatorConstants c;
  c.hull_name = model.description().hull.name;
  c.method = method;
  c.speed = speed;
  c.drift_angle = drift_angle;
  const Hydrostatics& h = model.hydrostatics();
  c.mass = h.mass_matrix;
  c.restoring = h.restoring;
  c.volume = h.volume;
  c.waterplane_area = h.waterplane_area;
  c.gm_transverse = h.gm_transverse;
  c.gm_longitudinal = h.gm_longitudinal;
  c.density = model.description().water.density;
  const double omega_low = model.encounterLimit(speed);  // 0.1 sqrt(g/L) at rest, 2U/L when faster
  for (int j = kSway; j <= kYaw; ++j) {
    const bool resonant = h.restoring(j, j) > 0.0 && (j == kHeave || j == kRoll || j == kPitch);
    const double omega = resonant ? naturalFrequency(model, method, beam, j) : omega_low;
    const HydrodynamicsAtFrequency f = coefficientsAt(model, method, beam, omega);
    if (std::abs(f.encounter_frequency - omega) > 1e-9 * omega)
      throw std::logic_error("simulator constants: omega_e differs from omega at the beam heading");
    c.frequency[j] = omega;
    c.at_resonance[j] = resonant;
    c.added_mass(j, j) = f.added_mass(j, j);
    c.damping(j, j) = f.damping(j, j);
  }
  // viscous roll damping the model uses at the roll natural frequency (beam seas, omega_e = omega)
  c.roll_viscous_damping = model.motions(method, beam, {c.frequency[kRoll]}).frequencies.front().roll_viscous_damping;
  c.damping(kRoll, kRoll) += c.roll_viscous_damping;
  return c;
}

void writeVrxPlugin(std::ostream& out, const SimulatorConstants& c) {
  out << "<!-- " << c.hull_name << ": drift_seakeeping constants (docs/reference/INTEROP.md); constant coefficients are an\n"
         "     approximation of frequency-dependent ones. usv_gazebo_dynamics_plugin: force = -Ma nudot - D nu,\n"
         "     positive magnitudes, link frame x fwd, y left, z up at G. Surge not from strip theory. -->\n"
         "<plugin name=\"usv_dynamics_wamv_dynamics_plugin\" filename=\"libusv_gazebo_dynamics_plugin.so\">\n"
         "  <bodyName>base_link</bodyName>\n  <waterLevel>0</waterLevel>\n";
  line(out, "  <%s>%.9g</%s>\n", "waterDensity", c.density);
  writeTags(out, c, 1.0);
  out << "</plugin>\n";
}

void writeVrxGzPlugin(std::ostream& out, const SimulatorConstants& c) {
  out << "<!-- " << c.hull_name << ": drift_seakeeping constants (docs/reference/INTEROP.md); constant coefficients are an\n"
         "     approximation of frequency-dependent ones. VRX on gz, vrx::SimpleHydrodynamics: force = -Ma nudot\n"
         "     + C_A(nu) nu - D nu, positive magnitudes, link frame x fwd, y left, z up at G; every tag is written\n"
         "     (a missing one takes the plugin's non-zero default). Surge not from strip theory. -->\n"
         "<plugin filename=\"libSimpleHydrodynamics.so\" name=\"vrx::SimpleHydrodynamics\">\n"
         "  <link_name>base_link</link_name>\n";
  writeTags(out, c, 1.0);
  for (const char* quadratic : {"xUU", "yVV", "zWW", "kPP", "mQQ", "nRR"}) line(out, "  <%s>%.9g</%s>\n", quadratic, 0.0);
  out << "</plugin>\n";
}

void writeGzHydrodynamics(std::ostream& out, const SimulatorConstants& c) {
  out << "<!-- " << c.hull_name << ": gz-sim Hydrodynamics, SNAME derivatives (X_udot = -A11, X_u = -B11) -->\n"
         "<plugin filename=\"gz-sim-hydrodynamics-system\" name=\"gz::sim::systems::Hydrodynamics\">\n"
         "  <link_name>base_link</link_name>\n";
  line(out, "  <%s>%.9g</%s>\n", "water_density", c.density);
  writeTags(out, c, -1.0);
  out << "</plugin>\n";
}

void writeUuvHydroModel(std::ostream& out, const SimulatorConstants& c) {
  const Matrix6d added = toNedBodyAxes(c.added_mass), linear = -toNedBodyAxes(c.damping);
  out << "<!-- " << c.hull_name << ": uuv_simulator HMFossen in its NED body axes (x fwd, y stbd, z down);\n"
         "     added_mass M_A (force -M_A nudot), linear_damping D_L = -B (force +D_L nu) -->\n"
         "<link name=\"${namespace}/base_link\">\n";
  line(out, "  <%s>%.9g</%s>\n", "volume", c.volume);
  line(out, "  <%s>%.9g</%s>\n", "metacentric_width", c.gm_transverse);
  line(out, "  <%s>%.9g</%s>\n", "metacentric_length", c.gm_longitudinal);
  line(out, "  <%s>%.9g</%s>\n", "water_level_plane_area", c.waterplane_area);
  line(out, "  <%s>%.9g</%s>\n", "submerged_height", c.volume / c.waterplane_area);
  out << "  <!-- buoyancy at G: GM_T and GM_L carry the whole restoring moment (an offset centre of\n"
         "       buoyancy would count KB - KG twice) -->\n"
         "  <center_of_buoyancy>0 0 0</center_of_buoyancy>\n"
         "  <hydrodynamic_model>\n    <type>fossen</type>\n"
      << "    <added_mass>" << matrixText(added) << "\n    </added_mass>\n"
      << "    <linear_damping>" << matrixText(linear) << "\n    </linear_damping>\n"
      << "    <quadratic_damping>0 0 0 0 0 0</quadratic_damping>\n  </hydrodynamic_model>\n</link>\n";
}

void writeConstantsTable(std::ostream& out, const SimulatorConstants& c) {
  out << "# " << c.hull_name << ", method " << methodName(c.method) << ", U = " << c.speed << " m/s, drift "
      << c.drift_angle * 180.0 / kPi << " deg; REP 103 body axes about G\n"
      << "# mode,omega_rad_per_s,taken_at,added_mass,damping (kg, kg m^2; kg/s, N m s/rad)\n";
  char buffer[200];
  for (int j = 0; j < 6; ++j) {
    const char* where = j == kSurge ? "not computed (strip theory has no surge)"
                        : c.at_resonance[j] ? "natural frequency"
                                            : "low-frequency end (lowest reliable omega_e)";
    std::snprintf(buffer, sizeof(buffer), "%s,%.9g,%s,%.9g,%.9g\n", kModeNames[j], c.frequency[j], where,
                  c.added_mass(j, j), c.damping(j, j));
    out << buffer;
  }
  std::snprintf(buffer, sizeof(buffer), "# roll damping includes the viscous B44 = %.9g N m s/rad\n",
                c.roll_viscous_damping);
  out << buffer;
}

}  // namespace drift_seakeeping::core
