// The hull's slope along the strip axis at the panels of a strip (docs/theory/UNIFIED_THEORY.md,
// "The incident wave's longitudinal normal velocity").
//
// With the hull surface r(x, l) (x along the strip axis, l the girth of the cut), the vector area
// element is exactly (-(r_x . n), n_s, n_z) dl dx, n = (n_s, n_z) the cut's unit normal out of
// the body: the strips' 2D normals are its lateral part, and
//     n_x = -(r_x . n)   [-, per unit girth and strip length]
// its longitudinal part, which strip theory drops. r_x . n is the rate at which the cut's contour
// moves along its own normal as x grows, taken here from the neighbour cuts at x +- h
// (StripSection::contour_ahead, contour_behind) by central differences of the distances along
// each panel's normal from its mid-point; one-sided where one neighbour cut is empty (beyond the
// hull's end) or out of reach (farther than 10 h: a surface within 6 deg of the cutting plane),
// 0 where both are.
#pragma once

#include <Eigen/Core>

#include "drift_seakeeping/section_panelling.hpp"
#include "drift_seakeeping/strip_sections.hpp"

namespace drift_seakeeping::core {

/// n_x per panel of `panels` (the panelled cut of `strip`), in the strip set's axes.
Eigen::VectorXd longitudinalNormals(const SectionPanels& panels, const StripSection& strip);

}  // namespace drift_seakeeping::core
