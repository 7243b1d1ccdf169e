// `drift_seakeeping_cli sections`: the strip sections of a hull at a drift angle (ordinary strips
// at 0), one CSV row per strip, optionally with the contour files for `section --contour`.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "cli_args.hpp"
#include "commands.hpp"
#include "contour_csv.hpp"
#include "drift_seakeeping/hull_checks.hpp"
#include "drift_seakeeping/hydrostatics.hpp"
#include "drift_seakeeping/ship_condition.hpp"
#include "drift_seakeeping/strip_sections.hpp"
#include "drift_seakeeping/yaml_config.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;

namespace {

const char* kSectionsUsage =
    "usage: drift_seakeeping_cli sections --hull FILE.yaml [--drift-deg 0] [--strips 30]\n"
    "         [--reference-x LCG] [--contours DIR]\n"
    "Cuts the hull with --strips vertical planes perpendicular to the track, uniformly spaced over\n"
    "the hull (strip boundaries also at the ends of a large flat end face's oblique ramp, see\n"
    "docs/theory/SECTIONS.md) (the Alternative Strip Method; ordinary strips at --drift-deg 0). The drift angle is\n"
    "positive when the ship moves towards port (beta = atan2(v, u), REP 103 body axes).\n"
    "Output: CSV per strip: track_position (m along the track from the reference point, default the\n"
    "LCG), x_centerline (m from the AP where the plane crosses the centre plane), centerline_offset\n"
    "(m, lateral s of that crossing), spacing (m), area (m2), waterline_breadth (m), pieces,\n"
    "closed_pieces, contour (file name or empty).\n"
    "--contours DIR writes DIR/strip_NNN.csv (section axes: s to the port side of the track, z up\n"
    "from the waterline), readable by `drift_seakeeping_cli section --contour`. Strips that cut\n"
    "nothing (or only negligible pieces) get no file.\n";

std::string contourFileName(size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "strip_%03zu.csv", index);
  return name;
}

void writeContourFile(const std::filesystem::path& path, const SectionContour& contour) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write contour file '" + path.string() + "'");
  writeContourCsv(out, contour);
  if (!out) throw std::runtime_error("error writing contour file '" + path.string() + "'");
}


int runSectionsCommand(int argc, char** argv) {
  const Arguments args(argc, argv, 2, {"hull", "drift-deg", "strips", "reference-x", "contours", "help"}, {"help"});
  if (args.has("help")) {
    std::cout << kSectionsUsage;
    return 0;
  }
  const double drift_deg = args.number("drift-deg", 0.0);
  if (!driftAngleInRange(toRadians(drift_deg))) throw UsageError("--drift-deg must lie between -90 and 90");
  const int strip_count = args.integer("strips", kDefaultStripCount);
  if (strip_count < 1 || strip_count > 100000) throw UsageError("--strips must be between 1 and 100000");
  const HullDescription description = loadHullArgument(args);
  const Hull hull(description.hull);
  printWarnings(hullConsistencyWarnings(description, hull, computeHydrostatics(hull, description.mass, description.water)));
  const double reference_x = args.number("reference-x", description.mass.lcg);
  const double beta = drift_deg * kPi / 180.0;
  const StripSet set = buildStrips(hull, beta, strip_count, reference_x);

  std::filesystem::path directory;
  if (args.has("contours")) {
    directory = args.text("contours");
    std::filesystem::create_directories(directory);
  }
  std::printf("# hull: %s, drift angle %.10g deg, reference x %.10g m from the AP, %d strips\n", hull.name().c_str(),
              drift_deg, reference_x, strip_count);
  std::printf(
      "strip,track_position,x_centerline,centerline_offset,spacing,area,waterline_breadth,pieces,closed_pieces,"
      "contour\n");
  for (size_t i = 0; i < set.strips.size(); ++i) {
    const StripSection& strip = set.strips[i];
    int closed = 0;
    for (const auto& piece : strip.contour.pieces) closed += piece.closed ? 1 : 0;
    std::string file;
    if (!directory.empty() && !strip.empty()) {
      file = contourFileName(i);
      writeContourFile(directory / file, strip.contour);
    }
    std::printf("%zu,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%zu,%d,%s\n", i, strip.position,
                reference_x + strip.position / std::cos(beta), strip.centerline_offset, strip.spacing, strip.area,
                strip.waterline_breadth, strip.contour.pieces.size(), closed, file.c_str());
  }
  return 0;
}

const CommandRegistration kRegistration("sections", "strip sections of a hull at a drift angle (ordinary or ASM cuts)",
                                        runSectionsCommand);
}  // namespace

}  // namespace cli
}  // namespace drift_seakeeping
