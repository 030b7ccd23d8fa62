#include "ergon/geometry/stl_reader.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <system_error>
#include <utility>

#include "ergon/base/error.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the binary STL reader assumes a little-endian host");

namespace ergon::geometry {

namespace {

constexpr std::size_t kHeaderBytes = 80;    // binary STL: free-form header
constexpr std::size_t kPreambleBytes = 84;  // header + uint32 triangle count
constexpr std::size_t kTriangleBytes = 50;  // normal, 3 vertices (12 floats) + uint16 attribute

// A number formatted for messages.
std::string number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

// A token quoted for messages: shortened, non-printable bytes shown as '?', so it stays one line.
std::string show(std::string_view token) {
  constexpr std::size_t kMaxShown = 32;
  std::string out = "'";
  for (std::size_t i = 0; i < token.size() && i < kMaxShown; ++i) {
    auto c = static_cast<unsigned char>(token[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (token.size() > kMaxShown) out += "...";
  return out + "'";
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

// Case-insensitive comparison of a token with a lower-case keyword.
bool is(std::string_view token, std::string_view keyword) {
  if (token.size() != keyword.size()) return false;
  for (std::size_t i = 0; i < token.size(); ++i) {
    char c = token[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != keyword[i]) return false;
  }
  return true;
}

// Text with surrounding white space removed and non-printable bytes replaced by '?'.
std::string cleanText(std::string_view text) {
  std::size_t b = 0, e = text.size();
  while (b < e && isSpace(text[b]))
    ++b;
  while (e > b && isSpace(text[e - 1]))
    --e;
  std::string out(text.substr(b, e - b));
  for (char& c : out) {
    auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u >= 0x7f) c = '?';
  }
  return out;
}

// Bit patterns of the coordinates, for hashing (callers fold -0 onto +0 first).
std::uint64_t bitsOf(float x) {
  std::uint32_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}
std::uint64_t bitsOf(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Final mixing step of MurmurHash3 (64-bit).
std::uint64_t mix(std::uint64_t h) {
  h ^= h >> 33;
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  return h;
}

// Welds vertices whose stored coordinates are exactly equal (as Scalar values, so -0 == +0),
// with an open-addressing hash table (linear probing, load factor at most 1/2). The vertices
// are kept as doubles (exact for floats, so equality is the same).
template <typename Scalar>
class VertexWelder {
 public:
  explicit VertexWelder(std::size_t expectedVertices) {
    std::size_t capacity = 1024;
    while (capacity < 2 * expectedVertices)
      capacity *= 2;
    slots_.assign(capacity, -1);
    vertices_.reserve(expectedVertices);
  }

  // Index of the vertex (x, y, z), added when new.
  int index(Scalar x, Scalar y, Scalar z) {
    // Fold -0 onto +0 so that equal coordinates have equal bits.
    if (x == 0) x = 0;
    if (y == 0) y = 0;
    if (z == 0) z = 0;
    const Eigen::Vector3d key(static_cast<double>(x), static_cast<double>(y),
                              static_cast<double>(z));
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t s = hash(x, y, z) & mask;; s = (s + 1) & mask) {
      const int v = slots_[s];
      if (v < 0) {
        // A free slot: the vertex is new.
        const int added = static_cast<int>(vertices_.size());
        vertices_.push_back(key);
        slots_[s] = added;
        if (2 * vertices_.size() > slots_.size()) grow();
        return added;
      }
      if (vertices_[static_cast<std::size_t>(v)] == key) return v;
    }
  }

  // The welded vertices in order of first appearance, multiplied by `scale`.
  std::vector<Eigen::Vector3d> take(double scale) {
    if (scale != 1.0) {
      for (Eigen::Vector3d& v : vertices_)
        v *= scale;
    }
    return std::move(vertices_);
  }

 private:
  static std::size_t hash(Scalar x, Scalar y, Scalar z) {
    return static_cast<std::size_t>(mix(bitsOf(x) * 0x9E3779B97F4A7C15ULL ^
                                        bitsOf(y) * 0xC2B2AE3D27D4EB4FULL ^
                                        bitsOf(z) * 0x165667B19E3779F9ULL));
  }

  // Doubles the table and re-inserts every vertex.
  void grow() {
    std::vector<int> bigger(2 * slots_.size(), -1);
    const std::size_t mask = bigger.size() - 1;
    for (std::size_t v = 0; v < vertices_.size(); ++v) {
      const Eigen::Vector3d& p = vertices_[v];
      std::size_t s =
          hash(static_cast<Scalar>(p.x()), static_cast<Scalar>(p.y()), static_cast<Scalar>(p.z())) &
          mask;
      while (bigger[s] >= 0)
        s = (s + 1) & mask;
      bigger[s] = static_cast<int>(v);
    }
    slots_.swap(bigger);
  }

  std::vector<int> slots_;                 // vertex index or -1 (free)
  std::vector<Eigen::Vector3d> vertices_;  // coordinates of each welded vertex
};

// The triangle count stored in a binary header (bytes 80..83, little-endian).
std::uint32_t binaryTriangleCount(std::string_view bytes) {
  std::uint32_t n;
  std::memcpy(&n, bytes.data() + kHeaderBytes, sizeof n);
  return n;
}

// True when the content begins (after white space) with the keyword "solid".
bool startsWithSolid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && isSpace(bytes[i]))
    ++i;
  if (bytes.size() - i < 5 || !is(bytes.substr(i, 5), "solid")) return false;
  return bytes.size() - i == 5 || isSpace(bytes[i + 5]);
}

// True when the start of the content holds bytes that never occur in ASCII STL text.
bool looksBinary(std::string_view bytes) {
  const std::size_t n = std::min<std::size_t>(bytes.size(), 65536);
  for (std::size_t i = 0; i < n; ++i) {
    auto c = static_cast<unsigned char>(bytes[i]);
    if ((c < 0x20 && !isSpace(bytes[i])) || c == 0x7f) return true;
  }
  return false;
}

// What is wrong with the size of a would-be binary STL (used when it does not match).
std::string binarySizeProblem(std::string_view bytes) {
  const std::string have = std::to_string(bytes.size());
  if (bytes.size() < kPreambleBytes)
    return "not a binary STL either: a binary STL has at least 84 bytes (80-byte header and "
           "triangle count) but the file has " +
           have + " bytes";
  const std::uint64_t n = binaryTriangleCount(bytes);
  const std::uint64_t expected = kPreambleBytes + kTriangleBytes * n;
  const std::string announced = "the header announces " + std::to_string(n) + " triangles (" +
                                std::to_string(expected) + " bytes) but the file has " + have +
                                " bytes";
  if (bytes.size() < expected) {
    const std::uint64_t incomplete = (bytes.size() - kPreambleBytes) / kTriangleBytes + 1;
    return "truncated binary STL: " + announced + "; triangle " + std::to_string(incomplete) +
           " of " + std::to_string(n) + " is incomplete";
  }
  return "binary STL size does not match its triangle count: " + announced + " (" +
         std::to_string(bytes.size() - expected) + " extra bytes)";
}

// Parses a binary STL whose size has been checked against its triangle count.
TriangleMesh parseBinary(std::string_view bytes, const std::string& name, double scale,
                         StlInfo& info) {
  info.binary = true;
  info.solidName = cleanText(bytes.substr(0, std::min(kHeaderBytes, bytes.find('\0'))));
  const std::uint32_t n = binaryTriangleCount(bytes);

  // Each record: normal (ignored), three vertices, attribute (ignored).
  TriangleMesh mesh;
  mesh.triangles.resize(n);
  VertexWelder<float> welder(n / 2 + 16);
  const char* record = bytes.data() + kPreambleBytes;
  for (std::uint32_t t = 0; t < n; ++t, record += kTriangleBytes) {
    float c[9];
    std::memcpy(c, record + 12, sizeof c);
    for (int k = 0; k < 3; ++k) {
      const float x = c[3 * k], y = c[3 * k + 1], z = c[3 * k + 2];
      if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
        throw InputError(name + ": triangle " + std::to_string(t + 1) + " of " + std::to_string(n) +
                         ": vertex " + std::to_string(k + 1) +
                         " has a NaN or infinite coordinate (" + number(x) + ", " + number(y) +
                         ", " + number(z) + ")");
      mesh.triangles[t][static_cast<std::size_t>(k)] = welder.index(x, y, z);
    }
  }
  mesh.vertices = welder.take(scale);
  return mesh;
}

// Splits ASCII STL text into white-space separated tokens, counting lines.
class AsciiLexer {
 public:
  explicit AsciiLexer(std::string_view text) : text_(text) {}

  // The next token, empty at the end of the text; line() is then the token's line.
  std::string_view next() {
    while (pos_ < text_.size() && isSpace(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    // At the end of the text, line() stays at the last token's line.
    const std::size_t start = pos_;
    if (start == text_.size()) return {};
    while (pos_ < text_.size() && !isSpace(text_[pos_]))
      ++pos_;
    tokenLine_ = line_;
    return text_.substr(start, pos_ - start);
  }

  // The rest of the current line after the last token (without the newline).
  std::string_view restOfLine() {
    const std::size_t start = pos_;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    pos_ = end;
    return text_.substr(start, end - start);
  }

  // Line (1-based) of the last token returned by next() (of the last non-empty one at the end).
  int line() const { return tokenLine_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int tokenLine_ = 1;
};

// Parses ASCII STL text: solid NAME, facets (normal, outer loop, 3 vertices), endsolid.
// Several solids in a row are accepted and merged.
class AsciiParser {
 public:
  AsciiParser(std::string_view text, const std::string& name)
      : lex_(text), name_(name), welder_(text.size() / 250 + 16) {}

  TriangleMesh parse(double scale, StlInfo& info) {
    info.binary = false;
    // Header line: "solid" and an optional name.
    std::string_view token = lex_.next();
    if (!is(token, "solid")) throw error("expected 'solid', found " + show(token));
    info.solidName = cleanText(lex_.restOfLine());

    // Facets until "endsolid"; after it, the end of the text or another solid.
    bool ended = false;
    for (;;) {
      token = lex_.next();
      if (token.empty()) break;
      if (is(token, "facet")) {
        if (ended) throw error("unexpected 'facet' after 'endsolid'");
        parseFacet();
      } else if (is(token, "endsolid") && !ended) {
        lex_.restOfLine();
        ended = true;
      } else if (is(token, "solid") && ended) {
        lex_.restOfLine();
        ended = false;
      } else {
        throw error(std::string(ended ? "expected 'solid' or the end of the file"
                                      : "expected 'facet' or 'endsolid'") +
                    ", found " + show(token));
      }
    }
    if (!ended)
      info.warnings.push_back(name_ + ": no 'endsolid' at the end of the file (truncated?)");

    TriangleMesh mesh;
    mesh.vertices = welder_.take(scale);
    mesh.triangles = std::move(triangles_);
    return mesh;
  }

 private:
  // An InputError at the line of the last token.
  InputError error(const std::string& what) const {
    return InputError(name_ + ": line " + std::to_string(lex_.line()) + ": " + what);
  }

  // Reads the keyword `keyword` (context names what it follows, for the message).
  void expect(std::string_view keyword, const char* context) {
    std::string_view token = lex_.next();
    if (!is(token, keyword))
      throw error("expected '" + std::string(keyword) + "' after '" + context + "', found " +
                  (token.empty() ? std::string("the end of the file") : show(token)));
  }

  // Reads one number; `what` names it for the message.
  double readNumber(const char* what) {
    std::string_view token = lex_.next();
    if (token.empty()) throw error(std::string("unexpected end of the file, expected ") + what);
    const char* begin = token.data();
    const char* end = begin + token.size();
    if (*begin == '+' && token.size() > 1 && begin[1] != '-') ++begin;
    double value = 0;
    auto [ptr, ec] = std::from_chars(begin, end, value);
    if (ec == std::errc::result_out_of_range)
      throw error(std::string(what) + " " + show(token) + " is out of range (not finite)");
    if (ec != std::errc() || ptr != end)
      throw error("bad number " + show(token) + " (expected " + what + ")");
    return value;
  }

  // Parses "facet" (already read) to "endfacet".
  void parseFacet() {
    const std::string facet = "facet of line " + std::to_string(lex_.line());
    expect("normal", "facet");
    for (int i = 0; i < 3; ++i)
      readNumber("a normal component");
    expect("outer", "facet normal");
    expect("loop", "outer");

    // Exactly three vertices, then "endloop".
    std::array<int, 3> triangle{};
    int count = 0;
    for (;;) {
      std::string_view token = lex_.next();
      if (is(token, "vertex")) {
        if (count == 3) throw error("the " + facet + " has more than 3 vertices");
        const double x = readNumber("a vertex coordinate");
        const double y = readNumber("a vertex coordinate");
        const double z = readNumber("a vertex coordinate");
        if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
          throw error("vertex has a NaN or infinite coordinate (" + number(x) + ", " + number(y) +
                      ", " + number(z) + ")");
        triangle[static_cast<std::size_t>(count++)] = welder_.index(x, y, z);
      } else if (is(token, "endloop") || is(token, "endfacet") || is(token, "facet") ||
                 is(token, "endsolid") || token.empty()) {
        if (count < 3)
          throw error("the " + facet + " has " + std::to_string(count) +
                      (count == 1 ? " vertex" : " vertices") + "; a facet needs 3");
        if (!is(token, "endloop"))
          throw error("missing 'endloop' in the " + facet + " (found " +
                      (token.empty() ? std::string("the end of the file") : show(token)) + ")");
        break;
      } else {
        throw error("expected 'vertex' or 'endloop', found " + show(token));
      }
    }

    // "endfacet" closes the facet.
    std::string_view token = lex_.next();
    if (!is(token, "endfacet"))
      throw error("missing 'endfacet' in the " + facet + " (found " +
                  (token.empty() ? std::string("the end of the file") : show(token)) + ")");
    triangles_.push_back(triangle);
  }

  AsciiLexer lex_;
  const std::string& name_;
  VertexWelder<double> welder_;
  std::vector<std::array<int, 3>> triangles_;
};

// The bytes of a file: a read-only memory map of a regular file (no copy: page-cache pages
// are used directly, much faster than reading 50 MB into fresh memory), else read into a
// string (pipes, devices). Files over kMaxStlBytes are refused before reading.
class FileBytes {
 public:
  explicit FileBytes(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(path + ": cannot open file: " + std::strerror(errno));
    try {
      load(path, fd);
    } catch (...) {
      ::close(fd);
      throw;
    }
    ::close(fd);
  }
  ~FileBytes() {
    if (map_) ::munmap(map_, size_);
  }
  FileBytes(const FileBytes&) = delete;
  FileBytes& operator=(const FileBytes&) = delete;

  std::string_view bytes() const {
    return map_ ? std::string_view(static_cast<const char*>(map_), size_) : std::string_view(copy_);
  }

 private:
  void load(const std::string& path, int fd) {
    struct stat st {};
    if (::fstat(fd, &st) != 0)
      throw InputError(path + ": cannot stat file: " + std::strerror(errno));
    if (S_ISDIR(st.st_mode)) throw InputError(path + ": is a directory, not a file");
    const auto tooLarge = [&](std::uint64_t size) {
      return InputError(path + ": file is " + std::to_string(size) + " bytes, over the limit of " +
                        std::to_string(kMaxStlBytes) + " bytes (2 GiB) for an STL file");
    };

    // A regular, non-empty file is mapped.
    if (S_ISREG(st.st_mode)) {
      const auto size = static_cast<std::uint64_t>(st.st_size);
      if (size > kMaxStlBytes) throw tooLarge(size);
      if (size == 0) return;
      int flags = MAP_PRIVATE;
#ifdef MAP_POPULATE
      flags |= MAP_POPULATE;
#endif
      void* p = ::mmap(nullptr, static_cast<std::size_t>(size), PROT_READ, flags, fd, 0);
      if (p != MAP_FAILED) {
        map_ = p;
        size_ = static_cast<std::size_t>(size);
        return;
      }
    }

    // Otherwise the content is read in chunks up to the limit.
    char chunk[65536];
    for (;;) {
      const ssize_t n = ::read(fd, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) throw InputError(path + ": read error: " + std::strerror(errno));
      if (n == 0) break;
      if (copy_.size() + static_cast<std::size_t>(n) > kMaxStlBytes)
        throw tooLarge(copy_.size() + static_cast<std::size_t>(n));
      copy_.append(chunk, static_cast<std::size_t>(n));
    }
  }

  void* map_ = nullptr;
  std::size_t size_ = 0;
  std::string copy_;
};

}  // namespace

TriangleMesh readStl(const std::string& path, double scale, StlInfo* info) {
  const FileBytes file(path);
  return parseStl(file.bytes(), path, scale, info);
}

TriangleMesh parseStl(std::string_view bytes, const std::string& nameForMessages, double scale,
                      StlInfo* info) {
  const std::string& name = nameForMessages;
  StlInfo local;
  StlInfo& out = info ? *info : local;
  out = StlInfo{};

  // Arguments and size limit.
  if (!(scale > 0) || !std::isfinite(scale))
    throw InputError(name + ": the scale must be a positive finite number (got " + number(scale) +
                     ")");
  if (bytes.size() > kMaxStlBytes)
    throw InputError(name + ": file is " + std::to_string(bytes.size()) +
                     " bytes, over the limit of " + std::to_string(kMaxStlBytes) +
                     " bytes (2 GiB) for an STL file");

  // Binary or ASCII: a binary file has exactly 84 + 50 n bytes, but its free-form header may
  // start with "solid" too; such a file is ASCII only when its text parses as ASCII STL.
  const bool solid = startsWithSolid(bytes);
  const bool sizeMatches =
      bytes.size() >= kPreambleBytes &&
      kPreambleBytes + kTriangleBytes * std::uint64_t{binaryTriangleCount(bytes)} == bytes.size();
  TriangleMesh mesh;
  if (sizeMatches && !solid) {
    mesh = parseBinary(bytes, name, scale, out);
  } else if (sizeMatches) {
    // ASCII only when the text parses and holds facets (a binary header without a newline
    // would otherwise pass as an empty solid).
    bool ascii = false;
    try {
      mesh = AsciiParser(bytes, name).parse(scale, out);
      ascii = !mesh.triangles.empty();
    } catch (const InputError&) {
    }
    if (!ascii) {
      out = StlInfo{};
      mesh = parseBinary(bytes, name, scale, out);
    }
  } else if (solid) {
    try {
      mesh = AsciiParser(bytes, name).parse(scale, out);
    } catch (const InputError& e) {
      // Binary bytes after a "solid" header: say why it is neither kind.
      if (!looksBinary(bytes)) throw;
      throw InputError(std::string(e.what()) + "; " + binarySizeProblem(bytes));
    }
  } else {
    throw InputError(name + ": " + binarySizeProblem(bytes));
  }

  // A usable mesh has triangles and finite coordinates after scaling.
  if (mesh.triangles.empty()) throw InputError(name + ": no triangles (empty mesh)");
  for (const Eigen::Vector3d& v : mesh.vertices) {
    if (!v.allFinite())
      throw InputError(name + ": coordinates overflow when multiplied by the scale " +
                       number(scale));
  }

  // Units: robot parts are metres in size; tens of units suggest millimetres.
  const BoundingBox box = mesh.boundingBox();
  if (box.diagonal() > kLargeMeshDiagonal) {
    const Eigen::Vector3d s = box.size();
    out.warnings.push_back(name + ": the bounding-box diagonal is " + number(box.diagonal()) +
                           " m (" + number(s.x()) + " x " + number(s.y()) + " x " + number(s.z()) +
                           "): the mesh is probably in millimetres where metres are expected; "
                           "use a scale of " +
                           number(0.001 * scale));
  }
  return mesh;
}

}  // namespace ergon::geometry
