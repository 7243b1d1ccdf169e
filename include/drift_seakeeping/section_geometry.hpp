// Geometry of one 2D section, the header callers include: its contour pieces and their
// validation (section_contour.hpp), and the solver's own panels (section_panelling.hpp).
#pragma once

#include "drift_seakeeping/section_contour.hpp"
#include "drift_seakeeping/section_panelling.hpp"
