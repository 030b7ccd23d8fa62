// Formatting and strict parsing of protocol lines (grammar in docs/protocol.md).

#include "ergon/ipc/message.h"

#include <charconv>
#include <cmath>
#include <set>
#include <system_error>
#include <utility>

#include "ergon/base/error.h"

namespace ergon::ipc {

namespace {

// Reads the space-separated fields of a line that has already been checked for stray spaces.
class FieldReader {
 public:
  explicit FieldReader(std::string_view line) : line_(line) {}

  // The next field, or false at the end of the line.
  bool next(std::string_view& field) {
    if (pos_ >= line_.size()) return false;
    std::size_t end = line_.find(' ', pos_);
    if (end == std::string_view::npos) end = line_.size();
    field = line_.substr(pos_, end - pos_);
    pos_ = end + 1;
    return true;
  }

  // Everything after the fields read so far (the ERROR text).
  std::string_view rest() const {
    return pos_ >= line_.size() ? std::string_view() : line_.substr(pos_);
  }

  bool atEnd() const { return pos_ >= line_.size(); }

 private:
  std::string_view line_;
  std::size_t pos_ = 0;
};

// Fills `error` and returns false, for the one-line `return fail(...)` in the parser.
bool fail(ProtocolError& error, ErrorCode code, std::uint64_t seq, std::string text) {
  error.code = code;
  error.seq = seq;
  error.text = std::move(text);
  return false;
}

// Quotes a field for an error text, cut to 40 characters.
std::string quoted(std::string_view field) {
  if (field.size() > 40) return "'" + std::string(field.substr(0, 40)) + "...'";
  return "'" + std::string(field) + "'";
}

// True when `s` is an unsigned decimal integer without sign or leading zeros.
bool isUnsignedText(std::string_view s) {
  if (s.empty() || s.size() > 20) return false;
  if (s.size() > 1 && s[0] == '0') return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// Parses an unsigned integer field (seq, counts, version).
bool parseUnsigned(std::string_view s, std::uint64_t& value) {
  if (!isUnsignedText(s)) return false;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && ptr == s.data() + s.size();
}

// True when `s` spells NaN or an infinity in any of the usual ways.
bool isNonFiniteText(std::string_view s) {
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) s.remove_prefix(1);
  std::string lower;
  for (char c : s)
    lower += static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return lower == "nan" || lower == "inf" || lower == "infinity" || lower.rfind("nan(", 0) == 0;
}

// True when `s` matches  ["-"] 1*DIGIT ["." 1*DIGIT] [("e"/"E") ["+"/"-"] 1*DIGIT].
bool isDecimalText(std::string_view s) {
  std::size_t i = 0;
  auto digits = [&]() {
    std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9')
      ++i;
    return i > start;
  };
  if (i < s.size() && s[i] == '-') ++i;
  if (!digits()) return false;
  if (i < s.size() && s[i] == '.') {
    ++i;
    if (!digits()) return false;
  }
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if (!digits()) return false;
  }
  return i == s.size();
}

// Parses a number field; on failure fills `error` (code number or non-finite).
bool parseNumber(std::string_view s, double& value, const char* what, std::uint64_t seq,
                 ProtocolError& error) {
  // NaN and infinities are named as such; anything else off the grammar is "number".
  if (isNonFiniteText(s))
    return fail(error, ErrorCode::NonFinite, seq,
                std::string(what) + " " + quoted(s) + " is not finite");
  if (!isDecimalText(s))
    return fail(error, ErrorCode::Number, seq,
                std::string(what) + " " + quoted(s) + " is not a decimal number");
  // Convert exactly; values beyond the range of a double are refused.
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (ec == std::errc::result_out_of_range || (ec == std::errc() && !std::isfinite(value)))
    return fail(error, ErrorCode::Number, seq,
                std::string(what) + " " + quoted(s) + " is out of the range of a double");
  if (ec != std::errc() || ptr != s.data() + s.size())
    return fail(error, ErrorCode::Number, seq,
                std::string(what) + " " + quoted(s) + " is not a decimal number");
  return true;
}

// Checks the characters and spaces of a whole line.
bool checkLine(std::string_view line, ProtocolError& error) {
  // Length (the LF counts), then emptiness.
  if (line.size() + 1 > kMaxLineLength)
    return fail(error, ErrorCode::TooLong, 0,
                "line of " + std::to_string(line.size() + 1) + " bytes exceeds the limit of " +
                    std::to_string(kMaxLineLength));
  if (line.empty()) return fail(error, ErrorCode::Syntax, 0, "empty line");
  // Only printable ASCII, single spaces between fields, none at the ends.
  for (std::size_t i = 0; i < line.size(); ++i) {
    auto c = static_cast<unsigned char>(line[i]);
    if (c < 0x20 || c > 0x7e)
      return fail(error, ErrorCode::Syntax, 0,
                  "byte " + std::to_string(c) + " at column " + std::to_string(i + 1) +
                      " is not printable ASCII");
    if (c == ' ' && (i == 0 || i + 1 == line.size() || line[i + 1] == ' '))
      return fail(error, ErrorCode::Syntax, 0,
                  "stray space at column " + std::to_string(i + 1) +
                      " (fields are separated by exactly one space)");
  }
  return true;
}

// Parses `count` names of HELLO into `names`.
bool parseNames(FieldReader& fields, std::uint64_t count, const char* what,
                std::vector<std::string>& names, ProtocolError& error) {
  names.clear();
  std::set<std::string_view> seen;
  std::string_view f;
  for (std::uint64_t i = 0; i < count; ++i) {
    if (!fields.next(f))
      return fail(error, ErrorCode::Count, 0,
                  "HELLO declares " + std::to_string(count) + " " + what + " names but lists " +
                      std::to_string(i));
    if (!isValidName(f)) return fail(error, ErrorCode::Name, 0, "invalid name " + quoted(f));
    if (!seen.insert(f).second)
      return fail(error, ErrorCode::Name, 0,
                  std::string("duplicate ") + what + " name " + quoted(f));
    names.emplace_back(f);
  }
  return true;
}

// Parses the version part "ergon-ipc <version>" of HELLO and READY.
bool parseVersion(FieldReader& fields, const char* keyword, int& version, ProtocolError& error) {
  std::string_view name, number;
  // A missing field is a syntax error; a present one that differs is a version mismatch.
  if (!fields.next(name))
    return fail(
        error, ErrorCode::Syntax, 0,
        std::string(keyword) + " without the protocol name '" + std::string(kProtocolName) + "'");
  if (name != kProtocolName)
    return fail(error, ErrorCode::Version, 0,
                std::string(keyword) + ": unknown protocol " + quoted(name) + ", expected '" +
                    std::string(kProtocolName) + "'");
  std::uint64_t v = 0;
  if (!fields.next(number))
    return fail(error, ErrorCode::Syntax, 0,
                std::string(keyword) + " without the protocol version");
  if (!parseUnsigned(number, v) || v != kProtocolVersion)
    return fail(error, ErrorCode::Version, 0,
                std::string(keyword) + ": unsupported protocol version " + quoted(number) +
                    ", this side speaks " + std::to_string(kProtocolVersion));
  version = static_cast<int>(v);
  return true;
}

// Parses "<seq> <t> <values>..." of STEP and REPLY.
bool parseValues(FieldReader& fields, Message& out, ProtocolError& error) {
  // The sequence number and the time.
  const char* keyword = out.kind == MessageKind::Step ? "STEP" : "REPLY";
  std::string_view f;
  if (!fields.next(f))
    return fail(error, ErrorCode::Syntax, 0, std::string(keyword) + " without seq");
  if (!parseUnsigned(f, out.seq))
    return fail(error, ErrorCode::Number, 0,
                std::string(keyword) + " seq " + quoted(f) + " is not an unsigned integer");
  if (!fields.next(f))
    return fail(error, ErrorCode::Syntax, out.seq, std::string(keyword) + " without time");
  if (!parseNumber(f, out.t, "time", out.seq, error)) return false;
  // The values, as many as there are fields left.
  out.values.clear();
  while (fields.next(f)) {
    double v = 0.0;
    std::string what = "value " + std::to_string(out.values.size() + 1);
    if (!parseNumber(f, v, what.c_str(), out.seq, error)) return false;
    out.values.push_back(v);
  }
  return true;
}

// Throws InternalError when a number cannot be sent.
void requireFinite(double v) {
  if (!std::isfinite(v))
    throw InternalError("ergon::ipc: cannot send the non-finite number " + std::to_string(v));
}

}  // namespace

std::string_view toString(MessageKind kind) {
  // One keyword per kind.
  switch (kind) {
    case MessageKind::Hello:
      return "HELLO";
    case MessageKind::Ready:
      return "READY";
    case MessageKind::Step:
      return "STEP";
    case MessageKind::Reply:
      return "REPLY";
    case MessageKind::Error:
      return "ERROR";
    case MessageKind::Bye:
      return "BYE";
  }
  return "?";
}

bool isValidName(std::string_view name) {
  // Length, then the allowed characters.
  if (name.empty() || name.size() > kMaxNameLength) return false;
  for (char c : name) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '.' || c == '-' || c == ':' || c == '/' || c == '[' || c == ']';
    if (!ok) return false;
  }
  return true;
}

void appendNumber(std::string& out, double value) {
  // Shortest round-trip text; a double never needs more than 32 characters.
  char buf[32];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  ERGON_ASSERT(ec == std::errc());
  out.append(buf, ptr);
}

std::string sanitizeText(std::string_view text) {
  // Replace non-printables, collapse spaces, trim, cut.
  std::string out;
  for (char ch : text) {
    auto c = static_cast<unsigned char>(ch);
    char put = (c == '\t' || c == '\n' || c == '\r') ? ' ' : (c < 0x20 || c > 0x7e) ? '?' : ch;
    if (put == ' ' && (out.empty() || out.back() == ' ')) continue;
    out += put;
    if (out.size() >= 1024) break;
  }
  while (!out.empty() && out.back() == ' ')
    out.pop_back();
  return out;
}

Message Message::hello(std::vector<std::string> jointNames, std::vector<std::string> returnNames) {
  Message m;
  m.kind = MessageKind::Hello;
  m.jointNames = std::move(jointNames);
  m.returnNames = std::move(returnNames);
  return m;
}

Message Message::ready() {
  Message m;
  m.kind = MessageKind::Ready;
  return m;
}

Message Message::step(std::uint64_t seq, double t, std::vector<double> values) {
  Message m;
  m.kind = MessageKind::Step;
  m.seq = seq;
  m.t = t;
  m.values = std::move(values);
  return m;
}

Message Message::reply(std::uint64_t seq, double t, std::vector<double> values) {
  Message m = step(seq, t, std::move(values));
  m.kind = MessageKind::Reply;
  return m;
}

Message Message::error(std::uint64_t seq, ErrorCode code, std::string text) {
  Message m;
  m.kind = MessageKind::Error;
  m.seq = seq;
  m.code = code;
  m.text = std::move(text);
  return m;
}

Message Message::bye() {
  return Message();
}

void Message::appendValues(std::string& out, MessageKind kind, std::uint64_t seq, double t,
                           const std::vector<double>& values) {
  // Keyword, seq, time, values, LF.
  ERGON_ASSERT(kind == MessageKind::Step || kind == MessageKind::Reply);
  out += toString(kind);
  out += ' ';
  out += std::to_string(seq);
  requireFinite(t);
  out += ' ';
  appendNumber(out, t);
  for (double v : values) {
    requireFinite(v);
    out += ' ';
    appendNumber(out, v);
  }
  out += '\n';
}

void Message::appendTo(std::string& out) const {
  // The version header of HELLO and READY.
  auto header = [&](std::string_view keyword) {
    out += keyword;
    out += ' ';
    out += kProtocolName;
    out += ' ';
    out += std::to_string(version);
  };
  // A counted list of names of HELLO.
  auto names = [&](const char* label, const std::vector<std::string>& list) {
    out += ' ';
    out += label;
    out += ' ';
    out += std::to_string(list.size());
    for (const auto& n : list) {
      if (!isValidName(n))
        throw InternalError("ergon::ipc: cannot send the invalid name '" + n + "'");
      out += ' ';
      out += n;
    }
  };
  // One branch per kind.
  switch (kind) {
    case MessageKind::Hello:
      header("HELLO");
      names("joints", jointNames);
      names("returns", returnNames);
      out += '\n';
      break;
    case MessageKind::Ready:
      header("READY");
      out += '\n';
      break;
    case MessageKind::Step:
    case MessageKind::Reply:
      appendValues(out, kind, seq, t, values);
      break;
    case MessageKind::Error: {
      out += "ERROR ";
      out += std::to_string(seq);
      out += ' ';
      out += toString(code);
      std::string clean = sanitizeText(text);
      if (!clean.empty()) {
        out += ' ';
        out += clean;
      }
      out += '\n';
      break;
    }
    case MessageKind::Bye:
      out += "BYE\n";
      break;
  }
}

std::string Message::format() const {
  std::string out;
  appendTo(out);
  return out;
}

bool Message::parse(std::string_view line, Message& out, ProtocolError& error) {
  // Characters and spacing first, then the keyword.
  if (!checkLine(line, error)) return false;
  FieldReader fields(line);
  std::string_view keyword;
  fields.next(keyword);
  out.seq = 0;

  // HELLO ergon-ipc 1 joints <n> <name>*n returns <m> <name>*m
  if (keyword == "HELLO") {
    out.kind = MessageKind::Hello;
    if (!parseVersion(fields, "HELLO", out.version, error)) return false;
    std::string_view f;
    std::uint64_t n = 0, m = 0;
    // A field that is missing (the line ends early) is a syntax error; "returns" in the
    // wrong place means the joint count does not match the names.
    if (!fields.next(f) || f != "joints")
      return fail(error, ErrorCode::Syntax, 0, "HELLO: expected 'joints' after the version");
    if (!fields.next(f)) return fail(error, ErrorCode::Syntax, 0, "HELLO without a joint count");
    if (!parseUnsigned(f, n))
      return fail(error, ErrorCode::Number, 0,
                  "HELLO: joint count " + quoted(f) + " is not an unsigned integer");
    if (!parseNames(fields, n, "joint", out.jointNames, error)) return false;
    if (!fields.next(f))
      return fail(error, ErrorCode::Syntax, 0,
                  "HELLO without 'returns' after " + std::to_string(n) + " joint names");
    if (f != "returns")
      return fail(error, ErrorCode::Count, 0,
                  "HELLO: expected 'returns' after " + std::to_string(n) + " joint names, found " +
                      quoted(f));
    if (!fields.next(f)) return fail(error, ErrorCode::Syntax, 0, "HELLO without a return count");
    if (!parseUnsigned(f, m))
      return fail(error, ErrorCode::Number, 0,
                  "HELLO: return count " + quoted(f) + " is not an unsigned integer");
    if (!parseNames(fields, m, "returned-value", out.returnNames, error)) return false;
    if (!fields.atEnd())
      return fail(error, ErrorCode::Count, 0,
                  "HELLO: extra fields after " + std::to_string(m) + " returned-value names");
    return true;
  }

  // READY ergon-ipc 1
  if (keyword == "READY") {
    out.kind = MessageKind::Ready;
    if (!parseVersion(fields, "READY", out.version, error)) return false;
    if (!fields.atEnd()) return fail(error, ErrorCode::Syntax, 0, "READY: extra fields");
    return true;
  }

  // STEP <seq> <t> <v>*   and   REPLY <seq> <t> <r>*
  if (keyword == "STEP" || keyword == "REPLY") {
    out.kind = keyword == "STEP" ? MessageKind::Step : MessageKind::Reply;
    return parseValues(fields, out, error);
  }

  // ERROR <seq> <code> [<text>]
  if (keyword == "ERROR") {
    out.kind = MessageKind::Error;
    std::string_view f;
    if (!fields.next(f)) return fail(error, ErrorCode::Syntax, 0, "ERROR without seq");
    if (!parseUnsigned(f, out.seq))
      return fail(error, ErrorCode::Number, 0,
                  "ERROR: seq " + quoted(f) + " is not an unsigned integer");
    if (!fields.next(f)) return fail(error, ErrorCode::Syntax, out.seq, "ERROR without code");
    auto code = errorCodeFromString(f);
    if (!code) return fail(error, ErrorCode::Syntax, out.seq, "ERROR: unknown code " + quoted(f));
    out.code = *code;
    out.text = std::string(fields.rest());
    return true;
  }

  // BYE
  if (keyword == "BYE") {
    out.kind = MessageKind::Bye;
    if (!fields.atEnd()) return fail(error, ErrorCode::Syntax, 0, "BYE: extra fields");
    return true;
  }

  return fail(error, ErrorCode::Keyword, 0, "unknown keyword " + quoted(keyword));
}

}  // namespace ergon::ipc
