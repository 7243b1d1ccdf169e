// libFuzzer target: section geometry validation and panelling (validatedContour, makePanels)
// and the section solver on what they accept. The input is read as a small header (pieces,
// panel count, frequency) followed by little-endian doubles (y, z) for the points, so that the
// fuzzer explores coordinates, degenerate shapes and non-finite values directly.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "drift_seakeeping/request_limits.hpp"
#include "drift_seakeeping/section_geometry.hpp"
#include "drift_seakeeping/section_solver.hpp"

namespace ds = drift_seakeeping::core;

namespace {

struct Reader {
  const uint8_t* data;
  size_t size;
  size_t pos = 0;
  bool byte(uint8_t& out) {
    if (pos >= size) return false;
    out = data[pos++];
    return true;
  }
  bool number(double& out) {
    if (pos + sizeof(double) > size) return false;
    std::memcpy(&out, data + pos, sizeof(double));
    pos += sizeof(double);
    return true;
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Reader in{data, size};
  uint8_t header = 0, panels = 0, closed_mask = 0;
  if (!in.byte(header) || !in.byte(panels) || !in.byte(closed_mask)) return 0;
  const int pieces = 1 + header % 3;
  ds::SectionContour contour;
  for (int p = 0; p < pieces; ++p) {
    uint8_t count = 0;
    if (!in.byte(count)) break;
    ds::ContourPiece piece;
    piece.closed = (closed_mask >> p) & 1;
    for (int k = 0; k < count % 40; ++k) {
      double y = 0.0, z = 0.0;
      if (!in.number(y) || !in.number(z)) break;
      piece.points.emplace_back(y, z);
    }
    contour.pieces.push_back(std::move(piece));
  }
  double omega = 1.0;
  in.number(omega);
  try {
    const ds::SectionContour valid = ds::validatedContour(contour);
    ds::SectionSolverOptions options;
    options.panels.panels = ds::kMinPanels + panels % (64 - ds::kMinPanels);  // bounded cost per input
    (void)ds::makePanels(valid, options.panels);
    const ds::SectionSolver solver(valid, options);
    if (std::isfinite(omega) && omega > 1e-3 && omega < 10.0) {
      const ds::SectionHydrodynamics h = solver.solve(omega, ds::Water());
      // an accepted section gives finite coefficients (the no-NaN rule of the interfaces)
      if (!h.complexCoefficients().allFinite()) __builtin_trap();
    }
  } catch (const std::invalid_argument&) {  // GeometryError and refused frequencies
  }
  return 0;
}
