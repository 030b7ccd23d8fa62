#include "ergon/scene/script_parser.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <set>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "ergon/base/error.h"
#include "ergon/base/file_io.h"

namespace ergon::scene {

namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegree = kPi / 180.0;  // [rad] per degree
constexpr double kPerpendicular = 1e-9;  // |cos| below which two axes count as perpendicular
constexpr int kMaxSegments = 1024;       // facets around a primitive, at most

// A number formatted for messages.
std::string show(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", x);
  return buffer;
}

// A token quoted for messages: shortened to `maxShown` bytes, non-printable bytes shown as '?'.
std::string quote(std::string_view text, std::size_t maxShown = 48) {
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < maxShown; ++i) {
    auto c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (text.size() > maxShown) out += "...";
  return out + "'";
}

// One word of a statement; `quoted` when it was written in double quotes.
struct Token {
  std::string text;
  bool quoted = false;
};

// Splits a line into tokens: words separated by blanks, "double-quoted" words (no escapes,
// for paths with blanks), and `#` outside quotes starts a comment. Control characters other
// than tab are refused (binary junk). Throws InputError at `where`.
std::vector<Token> tokenize(std::string_view line, const std::string& where) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    // Skip blanks; stop at a comment.
    const char c = line[i];
    if (c == ' ' || c == '\t') {
      ++i;
      continue;
    }
    if (c == '#') break;
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      throw InputError(where + ": control character (byte " +
                       std::to_string(static_cast<unsigned char>(c)) + ") in the script");

    // A quoted word runs to the next double quote, which must be followed by a blank or the end.
    if (c == '"') {
      const std::size_t end = line.find('"', i + 1);
      if (end == std::string_view::npos) throw InputError(where + ": unterminated \"quoted\" word");
      if (end + 1 < line.size() && line[end + 1] != ' ' && line[end + 1] != '\t' &&
          line[end + 1] != '#')
        throw InputError(where + ": a blank must follow the closing quote");
      const std::string_view text = line.substr(i + 1, end - i - 1);
      for (char q : text)
        if (static_cast<unsigned char>(q) < 0x20 || q == 0x7f)
          throw InputError(where + ": control character in a quoted word");
      tokens.push_back({std::string(text), true});
      i = end + 1;
      continue;
    }

    // A plain word runs to the next blank, comment or quote.
    std::size_t end = i;
    while (end < line.size() && line[end] != ' ' && line[end] != '\t' && line[end] != '#' &&
           line[end] != '"') {
      const auto b = static_cast<unsigned char>(line[end]);
      if (b < 0x20 || b == 0x7f)
        throw InputError(where + ": control character (byte " + std::to_string(b) +
                         ") in the script");
      ++end;
    }
    if (end < line.size() && line[end] == '"')
      throw InputError(where + ": a quote must start a word (" +
                       quote(line.substr(i, end - i + 1)) + ")");
    tokens.push_back({std::string(line.substr(i, end - i)), false});
    i = end;
  }
  return tokens;
}

// True when `t` is an unquoted number ("0.001", "+1e-3"; a clause's keyword never is).
bool isNumber(const Token& t) {
  if (t.quoted) return false;
  std::string_view s = t.text;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return !s.empty() && (ec == std::errc() || ec == std::errc::result_out_of_range) &&
         end == s.data() + s.size();
}

// True for an identifier: a letter or '_', then letters, digits and '_'.
bool isIdentifier(std::string_view s) {
  auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  return !s.empty() && letter(s.front()) && std::all_of(s.begin(), s.end(), [&](char c) {
    return letter(c) || (c >= '0' && c <= '9');
  });
}

// A path quoted for messages: whole up to 4096 bytes, non-printable bytes shown as '?'.
std::string quotePath(std::string_view path) {
  return quote(path, 4096);
}

// True when `path` lies strictly inside the directory `root` (both absolute and normal).
bool inside(const fs::path& path, const fs::path& root) {
  const fs::path rel = path.lexically_relative(root);
  return !rel.empty() && rel != "." && *rel.begin() != "..";
}

// The tokens of one statement with a read cursor; every error names the line and the
// statement ("robot.visual:7: joint 2: ...").
class Statement {
 public:
  Statement(std::vector<Token> tokens, std::string where)
      : tokens_(std::move(tokens)), where_(std::move(where)), label_(tokens_.front().text) {}

  /// The statement keyword (first word).
  const std::string& keyword() const { return tokens_.front().text; }
  /// True when the first word was quoted (a statement keyword never is).
  bool keywordQuoted() const { return tokens_.front().quoted; }
  /// "script:line".
  const std::string& where() const { return where_; }
  /// Names the statement in messages from now on ("joint 2", "part link1").
  void setLabel(std::string label) { label_ = std::move(label); }

  /// Throws InputError naming the line, the statement and `problem`.
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(where_ + ": " + label_ + ": " + problem);
  }

  /// True when every token has been read.
  bool done() const { return next_ >= tokens_.size(); }

  /// True when the next token is an unquoted number (a clause's keyword never is).
  bool nextIsNumber() const { return !done() && isNumber(tokens_[next_]); }

  /// The next token as an unquoted word; `what` names it when missing.
  std::string word(const std::string& what) {
    const Token& t = take(what);
    if (t.quoted) fail("expected " + what + ", got the quoted word " + quote(t.text));
    return t.text;
  }

  /// The next token as it is (quoted or not); `what` names it when missing.
  std::string text(const std::string& what) { return take(what).text; }

  /// The next token as a finite number; `what` names it in messages.
  double number(const std::string& what) {
    const Token& t = take(what);
    std::string_view s = t.text;
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (t.quoted || s.empty() || ec != std::errc() || end != s.data() + s.size() ||
        !std::isfinite(value))
      fail("expected " + what + " (a finite number), got " + quote(t.text));
    return value;
  }

  /// The next token as an integer; `what` names it in messages.
  int integer(const std::string& what) {
    const Token& t = take(what);
    int value = 0;
    const char* first = t.text.data();
    const char* last = first + t.text.size();
    const auto [end, ec] = std::from_chars(first, last, value);
    if (t.quoted || t.text.empty() || ec != std::errc() || end != last)
      fail("expected " + what + " (an integer), got " + quote(t.text));
    return value;
  }

  /// Three numbers (x y z) after the keyword `keyword`.
  Eigen::Vector3d vector3(const std::string& keyword) {
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i)
      v[i] = number("number " + std::to_string(i + 1) + " of 3 after '" + keyword + "'");
    return v;
  }

  /// Three numbers in [0, 1] (an RGB colour) after `keyword`.
  Eigen::Vector3d colour(const std::string& keyword) {
    const Eigen::Vector3d c = vector3(keyword);
    if ((c.array() < 0.0).any() || (c.array() > 1.0).any())
      fail("'" + keyword + "' components must lie in [0, 1]");
    return c;
  }

  /// A non-zero direction after `keyword`, made unit length.
  Eigen::Vector3d direction(const std::string& keyword) {
    const Eigen::Vector3d v = vector3(keyword);
    if (!(v.norm() > 0.0) || !std::isfinite(v.norm())) fail("'" + keyword + "' must not be zero");
    return v.normalized();
  }

  /// A name: letters, digits, '_', '-', '.'; `what` says whose.
  std::string name(const std::string& what) {
    const std::string s = word(what);
    const bool ok = std::all_of(s.begin(), s.end(), [](char c) {
      return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
             c == '_' || c == '-' || c == '.';
    });
    if (!ok) fail(what + " " + quote(s) + " may hold only letters, digits, '_', '-' and '.'");
    return s;
  }

  /// Records the clause `keyword` (or its group); throws when it was given before.
  void once(const std::string& keyword, const std::string& group = "") {
    const std::string key = group.empty() ? keyword : group;
    if (!seen_.insert(key).second)
      fail(group.empty() ? "'" + keyword + "' given twice"
                         : "'" + keyword + "': " + group + " given twice");
  }

  /// True when the clause (or group) `key` was given.
  bool seen(const std::string& key) const { return seen_.count(key) > 0; }

 private:
  // The next token; fails naming `what` at the end of the line.
  const Token& take(const std::string& what) {
    if (done()) fail("missing " + what + " at the end of the line");
    return tokens_[next_++];
  }

  std::vector<Token> tokens_;
  std::string where_;
  std::string label_;
  std::size_t next_ = 1;
  std::set<std::string> seen_;
};

// Reads a rotation clause whose keyword (`rotation` or `axes`) was just read:
// `rotation ANGLE AX AY AZ` (degrees about an axis) or `axes XX XY XZ YX YY YZ` (the frame's
// x and y axes in the parent frame, perpendicular; z = x × y).
Eigen::Matrix3d readRotation(Statement& st, const std::string& keyword) {
  if (keyword == "rotation") {
    const double angle = st.number("the angle [deg] after 'rotation'");
    const Eigen::Vector3d axis = st.direction("rotation axis");
    return Eigen::AngleAxisd(angle * kDegree, axis).toRotationMatrix();
  }
  const Eigen::Vector3d x = st.direction("axes (x axis)");
  const Eigen::Vector3d y = st.direction("axes (y axis)");
  if (std::abs(x.dot(y)) > kPerpendicular)
    st.fail("'axes': the x and y axes are not perpendicular (cos = " + show(x.dot(y)) + ")");
  const Eigen::Vector3d z = x.cross(y).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

// Handles a placement clause (position / rotation / axes) of `st` into `pose`; false when
// `keyword` is none of them.
bool placementClause(Statement& st, const std::string& keyword, Eigen::Isometry3d& pose) {
  if (keyword == "position") {
    st.once(keyword);
    pose.translation() = st.vector3(keyword);
    return true;
  }
  if (keyword == "rotation" || keyword == "axes") {
    st.once(keyword, "the orientation ('rotation' or 'axes')");
    pose.linear() = readRotation(st, keyword);
    return true;
  }
  return false;
}

// The parser's state while it reads a script statement by statement.
class Parser {
 public:
  Parser(std::string source, const fs::path& baseDir, const ScriptOptions& options)
      : source_(std::move(source)) {
    // Mesh paths resolve against the script's directory; the root defaults to it.
    std::error_code ec;
    fs::path base = baseDir.empty() ? fs::path(".") : baseDir;
    baseDir_ = fs::weakly_canonical(fs::absolute(base, ec), ec);
    if (ec) baseDir_ = fs::absolute(base).lexically_normal();
    if (options.meshRoot.empty()) {
      meshRoot_ = baseDir_;
    } else {
      meshRoot_ = fs::weakly_canonical(fs::absolute(options.meshRoot, ec), ec);
      if (ec) meshRoot_ = fs::absolute(options.meshRoot).lexically_normal();
    }
    scene_.source = source_;
  }

  // Parses the whole text and checks what can be checked only at the end.
  Scene parse(std::string_view text) {
    // One statement per line; blank and comment-only lines are skipped. A final line break
    // ends the last line rather than starting an empty one.
    int lineNumber = 0;
    std::size_t start = 0;
    while (start < text.size() || (start == 0 && text.empty())) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++lineNumber;
      const std::string where = source_ + ":" + std::to_string(lineNumber);
      std::vector<Token> tokens = tokenize(line, where);
      if (!tokens.empty()) statement(Statement(std::move(tokens), where), lineNumber, line);
      start = end + 1;
    }
    finish(source_ + ":" + std::to_string(std::max(lineNumber, 1)));
    return std::move(scene_);
  }

 private:
  // Dispatches one statement by its keyword; the robot statement comes first.
  void statement(Statement st, int line, std::string_view text) {
    const std::string& kw = st.keyword();
    if (st.keywordQuoted())
      throw InputError(st.where() + ": a statement starts with a keyword, not a quoted word");
    if (!sawRobot_ && kw != "robot")
      throw InputError(st.where() + ": the first statement must be 'robot', not " + quote(kw));
    if (kw == "robot") return robot(st);
    if (kw == "joint") return joint(st, line);
    if (kw == "part") return part(st, line, text);
    if (kw == "tip") return tip(st, line);
    if (kw == "camera") return camera(st);
    if (kw == "light") return light(st, line);
    if (kw == "background") return background(st);
    throw InputError(st.where() + ": unknown statement " + quote(kw) +
                     " (expected robot, joint, part, tip, camera, light or background)");
  }

  // robot NAME [position X Y Z] [rotation ANGLE AX AY AZ | axes ...]
  void robot(Statement& st) {
    if (sawRobot_) st.fail("the script has a robot already (" + robotWhere_ + ")");
    sawRobot_ = true;
    robotWhere_ = st.where();
    scene_.robotName = st.name("the robot's name");
    st.setLabel("robot " + scene_.robotName);
    while (!st.done()) {
      const std::string kw = st.word("a clause");
      if (!placementClause(st, kw, scene_.baseInScene))
        st.fail("unknown clause " + quote(kw) + " (expected position, rotation or axes)");
    }
  }

  // joint INDEX revolute|prismatic [name NAME] [parent P] axis X Y Z point X Y Z
  //   [limits LO HI]
  // joint INDEX ball|free [name NAME] [parent P] point X Y Z [rotation ... | axes ...]
  void joint(Statement& st, int line) {
    Joint j;
    j.line = line;
    j.index = st.integer("the joint's number");
    const int expected = scene_.jointCount() + 1;
    st.setLabel("joint " + std::to_string(j.index));
    if (j.index != expected)
      st.fail("joints must be numbered 1, 2, ... in order: expected joint " +
              std::to_string(expected));
    const std::string type = st.word("the joint type (revolute, prismatic, ball or free)");
    if (type == "revolute")
      j.type = JointType::kRevolute;
    else if (type == "prismatic")
      j.type = JointType::kPrismatic;
    else if (type == "ball")
      j.type = JointType::kBall;
    else if (type == "free")
      j.type = JointType::kFree;
    else
      st.fail("unknown joint type " + quote(type) +
              " (expected revolute, prismatic, ball or free)");
    const bool turnsFreely = j.type == JointType::kBall || j.type == JointType::kFree;
    j.name = "joint" + std::to_string(j.index);
    j.parent = j.index - 1;

    // Clauses in any order; axis and point are required.
    while (!st.done()) {
      const std::string kw = st.word("a clause");
      if (kw == "name") {
        st.once(kw);
        j.name = st.name("the joint's name");
      } else if (kw == "parent") {
        // The link it hangs on: the base or the link of a joint numbered before it.
        st.once(kw);
        j.parent = st.integer("the parent link (0 = base, i = the link after joint i)");
        if (j.parent < 0 || j.parent >= j.index)
          st.fail("the parent must be 0 (the base) or a joint numbered before this one (1.." +
                  std::to_string(j.index - 1) + "), not " + std::to_string(j.parent));
      } else if (kw == "axis" && !turnsFreely) {
        st.once(kw);
        j.axis = st.direction(kw);
      } else if ((kw == "rotation" || kw == "axes") && turnsFreely) {
        // A ball or free joint's frame a at home: the axes its values are given in.
        st.once(kw, "the orientation ('rotation' or 'axes')");
        j.frame = readRotation(st, kw);
      } else if (kw == "point") {
        st.once(kw);
        j.point = st.vector3(kw);
      } else if (kw == "limits" && !turnsFreely) {
        st.once(kw);
        const bool revolute = j.type == JointType::kRevolute;
        const double unit = revolute ? kDegree : 1.0;
        const std::string u = revolute ? " [deg]" : " [m]";
        const double lower = st.number("the lower limit" + u);
        const double upper = st.number("the upper limit" + u);
        if (lower > upper)
          st.fail("the lower limit " + show(lower) + " exceeds the upper limit " + show(upper));
        j.lower = lower * unit;
        j.upper = upper * unit;
      } else if (turnsFreely) {
        st.fail("unknown clause " + quote(kw) + " (a " + type +
                " joint takes name, parent, point, and rotation or axes; it has no axis and "
                "no limits)");
      } else {
        st.fail("unknown clause " + quote(kw) + " (expected name, parent, axis, point or limits)");
      }
    }
    if (!turnsFreely && !st.seen("axis")) st.fail("missing 'axis X Y Z'");
    if (!st.seen("point")) st.fail("missing 'point X Y Z'");
    scene_.joints.push_back(std::move(j));
  }

  // part NAME (file PATH | box AX AY AZ | cylinder R H | sphere R) link N [position ...]
  //   [rotation ... | axes ...] [colour R G B] [opacity A] [scale S] [segments N]
  void part(Statement& st, int line, std::string_view text) {
    Part p;
    p.line = line;
    p.where = st.where();
    p.statement = std::string(text);
    p.name = st.name("the part's name");
    st.setLabel("part " + p.name);
    if (!partNames_.insert(p.name).second) st.fail("a part of this name exists already");

    // Clauses in any order; exactly one shape, and the link, are required.
    const std::string shapeGroup = "the shape (file, box, cylinder or sphere)";
    while (!st.done()) {
      const std::string kw = st.word("a clause");
      if (placementClause(st, kw, p.placement)) continue;
      if (kw == "file") {
        st.once(kw, shapeGroup);
        p.shape = PartShape::kFile;
        p.file = st.text("the STL file's path");
        p.resolvedPath = resolveMesh(st, p.file);
      } else if (kw == "box") {
        st.once(kw, shapeGroup);
        p.shape = PartShape::kBox;
        p.sides = st.vector3(kw);
        if ((p.sides.array() <= 0.0).any()) st.fail("the box's sides must be positive");
      } else if (kw == "cylinder") {
        st.once(kw, shapeGroup);
        p.shape = PartShape::kCylinder;
        p.radius = st.number("the cylinder's radius [m]");
        p.height = st.number("the cylinder's height [m]");
        if (!(p.radius > 0) || !(p.height > 0))
          st.fail("the cylinder's radius and height must be positive");
      } else if (kw == "sphere") {
        st.once(kw, shapeGroup);
        p.shape = PartShape::kSphere;
        p.radius = st.number("the sphere's radius [m]");
        if (!(p.radius > 0)) st.fail("the sphere's radius must be positive");
      } else if (kw == "link") {
        st.once(kw);
        p.link = st.integer("the link number (0 = base)");
        if (p.link < 0) st.fail("the link number must be 0 (base) or a joint's number");
      } else if (kw == "colour" || kw == "color") {
        st.once(kw, "the colour");
        p.colour = st.colour(kw);
      } else if (kw == "opacity") {
        st.once(kw);
        p.opacity = st.number("the opacity");
        if (p.opacity < 0.0 || p.opacity > 1.0) st.fail("the opacity must lie in [0, 1]");
      } else if (kw == "scale") {
        // One factor for all three axes, or one per axis (x, y, z).
        st.once(kw);
        p.scale.setConstant(st.number("the scale factor"));
        if (st.nextIsNumber()) {
          p.scale.y() = st.number("the scale along y");
          p.scale.z() = st.number("the scale along z");
        }
        if (!(p.scale.array() > 0.0).all()) st.fail("the scale must be positive");
      } else if (kw == "segments") {
        st.once(kw);
        p.segments = st.integer("the number of segments");
        if (p.segments < 3 || p.segments > kMaxSegments)
          st.fail("segments must lie in 3.." + std::to_string(kMaxSegments));
      } else {
        st.fail("unknown clause " + quote(kw) +
                " (expected file, box, cylinder, sphere, link, position, rotation, axes, "
                "colour, opacity, scale or segments)");
      }
    }
    if (!st.seen(shapeGroup)) st.fail("missing the shape: file PATH, box, cylinder or sphere");
    if (!st.seen("link")) st.fail("missing 'link N' (0 = base, i = the link after joint i)");
    if (st.seen("segments") && p.shape != PartShape::kCylinder && p.shape != PartShape::kSphere)
      st.fail("'segments' applies to cylinders and spheres only");
    scene_.parts.push_back(std::move(p));
  }

  // tip X Y Z [link N] [name NAME]: the first is the tip (px, py, pz); further ones are named.
  void tip(Statement& st, int line) {
    Tip t;
    t.line = line;
    t.point = st.vector3("tip");
    bool linkGiven = false;
    while (!st.done()) {
      const std::string kw = st.word("a clause");
      st.once(kw);
      if (kw == "link") {
        t.link = st.integer("the link number");
        if (t.link < 0) st.fail("the link number must be 0 (base) or a joint's number");
        linkGiven = true;
      } else if (kw == "name") {
        t.name = st.name("the tip's name");
        if (!isIdentifier(t.name))
          st.fail("the tip's name " + quote(t.name) +
                  " must be an identifier (a letter or '_', then letters, digits, '_'): it is "
                  "returned as " +
                  t.name + "_x, " + t.name + "_y, " + t.name + "_z");
        st.setLabel("tip " + t.name);
        for (const Tip& other : scene_.moreTips)
          if (other.name == t.name)
            st.fail("a tip of this name exists already (line " + std::to_string(other.line) + ")");
        if (tipLine_ != 0 && scene_.tipName == t.name)
          st.fail("a tip of this name exists already (line " + std::to_string(tipLine_) + ")");
      } else {
        st.fail("unknown clause " + quote(kw) + " (expected link or name)");
      }
    }
    if (tipLine_ == 0) {
      tipLine_ = line;
      scene_.tip = t.point;
      scene_.tipLink = t.link;
      scene_.tipName = t.name;
      tipLinkGiven_ = linkGiven;
      return;
    }
    if (t.name.empty())
      st.fail("the tip is given twice (first on line " + std::to_string(tipLine_) +
              "); a further tip needs 'name NAME'");
    if (!linkGiven) t.link = -1;  // the last link, once the joints are known
    scene_.moreTips.push_back(std::move(t));
  }

  // camera position X Y Z focal X Y Z [up X Y Z] [angle DEG]
  void camera(Statement& st) {
    if (scene_.camera) st.fail("the camera is given twice");
    Camera c;
    while (!st.done()) {
      const std::string kw = st.word("a clause");
      st.once(kw);
      if (kw == "position") {
        c.position = st.vector3(kw);
      } else if (kw == "focal") {
        c.focalPoint = st.vector3(kw);
      } else if (kw == "up") {
        c.viewUp = st.direction(kw);
      } else if (kw == "angle") {
        c.viewAngle = st.number("the view angle [deg]");
        if (!(c.viewAngle > 0.0 && c.viewAngle < 180.0))
          st.fail("the view angle must lie between 0 and 180 degrees");
      } else {
        st.fail("unknown clause " + quote(kw) + " (expected position, focal, up or angle)");
      }
    }
    if (!st.seen("position")) st.fail("missing 'position X Y Z'");
    if (!st.seen("focal")) st.fail("missing 'focal X Y Z' (the point looked at)");
    const Eigen::Vector3d view = c.focalPoint - c.position;
    if (!(view.norm() > 0.0)) st.fail("the position and the focal point coincide");
    if (view.normalized().cross(c.viewUp).norm() < 1e-6)
      st.fail("'up' must not be parallel to the direction of view");
    scene_.camera = c;
  }

  // light [type scene|camera|head] [position X Y Z] [focal X Y Z] [colour R G B] [intensity I]
  void light(Statement& st, int line) {
    Light l;
    l.line = line;
    while (!st.done()) {
      const std::string kw = st.word("a clause");
      if (kw == "colour" || kw == "color") {
        st.once(kw, "the colour");
        l.colour = st.colour(kw);
        continue;
      }
      st.once(kw);
      if (kw == "type") {
        const std::string type = st.word("the light type (scene, camera or head)");
        if (type == "scene")
          l.type = LightType::kScene;
        else if (type == "camera")
          l.type = LightType::kCamera;
        else if (type == "head")
          l.type = LightType::kHead;
        else
          st.fail("unknown light type " + quote(type) + " (expected scene, camera or head)");
      } else if (kw == "position") {
        l.position = st.vector3(kw);
      } else if (kw == "focal") {
        l.focalPoint = st.vector3(kw);
      } else if (kw == "intensity") {
        l.intensity = st.number("the intensity");
        if (l.intensity < 0.0) st.fail("the intensity must not be negative");
      } else {
        st.fail("unknown clause " + quote(kw) +
                " (expected type, position, focal, colour or intensity)");
      }
    }
    if (l.type != LightType::kHead && !((l.focalPoint - l.position).norm() > 0.0))
      st.fail("the position and the focal point coincide");
    scene_.lights.push_back(l);
  }

  // background R G B
  void background(Statement& st) {
    if (scene_.background) st.fail("the background is given twice");
    scene_.background = st.colour("background");
    if (!st.done()) st.fail("unexpected " + quote(st.text("")) + " after the colour");
  }

  // The checked absolute path of mesh `file`: relative, an .stl file, inside the mesh root
  // both as written and after following symbolic links, an existing regular file.
  fs::path resolveMesh(const Statement& st, const std::string& file) const {
    const fs::path written(file);
    if (file.empty()) st.fail("the file's path is empty");
    if (written.is_absolute() || written.has_root_name() || written.has_root_directory())
      st.fail("absolute mesh paths are refused (" + quotePath(file) +
              "); write the path relative to the script's directory");
    std::string ext = written.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](char c) {
      return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
    });
    if (ext != ".stl") st.fail("only .stl mesh files can be named (" + quotePath(file) + ")");

    // As written: '..' must not lead out of the mesh root.
    const fs::path candidate = (baseDir_ / written).lexically_normal();
    if (!inside(candidate, meshRoot_))
      st.fail(quotePath(file) + " lies outside the mesh root " + quotePath(meshRoot_.string()) +
              " (mesh paths may not leave it with '..')");

    // On disk: it exists, symbolic links stay inside the root, it is a regular file.
    std::error_code ec;
    const fs::path real = fs::canonical(candidate, ec);
    if (ec) st.fail("cannot find the mesh file " + quotePath(file) + " (" + ec.message() + ")");
    if (!inside(real, meshRoot_))
      st.fail(quotePath(file) + " leads outside the mesh root " + quotePath(meshRoot_.string()) +
              " through a symbolic link");
    if (!fs::is_regular_file(real, ec)) st.fail(quotePath(file) + " is not a regular file");
    return real;
  }

  // Checks that need the whole script: a robot and a tip, and links that exist.
  void finish(const std::string& endWhere) {
    if (!sawRobot_) throw InputError(endWhere + ": end of script: no 'robot' statement");
    if (tipLine_ == 0) throw InputError(endWhere + ": end of script: no 'tip X Y Z' statement");
    const int n = scene_.jointCount();
    const std::string joints =
        "the robot has " + std::to_string(n) + " joint" + (n == 1 ? "" : "s");
    for (const Part& p : scene_.parts)
      if (p.link > n)
        throw InputError(p.where + ": part " + p.name + ": link " + std::to_string(p.link) +
                         " does not exist (" + joints + ")");
    if (!tipLinkGiven_) scene_.tipLink = n;
    if (scene_.tipLink > n)
      throw InputError(source_ + ":" + std::to_string(tipLine_) + ": tip: link " +
                       std::to_string(scene_.tipLink) + " does not exist (" + joints + ")");
    for (Tip& t : scene_.moreTips) {
      if (t.link < 0) t.link = n;
      if (t.link > n)
        throw InputError(source_ + ":" + std::to_string(t.line) + ": tip " + t.name + ": link " +
                         std::to_string(t.link) + " does not exist (" + joints + ")");
    }
  }

  std::string source_;
  fs::path baseDir_;
  fs::path meshRoot_;
  Scene scene_;
  bool sawRobot_ = false;
  std::string robotWhere_;
  std::set<std::string> partNames_;
  int tipLine_ = 0;
  bool tipLinkGiven_ = false;
};

}  // namespace

Scene parseScriptText(const std::string& text, const std::string& nameForMessages,
                      const fs::path& baseDir, const ScriptOptions& options) {
  // Refuse oversized input before looking at it.
  if (text.size() > kMaxScriptBytes)
    throw InputError(nameForMessages + ": the script is larger than " +
                     std::to_string(kMaxScriptBytes) + " bytes");
  return Parser(nameForMessages, baseDir, options).parse(text);
}

std::string partStatementWithScale(const Part& part, const Eigen::Vector3d& scale) {
  ERGON_ASSERT((scale.array() > 0.0).all());
  // The shortest text of a number that reads back as exactly it.
  const auto number = [](double x) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
    return std::string(buffer, ec == std::errc() ? end : buffer);
  };
  // The line's words as written (quoted ones quoted again), its scale clause (the keyword and
  // one or three numbers) left out; then the new clause at the end.
  const std::vector<Token> tokens = tokenize(part.statement, part.where);
  std::string out;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (i >= 2 && !tokens[i].quoted && tokens[i].text == "scale") {
      std::size_t values = 0;
      while (values < 3 && i + 1 < tokens.size() && isNumber(tokens[i + 1])) {
        ++i;
        ++values;
      }
      continue;
    }
    out += (out.empty() ? "" : " ") +
           (tokens[i].quoted ? "\"" + tokens[i].text + "\"" : tokens[i].text);
  }
  out += " scale " + number(scale.x());
  if (scale.y() != scale.x() || scale.z() != scale.x())
    out += " " + number(scale.y()) + " " + number(scale.z());
  return out;
}

Scene parseScript(const std::string& path, const ScriptOptions& options) {
  // Check the size first, then read the whole file; meshes are relative to its directory.
  std::error_code ec;
  const auto size = fs::file_size(path, ec);
  if (!ec && size > kMaxScriptBytes)
    throw InputError(path + ": the script is larger than " + std::to_string(kMaxScriptBytes) +
                     " bytes");
  const std::string text = readFile(path);
  fs::path dir = fs::path(path).parent_path();
  if (dir.empty()) dir = ".";
  return parseScriptText(text, path, dir, options);
}

}  // namespace ergon::scene
