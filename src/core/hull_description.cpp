// Hull description parsing and validation (see hull_description.hpp, docs/reference/HULL_FORMAT.md).
#include "drift_seakeeping/hull_description.hpp"

#include <algorithm>
#include <cmath>

namespace drift_seakeeping::core {
namespace {

std::string stationText(double x) { return "station x = " + numberText(x) + " m"; }

// ---------------------------------------------------------------------------------------------
// hull geometry

// Stations x [m] from the AP and the highest point z [m] above the base of a hull (at least one
// section).
struct HullExtent {
  double x_min, x_max, top;
};

HullExtent extentOf(const HullGeometry& hull) {
  HullExtent e{hull.sections.front().x, hull.sections.back().x, -1e300};
  for (const auto& section : hull.sections) e.top = std::max(e.top, section.z.back());
  return e;
}

// Points at the same height form a horizontal run (a flat bottom, a shelf). A run goes on in the
// horizontal direction of the contour before it: one that turns back, on itself or on the face
// that led to it (y 0, 8, 3 at z 0, 1, 1), folds the half-breadth contour into a wall or a fin
// of zero thickness, whose faces the panels cannot tell apart.
void checkHorizontalRuns(const HullSection& section, const std::string& path) {
  double direction = 0.0;  // sign of the last non-zero step in y
  for (size_t k = 1; k < section.y.size(); ++k) {
    const double step = section.y[k] - section.y[k - 1];
    const bool horizontal = section.z[k] == section.z[k - 1];
    if (horizontal && step * direction < 0.0)
      throw ConfigError(indexPath(path + ".y", k) + ": the horizontal run at z = " + numberText(section.z[k]) +
                        " m turns back (y " + numberText(section.y[k - 1]) + " -> " + numberText(section.y[k]) +
                        " m after the contour ran the other way), folding the section onto itself (" +
                        stationText(section.x) + ")");
    if (step != 0.0) direction = step;
  }
}

void validateSectionPoints(const HullSection& section, const std::string& path) {
  if (!std::isfinite(section.x)) throw ConfigError(path + ".x: must be a finite number");
  if (section.y.size() != section.z.size())
    throw ConfigError(path + ": y has " + std::to_string(section.y.size()) + " values but z has " +
                      std::to_string(section.z.size()) + " (" + stationText(section.x) + ")");
  if (section.y.size() < 2)
    throw ConfigError(path + ": at least two points (y, z) are needed, got " + std::to_string(section.y.size()) + " (" +
                      stationText(section.x) + ")");
  for (size_t k = 0; k < section.y.size(); ++k) {
    const std::string at = " (" + stationText(section.x) + ")";
    if (!std::isfinite(section.y[k])) throw ConfigError(indexPath(path + ".y", k) + ": must be a finite number" + at);
    if (!std::isfinite(section.z[k])) throw ConfigError(indexPath(path + ".z", k) + ": must be a finite number" + at);
    if (section.y[k] < 0.0)
      throw ConfigError(indexPath(path + ".y", k) + ": half-breadth must be >= 0 m, got " + numberText(section.y[k]) +
                        at);
    if (k > 0 && section.z[k] < section.z[k - 1])
      throw ConfigError(path + ".z: values must not decrease (z[" + std::to_string(k) +
                        "] = " + numberText(section.z[k]) + " < z[" + std::to_string(k - 1) +
                        "] = " + numberText(section.z[k - 1]) + ") at " + stationText(section.x));
  }
  checkHorizontalRuns(section, path);
}

// An interior section must not close in on the centre plane above a wider part: that would split
// the wetted body into separate pieces.
void checkNoInteriorPinch(const HullSection& section, double draft, const std::string& path) {
  const std::vector<Eigen::Vector2d> half = wettedHalfSection(section, draft);
  bool off_centre = false;
  for (const auto& p : half) {
    if (p.x() > 0.0) off_centre = true;
    if (off_centre && p.x() == 0.0)
      throw ConfigError(path + ".y: the half-breadth returns to 0 at z = " + numberText(p.y()) +
                        " m above a wider part (" + stationText(section.x) +
                        "); only the end sections may close in on the centre plane");
  }
}

void checkDraftAgainstSections(const HullGeometry& hull) {
  const double top = extentOf(hull).top;
  if (hull.draft > top)
    throw ConfigError("hull.draft: " + numberText(hull.draft) +
                      " m is above the highest point of the sections (z = " + numberText(top) + " m)");
  std::vector<size_t> wet;
  for (size_t i = 0; i < hull.sections.size(); ++i) {
    const HullSection& section = hull.sections[i];
    const std::string path = indexPath("hull.sections", i);
    if (section.z.front() >= hull.draft) continue;
    if (section.z.back() < hull.draft)
      throw ConfigError(path + ".z: the section ends at z = " + numberText(section.z.back()) + " m, below the draft " +
                        numberText(hull.draft) + " m (" + stationText(section.x) +
                        "); every section under water must reach the waterline");
    wet.push_back(i);
  }
  if (wet.size() < 2)
    throw ConfigError("hull.draft: " + std::string(wet.empty() ? "no section" : "only one section") +
                      " reaches below the draft " + numberText(hull.draft) + " m; at least two are needed");
  for (size_t i = wet.front(); i <= wet.back(); ++i) {
    const HullSection& section = hull.sections[i];
    const std::string path = indexPath("hull.sections", i);
    if (section.z.front() >= hull.draft)
      throw ConfigError(path + ": lies wholly above the draft " + numberText(hull.draft) +
                        " m (lowest point z = " + numberText(section.z.front()) + " m) between wetted sections (" +
                        stationText(section.x) + "); only end sections may be dry");
    if (i != wet.front() && i != wet.back()) checkNoInteriorPinch(section, hull.draft, path);
  }
}

HullSection parseSection(const ConfigNode& node, const std::string& path) {
  requireMap(node, path);
  node.requireOnlyKeys({"x", "y", "z"}, path);
  HullSection section;
  section.x = numberAt(node, "x", path);
  section.y = node.at("y", path).asNumberList(path + ".y");
  section.z = node.at("z", path).asNumberList(path + ".z");
  return section;
}

std::vector<double> increasingList(const ConfigNode& node, const std::string& path) {
  const std::vector<double> values = node.asNumberList(path);
  if (values.size() < 2)
    throw ConfigError(path + ": at least two values are needed, got " + std::to_string(values.size()));
  const std::string name = path.substr(path.rfind('.') + 1);
  for (size_t i = 1; i < values.size(); ++i)
    if (!(values[i] > values[i - 1]))
      throw ConfigError(path + ": values must increase (" + indexPath(name, i) + " = " + numberText(values[i]) +
                        " <= " + indexPath(name, i - 1) + " = " + numberText(values[i - 1]) + ")");
  return values;
}

// One station of an offsets table: leading nulls (below the station's lowest point) are skipped.
HullSection tableStation(const ConfigNode& row, double x, const std::vector<double>& waterlines,
                         const std::string& path) {
  requireList(row, path);
  if (row.size() != waterlines.size())
    throw ConfigError(path + ": has " + std::to_string(row.size()) + " half-breadths but waterlines_z has " +
                      std::to_string(waterlines.size()) + " (" + stationText(x) + ")");
  HullSection section;
  section.x = x;
  for (size_t j = 0; j < row.size(); ++j) {
    const std::string cell = indexPath(path, j);
    const std::string where = " (" + stationText(x) + ", waterline z = " + numberText(waterlines[j]) + " m)";
    if (row[j].isNull()) {
      if (!section.y.empty())
        throw ConfigError(cell + ": null (~) is only allowed below the lowest point of a station" + where);
      continue;
    }
    const double y = row[j].asNumber(cell);
    if (y < 0.0) throw ConfigError(cell + ": half-breadth must be >= 0 m, got " + numberText(y) + where);
    section.y.push_back(y);
    section.z.push_back(waterlines[j]);
  }
  if (section.y.size() < 2)
    throw ConfigError(path + ": at least two half-breadths are needed, got " + std::to_string(section.y.size()) + " (" +
                      stationText(x) + ")");
  return section;
}

std::vector<HullSection> parseOffsetsTable(const ConfigNode& node, const std::string& path) {
  requireMap(node, path);
  node.requireOnlyKeys({"stations_x", "waterlines_z", "half_breadths"}, path);
  const std::vector<double> stations = increasingList(node.at("stations_x", path), path + ".stations_x");
  const std::vector<double> waterlines = increasingList(node.at("waterlines_z", path), path + ".waterlines_z");
  const ConfigNode& table = node.at("half_breadths", path);
  const std::string table_path = path + ".half_breadths";
  requireList(table, table_path);
  if (table.size() != stations.size())
    throw ConfigError(table_path + ": has " + std::to_string(table.size()) + " rows but stations_x has " +
                      std::to_string(stations.size()));
  std::vector<HullSection> sections;
  for (size_t i = 0; i < stations.size(); ++i)
    sections.push_back(tableStation(table[i], stations[i], waterlines, indexPath(table_path, i)));
  return sections;
}

BilgeKeels parseBilgeKeels(const ConfigNode& node, const std::string& path) {
  requireMap(node, path);
  node.requireOnlyKeys({"width", "stations"}, path);
  BilgeKeels keels;
  keels.width = numberAt(node, "width", path);
  const ConfigNode& stations = node.at("stations", path);
  requireList(stations, path + ".stations");
  for (size_t i = 0; i < stations.size(); ++i) {
    const std::string station_path = indexPath(path + ".stations", i);
    requireMap(stations[i], station_path);
    stations[i].requireOnlyKeys({"x", "y", "z"}, station_path);
    keels.stations.push_back({numberAt(stations[i], "x", station_path), numberAt(stations[i], "y", station_path),
                              numberAt(stations[i], "z", station_path)});
  }
  return keels;
}

HullGeometry parseHullGeometry(const ConfigNode& node, const std::string& path) {
  requireMap(node, path);
  node.requireOnlyKeys({"name", "length_between_perpendiculars", "draft", "sections", "offsets_table", "bilge_keels"},
                       path);
  HullGeometry hull;
  const ConfigNode* name = node.find("name");
  hull.name = name && !name->isNull() ? name->asString(path + ".name") : "hull";
  hull.length_between_perpendiculars = numberAt(node, "length_between_perpendiculars", path);
  hull.draft = numberAt(node, "draft", path);
  const ConfigNode* sections = node.find("sections");
  const ConfigNode* table = node.find("offsets_table");
  if (const ConfigNode* keels = node.find("bilge_keels"))
    if (!keels->isNull()) hull.bilge_keels = parseBilgeKeels(*keels, path + ".bilge_keels");
  if (sections && table) throw ConfigError(path + ": give either sections or offsets_table, not both");
  if (!sections && !table) throw ConfigError(path + ".sections: missing (or give hull.offsets_table)");
  if (table) {
    hull.sections = parseOffsetsTable(*table, path + ".offsets_table");
  } else {
    requireList(*sections, path + ".sections");
    for (size_t i = 0; i < sections->size(); ++i)
      hull.sections.push_back(parseSection((*sections)[i], indexPath(path + ".sections", i)));
  }
  return hull;
}

// ---------------------------------------------------------------------------------------------
// mass, bilge keels, water

MassProperties parseMass(const ConfigNode& node, const std::string& path) {
  requireMap(node, path);
  node.requireOnlyKeys({"displacement", "lcg", "kg", "radii_of_gyration", "roll_damping"}, path);
  MassProperties mass;
  const ConfigNode* displacement = node.find("displacement");
  mass.displacement_given = displacement && !displacement->isNull();
  if (mass.displacement_given) mass.displacement_mass = displacement->asNumber(path + ".displacement");
  mass.lcg = numberAt(node, "lcg", path);
  mass.kg = numberAt(node, "kg", path);
  const std::string radii_path = path + ".radii_of_gyration";
  const ConfigNode& radii = node.at("radii_of_gyration", path);
  requireMap(radii, radii_path);
  radii.requireOnlyKeys({"roll", "pitch", "yaw"}, radii_path);
  mass.radius_roll = numberAt(radii, "roll", radii_path);
  mass.radius_pitch = numberAt(radii, "pitch", radii_path);
  mass.radius_yaw = numberAt(radii, "yaw", radii_path);
  return mass;  // a deprecated roll_damping is read by deprecatedRollDampingNode
}

Water parseWater(const ConfigNode& node, const std::string& path) {
  requireMap(node, path);
  node.requireOnlyKeys({"density", "gravity", "kinematic_viscosity"}, path);
  Water water;
  water.density = numberOr(node, "density", path, water.density);
  water.gravity = numberOr(node, "gravity", path, water.gravity);
  water.kinematic_viscosity = numberOr(node, "kinematic_viscosity", path, water.kinematic_viscosity);
  return water;
}

void validateBilgeKeels(const BilgeKeels& keels, const HullGeometry& hull, const std::string& path) {
  requireNonNegative(keels.width, path + ".width", " m");
  if (keels.stations.empty()) {
    if (keels.width > 0.0)
      throw ConfigError(path + ".stations: bilge keels of width " + numberText(keels.width) +
                        " m need at least two stations");
    return;
  }
  if (keels.width <= 0.0) throw ConfigError(path + ".width: must be > 0 m when stations are given");
  if (keels.stations.size() < 2) throw ConfigError(path + ".stations: at least two stations are needed, got 1");
  const HullExtent extent = extentOf(hull);
  for (size_t i = 0; i < keels.stations.size(); ++i) {
    const BilgeKeelStation& s = keels.stations[i];
    const std::string at = indexPath(path + ".stations", i);
    if (!std::isfinite(s.x) || s.x < extent.x_min || s.x > extent.x_max)
      throw ConfigError(at + ".x: " + numberText(s.x) + " m is outside the hull (x = " + numberText(extent.x_min) +
                        " to " + numberText(extent.x_max) + " m from the AP)");
    if (i > 0 && !(s.x > keels.stations[i - 1].x))
      throw ConfigError(at + ".x: stations must be in increasing order of x (" + numberText(s.x) + " m after " +
                        numberText(keels.stations[i - 1].x) + " m)");
    if (!std::isfinite(s.y) || s.y < 0.0)
      throw ConfigError(at + ".y: half-breadth must be >= 0 m, got " + numberText(s.y));
    if (!std::isfinite(s.z) || s.z >= hull.draft)
      throw ConfigError(at + ".z: " + numberText(s.z) + " m is not below the draft " + numberText(hull.draft) +
                        " m; bilge keels must be under water");
  }
}

// The keys of the deprecated mass.roll_damping (deprecatedHullFileKeys): the model fields, read by
// modelOptionsOfHullFile, and the bilge keels, read here.
const std::vector<std::string> kLegacyRollDampingKeys = {"model", "fraction_of_critical", "linearization_wave_amplitude",
                                                         "roll_amplitude", "bilge_keels"};

}  // namespace

void validateHullGeometry(const HullGeometry& hull) {
  requirePositive(hull.length_between_perpendiculars, "hull.length_between_perpendiculars", " m");
  requirePositive(hull.draft, "hull.draft", " m");
  if (hull.sections.size() < 2)
    throw ConfigError("hull.sections: at least two sections are needed, got " + std::to_string(hull.sections.size()));
  // lengths beyond 1e5 m overflow the section wave functions (see section_geometry.cpp)
  if (hull.length_between_perpendiculars > 1e5 || hull.draft > 1e5)
    throw ConfigError("hull: length_between_perpendiculars and draft must be at most 1e5 m");
  for (size_t i = 0; i < hull.sections.size(); ++i) {
    const std::string path = indexPath("hull.sections", i);
    validateSectionPoints(hull.sections[i], path);
    for (size_t k = 0; k < hull.sections[i].y.size(); ++k)
      if (std::abs(hull.sections[i].x) > 1e5 || std::abs(hull.sections[i].y[k]) > 1e5 ||
          std::abs(hull.sections[i].z[k]) > 1e5)
        throw ConfigError(indexPath(path + ".y", k) + ": the point (x, y, z) is more than 1e5 m from the origin");
    if (i > 0 && !(hull.sections[i].x > hull.sections[i - 1].x))
      throw ConfigError(path + ".x: stations must be in increasing order of x (" + numberText(hull.sections[i].x) +
                        " m is not greater than the previous " + numberText(hull.sections[i - 1].x) + " m)");
  }
  checkDraftAgainstSections(hull);
  validateBilgeKeels(hull.bilge_keels, hull, "hull.bilge_keels");
}

void validateWater(const Water& water) {
  requirePositive(water.density, "water.density", " kg/m^3");
  requirePositive(water.gravity, "water.gravity", " m/s^2");
  requirePositive(water.kinematic_viscosity, "water.kinematic_viscosity", " m^2/s");
}

void validateMassProperties(const MassProperties& mass, const HullGeometry& hull) {
  if (mass.displacement_given) requirePositive(mass.displacement_mass, "mass.displacement", " kg");
  const HullExtent extent = extentOf(hull);
  if (!std::isfinite(mass.lcg) || mass.lcg < extent.x_min || mass.lcg > extent.x_max)
    throw ConfigError("mass.lcg: " + numberText(mass.lcg) + " m is outside the hull (sections from x = " +
                      numberText(extent.x_min) + " to " + numberText(extent.x_max) + " m from the AP)");
  requirePositive(mass.kg, "mass.kg", " m above the base line");
  const double depth = std::max(hull.draft, extent.top);
  if (mass.kg > 3.0 * depth)
    throw ConfigError("mass.kg: " + numberText(mass.kg) + " m is impossible: more than 3 times the hull depth (" +
                      numberText(depth) + " m)");
  const double length = extent.x_max - extent.x_min;
  const std::pair<const char*, double> radii[] = {
      {"roll", mass.radius_roll}, {"pitch", mass.radius_pitch}, {"yaw", mass.radius_yaw}};
  for (const auto& radius : radii) {
    const std::string path = std::string("mass.radii_of_gyration.") + radius.first;
    requirePositive(radius.second, path, " m");
    if (radius.second > length)
      throw ConfigError(path + ": " + numberText(radius.second) + " m is impossible: larger than the hull length (" +
                        numberText(length) + " m)");
  }
}

namespace {

// The bilge keels of a deprecated mass.roll_damping, checked under the name the file gives them
// and moved to the hull (validated `hull`); both places given is an error naming both.
void moveLegacyBilgeKeels(const ConfigNode& root, HullGeometry& hull) {
  const ConfigNode* damping = deprecatedRollDampingNode(root);
  const ConfigNode* keels = damping ? damping->find("bilge_keels") : nullptr;
  if (!keels || keels->isNull()) return;
  const ConfigNode* hull_keels = root.at("hull", "").find("bilge_keels");
  if (hull_keels && !hull_keels->isNull())
    throw ConfigError("hull.bilge_keels: also given as mass.roll_damping.bilge_keels (deprecated); give them once, "
                      "under hull.bilge_keels");
  hull.bilge_keels = parseBilgeKeels(*keels, "mass.roll_damping.bilge_keels");
  validateBilgeKeels(hull.bilge_keels, hull, "mass.roll_damping.bilge_keels");
}

}  // namespace

const ConfigNode* deprecatedRollDampingNode(const ConfigNode& root) {
  const ConfigNode* mass = root.isMap() ? root.find("mass") : nullptr;
  const ConfigNode* damping = mass && mass->isMap() ? mass->find("roll_damping") : nullptr;
  if (!damping || damping->isNull()) return nullptr;
  requireMap(*damping, "mass.roll_damping");
  damping->requireOnlyKeys(kLegacyRollDampingKeys, "mass.roll_damping");
  return damping;
}

std::vector<std::string> deprecatedHullFileKeys(const ConfigNode& root) {
  std::vector<std::string> notes;
  if (deprecatedRollDampingNode(root))
    notes.push_back("mass.roll_damping: deprecated, still read; move model, fraction_of_critical, "
                    "linearization_wave_amplitude and roll_amplitude to model.formulation.roll_damping and "
                    "bilge_keels to hull.bilge_keels (docs/reference/MODEL_OPTIONS.md, docs/reference/HULL_FORMAT.md)");
  return notes;
}

std::vector<Eigen::Vector2d> wettedHalfSection(const HullSection& section, double draft) {
  std::vector<Eigen::Vector2d> points;
  for (size_t k = 0; k < section.y.size(); ++k) {
    const Eigen::Vector2d p(section.y[k], section.z[k]);
    if (p.y() < draft) {
      points.push_back(p);
      continue;
    }
    if (points.empty()) return {};  // the section lies wholly above the waterline
    const Eigen::Vector2d& below = points.back();
    const double t = (draft - below.y()) / (p.y() - below.y());
    points.emplace_back(p.y() == draft ? p.x() : below.x() + t * (p.x() - below.x()), draft);
    break;
  }
  if (points.empty() || points.back().y() != draft) return {};  // does not reach the waterline
  // a centre-plane run at the keel (zero thickness) keeps only its top point
  const auto first_off_centre =
      std::find_if(points.begin(), points.end(), [](const Eigen::Vector2d& p) { return p.x() > 0.0; });
  if (first_off_centre == points.begin()) {
    points.insert(points.begin(), Eigen::Vector2d(0.0, points.front().y()));
  } else if (first_off_centre != points.end()) {
    points.erase(points.begin(), first_off_centre - 1);
  }
  std::vector<Eigen::Vector2d> distinct;
  for (const Eigen::Vector2d& p : points)
    if (distinct.empty() || p != distinct.back()) distinct.push_back(p);
  return distinct;
}

HullDescription parseHullDescriptionParts(const ConfigNode& root) {
  if (!root.isMap())
    throw ConfigError("configuration: expected a map with the keys hull, mass and water, got " + root.typeName());
  // points, criteria and operability belong to the operability stage (operability.hpp), read
  // from the same tree by parseSeakeepingSetup; model holds the model options
  // (model_options.hpp, modelOptionsOfHullFile).
  root.requireOnlyKeys({"hull", "mass", "water", "points", "criteria", "operability", "model"}, "");
  HullGeometry hull = parseHullGeometry(root.at("hull", ""), "hull");
  MassProperties mass = parseMass(root.at("mass", ""), "mass");
  const ConfigNode* water_node = root.find("water");
  const Water water = water_node && !water_node->isNull() ? parseWater(*water_node, "water") : Water();
  validateHullGeometry(hull);
  moveLegacyBilgeKeels(root, hull);
  validateWater(water);
  validateMassProperties(mass, hull);
  HullDescription description;
  description.hull = std::move(hull);
  description.mass = mass;
  description.water = water;
  return description;
}

}  // namespace drift_seakeeping::core
