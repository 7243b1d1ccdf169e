// Persistent section lattice (see section_cache.hpp and docs/reference/CACHE_FORMAT.md).
#include "drift_seakeeping/section_cache.hpp"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <sys/stat.h>

namespace drift_seakeeping::core {
namespace {

using cd = std::complex<double>;

constexpr char kMagic[8] = {'D', 'S', 'S', 'E', 'C', 'D', 'B', '\n'};
constexpr std::uint32_t kByteOrderMark = 0x01020304u;

// FNV-1a, 64 bit (http://www.isthe.com/chongo/tech/comp/fnv/): file names and checksum.
std::uint64_t fnv1a(const char* data, size_t size) {
  std::uint64_t h = 14695981039346656037ull;
  for (size_t i = 0; i < size; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

// Appends values in the machine's byte order (the header's byte-order mark tells a reader).
class Writer {
 public:
  template <typename T>
  void put(T value) {
    static_assert(std::is_trivially_copyable<T>::value, "plain values only");
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void putBytes(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
  }
  template <typename Matrix>
  void putMatrix(const Matrix& m) {
    put<std::uint32_t>(static_cast<std::uint32_t>(m.rows()));
    put<std::uint32_t>(static_cast<std::uint32_t>(m.cols()));
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      for (Eigen::Index r = 0; r < m.rows(); ++r) put<cd>(m(r, c));
  }
  std::string& bytes() { return bytes_; }

 private:
  std::string bytes_;
};

class Reader {
 public:
  Reader(const std::string& bytes, size_t end) : bytes_(bytes), end_(end) {}
  template <typename T>
  T get() {
    need(sizeof(T));
    T value;
    std::memcpy(&value, bytes_.data() + position_, sizeof(T));
    position_ += sizeof(T);
    return value;
  }
  std::string getBytes() {
    const std::uint64_t size = get<std::uint64_t>();
    need(size);
    std::string s = bytes_.substr(position_, size);
    position_ += size;
    return s;
  }
  template <typename Matrix>
  void getMatrix(Matrix& m) {
    const std::uint32_t rows = get<std::uint32_t>(), cols = get<std::uint32_t>();
    if (Matrix::ColsAtCompileTime != Eigen::Dynamic && static_cast<int>(cols) != static_cast<int>(Matrix::ColsAtCompileTime))
      throw std::runtime_error("matrix with " + std::to_string(cols) + " columns where " +
                               std::to_string(Matrix::ColsAtCompileTime) + " are expected");
    if (Matrix::RowsAtCompileTime != Eigen::Dynamic && static_cast<int>(rows) != static_cast<int>(Matrix::RowsAtCompileTime))
      throw std::runtime_error("matrix with " + std::to_string(rows) + " rows");
    need(static_cast<size_t>(rows) * cols * sizeof(cd));
    m.resize(rows, cols);
    for (Eigen::Index c = 0; c < m.cols(); ++c)
      for (Eigen::Index r = 0; r < m.rows(); ++r) m(r, c) = get<cd>();
  }
  size_t position() const { return position_; }

 private:
  void need(size_t size) const {
    if (size > end_ - position_) throw std::runtime_error("truncated");
  }
  const std::string& bytes_;
  size_t end_;
  size_t position_ = 0;
};

void putSectionData(Writer& w, const SectionFrequencyData& d) {
  w.putMatrix(d.coefficients);
  w.putMatrix(d.potentials);
  w.putMatrix(d.first_order_coefficients);
  w.putMatrix(d.cross_flow_coefficients);
  w.putMatrix(d.first_order_potentials);
  w.putMatrix(d.diffraction_functionals);
  w.putMatrix(d.lever_potentials);
  w.putMatrix(d.surge_potential);
}

SectionFrequencyData getSectionData(Reader& r) {
  SectionFrequencyData d;
  r.getMatrix(d.coefficients);
  r.getMatrix(d.potentials);
  r.getMatrix(d.first_order_coefficients);
  r.getMatrix(d.cross_flow_coefficients);
  r.getMatrix(d.first_order_potentials);
  r.getMatrix(d.diffraction_functionals);
  r.getMatrix(d.lever_potentials);
  r.getMatrix(d.surge_potential);
  return d;
}

std::string hex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// mkdir -p
bool makeDirectories(const std::string& path) {
  for (size_t i = 1; i <= path.size(); ++i) {
    if (i < path.size() && path[i] != '/') continue;
    const std::string part = path.substr(0, i);
    struct stat info;
    if (stat(part.c_str(), &info) == 0) {
      if (!S_ISDIR(info.st_mode)) return false;
      continue;
    }
    if (mkdir(part.c_str(), 0755) != 0 && errno != EEXIST) return false;
  }
  return true;
}

}  // namespace

std::string defaultSectionCacheDirectory() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && xdg[0] == '/') return std::string(xdg) + "/drift_seakeeping";
  const char* home = std::getenv("HOME");
  if (home && home[0] == '/') return std::string(home) + "/.cache/drift_seakeeping";
  return "";
}

std::string radiationNodeSolverTag() { return "radiation"; }

std::string obliqueCutNodeSolverTag() { return "oblique_cut"; }

std::string firstOrderNodeSolverTag(const DriftCorrectionTerms& terms) {
  Writer w;
  for (bool on : {terms.free_surface_cross_flow, terms.roll_body_condition, terms.convective_pressure,
                  terms.first_order_diffraction, terms.diffraction_stream_pressure})
    w.put<std::uint8_t>(on ? 1 : 0);
  w.put(terms.quadrature.first_step);
  w.put(terms.quadrature.growth);
  w.put(terms.quadrature.extent);
  w.put<std::uint8_t>(terms.lateral_tuck_form ? 1 : 0);
  w.put<std::uint8_t>(terms.lateral_tuck_line_terms ? 1 : 0);
  return "first_order:" + w.bytes();
}

namespace {
void putContour(Writer& w, const SectionContour& contour) {
  w.put<std::uint64_t>(contour.pieces.size());
  for (const ContourPiece& piece : contour.pieces) {
    w.put<std::uint8_t>(piece.closed ? 1 : 0);
    w.put<std::uint64_t>(piece.points.size());
    for (const Eigen::Vector2d& p : piece.points) {
      w.put(p.x());
      w.put(p.y());
    }
  }
}
}  // namespace

std::string sectionCacheKey(const StripSet& strips, const SectionSolverOptions& options, const Water& water,
                            double frequency_step, const std::string& node_solver_tag) {
  Writer w;
  w.put(kSectionSolverCodeVersion);
  w.putBytes(node_solver_tag);
  w.put(water.density);
  w.put(water.gravity);
  w.put(frequency_step);
  w.put<std::int32_t>(options.panels.panels);
  w.put(options.panels.waterline_clustering);
  w.put(options.panels.corner_angle_deg);
  w.put<std::int32_t>(options.panels.lid_points_per_piece);
  w.put<std::uint8_t>(options.panels.follow_polyline ? 1 : 0);
  w.put(options.panels.max_turn_per_panel_deg);
  w.put(options.panels.straight_density);
  w.put(options.panels.panel_growth);
  w.put(options.panels.shortest_wave_number);
  w.put(options.panels.wave_resolution);
  w.put(options.roll_axis.x());
  w.put(options.roll_axis.y());
  w.put<std::uint8_t>(options.surge ? 1 : 0);
  w.put(strips.drift_angle);
  w.put(strips.reference_x);
  w.put<std::uint64_t>(strips.strips.size());
  for (const StripSection& s : strips.strips) {
    w.put(s.position);
    w.put(s.spacing);
    w.put(s.centerline_offset);
    putContour(w, s.contour);
    if (options.surge) {  // the surge problem's n_x comes from the neighbour cuts
      w.put(s.slope_step);
      putContour(w, s.contour_ahead);
      putContour(w, s.contour_behind);
    }
  }
  return w.bytes();
}

std::string sectionCacheFileName(const std::string& key) {
  return "sections-" + hex(fnv1a(key.data(), key.size())) + ".dsdb";
}

std::string encodeSectionLattice(const std::string& key, const std::map<int, std::vector<SectionFrequencyData>>& nodes) {
  Writer w;
  w.bytes().append(kMagic, sizeof kMagic);
  w.put(kSectionCacheFormatVersion);
  w.put(kByteOrderMark);
  w.putBytes(key);
  const size_t strips = nodes.empty() ? 0 : nodes.begin()->second.size();
  w.put<std::uint32_t>(static_cast<std::uint32_t>(nodes.size()));
  w.put<std::uint32_t>(static_cast<std::uint32_t>(strips));
  for (const auto& [index, data] : nodes) {
    w.put<std::int32_t>(index);
    for (const SectionFrequencyData& d : data) putSectionData(w, d);
  }
  const std::uint64_t checksum = fnv1a(w.bytes().data(), w.bytes().size());
  w.put(checksum);
  return std::move(w.bytes());
}

std::map<int, std::vector<SectionFrequencyData>> decodeSectionLattice(const std::string& bytes, const std::string& key,
                                                                      size_t strip_count) {
  if (bytes.size() < sizeof kMagic + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    throw std::runtime_error("not a section cache file (magic)");
  Reader header(bytes, bytes.size());
  for (size_t i = 0; i < sizeof kMagic; ++i) header.get<char>();
  const auto version = header.get<std::uint32_t>();
  if (version != kSectionCacheFormatVersion)
    throw std::runtime_error("format version " + std::to_string(version) + ", expected " +
                             std::to_string(kSectionCacheFormatVersion));
  if (header.get<std::uint32_t>() != kByteOrderMark) throw std::runtime_error("written with another byte order");
  if (bytes.size() < sizeof(std::uint64_t) + header.position()) throw std::runtime_error("truncated");
  const size_t body = bytes.size() - sizeof(std::uint64_t);
  std::uint64_t stored;
  std::memcpy(&stored, bytes.data() + body, sizeof stored);
  if (stored != fnv1a(bytes.data(), body)) throw std::runtime_error("checksum mismatch (corrupt or truncated)");
  Reader r(bytes, body);
  for (size_t i = 0; i < sizeof kMagic + 8; ++i) r.get<char>();
  if (r.getBytes() != key) throw std::runtime_error("stale: written for other inputs (key mismatch)");
  const auto node_count = r.get<std::uint32_t>();
  const auto strips = r.get<std::uint32_t>();
  if (node_count > 0 && strips != strip_count)
    throw std::runtime_error(std::to_string(strips) + " strips, expected " + std::to_string(strip_count));
  std::map<int, std::vector<SectionFrequencyData>> nodes;
  for (std::uint32_t n = 0; n < node_count; ++n) {
    const auto index = r.get<std::int32_t>();
    std::vector<SectionFrequencyData>& data = nodes[index];
    for (std::uint32_t i = 0; i < strips; ++i) data.push_back(getSectionData(r));
  }
  if (r.position() != body) throw std::runtime_error("trailing bytes");
  return nodes;
}

SectionCacheFile::SectionCacheFile(const SectionCacheOptions& options, std::string key)
    : options_(options), key_(std::move(key)) {}

std::string SectionCacheFile::path() const { return options_.directory + "/" + sectionCacheFileName(key_); }

void SectionCacheFile::warn(const std::string& message) const {
  if (options_.warn) {
    options_.warn(message);
  } else {
    std::cerr << "warning: " << message << "\n";
  }
}

std::map<int, std::vector<SectionFrequencyData>> SectionCacheFile::load(size_t strip_count) const {
  std::ifstream in(path(), std::ios::binary);
  if (!in) return {};  // no file yet: nothing to say
  std::ostringstream contents;
  contents << in.rdbuf();
  try {
    return decodeSectionLattice(contents.str(), key_, strip_count);
  } catch (const std::exception& e) {
    warn("section cache " + path() + " rejected (" + e.what() + "); the sections are solved again");
    return {};
  }
}

bool SectionCacheFile::store(const std::map<int, std::vector<SectionFrequencyData>>& nodes) const {
  if (!makeDirectories(options_.directory)) {
    warn("section cache directory " + options_.directory + " cannot be created; nothing cached");
    return false;
  }
  const std::string bytes = encodeSectionLattice(key_, nodes);
  // unique temporary name in the same directory, then rename(2): readers see the old or the new
  // file, never a partial one
  static std::atomic<unsigned> writes{0};
  const std::string temporary = path() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(writes++);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::remove(temporary.c_str());
      warn("section cache " + temporary + " cannot be written; nothing cached");
      return false;
    }
  }
  if (std::rename(temporary.c_str(), path().c_str()) != 0) {
    std::remove(temporary.c_str());
    warn("section cache " + path() + " cannot be replaced; nothing cached");
    return false;
  }
  return true;
}

}  // namespace drift_seakeeping::core
