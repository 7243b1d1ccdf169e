// libFuzzer target: the contour CSV reader of `drift_seakeeping_cli section --contour`
// (src/cli/contour_csv.cpp) and the geometry checks and panelling of what it reads.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>

#include "contour_csv.hpp"
#include "drift_seakeeping/section_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 64 * 1024) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const drift_seakeeping::core::SectionContour contour = drift_seakeeping::cli::parseContourCsv(in, "fuzz.csv");
    const drift_seakeeping::core::SectionContour valid = drift_seakeeping::core::validatedContour(contour);
    drift_seakeeping::core::PanelOptions options;
    options.panels = 24;
    (void)drift_seakeeping::core::makePanels(valid, options);
  } catch (const std::invalid_argument&) {  // GeometryError
  } catch (const std::runtime_error&) {     // UsageError (bad CSV)
  }
  return 0;
}
