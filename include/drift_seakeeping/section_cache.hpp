// Persistent section lattice: the solved lattice nodes of a SectionDatabase kept in a file so that
// a later process on the same hull, options and method starts warm (format: docs/reference/CACHE_FORMAT.md).
//
// A file is named by a 64-bit hash of its key and holds the full key, so a hash collision or any
// change of an input is detected by comparing keys. The key is everything the section data depend
// on: the strip contours (hull geometry, drift angle of the cut, strip count), the section solver
// options, the lattice step, the water, the node solver (method and drift-correction terms) and the
// format and solver-code versions. A file whose magic, version, key, length or checksum does not
// match is ignored with a warning and rewritten; a loaded lattice is also spot-checked by solving
// one (node, strip) pair again, so results never come from a file the current code would not
// reproduce. Writes go to a temporary file in the same directory and are renamed into place
// (atomic on POSIX file systems), so concurrent processes never see a half-written file.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "drift_seakeeping/methods/drift_correction/drift_correction_terms.hpp"
#include "drift_seakeeping/section_database.hpp"

namespace drift_seakeeping::core {

/// Bump whenever a change of the section solver or of a node solver changes section data
/// (part of every key; the spot check on loading is the safety net if it is forgotten).
constexpr std::uint32_t kSectionSolverCodeVersion = 4;  // 4: hull-cut panels on a C1 cubic (follow_polyline); 3: cross-flow quadrature with 12-point segments
/// Version of the file layout of docs/reference/CACHE_FORMAT.md.
constexpr std::uint32_t kSectionCacheFormatVersion = 4;  // 4: surge potentials; 3: cross-flow coefficients; 2: lever potentials of oblique cuts

struct SectionCacheOptions {
  /// Directory of the cache files; empty disables the cache (the default of the core library:
  /// the CLI, node and benchmark set it, tests use a temporary directory).
  std::string directory;
  /// Also cache the strip sets of cuts that follow the drift angle (the ASM's; one file per drift
  /// angle); the node switches this off because a continuously changing drift estimate would add
  /// a file per angle.
  bool drift_angle_sets = true;
  /// Called with a one-line message when a file is rejected or cannot be written; empty: std::cerr.
  std::function<void(const std::string&)> warn;
};

/// $XDG_CACHE_HOME/drift_seakeeping, else $HOME/.cache/drift_seakeeping, else "" (no cache).
std::string defaultSectionCacheDirectory();

/// Identity of a node solver for the key, e.g. "radiation" or the drift-correction terms.
std::string radiationNodeSolverTag();
/// ASM cuts at a non-zero drift angle: radiation plus the two lever modes (oblique_cuts.hpp).
std::string obliqueCutNodeSolverTag();
std::string firstOrderNodeSolverTag(const DriftCorrectionTerms& terms);

/// The key of a lattice (bytes, see docs/reference/CACHE_FORMAT.md) and the file name derived from it.
std::string sectionCacheKey(const StripSet& strips, const SectionSolverOptions& options, const Water& water,
                            double frequency_step, const std::string& node_solver_tag);
std::string sectionCacheFileName(const std::string& key);

/// The file of one lattice.
class SectionCacheFile {
 public:
  SectionCacheFile(const SectionCacheOptions& options, std::string key);

  /// Nodes stored for this key; empty (with a warning unless the file is simply absent) when the
  /// file is missing, corrupt, truncated, of another version or another key. `strip_count` is the
  /// number of strips the nodes must hold.
  std::map<int, std::vector<SectionFrequencyData>> load(size_t strip_count) const;
  /// Writes these nodes atomically (temporary file + rename); false (with a warning) on failure.
  bool store(const std::map<int, std::vector<SectionFrequencyData>>& nodes) const;
  std::string path() const;
  void warn(const std::string& message) const;

 private:
  SectionCacheOptions options_;
  std::string key_;
};

/// Serialisation of a lattice (exposed for the tests of docs/reference/CACHE_FORMAT.md).
std::string encodeSectionLattice(const std::string& key, const std::map<int, std::vector<SectionFrequencyData>>& nodes);
/// Decodes a file; throws std::runtime_error naming what is wrong (magic, version, key, length,
/// checksum, strip count).
std::map<int, std::vector<SectionFrequencyData>> decodeSectionLattice(const std::string& bytes, const std::string& key,
                                                                      size_t strip_count);

}  // namespace drift_seakeeping::core
