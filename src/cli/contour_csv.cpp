// Section contour CSV reading and writing (format in contour_csv.hpp).
#include "contour_csv.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cli_args.hpp"

namespace drift_seakeeping {
namespace cli {
using namespace drift_seakeeping::core;
namespace {

constexpr long kMaxPieceId = 1000000;

std::vector<std::string> splitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) {
    const size_t a = cell.find_first_not_of(" \t\r");
    const size_t b = cell.find_last_not_of(" \t\r");
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return cells;
}

}  // namespace

SectionContour readContourCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError("cannot open contour file '" + path + "'");
  return parseContourCsv(in, path);
}

SectionContour parseContourCsv(std::istream& in, const std::string& path) {
  std::string line;
  std::vector<std::string> header;
  std::map<long, ContourPiece> pieces;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = splitCells(line);
    if (header.empty()) {
      header = cells;
      const bool simple = header == std::vector<std::string>{"y", "z"};
      const bool multi = header == std::vector<std::string>{"piece", "closed", "y", "z"};
      if (!simple && !multi)
        throw UsageError(path + ":" + std::to_string(line_number) + ": header must be 'y,z' or 'piece,closed,y,z'");
      continue;
    }
    if (cells.size() != header.size())
      throw UsageError(path + ":" + std::to_string(line_number) + ": expected " + std::to_string(header.size()) +
                       " values, got " + std::to_string(cells.size()));
    const std::string where = path + ":" + std::to_string(line_number);
    std::vector<double> values;
    for (const auto& cell : cells) values.push_back(parseNumber(cell, where));
    const size_t n = values.size();
    // the piece id must be a small integer (a cast of 1e300 to long would be undefined)
    if (n == 4 && !(values[0] == std::floor(values[0]) && std::abs(values[0]) <= kMaxPieceId))
      throw UsageError(where + ": piece must be an integer id with |piece| <= " + std::to_string(kMaxPieceId) +
                       ", got " + cells[0]);
    if (n == 4 && !(values[1] == 0.0 || values[1] == 1.0))
      throw UsageError(where + ": closed must be 0 or 1, got " + cells[1]);
    const long id = n == 2 ? 0 : static_cast<long>(values[0]);
    ContourPiece& piece = pieces[id];
    if (n == 4) piece.closed = values[1] != 0.0;
    piece.points.emplace_back(values[n - 2], values[n - 1]);
  }
  if (header.empty()) throw UsageError("contour file '" + path + "' has no header line 'y,z'");
  SectionContour contour;
  for (auto& entry : pieces) contour.pieces.push_back(std::move(entry.second));
  if (contour.pieces.empty()) throw UsageError("contour file '" + path + "' has no points");
  return contour;
}

void writeContourCsv(std::ostream& out, const SectionContour& contour) {
  const bool simple = contour.pieces.size() == 1 && !contour.pieces[0].closed;
  out << std::setprecision(12);
  out << (simple ? "y,z\n" : "piece,closed,y,z\n");
  for (size_t p = 0; p < contour.pieces.size(); ++p)
    for (const auto& point : contour.pieces[p].points) {
      if (!simple) out << p << "," << (contour.pieces[p].closed ? 1 : 0) << ",";
      out << point.x() << "," << point.y() << "\n";
    }
}

}  // namespace cli
}  // namespace drift_seakeeping
