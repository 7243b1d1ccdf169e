// Section contour CSV files read by `drift_seakeeping_cli section --contour` and written by
// `drift_seakeeping_cli sections --contours`.
//
// Format: comment lines start with '#'. Header `y,z` for one surface-piercing piece, or
// `piece,closed,y,z` for several pieces (piece: integer id, closed: 0 surface-piercing, 1 fully
// submerged loop). Points in metres, section axes (y to port, z up, z <= 0 in the water).
#pragma once

#include <istream>
#include <ostream>
#include <string>

#include "drift_seakeeping/section_geometry.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;

/// Reads a contour file; throws std::runtime_error naming the file and line on bad content.
SectionContour readContourCsv(const std::string& path);

/// The same from a stream; `path` names the source in messages (throws UsageError).
SectionContour parseContourCsv(std::istream& in, const std::string& path);

/// Writes a contour in the format above (`y,z` when it is a single open piece).
void writeContourCsv(std::ostream& out, const SectionContour& contour);

}  // namespace cli
}  // namespace drift_seakeeping
